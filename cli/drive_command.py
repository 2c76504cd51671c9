"""`citynav drive`: the LLC alone follows a fixed velocity command in a site."""

from typing import Annotated

import typer

from cli.common import JsonOption, MapsOption, emit, fail, maps_dir


def register(app: typer.Typer) -> None:
    app.command("drive")(drive)


def _command(text: str) -> tuple[float, float, float]:
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        values = ()
    if len(values) != 3:
        raise typer.BadParameter("expected VX,VY,WZ, e.g. 1.0,0,0")
    return values


def drive(site: Annotated[str, typer.Option("--site", help="Site to drive in.")],
          cmd: Annotated[str, typer.Option("--cmd", help="VX,VY,WZ (m/s, m/s, rad/s).")],
          seconds: Annotated[float, typer.Option("--seconds", min=0.1, max=3600)] = 10.0,
          controller: Annotated[str, typer.Option(help="llc (student) or llc-teacher.")] = "llc",
          maps: MapsOption = None, as_json: JsonOption = False) -> None:
    """Follow a constant velocity command from the site's spawn; print tracking and COT."""
    from policies.checkpoints import CheckpointError
    from policies.llc.drive import drive as run_drive
    from sim.site import SiteError, load_site

    command = _command(cmd)
    try:
        result = run_drive(load_site(site, maps_dir(maps)), command, seconds, controller)
    except (SiteError, CheckpointError) as err:
        fail(str(err))
    emit(result, as_json)
