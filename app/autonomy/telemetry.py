"""Telemetry of a mission: one row per 10 Hz tick, named columns, float32 when stored.

Columns hold what the robot estimated and commanded beside the simulator's ground truth
(`true_*`, for scoring only: navigation never reads them). `Telemetry` keeps the rows of a
whole mission in memory (a kilometre is ~10^4 rows); publishers copy what they need.
"""

import numpy as np

from sim.robot import constants as rc

STATUS_CODES = {"OK": 0, "DEGENERATE": 1, "LOST": 2}

COLUMNS = (
    "t",
    "true_x", "true_y", "true_z", "true_yaw",
    "est_x", "est_y", "est_z", "est_yaw",
    "cmd_vx", "cmd_vy", "cmd_wz",
    "true_vx", "true_vy", "true_wz",
    "power_w", "leg_tau_sq",
    *(f"contact_{leg}" for leg in rc.LEGS),
    "loc_status", "loc_std_m", "loc_fitness",
    "wp1_x", "wp1_y", "wp2_x", "wp2_y",
    "goal_index", "next_node", "remaining_m", "eta_s",
    "blocked", "person_clearance_m", "fallen",
    *(f"q_{j}" for j in rc.ALL_JOINTS),
    *(f"qd_{j}" for j in rc.ALL_JOINTS),
    *(f"tau_{j}" for j in rc.ALL_JOINTS),
)
INDEX = {name: i for i, name in enumerate(COLUMNS)}


class Telemetry:
    def __init__(self):
        self.rows: list[np.ndarray] = []

    def append(self, values: dict[str, float | np.ndarray]) -> np.ndarray:
        row = np.full(len(COLUMNS), np.nan)
        for name, value in values.items():
            if name in INDEX:
                row[INDEX[name]] = value
            else:  # a vector column group (q, qd, tau, contact)
                start = INDEX[f"{name}_{rc.ALL_JOINTS[0]}"] if name in ("q", "qd", "tau") \
                    else INDEX[f"{name}_{rc.LEGS[0]}"]
                row[start:start + len(value)] = value
        self.rows.append(row)
        return row

    def array(self) -> np.ndarray:
        return np.array(self.rows).reshape(-1, len(COLUMNS))

    def __len__(self) -> int:
        return len(self.rows)


def column(rows: np.ndarray, name: str, columns=COLUMNS) -> np.ndarray:
    return rows[:, list(columns).index(name)]
