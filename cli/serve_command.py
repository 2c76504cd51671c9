"""`citynav serve`: the dashboard, REST service (uvicorn) and 3D view (viser) in one process.

viser runs its own server thread; uvicorn runs in the main thread. Both share one set of
services (mission store, site graphs), so a goal clicked in the view is a mission in the API.
"""

from typing import Annotated

import typer

from cli.common import MapsOption, fail, log, maps_dir


def register(app: typer.Typer) -> None:
    app.command("serve")(serve)


def serve(
    site: Annotated[str | None, typer.Option("--site", help="Site the 3D view opens "
                                             "(default: CITYNAV_SITE or 'default').")] = None,
    host: Annotated[str | None, typer.Option(help="Address to bind (default 127.0.0.1; "
                                             "others need CITYNAV_TOKEN).")] = None,
    port: Annotated[int | None, typer.Option(help="REST service port (default 8000).")] = None,
    viewer_port: Annotated[int | None, typer.Option(
        "--viewer-port", help="3D view port (default 8080).")] = None,
    maps: MapsOption = None,
) -> None:
    """Serve the dashboard: REST API (/docs) and the 3D view of a site."""
    import uvicorn
    from pydantic import ValidationError

    from app.main import create_app
    from app.services import Services
    from app.settings import Settings
    from frontend.view import DashboardView
    from sim.site import SiteError

    given = {"site": site, "host": host, "port": port, "viewer_port": viewer_port,
             "maps": maps_dir(maps) if maps else None}
    try:
        settings = Settings(**{k: v for k, v in given.items() if v is not None})
    except ValidationError as err:
        fail("; ".join(e["msg"].removeprefix("Value error, ") for e in err.errors()))
    services = Services.create(settings)
    try:
        view = DashboardView(services, settings.site, host=settings.host,
                             port=settings.viewer_port)
    except SiteError as err:
        services.close()
        fail(str(err))
    services.viewer_port = view.server.get_port()
    services.start()
    log.info("3D view on http://%s:%s/  -  service on http://%s:%s/ (API docs at /docs)",
             settings.host, services.viewer_port, settings.host, settings.port)
    try:
        uvicorn.run(create_app(services=services), host=settings.host, port=settings.port,
                    log_level="info")
    finally:
        view.stop()
        services.close()
