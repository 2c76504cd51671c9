"""Mission statistics as the paper computes them ("Statistical Analysis").

From the 10 Hz telemetry: distance and duration; average speed and mechanical cost of
transport over the samples moving faster than 0.2 m/s; velocity tracking error over the samples
commanded faster than 0.5 m/s; localization error against ground truth; the smallest clearance
to people. Velocities are the ground-truth base velocity (what the robot really did).

`summary_figures` gives the headline numbers (the runner's summary); `mission_statistics` gives
everything the review page plots: histograms, sum of tau^2, the visitation heat map, the gait
(wheel-contact) sequence, localization error over time, re-plans and events, thinned series.
No low-pass filter is applied: at 10 Hz the paper's 5 Hz cut-off is the Nyquist frequency.
"""

import functools
import math
from collections.abc import Iterable, Sequence
from typing import Protocol

import numpy as np

from app.autonomy.telemetry import COLUMNS, STATUS_CODES
from sim import metrics
from sim.robot import constants as rc

MOVING_SPEED = metrics.MIN_SPEED  # 0.2 m/s
COMMANDED_SPEED = 0.5  # m/s


def summary_figures(rows: np.ndarray, mass: float, columns=COLUMNS) -> dict:
    """The headline figures of a mission from its telemetry rows."""
    col = {name: rows[:, i] for i, name in enumerate(columns)} if len(rows) else {}
    if len(rows) < 2:
        return {"distance_m": 0.0, "duration_s": 0.0, "avg_speed_mps": None, "cot_mech": None,
                "tracking_error_mps": None, "loc_ate_mean_m": None, "loc_ate_max_m": None,
                "min_person_clearance_m": None}
    xy = np.stack([col["true_x"], col["true_y"]], axis=1)
    distance = float(np.sum(np.linalg.norm(np.diff(xy, axis=0), axis=1)))
    speed = np.hypot(col["true_vx"], col["true_vy"])
    moving = speed > MOVING_SPEED
    cot = col["power_w"][moving] / (mass * metrics.GRAVITY * speed[moving])
    commanded = np.hypot(col["cmd_vx"], col["cmd_vy"]) > COMMANDED_SPEED
    tracking = np.hypot(col["true_vx"] - col["cmd_vx"], col["true_vy"] - col["cmd_vy"])
    loc = np.linalg.norm(np.stack([col["est_x"] - col["true_x"], col["est_y"] - col["true_y"],
                                   col["est_z"] - col["true_z"]], axis=1), axis=1)
    loc = loc[np.isfinite(loc)]  # before the first fix there is no estimate
    clearance = col["person_clearance_m"][np.isfinite(col["person_clearance_m"])]
    return {
        "distance_m": round(distance, 2),
        "duration_s": round(float(col["t"][-1] - col["t"][0]), 2),
        "avg_speed_mps": _mean(speed[moving], 3),
        "cot_mech": _mean(cot, 4),
        "tracking_error_mps": _mean(tracking[commanded], 3),
        "loc_ate_mean_m": _mean(loc, 4),
        "loc_ate_max_m": round(float(loc.max()), 4) if len(loc) else None,
        "min_person_clearance_m": round(float(clearance.min()), 3) if len(clearance) else None,
    }


def _mean(values: np.ndarray, digits: int) -> float | None:
    return round(float(np.mean(values)), digits) if len(values) else None


# --- the full statistics ------------------------------------------------------------------------

HEAT_CELL_M = 1.0  # the paper's visitation heat map counts every 1 m
SPEED_BIN = 0.1  # m/s
COT_BIN = 0.02
TRACKING_BIN = 0.05  # m/s
MAX_BINS = 200  # a histogram's last bin also holds everything above it
MAX_POINTS = 2000  # samples kept in each series over time (evenly thinned)
SWING_CONTACT = 0.5  # a wheel touching the ground less than half of a tick is in swing


class EventLike(Protocol):
    """A mission event as the runner publishes it or the store keeps it."""

    t: float | None
    kind: str
    message: str


@functools.cache
def robot_mass() -> float:
    """kg: the robot's total mass, from its MJCF (the base's subtree)."""
    import mujoco

    from sim.robot import robot_xml_path

    model = mujoco.MjModel.from_xml_path(robot_xml_path())
    return float(model.body_subtreemass[model.body(rc.BASE_BODY).id])


def mission_statistics(rows: np.ndarray, mass: float, columns: Sequence[str] = COLUMNS,
                       events: Iterable[EventLike] = (), max_points: int = MAX_POINTS) -> dict:
    """Every statistic of a mission from its telemetry rows (and events), as plain JSON data.

    Columns missing from `columns` read as NaN (telemetry of an older layout); NaN values come
    out as None. See docs/dashboard.md ("Mission statistics") for every key.
    """
    rows = np.asarray(rows, dtype=float).reshape(-1, len(columns))
    index = {name: i for i, name in enumerate(columns)}

    def col(name: str) -> np.ndarray:
        return rows[:, index[name]] if name in index else np.full(len(rows), np.nan)

    t = col("t")
    true_xy = np.stack([col("true_x"), col("true_y")], axis=1)
    steps = np.linalg.norm(np.diff(true_xy, axis=0), axis=1)
    speed = np.hypot(col("true_vx"), col("true_vy"))
    moving = speed > MOVING_SPEED
    cot = np.full(len(rows), np.nan)
    cot[moving] = col("power_w")[moving] / (mass * metrics.GRAVITY * speed[moving])
    cmd_speed = np.hypot(col("cmd_vx"), col("cmd_vy"))
    commanded = cmd_speed > COMMANDED_SPEED
    tracking = np.hypot(col("true_vx") - col("cmd_vx"), col("true_vy") - col("cmd_vy"))
    tau_sq = col("leg_tau_sq")
    period = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    clearance = _finite(col("person_clearance_m"))
    keep = _thin(len(rows), max_points)
    event_list = [{"t": _num(e.t, 2), "kind": e.kind, "message": e.message} for e in events]
    cot_moving = cot[moving & np.isfinite(cot)]
    return {
        "samples": len(rows),
        "sample_period_s": round(period, 4),
        "mass_kg": round(mass, 3),
        "distance_m": round(float(np.nansum(steps)), 2),
        "duration_s": round(float(t[-1] - t[0]), 2) if len(t) > 1 else 0.0,
        "moving_samples": int(moving.sum()),
        "avg_speed_mps": _mean(speed[moving], 3),
        "speed_std_mps": _std(speed[moving], 3),
        "cot_mech": _mean(cot_moving, 4),
        "cot_mech_std": _std(cot_moving, 4),
        "speed_histogram": _histogram(speed[moving], SPEED_BIN, MOVING_SPEED, 2.0),
        "cot_histogram": _histogram(cot_moving, COT_BIN, 0.0, 0.5),
        "leg_tau_sq": {"mean_nm2": _mean(_finite(tau_sq), 1),
                       "total_nm2s": round(float(np.nansum(tau_sq) * period), 1)},
        "tracking_error_mps": _mean(_finite(tracking[commanded]), 3),
        "tracking": {"samples": int(np.isfinite(tracking[commanded]).sum()),
                     "histogram": _histogram(_finite(tracking[commanded]), TRACKING_BIN, 0.0,
                                             1.0)},
        "heat_map": heat_map(_localized_xy(col, true_xy)),
        "gait": _gait(col, t, keep),
        **_localization(col, t, keep),
        "replans": sum(e["kind"] == "replan" for e in event_list),
        "events": event_list,
        "min_person_clearance_m": round(float(clearance.min()), 3) if len(clearance) else None,
        "series": {"t": _list(t[keep], 2), "x": _list(true_xy[keep, 0], 2),
                   "y": _list(true_xy[keep, 1], 2), "speed_mps": _list(speed[keep], 3),
                   "cmd_speed_mps": _list(cmd_speed[keep], 3), "cot_mech": _list(cot[keep], 4),
                   "tracking_error_mps": _list(tracking[keep], 3),
                   "power_w": _list(col("power_w")[keep], 1)},
    }


def headline(statistics: dict) -> dict:
    """The figures a table of missions compares (the keys `summary_figures` gives too)."""
    keys = ("distance_m", "duration_s", "avg_speed_mps", "cot_mech", "tracking_error_mps",
            "loc_ate_mean_m", "loc_ate_max_m", "min_person_clearance_m", "replans")
    return {k: statistics.get(k) for k in keys}


def heat_map(xy: np.ndarray, cell: float = HEAT_CELL_M) -> dict:
    """Samples counted in `cell`-metre squares: counts[j][i] is the square from
    (x0 + i cell, y0 + j cell); one sample is one 10 Hz tick there."""
    xy = xy[np.isfinite(xy).all(axis=1)]
    if not len(xy):
        return {"cell_m": cell, "x0": None, "y0": None, "counts": []}
    cells = np.floor(xy / cell).astype(int)
    low = cells.min(axis=0)
    shape = cells.max(axis=0) - low + 1
    counts = np.zeros((shape[1], shape[0]), dtype=int)
    np.add.at(counts, (cells[:, 1] - low[1], cells[:, 0] - low[0]), 1)
    return {"cell_m": cell, "x0": float(low[0] * cell), "y0": float(low[1] * cell),
            "counts": counts.tolist()}


def _localized_xy(col, true_xy: np.ndarray) -> np.ndarray:
    """Where the robot was by its localization (as the paper's heat map), else ground truth."""
    est = np.stack([col("est_x"), col("est_y")], axis=1)
    known = np.isfinite(est).all(axis=1)
    return np.where(known[:, None], est, true_xy)


def _gait(col, t: np.ndarray, keep: np.ndarray) -> dict:
    """Wheel contact per leg: the ratio of the tick's LLC steps with the wheel on the ground."""
    contact = {leg: col(f"contact_{leg}") for leg in rc.LEGS}
    swing = {leg: _mean(_finite(c) < SWING_CONTACT, 4) for leg, c in contact.items()}
    known = np.isfinite(np.stack(list(contact.values()), axis=1)).all(axis=1)
    lifted = np.any(np.stack([c < SWING_CONTACT for c in contact.values()], axis=1), axis=1)
    return {"legs": list(rc.LEGS), "t": _list(t[keep], 2),
            "contact": {leg: _list(c[keep], 2) for leg, c in contact.items()},
            "swing_fraction": swing,
            "stepping_fraction": _mean(lifted[known], 4)}


def _localization(col, t: np.ndarray, keep: np.ndarray) -> dict:
    """Estimate against ground truth: position error (3D), yaw error, status counts."""
    error = np.linalg.norm(np.stack([col("est_x") - col("true_x"), col("est_y") - col("true_y"),
                                     col("est_z") - col("true_z")], axis=1), axis=1)
    dyaw = np.degrees(np.abs(np.angle(np.exp(1j * (col("est_yaw") - col("true_yaw"))))))
    known = error[np.isfinite(error)]
    status = col("loc_status")
    names = {code: name for name, code in STATUS_CODES.items()}
    counts = {name: int(np.sum(status == code)) for code, name in names.items()}
    return {
        "loc_ate_mean_m": _mean(known, 4),
        "loc_ate_max_m": round(float(known.max()), 4) if len(known) else None,
        "localization": {
            "samples": len(known), "rmse_m": _rms(known, 4),
            "yaw_error_mean_deg": _mean(_finite(dyaw), 3), "status_samples": counts,
            "t": _list(t[keep], 2), "error_m": _list(error[keep], 4)},
    }


def _histogram(values: np.ndarray, width: float, low: float, high_at_least: float) -> dict:
    """Counts in bins of `width` from `low`: up to the largest value (at least to
    `high_at_least`, at most MAX_BINS bins, the last one holding everything above)."""
    values = np.asarray(values, dtype=float)
    top = max(high_at_least, float(values.max()) if len(values) else high_at_least)
    bins = min(MAX_BINS, max(1, math.ceil(round((top - low) / width, 9))))
    edges = low + width * np.arange(bins + 1)
    counts, _ = np.histogram(np.clip(values, low, edges[-1]), bins=edges)
    return {"edges": [round(float(e), 6) for e in edges], "counts": counts.tolist()}


def _thin(n: int, max_points: int) -> np.ndarray:
    """Indices of at most `max_points` samples, evenly spread, first and last kept."""
    if n <= max_points:
        return np.arange(n)
    return np.unique(np.linspace(0, n - 1, max_points).round().astype(int))


def _finite(values: np.ndarray) -> np.ndarray:
    values = np.asarray(values, dtype=float)
    return values[np.isfinite(values)]


def _num(value: float | None, digits: int) -> float | None:
    if value is None or not math.isfinite(value):
        return None
    return round(float(value), digits)


def _list(values: np.ndarray, digits: int) -> list[float | None]:
    return [_num(v, digits) for v in np.asarray(values, dtype=float).tolist()]


def _std(values: np.ndarray, digits: int) -> float | None:
    return round(float(np.std(values)), digits) if len(values) else None


def _rms(values: np.ndarray, digits: int) -> float | None:
    return round(float(np.sqrt(np.mean(np.square(values)))), digits) if len(values) else None
