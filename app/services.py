"""The service objects shared by the REST API and the 3D view (one set per process)."""

import logging
from dataclasses import dataclass

from app.autonomy.capabilities import Capabilities
from app.autonomy.mission_runner import RunnerConfig
from app.mission_setup import MissionSetup
from app.mission_worker import MissionWorker
from app.missions import MissionService
from app.settings import Settings
from app.site_graphs import SiteGraphs
from app.store import Store

log = logging.getLogger("citynav.app")


@dataclass
class Services:
    settings: Settings
    store: Store
    graphs: SiteGraphs
    missions: MissionService
    viewer_port: int | None = None
    """Port the 3D view actually listens on (viser moves on when the asked one is taken)."""

    @classmethod
    def create(cls, settings: Settings) -> "Services":
        store = Store(settings.db_url)
        interrupted = store.interrupt_active()
        if interrupted:
            log.warning("missions %s were running when the service stopped: interrupted",
                        interrupted)
        capabilities = llc_capabilities(settings)
        graphs = SiteGraphs(settings.maps, store, settings.graph_versions_kept, capabilities)
        worker = MissionWorker(store, graphs, MissionSetup(capabilities),
                               RunnerConfig(realtime=settings.realtime_missions)) \
            if settings.run_missions else None
        return cls(settings, store, graphs, MissionService(store, graphs, settings, worker))

    def start(self) -> None:
        """Start running queued missions (if this service runs them)."""
        if self.missions.worker is not None:
            self.missions.worker.start()

    def close(self) -> None:
        if self.missions.worker is not None:
            self.missions.worker.stop()
        self.store.close()


def llc_capabilities(settings: Settings) -> Capabilities | None:
    """The committed LLC's limits, unless routing is told to ignore them."""
    if not settings.respect_llc_limits:
        return None
    try:
        return Capabilities.of_committed_llc()
    except ValueError as err:
        log.warning("routing ignores the LLC's limits: %s", err)
        return None
