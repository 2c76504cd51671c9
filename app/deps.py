"""Dependencies of the route handlers, as `Annotated` aliases."""

import secrets
from typing import Annotated

from fastapi import Depends, HTTPException, Path, Request

from app.missions import MissionService
from app.schemas import SITE_NAME
from app.services import Services
from app.settings import Settings
from app.site_graphs import SiteGraph, SiteGraphs
from app.store import Store
from sim.site import Site, SiteError


def get_services(request: Request) -> Services:
    return request.app.state.services


ServicesDep = Annotated[Services, Depends(get_services)]


def get_settings(services: ServicesDep) -> Settings:
    return services.settings


def get_store(services: ServicesDep) -> Store:
    return services.store


def get_graphs(services: ServicesDep) -> SiteGraphs:
    return services.graphs


def get_missions(services: ServicesDep) -> MissionService:
    return services.missions


SettingsDep = Annotated[Settings, Depends(get_settings)]
StoreDep = Annotated[Store, Depends(get_store)]
GraphsDep = Annotated[SiteGraphs, Depends(get_graphs)]
MissionsDep = Annotated[MissionService, Depends(get_missions)]
SiteName = Annotated[str, Path(pattern=SITE_NAME, description="Folder name under maps/.")]
MissionId = Annotated[int, Path(ge=1, le=2**62)]
VersionNo = Annotated[int, Path(ge=1, le=2**62)]


def get_site(site: SiteName, graphs: GraphsDep) -> Site:
    if site not in graphs.site_names():
        raise HTTPException(404, f"no site {site!r}")
    try:
        return graphs.site(site)
    except SiteError as err:
        raise HTTPException(409, f"site {site!r} cannot be used: {err}") from err


SiteDep = Annotated[Site, Depends(get_site)]


def get_site_graph(site: SiteDep, graphs: GraphsDep) -> SiteGraph:
    """The site's graph; a broken graph file gives 409 (GraphError, see app.main)."""
    return graphs.get(site.name)


SiteGraphDep = Annotated[SiteGraph, Depends(get_site_graph)]

SAFE_METHODS = ("GET", "HEAD", "OPTIONS")


def require_token(request: Request, settings: SettingsDep) -> None:
    """Mutating requests need the bearer token when the service is exposed.

    The header is read here rather than through a security dependency, so that the OpenAPI
    spec declares the scheme only where it applies (see app.api.openapi).
    """
    if request.method in SAFE_METHODS or not settings.requires_token:
        return
    expected = settings.token.get_secret_value() if settings.token else ""
    scheme, _, given = request.headers.get("authorization", "").partition(" ")
    if scheme.lower() != "bearer":
        given = ""
    given = given.strip()
    if not given or not secrets.compare_digest(given.encode(), expected.encode()):
        raise HTTPException(401, "this change needs the service token (Authorization: Bearer)",
                            headers={"WWW-Authenticate": "Bearer"})
