"""The HLC's observation and action layout (paper, "High-level Policy Details").

Defined once here; the surrogate and full-simulation training environments fill it from
simulated ground truth, the mission runner (app/autonomy/hlc_navigator.py) from the elevation
map and the estimated pose, all through `observation.HLCObserver`.

Observation groups (each a flat float32 vector per robot):
  scan        3 height scans (now, 0.1 s and 0.2 s ago; policies/observations.py's base grid,
              3 m ahead, 1.5 m to the sides and back), heights relative to the ground under
              the robot, clipped to SCAN_CLIP
  memory      the 20 most recent visited positions, recorded every 0.5 m, in the robot frame:
              (x, y, visits, valid) each, visits = HLC steps spent within 0.5 m of it / 10
  state       WP1, WP2 and the two previous pairs (robot frame: x, y, distance, capped at
              WAYPOINT_RANGE) and the three previous actions, normalised by ACTION_BOUNDS
  llc_hidden  the LLC student's GRU hidden state (zero in the surrogate)
Actions: (v_x, v_y, omega_z) in the base frame, in ACTION_BOUNDS (Beta samples mapped onto it).
"""

import numpy as np

from policies.observations import (
    HLC_SCAN_HISTORY_S,
    HLC_SCAN_SHAPE,
    hlc_base_scan_offsets,
    layout_metadata,
    to_map_frame,
)

ACTION_BOUNDS = ((-1.0, 2.0), (-0.75, 0.75), (-1.25, 1.25))  # v_x m/s, v_y m/s, omega_z rad/s
ACTION_LOW = np.array([b[0] for b in ACTION_BOUNDS])
ACTION_HIGH = np.array([b[1] for b in ACTION_BOUNDS])
NUM_ACTIONS = 3
HLC_DT = 0.1  # s, 10 Hz

SCAN_POINTS = HLC_SCAN_SHAPE[0] * HLC_SCAN_SHAPE[1]  # 651
SCAN_DEPTH = len(HLC_SCAN_HISTORY_S)  # 3
SCAN_CLIP = (-1.0, 1.0)  # m; a wall reads +1, a drop of a level -0.45
MEMORY_SIZE = 20
MEMORY_SPACING = 0.5  # m between recorded positions
MEMORY_VISIT_RADIUS = 0.5  # m: a step spent this close to an entry counts as a visit
MEMORY_FEATURES = 4  # x, y, visits / VISIT_SCALE, valid
VISIT_SCALE = 10.0
WAYPOINT_HISTORY = 3  # the current pair and the two previous ones
WAYPOINT_RANGE = 20.0  # m: farther waypoints are seen at this distance, in their direction
ACTION_HISTORY = 3
LLC_HIDDEN = 256  # the committed student's GRU width

GROUP_SIZES = {
    "scan": SCAN_DEPTH * SCAN_POINTS,
    "memory": MEMORY_SIZE * MEMORY_FEATURES,
    "state": WAYPOINT_HISTORY * 2 * 3 + ACTION_HISTORY * NUM_ACTIONS,
    "llc_hidden": LLC_HIDDEN,
}
PRIVILEGED_SIZE = 3  # the critic also sees the true base velocity

_OFFSETS = hlc_base_scan_offsets()


def scan_points(xy: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """(n, 651, 2) map-frame points of the HLC scan of robots at (n, 2) positions, (n,) yaws."""
    xy, yaw = np.asarray(xy, float).reshape(-1, 2), np.asarray(yaw, float).reshape(-1)
    return to_map_frame(_OFFSETS[None], xy[:, :1], xy[:, 1:], yaw[:, None])


def normalise_actions(actions: np.ndarray) -> np.ndarray:
    """Commands -> [-1, 1] per axis (what the policy sees of its previous outputs)."""
    return 2 * (np.asarray(actions) - ACTION_LOW) / (ACTION_HIGH - ACTION_LOW) - 1


def layout_signature() -> dict:
    """The layout as plain data, stored in the checkpoint; loading refuses any difference."""
    return {"scan": layout_metadata(), "groups": dict(GROUP_SIZES),
            "action_bounds": [list(b) for b in ACTION_BOUNDS], "dt": HLC_DT,
            "scan_clip": list(SCAN_CLIP), "memory_spacing": MEMORY_SPACING,
            "memory_visit_radius": MEMORY_VISIT_RADIUS, "visit_scale": VISIT_SCALE,
            "waypoint_range": WAYPOINT_RANGE}
