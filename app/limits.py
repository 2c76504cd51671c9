"""Limits on request bodies, as plain ASGI middleware: their size (chunked uploads included)
and their numbers (JSON has no NaN or Infinity, though Python's reader takes them)."""

import email.message
import json

from starlette.types import ASGIApp, Message, Receive, Scope, Send


class BodySizeLimit:
    """Answers 413 to any request whose body is larger than `max_bytes`.

    A declared Content-Length is checked up front (the server holds the client to it); a body
    without one (chunked) is read here up to the limit and then handed on.
    """

    def __init__(self, app: ASGIApp, max_bytes: int):
        self.app = app
        self.max_bytes = max_bytes

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        declared = dict(scope.get("headers") or []).get(b"content-length")
        if declared is not None:
            if not declared.isdigit() or int(declared) > self.max_bytes:
                await self._refuse(send)
                return
            await self.app(scope, receive, send)
            return
        body = bytearray()
        while True:
            message = await receive()
            if message["type"] != "http.request":
                return  # client went away
            body += message.get("body", b"")
            if len(body) > self.max_bytes:
                await self._refuse(send)
                return
            if not message.get("more_body", False):
                break
        await self.app(scope, replaying(body, receive), send)

    async def _refuse(self, send: Send) -> None:
        await _send_json(send, 413, {"detail": f"request body larger than {self.max_bytes} "
                                               "bytes"})


class FiniteJson:
    """Answers 422 to a JSON body that holds NaN or Infinity, or is not text.

    Python's JSON reader takes `NaN`, `Infinity` and `-Infinity`; let through, they would reach
    the graph files (which other readers then cannot parse) or break the 422 answer that
    echoes them. Each body of a request that may change something is read here once (the size
    limit outside this middleware bounds it) and handed on unchanged; other malformed JSON is
    left to FastAPI, which answers it with 422 too.
    """

    METHODS = ("POST", "PUT", "PATCH", "DELETE")

    def __init__(self, app: ASGIApp):
        self.app = app

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http" or scope["method"] not in self.METHODS or not _is_json(
                dict(scope.get("headers") or []).get(b"content-type")):
            await self.app(scope, receive, send)
            return
        body = bytearray()
        while True:
            message = await receive()
            if message["type"] != "http.request":
                return  # client went away
            body += message.get("body", b"")
            if not message.get("more_body", False):
                break
        problem = _json_problem(bytes(body))
        if problem is not None:
            await _send_json(send, 422, {"detail": [{
                "type": "json_invalid", "loc": ["body"], "msg": problem, "input": None}]})
            return
        await self.app(scope, replaying(body, receive), send)


def replaying(body: bytes | bytearray, receive: Receive) -> Receive:
    """A `receive` that hands the app the body already read, whole, then reads on."""
    replayed = False

    async def replay() -> Message:
        nonlocal replayed
        if replayed:
            return await receive()
        replayed = True
        return {"type": "http.request", "body": bytes(body), "more_body": False}

    return replay


class _NotFinite(ValueError):
    pass


def _reject_constant(name: str) -> float:
    raise _NotFinite(name)


def _json_problem(body: bytes) -> str | None:
    """Why a JSON body cannot be used, for the cases FastAPI would not answer with 422."""
    if not body:
        return None
    try:
        json.loads(body, parse_constant=_reject_constant)
    except _NotFinite as err:
        return (f"JSON has no number {err.args[0]}: every number must be finite "
                "(leave the field out, or give null where it may be null)")
    except UnicodeDecodeError:
        return "the body is not text (JSON must be UTF-8)"
    except json.JSONDecodeError:
        return None  # FastAPI answers this one, with where it went wrong
    return None


def _is_json(content_type: bytes | None) -> bool:
    """Whether FastAPI would read the body as JSON (no content type, or */json, */*+json)."""
    if content_type is None:
        return True
    message = email.message.Message()
    message["content-type"] = content_type.decode("latin-1")
    subtype = message.get_content_subtype()
    return message.get_content_maintype() == "application" and (
        subtype == "json" or subtype.endswith("+json"))


async def _send_json(send: Send, status: int, content: dict) -> None:
    body = json.dumps(content).encode()
    await send({"type": "http.response.start", "status": status,
                "headers": [(b"content-type", b"application/json"),
                            (b"content-length", str(len(body)).encode())]})
    await send({"type": "http.response.body", "body": body})
