"""`citynav route` and `citynav graph validate / import / export` (Nav2 GeoJSON graphs).

The graph and routing modules are imported inside the commands, so that other commands start
without networkx and scipy.
"""

import sys
from pathlib import Path
from typing import Annotated

import typer

from cli.common import JsonOption, MapsOption, emit, fail, maps_dir
from sim.site import SiteError, load_site

METHODS = ("astar", "dijkstra", "networkx")  # as app.autonomy.routing.METHODS

graph_app = typer.Typer(no_args_is_help=True,
                        help="Navigation graphs in the Nav2 Route Server GeoJSON format.")

SiteOption = Annotated[str, typer.Option("--site", help="Site whose graph to use.")]


def register(app: typer.Typer) -> None:
    app.command("route")(route)
    app.add_typer(graph_app, name="graph")


def _graph_file(site: str | None, graph: Path | None, maps: Path | None) -> Path:
    if (site is None) == (graph is None):
        fail("give exactly one of --site NAME or --graph FILE")
    if graph is not None:
        return graph
    try:
        return load_site(site, maps_dir(maps)).graph_path
    except SiteError as err:
        fail(str(err))


def _node(router, text: str) -> int:
    """A node id, or "X,Y" map metres snapped to the nearest node."""
    parts = text.split(",")
    try:
        if len(parts) == 2:
            return router.nearest_node(float(parts[0]), float(parts[1]))[0]
        return int(text)
    except ValueError:
        fail(f"{text!r} is neither a node id nor X,Y map coordinates")


def route(
    source: Annotated[str, typer.Option("--from", help="Start: node id or X,Y (map m).")],
    target: Annotated[str, typer.Option("--to", help="Goal: node id or X,Y (map m).")],
    site: Annotated[str | None, typer.Option("--site", help="Use this site's graph.")] = None,
    graph: Annotated[Path | None, typer.Option("--graph", help="Use this graph file.")] = None,
    method: Annotated[str, typer.Option(help=f"One of {', '.join(METHODS)}.")] = "astar",
    speed: Annotated[float, typer.Option(help="Nominal full speed for the ETA (m/s).")] = 1.5,
    any_edge: Annotated[bool, typer.Option(
        "--any-edge", help="Also route over edges beyond the committed LLC's limits.")] = False,
    maps: MapsOption = None, as_json: JsonOption = False,
) -> None:
    """Shortest route between two nodes: node ids, edges, length (m), cost and ETA.

    Edges whose metadata ask more than the committed LLC measurably does (stair risers, steps,
    slopes) are closed unless --any-edge; `avoided` lists those the route would have taken.
    """
    from app.autonomy.capabilities import Capabilities, edges_beyond
    from app.autonomy.graph import GraphError, load_graph
    from app.autonomy.routing import NoRoute, Router

    path = _graph_file(site, graph, maps)
    try:
        loaded = load_graph(path)
        router = Router(loaded)
        beyond = {} if any_edge else edges_beyond(loaded, Capabilities.of_committed_llc())
    except (OSError, GraphError, ValueError) as err:
        fail(f"{path}: {err}")
    a, b = _node(router, source), _node(router, target)
    try:
        unrestricted = router.shortest_path(a, b, method)
        for edge_id in beyond:
            router.close_edge(edge_id)
        found = router.shortest_path(a, b, method)
    except (KeyError, NoRoute, ValueError) as err:
        fail(str(err).strip("'\"") + (" (with the edges beyond the LLC's limits closed: "
                                        f"{sorted(beyond)}; --any-edge opens them)"
                                        if beyond else ""))
    avoided = [{"edge": e, "reason": beyond[e]} for e in unrestricted.edges if e in beyond]
    emit({"from": a, "to": b, "nodes": list(found.nodes), "edges": list(found.edges),
          "length_m": round(found.length_m, 3), "cost": round(found.cost, 3),
          "eta_s": round(found.eta_s(speed), 1), "avoided": avoided}, as_json)


@graph_app.command("validate")
def validate(file: Annotated[Path, typer.Argument(help="Graph file to check.")],
             as_json: JsonOption = False) -> None:
    """Print every problem in a graph file; exit non-zero only when there are errors."""
    from app.autonomy.graph import validate_text

    try:
        problems = validate_text(file.read_bytes())
    except OSError as err:
        fail(f"{file}: {err.strerror or err}")
    errors = sum(p.severity == "error" for p in problems)
    if as_json:
        emit({"file": str(file), "valid": errors == 0, "errors": errors,
              "warnings": len(problems) - errors,
              "problems": [p.__dict__ for p in problems]}, True)
    else:
        for problem in problems:
            typer.echo(str(problem))
        typer.echo(f"{file}: {errors} error(s), {len(problems) - errors} warning(s)", err=True)
    if errors:
        raise typer.Exit(1)


@graph_app.command("import")
def import_graph(file: Annotated[Path, typer.Argument(help="Graph file to install.")],
                 site: SiteOption, maps: MapsOption = None, as_json: JsonOption = False) -> None:
    """Validate a graph file and make it the site's graph (the previous one is kept as a
    version in the mission store)."""
    from pydantic import ValidationError

    from app.services import Services
    from app.settings import Settings
    from app.site_graphs import GraphRejected

    try:
        text = file.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        fail(f"{file}: {err}")
    try:
        settings = Settings(maps=maps_dir(maps))
    except ValidationError as err:
        fail(f"settings: {err.errors()[0]['msg']}")
    services = Services.create(settings)
    try:
        saved = services.graphs.replace(site, text, reason=f"import {file.name}")
    except GraphRejected as err:
        for problem in err.problems:
            typer.echo(str(problem), err=True)
        fail(f"{file}: refused, {err}")
    except SiteError as err:
        fail(str(err))
    finally:
        services.close()
    emit({"site": site, "file": str(saved.path), "version": saved.version,
          "nodes": len(saved.graph.nodes), "edges": len(saved.graph.edges),
          "warnings": len(saved.problems)}, as_json)


@graph_app.command("export")
def export_graph(site: SiteOption, maps: MapsOption = None,
                 out: Annotated[Path | None, typer.Option(
                     "--out", help="Write here instead of stdout.")] = None) -> None:
    """Print the site's graph (Nav2 GeoJSON) on stdout, or write it to --out."""
    try:
        path = load_site(site, maps_dir(maps)).graph_path
        text = path.read_text(encoding="utf-8")
    except SiteError as err:
        fail(str(err))
    except OSError as err:
        fail(f"{site}: no graph file ({err.strerror or err})")
    if out is None:
        sys.stdout.write(text)
    else:
        out.write_text(text, encoding="utf-8")
