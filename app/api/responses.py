"""The error answers of the operations, for their `responses=` (what the OpenAPI spec shows).

Every error body has a `detail`; 404 and 409 are `ErrorOut`, 422 is `UnprocessableOut` (the
request's own errors as a list, or a text for a request that cannot be carried out).
"""

from app.schemas import ErrorOut, UnprocessableOut


def answer(status: int, description: str) -> dict[int | str, dict]:
    model = UnprocessableOut if status == 422 else ErrorOut
    return {status: {"model": model, "description": description}}


INVALID = answer(422, "The request is malformed (a list of its errors).")
NO_SITE = answer(404, "No such site.")
SITE = NO_SITE | answer(409, "The site, or its saved graph file, cannot be used (its errors "
                             "are given).")
GRAPH_EDIT = answer(404, "No such site, node, edge or version.") | answer(
    409, "The site, or its saved graph file, cannot be used, or the change would leave the "
         "graph without nodes or edges.") | answer(
    422, "The request is malformed, or the graph it would make has errors (they are listed; "
         "nothing was saved).")
GOALS = answer(404, "No such site, or a goal names a node or goal the site's graph does not "
                    "have.") | answer(
    409, "The site's graph cannot be used, or the mission has started.") | answer(
    422, "The request is malformed, or a goal is too far from the graph or cannot be reached.")
NO_MISSION = answer(404, "No such mission.")
