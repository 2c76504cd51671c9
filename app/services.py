"""The service objects shared by the REST API and the 3D view (one set per process)."""

import logging
from dataclasses import dataclass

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
        graphs = SiteGraphs(settings.maps, store, settings.graph_versions_kept)
        return cls(settings, store, graphs, MissionService(store, graphs, settings))

    def close(self) -> None:
        self.store.close()
