"""A hand-made telemetry sample (five 10 Hz ticks) whose statistics are worked out by hand in
tests/app/test_mission_statistics.py, and a store holding it as a finished mission.

    tick  t    true x, y     est - true          speed (vx, vy)   cmd (vx)  COT   contacts
    0     0.0  (0.0, 0.0)    no fix yet          0.1   (0.1, 0)   0         -     1 1 1 1
    1     0.1  (0.3, 0.4)    (0.03, -0.04, 0)    1.05  (1.05, 0)  1.23      0.25  1 1 1 1
    2     0.2  (0.6, 0.8)    (0.06, 0.08, 0)     1.05  (.63, .84) 1.0       0.15  0 1 1 1
    3     0.3  (1.6, 0.8)    (0, 0, 0.2)         1.95  (1.95, 0)  2.02      0.25  1 .4 1 1
    4     0.4  (2.6, 0.8)    (-0.3, 0.4, 0)      0.35  (0.35, 0)  0.4       0.35  1 1 1 1

Mass 50 kg (m g = 490.5 N): power = COT x 490.5 x speed. Yaw: true 0 except tick 3 (pi - 0.05,
estimate -pi + 0.05: 0.1 rad apart across the wrap) and tick 4 (estimate 10 deg off).
"""

import math

import numpy as np

from app.autonomy.mission_runner import MissionEvent
from app.autonomy.telemetry import COLUMNS, Telemetry

MASS = 50.0
MG = MASS * 9.81  # 490.5 N

TICKS = [  # t, (x, y), est offset (dx, dy, dz) or None, (vx, vy), cmd_vx, COT, contacts
    (0.0, (0.0, 0.0), None, (0.1, 0.0), 0.0, None, (1, 1, 1, 1)),
    (0.1, (0.3, 0.4), (0.03, -0.04, 0.0), (1.05, 0.0), 1.23, 0.25, (1, 1, 1, 1)),
    (0.2, (0.6, 0.8), (0.06, 0.08, 0.0), (0.63, 0.84), 1.0, 0.15, (0, 1, 1, 1)),
    (0.3, (1.6, 0.8), (0.0, 0.0, 0.2), (1.95, 0.0), 2.02, 0.25, (1, 0.4, 1, 1)),
    (0.4, (2.6, 0.8), (-0.3, 0.4, 0.0), (0.35, 0.0), 0.4, 0.35, (1, 1, 1, 1)),
]
TRUE_YAW = [0.0, 0.0, 0.0, math.pi - 0.05, 0.0]
EST_YAW = [None, 0.0, 0.0, -math.pi + 0.05, math.radians(10.0)]
LOC_STATUS = [None, 0, 0, 0, 1]  # OK x3, DEGENERATE x1
CLEARANCE = [math.nan, 3.0, 2.5, 1.2, math.nan]
EVENTS = [MissionEvent(0.0, "start", "mission of 1 goals"),
          MissionEvent(0.2, "replan", "way blocked (stalled): closed edges [100, 101]"),
          MissionEvent(0.4, "goal_reached", "reached Cafe Corner")]


def sample_rows() -> np.ndarray:
    tele = Telemetry()
    for k, (t, (x, y), est, (vx, vy), cmd, cot, contacts) in enumerate(TICKS):
        speed = math.hypot(vx, vy)
        row = {"t": t, "true_x": x, "true_y": y, "true_z": 0.55, "true_yaw": TRUE_YAW[k],
               "true_vx": vx, "true_vy": vy, "true_wz": 0.1 * k, "cmd_vx": cmd, "cmd_vy": 0.0,
               "cmd_wz": 0.0, "power_w": 20.0 if cot is None else cot * MG * speed,
               "leg_tau_sq": 100.0 * (k + 1), "contact": np.array(contacts, dtype=float),
               "person_clearance_m": CLEARANCE[k], "goal_index": 0.0, "blocked": 0.0,
               "q": np.full(16, 0.01 * k), "qd": np.full(16, -0.5), "tau": np.arange(16.0)}
        if est is not None:
            row.update(est_x=x + est[0], est_y=y + est[1], est_z=0.55 + est[2],
                       est_yaw=EST_YAW[k], loc_status=LOC_STATUS[k], loc_std_m=0.02,
                       loc_fitness=0.9)
        if k >= 1:
            row.update(wp1_x=10.0, wp1_y=0.0, wp2_x=10.0, wp2_y=3.0, next_node=2,
                       remaining_m=10.0 - x, eta_s=5.0)
        tele.append(row)
    return tele.array()


def store_finished_mission(store, site: str = "test", state: str = "succeeded") -> int:
    """A mission in `store` that ran the sample (telemetry in two chunks, the events) and ended
    in `state` (or still runs, for "running"); returns its id."""
    from app.mission_states import MissionState

    goals = [{"node": 3, "x": 10.0, "y": 10.0, "snap_m": 0.0, "name": "Cafe Corner",
              "requested": {"node": 3}}]
    mission = store.create_mission(site, goals, {"nodes": [1, 2, 3], "edges": [100, 102],
                                                 "points": [[0, 0], [10, 0], [10, 10]],
                                                 "length_m": 20.0, "cost": 20.0,
                                                 "eta_s": 13.3})
    store.set_state(mission.id, MissionState.RUNNING, "the robot takes the mission")
    rows = sample_rows()
    store.append_telemetry(mission.id, COLUMNS, rows[:3])
    store.append_telemetry(mission.id, COLUMNS, rows[3:])
    for e in EVENTS:
        store.add_event(mission.id, e.kind, e.message, e.data, t=e.t)
    if state != "running":
        store.set_state(mission.id, MissionState(state), "all 1 goals reached")
    return mission.id


def drive_rows(points, speed: float = 1.2, seed: int = 0) -> np.ndarray:
    """Synthetic telemetry of a drive along `points` (map metres) at about `speed`: noisy speed,
    a localization error of a few cm, a stepping wheel now and then (for pages and files, not
    for hand-checked figures)."""
    rng = np.random.default_rng(seed)
    pts = np.asarray(points, dtype=float)
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    along = np.concatenate([[0.0], np.cumsum(seg)])
    tele, s, t = Telemetry(), 0.0, 0.0
    while s < along[-1]:
        k = min(int(np.searchsorted(along, s, side="right")) - 1, len(seg) - 1)
        u = (s - along[k]) / seg[k]
        x, y = pts[k] + u * (pts[k + 1] - pts[k])
        yaw = math.atan2(*(pts[k + 1] - pts[k])[::-1])
        v = max(0.0, speed * (1 + 0.15 * math.sin(t / 3)) + rng.normal(0, 0.05))
        contacts = np.ones(4)
        if rng.random() < 0.05:
            contacts[rng.integers(4)] = 0.0
        err = rng.normal(0, 0.03, 3)
        tele.append({"t": t, "true_x": x, "true_y": y, "true_z": 0.55, "true_yaw": yaw,
                     "est_x": x + err[0], "est_y": y + err[1], "est_z": 0.55 + err[2],
                     "est_yaw": yaw + rng.normal(0, 0.01), "loc_status": 0, "loc_std_m": 0.03,
                     "loc_fitness": 0.9, "true_vx": v, "true_vy": rng.normal(0, 0.03),
                     "true_wz": 0.0, "cmd_vx": speed, "cmd_vy": 0.0, "cmd_wz": 0.0,
                     "power_w": 60.0 + 40.0 * v + rng.normal(0, 5), "leg_tau_sq":
                     800.0 + rng.normal(0, 50), "contact": contacts, "goal_index": 0.0,
                     "person_clearance_m": 2.0 + 3 * abs(math.sin(t / 7)), "blocked": 0.0,
                     "q": np.zeros(16), "qd": np.zeros(16), "tau": np.zeros(16)})
        s += v * 0.1
        t += 0.1
    return tele.array()
