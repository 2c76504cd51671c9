"""The sites' navigation graphs as the service holds them: loaded once, edited safely.

Every change goes the same way: the edit is applied to a copy, the copy is validated (errors
refuse it and nothing is written), the file is written atomically (temporary file + os.replace),
and the new content is recorded as a version in the store. The content on disk before the first
edit (or after a change made outside the service) is recorded too, so each save keeps the
previous version. A whole graph (an upload, a restored version) must have nodes and edges, as
Nav2 asks; an edit may not take them away from a graph that has them (a site without a graph is
built up node by node). Edge closures are run-time state: they survive edits (for edges that still
exist) but are never written to the file.

A `SiteGraph` is a snapshot that is never changed once handed out: edits and closures build a
new one and swap it in, so readers in other threads (REST handlers, the 3D view) need no lock.
"""

import logging
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypeVar

from app.autonomy.capabilities import Capabilities, edges_beyond
from app.autonomy.graph import (
    GraphError,
    GraphProblem,
    NavGraph,
    check_graph,
    completeness_problems,
    dumps_graph,
    parse_graph,
    read_graph,
    write_atomic,
)
from app.autonomy.routing import Router
from app.store import GraphVersion, Store, sha256
from sim.site import Site, list_sites, load_site

T = TypeVar("T")
log = logging.getLogger("citynav.graphs")


class GraphRejected(ValueError):
    """An edit or upload refused because the result has errors; nothing was saved."""

    def __init__(self, problems: list[GraphProblem], message: str = "graph has errors"):
        self.problems = problems
        errors = [str(p) for p in problems if p.severity == "error"]
        super().__init__(f"{message}: " + "; ".join(errors[:5]) if errors else message)


class GraphWouldEmpty(GraphRejected):
    """An edit refused because it would take the last node or edge away from the graph."""


@dataclass(frozen=True)
class SiteGraph:
    """One site's graph as loaded: the graph, its router, its warnings, its file."""

    site: Site
    graph: NavGraph
    router: Router
    problems: list[GraphProblem]
    version: int | None
    stat: tuple[int, int] | None = field(default=None, repr=False)
    beyond_llc: dict[int, str] = field(default_factory=dict)
    """Edges closed because they ask more than the LLC measurably does, with the reason."""

    @property
    def path(self) -> Path:
        return self.site.graph_path


def empty_graph_doc(name: str) -> dict:
    return {"type": "FeatureCollection", "name": name, "features": []}


class SiteGraphs:
    """Graphs of all sites under a maps folder, shared by the REST service and the 3D view."""

    def __init__(self, maps_dir: Path, store: Store, versions_kept: int = 50,
                 capabilities: Capabilities | None = None):
        self.maps_dir = Path(maps_dir)
        self.capabilities = capabilities
        """The LLC's limits: edges beyond them are closed for routing (None: none closed)."""
        self.store = store
        self.versions_kept = versions_kept
        self._cache: dict[str, SiteGraph] = {}
        self._lock = threading.RLock()
        self._listeners: list[Callable[[str], None]] = []

    def site_names(self) -> list[str]:
        return list_sites(self.maps_dir)

    def site(self, name: str) -> Site:
        """Raises SiteError for unknown or invalid sites (and names escaping the maps folder)."""
        return load_site(name, self.maps_dir)

    def subscribe(self, listener: Callable[[str], None]) -> None:
        """Call `listener(site_name)` after each change of a graph (edits, closures)."""
        self._listeners.append(listener)

    # --- reading --------------------------------------------------------------------------------

    def get(self, name: str) -> SiteGraph:
        """The site's graph, reloaded when the file changed on disk; raises GraphError."""
        site = self.site(name)
        with self._lock:
            cached = self._cache.get(name)
            stat = _stat(site.graph_path)
            if cached is not None and cached.stat == stat:
                return cached
            if stat is None:
                graph, problems = parse_graph(empty_graph_doc(name))
                version = None
            else:
                content = site.graph_path.read_bytes()
                graph, problems = read_graph(content)
                latest = next(iter(self.store.graph_versions(name)), None)
                matches = latest is not None and latest.sha256 == sha256(content)
                version = latest.version if matches else None
            loaded = self._index(site, graph, problems, stat, version,
                                 cached.router.closed_edges if cached else frozenset())
            self._cache[name] = loaded
            return loaded

    def versions(self, name: str) -> list[GraphVersion]:
        self.site(name)
        return self.store.graph_versions(name)

    # --- changing -------------------------------------------------------------------------------

    def edit(self, name: str, change: Callable[[NavGraph], T], reason: str) -> tuple[SiteGraph, T]:
        """Apply `change` to a copy of the graph, validate, save; returns (saved, change's result).

        KeyError / ValueError raised by `change` propagate with nothing saved.
        """
        with self._lock:
            current = self.get(name)
            draft = current.graph.copy()
            result = change(draft)
            saved = self._save(current, draft, reason)
        self._notify(name)
        return saved, result

    def replace(self, name: str, content: str | bytes | dict, reason: str,
                whole: bool = True) -> SiteGraph:
        """Replace the whole graph with a new document (validated first); `whole=False` takes
        it as an edit (see `_save`)."""
        if isinstance(content, dict):
            graph, problems = parse_graph(content)
            if graph is None:
                raise GraphRejected(problems)
        else:
            try:
                graph, _ = read_graph(content)
            except GraphError as err:
                raise GraphRejected(err.problems) from None
        with self._lock:
            try:
                current = self.get(name)
            except GraphError:  # a broken file on disk may be replaced by a good one
                current = None
            saved = self._save(current, graph, reason, site=self.site(name),
                               whole=whole or current is None)
        self._notify(name)
        return saved

    def restore(self, name: str, version: int) -> SiteGraph:
        content = self.store.graph_version_content(name, version)
        if content is None:
            raise KeyError(f"site {name!r} has no graph version {version}")
        # An edit to an earlier state: a version saved while the graph was being built up
        # may be restored only while it still is.
        return self.replace(name, content, reason=f"restore version {version}", whole=False)

    def set_closed(self, name: str, edge_id: int, closed: bool) -> SiteGraph:
        """Close (or reopen) an edge for routing; raises KeyError for unknown edges."""
        with self._lock:
            current = self.get(name)
            if not current.graph.edges_with_id(edge_id):
                raise KeyError(f"no edge {edge_id}")
            closures = current.router.closed_edges
            closures = closures | {edge_id} if closed else closures - {edge_id}
            updated = self._index(current.site, current.graph, current.problems, current.stat,
                                  current.version, closures)
            self._cache[name] = updated
        self._notify(name)
        return updated

    # --- internals ------------------------------------------------------------------------------

    def _save(self, current: SiteGraph | None, graph: NavGraph, reason: str,
              site: Site | None = None, whole: bool = False) -> SiteGraph:
        """Validate, write, record (the caller holds the lock, and notifies after it).

        `whole`: the graph replaces the site's graph, so it must have nodes and edges; an edit
        must keep them if the current graph has them.
        """
        site = site or current.site
        problems = check_graph(graph)
        if any(p.severity == "error" for p in problems):
            raise GraphRejected(problems)
        incomplete = completeness_problems(graph)
        if incomplete and whole:
            raise GraphRejected(incomplete + problems)
        if incomplete and not completeness_problems(current.graph):
            raise GraphWouldEmpty(incomplete, "the change would leave the graph without "
                                  "nodes or edges (Nav2 refuses such a graph); replace the "
                                  "whole graph instead")
        if graph.doc.get("name") is None:
            graph.doc["name"] = site.name
        text = dumps_graph(graph)
        if current is not None and current.stat is not None and text == dumps_graph(
                current.graph):
            return current  # nothing changed: no write, no new version
        self._record_disk_version(site)
        write_atomic(site.graph_path, text)
        version = self.store.add_graph_version(site.name, text.encode(), reason,
                                               keep=self.versions_kept)
        graph, problems = read_graph(text)  # index exactly what was written
        closures = current.router.closed_edges if current else frozenset()
        saved = self._index(site, graph, problems, _stat(site.graph_path), version.version,
                            closures)
        self._cache[site.name] = saved
        return saved

    def _record_disk_version(self, site: Site) -> None:
        """Keep what is on disk now if the store does not have it yet."""
        if not site.graph_path.is_file():
            return
        content = site.graph_path.read_bytes()
        latest = next(iter(self.store.graph_versions(site.name)), None)
        if latest is None or latest.sha256 != sha256(content):
            self.store.add_graph_version(site.name, content, "on disk before the edit",
                                         keep=self.versions_kept)

    def _index(self, site: Site, graph: NavGraph, problems: list[GraphProblem],
               stat: tuple[int, int] | None, version: int | None,
               closures: frozenset[int]) -> SiteGraph:
        beyond = edges_beyond(graph, self.capabilities) if self.capabilities else {}
        router = Router(graph)
        for edge_id in (closures | beyond.keys()) & {e.id for e in graph.edges}:
            router.close_edge(edge_id)  # for the edges that remain
        return SiteGraph(site, graph, router, problems, version, stat, beyond)

    def _notify(self, name: str) -> None:
        """Tell the listeners, outside the lock; a failing listener fails no edit."""
        for listener in list(self._listeners):
            try:
                listener(name)
            except Exception:
                log.exception("graph listener failed for site %s", name)


def _stat(path: Path) -> tuple[int, int] | None:
    try:
        st = path.stat()
    except FileNotFoundError:
        return None
    return st.st_mtime_ns, st.st_size
