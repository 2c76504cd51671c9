"""Service settings: environment variables with the prefix CITYNAV_ (or a .env file)."""

import ipaddress
from pathlib import Path

from pydantic import Field, SecretStr, model_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from sim.site import default_maps_dir


def is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


class Settings(BaseSettings):
    """Everything the dashboard service reads at start-up."""

    model_config = SettingsConfigDict(env_prefix="CITYNAV_", env_file=".env", extra="ignore")

    maps: Path = Field(default_factory=default_maps_dir)
    """Folder of sites (CITYNAV_MAPS)."""
    site: str = "default"
    """Site the 3D view opens."""
    host: str = "127.0.0.1"
    port: int = Field(8000, ge=1, le=65535)
    viewer_port: int = Field(8080, ge=1, le=65535)
    data_dir: Path = Path("data")
    """Folder of the SQLite mission store (when database_url is not set)."""
    database_url: str | None = None
    """Any SQLAlchemy URL; default sqlite:///<data_dir>/citynav.db."""
    token: SecretStr | None = None
    """Bearer token for mutating endpoints; required when bound to a non-loopback address."""
    max_body_bytes: int = Field(8 * 1024 * 1024, ge=1024)
    """Largest request body accepted (graph uploads included)."""
    max_goals: int = Field(100, ge=1)
    max_snap_m: float = Field(25.0, gt=0)
    """Farthest a goal point may lie from the nearest graph node."""
    nominal_speed_mps: float = Field(1.5, gt=0)
    """Full speed for ETAs; each edge is taken at its speed-limit fraction of it."""
    graph_versions_kept: int = Field(50, ge=2)
    run_missions: bool = True
    """Run queued missions on the simulated robot (False: plan and store them only)."""
    realtime_missions: bool = True
    """Run them in real time (the live view); False: as fast as the machine allows."""
    respect_llc_limits: bool = True
    """Close graph edges beyond what the committed LLC measurably handles (stairs, steps,
    slopes in their metadata) for routing and missions."""

    @property
    def db_url(self) -> str:
        return self.database_url or f"sqlite:///{self.data_dir / 'citynav.db'}"

    @property
    def requires_token(self) -> bool:
        return not is_loopback(self.host)

    @model_validator(mode="after")
    def _token_when_exposed(self) -> "Settings":
        if self.requires_token and not (self.token and self.token.get_secret_value()):
            raise ValueError(f"binding to {self.host} (not loopback) needs a token: "
                             "set CITYNAV_TOKEN")
        return self
