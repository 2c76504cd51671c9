"""`citynav sites` and `citynav prescan`."""

import typer

from cli.common import JsonOption, MapsOption, emit, fail, maps_dir
from sim.site import SiteError, list_sites, load_site


def register(app: typer.Typer) -> None:
    app.command("sites")(sites)
    app.command("prescan")(prescan)


def sites(maps: MapsOption = None, as_json: JsonOption = False) -> None:
    """List the sites under the maps folder."""
    root = maps_dir(maps)
    names = list_sites(root)
    if as_json:
        emit({"maps": str(root), "sites": names}, True)
        return
    for name in names:
        try:
            typer.echo(f"{name}\t{load_site(name, root).description}")
        except SiteError as err:
            typer.echo(f"{name}\t(invalid: {err})")


def prescan(site: str = typer.Option(..., "--site", help="Site to survey."),
            maps: MapsOption = None, as_json: JsonOption = False) -> None:
    """Survey the twin with a simulated handheld scanner -> maps/SITE/prescan.ply."""
    from sim.prescan import survey_site

    try:
        result = survey_site(load_site(site, maps_dir(maps)))
    except SiteError as err:
        fail(str(err))
    emit(result, as_json)
