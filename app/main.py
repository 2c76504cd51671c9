"""The FastAPI application: `create_app()`; state is made in the lifespan, not at import."""

from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI, Request
from fastapi.responses import JSONResponse

from app.api.main import api_router
from app.api.routes import home
from app.autonomy.graph import GraphError
from app.limits import BodySizeLimit
from app.missions import MissionNotFound
from app.planning import GoalError
from app.services import Services
from app.settings import Settings
from app.site_graphs import GraphRejected
from app.store import InvalidTransition
from sim.site import SiteError


def create_app(settings: Settings | None = None, services: Services | None = None) -> FastAPI:
    """The service; pass `services` to share them with the 3D view (they are then not closed
    here), or `settings` to have the lifespan make its own."""

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        owned = services is None
        app.state.services = services or Services.create(settings or Settings())
        try:
            yield
        finally:
            if owned:
                app.state.services.close()

    max_body = (services.settings if services else settings or Settings()).max_body_bytes
    app = FastAPI(title="citynav", lifespan=lifespan,
                  description="Navigation graphs, routes and missions for the citynav robot. "
                              "The 3D view runs on its own port (see the home page).")
    app.add_middleware(BodySizeLimit, max_bytes=max_body)
    app.include_router(api_router)
    app.include_router(home.router)
    _add_error_handlers(app)
    return app


def _problems(err: GraphRejected | GraphError) -> list[dict]:
    return [p.__dict__ for p in err.problems]


def _add_error_handlers(app: FastAPI) -> None:
    """Domain errors raised below the handlers become 4xx answers that say what is wrong."""

    @app.exception_handler(GraphRejected)
    async def graph_rejected(_: Request, err: GraphRejected) -> JSONResponse:
        return JSONResponse({"detail": "graph refused, nothing saved: " + str(err),
                             "problems": _problems(err)}, status_code=422)

    @app.exception_handler(GraphError)
    async def graph_broken(_: Request, err: GraphError) -> JSONResponse:
        return JSONResponse({"detail": "the saved graph file has errors; replace it (PUT): "
                             + str(err), "problems": _problems(err)}, status_code=409)

    @app.exception_handler(GoalError)
    async def goal_error(_: Request, err: GoalError) -> JSONResponse:
        return JSONResponse({"detail": str(err)}, status_code=422)

    @app.exception_handler(MissionNotFound)
    async def mission_not_found(_: Request, err: MissionNotFound) -> JSONResponse:
        return JSONResponse({"detail": str(err)}, status_code=404)

    @app.exception_handler(InvalidTransition)
    async def invalid_transition(_: Request, err: InvalidTransition) -> JSONResponse:
        return JSONResponse({"detail": str(err)}, status_code=409)

    @app.exception_handler(SiteError)
    async def site_error(_: Request, err: SiteError) -> JSONResponse:
        return JSONResponse({"detail": str(err)}, status_code=404)
