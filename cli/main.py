"""The `citynav` command: every user-facing entry point (DESIGN.md, "Command line").

Each command group lives in its own module and is registered here; `cli/` is the only package
that imports from all of sim/, policies/, app/ and frontend/.
"""

import typer

from cli import bench_commands, perception_commands, site_commands
from cli.common import setup_logging

app = typer.Typer(name="citynav", no_args_is_help=True, add_completion=False,
                  help="Autonomous navigation for a wheeled-legged robot in a city digital twin.")
site_commands.register(app)
perception_commands.register(app)
app.add_typer(bench_commands.bench_app, name="bench")


def main() -> None:
    setup_logging()
    app()


if __name__ == "__main__":
    main()
