"""API output schemas of mission statistics (app.autonomy.mission_statistics; the keys are
listed in docs/dashboard.md, "Mission statistics")."""

from pydantic import BaseModel, Field

from app.mission_states import MissionState

Maybe = float | None


class HistogramOut(BaseModel):
    edges: list[float] = Field(description="Bin edges; len(counts) + 1 of them.")
    counts: list[int]


class LegTauSqOut(BaseModel):
    mean_nm2: Maybe = Field(description="Mean over samples of the sum of tau^2 over the 12 leg "
                                        "joints (Nm^2).")
    total_nm2s: float = Field(description="That sum integrated over the mission (Nm^2 s).")


class TrackingOut(BaseModel):
    samples: int = Field(description="Samples commanded faster than 0.5 m/s.")
    histogram: HistogramOut


class HeatMapOut(BaseModel):
    cell_m: float
    x0: Maybe
    y0: Maybe
    counts: list[list[int]] = Field(description="counts[j][i]: samples in the cell from "
                                                "(x0 + i cell_m, y0 + j cell_m).")


class GaitOut(BaseModel):
    legs: list[str]
    t: list[Maybe]
    contact: dict[str, list[Maybe]] = Field(description="Per wheel, the share of the tick's "
                                                        "LLC steps it touched the ground.")
    swing_fraction: dict[str, Maybe]
    stepping_fraction: Maybe


class LocalizationOut(BaseModel):
    samples: int
    rmse_m: Maybe
    yaw_error_mean_deg: Maybe
    status_samples: dict[str, int]
    t: list[Maybe]
    error_m: list[Maybe]


class StatisticsEventOut(BaseModel):
    t: Maybe = Field(description="Mission time (s); null for the store's own events.")
    kind: str
    message: str


class SeriesOut(BaseModel):
    t: list[Maybe]
    x: list[Maybe]
    y: list[Maybe]
    speed_mps: list[Maybe]
    cmd_speed_mps: list[Maybe]
    cot_mech: list[Maybe]
    tracking_error_mps: list[Maybe]
    power_w: list[Maybe]


class MissionStatisticsOut(BaseModel):
    """A mission's statistics as the paper computes them (docs/dashboard.md lists each key)."""

    mission_id: int
    state: MissionState
    stored: bool = Field(description="Kept with the mission when it ended (else computed now "
                                     "from the telemetry stored so far).")
    partial: bool = Field(description="The mission has not ended: statistics so far.")
    samples: int
    sample_period_s: float
    mass_kg: float
    distance_m: float
    duration_s: float
    moving_samples: int
    avg_speed_mps: Maybe
    speed_std_mps: Maybe
    cot_mech: Maybe
    cot_mech_std: Maybe
    speed_histogram: HistogramOut
    cot_histogram: HistogramOut
    leg_tau_sq: LegTauSqOut
    tracking_error_mps: Maybe
    tracking: TrackingOut
    heat_map: HeatMapOut
    gait: GaitOut
    loc_ate_mean_m: Maybe
    loc_ate_max_m: Maybe
    localization: LocalizationOut
    replans: int
    events: list[StatisticsEventOut]
    min_person_clearance_m: Maybe
    series: SeriesOut
