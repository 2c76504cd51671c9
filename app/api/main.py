"""The REST API under /api: one router per resource; changes need the token when exposed."""

from fastapi import APIRouter, Depends

from app.api.routes import graph, missions, routes, sites
from app.deps import require_token

api_router = APIRouter(prefix="/api", dependencies=[Depends(require_token)])
api_router.include_router(sites.router)
api_router.include_router(graph.router)
api_router.include_router(routes.router)
api_router.include_router(missions.router)
