"""Mission statistics as the paper computes them ("Statistical Analysis").

From the 10 Hz telemetry: distance and duration; average speed and mechanical cost of
transport over the samples moving faster than 0.2 m/s; velocity tracking error over the samples
commanded faster than 0.5 m/s; localization error against ground truth; the smallest clearance
to people. Velocities are the ground-truth base velocity (what the robot really did).
"""

import numpy as np

from app.autonomy.telemetry import COLUMNS
from sim import metrics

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
