"""The OpenAPI spec as the service answers: the token scheme only on the operations that need
it (changes, when the service is exposed), and 413 on every operation that reads a body."""

from typing import Any

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi

from app.deps import SAFE_METHODS

ERROR = {"application/json": {"schema": {"$ref": "#/components/schemas/ErrorOut"}}}
BEARER = "bearerToken"


def install_openapi(app: FastAPI, requires_token: bool, max_body_bytes: int) -> None:
    """Have `app` serve its spec with what the route declarations cannot say."""

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            spec = get_openapi(title=app.title, version=app.version,
                               description=app.description, routes=app.routes)
            for path, operations in spec.get("paths", {}).items():
                for method, operation in operations.items():
                    _complete(operation, path, method, requires_token, max_body_bytes)
            if requires_token:
                spec.setdefault("components", {})["securitySchemes"] = {BEARER: {
                    "type": "http", "scheme": "bearer",
                    "description": "The service token (CITYNAV_TOKEN), needed for changes "
                                   "because the service is bound to a non-loopback address."}}
            app.openapi_schema = spec
        return app.openapi_schema

    app.openapi = openapi  # type: ignore[method-assign]


def _complete(operation: dict, path: str, method: str, requires_token: bool,
              max_body_bytes: int) -> None:
    responses = operation.setdefault("responses", {})
    if "requestBody" in operation:
        responses["413"] = {"description": f"The body is larger than {max_body_bytes} bytes.",
                            "content": ERROR}
    if requires_token and path.startswith("/api") and method.upper() not in SAFE_METHODS:
        operation["security"] = [{BEARER: []}]
        responses["401"] = {"description": "The service token is missing or wrong.",
                            "content": ERROR}
