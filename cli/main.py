"""The `citynav` command: every user-facing entry point (DESIGN.md, "Command line").

Each command group lives in its own module and is registered here; `cli/` is the only package
that imports from all of sim/, policies/, app/ and frontend/.
"""

import typer

from cli import (
    bench_commands,
    drive_command,
    graph_commands,
    mission_command,
    perception_commands,
    serve_command,
    site_commands,
    train_commands,
)
from cli.common import setup_logging

app = typer.Typer(name="citynav", no_args_is_help=True, add_completion=False,
                  help="Autonomous navigation for a wheeled-legged robot in a city digital twin.")
site_commands.register(app)
drive_command.register(app)
perception_commands.register(app)
graph_commands.register(app)
mission_command.register(app)
serve_command.register(app)
app.add_typer(bench_commands.bench_app, name="bench")
app.add_typer(train_commands.train_app, name="train")


def main() -> None:
    setup_logging()
    app()


if __name__ == "__main__":
    main()
