"""The FastAPI application: `create_app()`; state is made in the lifespan, not at import.

The API docs (/docs, /redoc) work without a network (see app.api.docs).
"""

import math
import re
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from typing import Any

from fastapi import FastAPI, Request
from fastapi.encoders import jsonable_encoder
from fastapi.exception_handlers import http_exception_handler
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse, Response
from starlette.exceptions import HTTPException as StarletteHTTPException

from app.api.docs import install_docs
from app.api.main import api_router
from app.api.openapi import install_openapi
from app.api.routes import home, review
from app.autonomy.graph import GraphError
from app.limits import BodySizeLimit, FiniteJson
from app.missions import MissionNotFound
from app.planning import GoalError, GoalNotFound
from app.services import Services
from app.settings import Settings
from app.site_graphs import GraphRejected, GraphWouldEmpty
from app.store import InvalidTransition
from sim.site import SiteError


def create_app(settings: Settings | None = None, services: Services | None = None) -> FastAPI:
    """The service; pass `services` to share them with the 3D view (they are then not closed
    here), or `settings` to have the lifespan make its own."""

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        owned = services is None
        app.state.services = services or Services.create(settings or Settings())
        if owned:
            app.state.services.start()
        try:
            yield
        finally:
            if owned:
                app.state.services.close()

    known = services.settings if services else settings or Settings()
    app = FastAPI(title="citynav", lifespan=lifespan, docs_url=None, redoc_url=None,
                  description="Navigation graphs, routes and missions for the citynav robot. "
                              "The 3D view runs on its own port (see the home page).")
    install_docs(app)
    app.add_middleware(FiniteJson)
    app.add_middleware(BodySizeLimit, max_bytes=known.max_body_bytes)  # outermost: runs first
    app.include_router(api_router)
    app.include_router(home.router)
    app.include_router(review.router)
    _add_error_handlers(app)
    install_openapi(app, known.requires_token, known.max_body_bytes)
    return app


def _problems(err: GraphRejected | GraphError) -> list[dict]:
    return [p.__dict__ for p in err.problems]


def allowed_methods(app: FastAPI, path: str) -> list[str]:
    """The methods the spec gives a concrete path (HEAD where there is GET); [] if none."""
    methods: set[str] = set()
    for template, operations in app.openapi().get("paths", {}).items():
        pattern = re.sub(r"\\{[^/]+?\\}", "[^/]+", re.escape(template))
        if re.fullmatch(pattern, path):
            methods |= {m.upper() for m in operations}
    return sorted(methods | ({"HEAD"} if "GET" in methods else set()))


def _echo(value: Any) -> Any:
    """A validation error's input or context as JSON can carry it: numbers that are not finite
    as text, long texts cut (a 5 MB name is not sent back)."""
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    if isinstance(value, str) and len(value) > 200:
        return f"{value[:200]}... ({len(value)} characters)"
    if isinstance(value, dict):
        return {_echo(k): _echo(v) for k, v in list(value.items())[:50]}
    if isinstance(value, list | tuple):
        return [_echo(v) for v in value[:50]]
    return value


def _add_error_handlers(app: FastAPI) -> None:
    """Domain errors raised below the handlers become 4xx answers that say what is wrong."""

    @app.exception_handler(StarletteHTTPException)
    async def http_error(request: Request, err: StarletteHTTPException) -> Response:
        """405 lists every method of the path in `Allow` (Starlette names one route's only)."""
        methods = allowed_methods(app, request.url.path) if err.status_code == 405 else None
        if methods:
            err.headers = {**(err.headers or {}), "Allow": ", ".join(methods)}
        return await http_exception_handler(request, err)

    @app.exception_handler(RequestValidationError)
    async def invalid_request(_: Request, err: RequestValidationError) -> JSONResponse:
        return JSONResponse({"detail": _echo(jsonable_encoder(err.errors()))}, status_code=422)

    @app.exception_handler(GoalNotFound)
    async def goal_not_found(_: Request, err: GoalNotFound) -> JSONResponse:
        return JSONResponse({"detail": str(err)}, status_code=404)

    @app.exception_handler(GraphWouldEmpty)
    async def graph_would_empty(_: Request, err: GraphWouldEmpty) -> JSONResponse:
        return JSONResponse({"detail": "not done, nothing saved: " + str(err),
                             "problems": _problems(err)}, status_code=409)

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
