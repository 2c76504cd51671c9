"""Everything a mission needs, put together once: the site, its graph, the prescan, the LLC,
the navigator. Shared by `citynav mission`, `citynav bench mission` and the service's worker."""

import logging
from pathlib import Path

from app.autonomy.capabilities import Capabilities, edges_beyond
from app.autonomy.graph import NavGraph
from app.autonomy.hlc_navigator import HLCNavigator
from app.autonomy.localization import PrescanMap
from app.autonomy.mission_runner import (
    MissionControl,
    MissionGoal,
    MissionRunner,
    Publisher,
    RunnerConfig,
)
from app.autonomy.navigator import Navigator
from app.autonomy.planner import PlannerNavigator
from app.autonomy.pointcloud_io import PointCloudError, read_point_cloud
from policies.checkpoints import CheckpointError
from policies.llc.policy import LLCPolicy
from sim.prescan import ensure_prescan
from sim.site import Site

log = logging.getLogger("citynav.mission")

NAVIGATORS: dict[str, type] = {"planner": PlannerNavigator, "hlc": HLCNavigator}
DEFAULT_NAVIGATOR = "planner"


class MissionSetupError(ValueError):
    """A mission that cannot start: unknown navigator, unreadable prescan, missing policy."""


def make_navigator(name: str | None = None) -> Navigator:
    """A navigator by name (None: DEFAULT_NAVIGATOR)."""
    name = name or DEFAULT_NAVIGATOR
    if name not in NAVIGATORS:
        raise MissionSetupError(f"unknown navigator {name!r}; choose one of "
                                f"{', '.join(NAVIGATORS)}")
    try:
        return NAVIGATORS[name]()
    except CheckpointError as err:
        raise MissionSetupError(f"navigator {name!r}: {err}") from err


class MissionSetup:
    """Loads the heavy pieces once (the prescan takes seconds) and builds runners from them."""

    def __init__(self, capabilities: Capabilities | None = None):
        self.capabilities = capabilities
        self._prescans: dict[Path, tuple[float, PrescanMap]] = {}

    def prescan(self, site: Site) -> PrescanMap:
        path = ensure_prescan(site)
        stamp = path.stat().st_mtime
        cached = self._prescans.get(path)
        if cached is None or cached[0] != stamp:
            log.info("loading the prescan of %s", site.name)
            try:
                cached = (stamp, PrescanMap.from_points(read_point_cloud(path)))
            except (PointCloudError, ValueError) as err:
                raise MissionSetupError(f"prescan of site {site.name!r} unusable: {err}") \
                    from None
            self._prescans[path] = cached
        return cached[1]

    def runner(self, site: Site, graph: NavGraph, goals: list[MissionGoal],
               navigator: str | None,
               publishers: tuple[Publisher, ...] = (), config: RunnerConfig | None = None,
               control: MissionControl | None = None,
               closed_edges: dict[int, str] | None = None) -> MissionRunner:
        closed = dict(closed_edges or {})
        if self.capabilities is not None:
            closed.update(edges_beyond(graph, self.capabilities))
        return MissionRunner(site, graph, goals, make_navigator(navigator), self.prescan(site),
                             LLCPolicy.load("llc"), publishers, config, control, closed)
