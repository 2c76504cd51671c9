"""Observation and action layouts of the LLC, defined once (DESIGN.md, "Policies").

The training environment fills them from simulated ground truth (+ noise for the student);
the mission runner fills the student's from the IMU, the encoders and the elevation map.
Heights are `base_z - terrain_z - NOMINAL_BASE_HEIGHT`, clipped to +-1 m, at the points of
`policies.observations.llc_wheel_scan_offsets` (rings around each wheel, yaw-aligned).
docs/llc.md tabulates both groups and the action; tests/policies/test_llc_doc.py checks the
tables against this module.
"""

import numpy as np

from policies.observations import LLC_NUM_WHEELS, LLC_POINTS_PER_WHEEL, layout_metadata
from sim.robot import constants as rc

NUM_ACTIONS = 16  # 12 leg joint position targets, then 4 wheel velocity targets
LEG_ACTION_SCALE = 0.5  # rad: target = default + scale * action
WHEEL_ACTION_SCALE = 5.0  # rad/s per unit action (0.7 m/s), on top of the feed-forward
# Wheel positions across the base (m, +y left), for the feed-forward below: hip offset +
# thigh offset + wheel offset of sim/robot/gen_robot_xml.py.
WHEEL_Y = np.array([0.26 if leg[0] == "L" else -0.26 for leg in rc.LEGS])
WHEEL_X = np.array([0.30 if leg[1] == "F" else -0.30 for leg in rc.LEGS])  # hips over wheels
# Skid-steering prior (docs/llc.md, "Action"). With every wheel sliding on
# isotropic Coulomb friction, the yaw moments balance at Omega = g omega y^2 / (x^2 + y^2)
# for wheels at (+-x, +-y) = (+-0.30, +-0.26) m and a differential gain g, whatever the
# friction: g = 2.33 turns at the command.
YAW_WHEEL_GAIN = 2.33
# Scrub compensation. Turning slides the front wheels sideways one way and the hind ones the
# other; the friction, mu N ~ 100 N at mu 0.7, acts 0.55 m below the HAA axes and bends
# the hips by ~0.3 rad at kp 180 Nm/rad, so the robot sank and fell within 3 s with zero
# action. Biasing the HAA targets against that push (for a left turn the front wheels +y,
# the hind ones -y) kept zero action turning at about half the command for 5 s at mu 0.4
# and 0.7, in place and at 0.5-1.5 m/s. Full bias from |omega_z| >= 0.5 rad/s: Coulomb
# friction does not grow with the slip speed.
SCRUB_HAA_BIAS = 0.3  # rad
SCRUB_FULL_RATE = 0.5  # rad/s
_HAA = np.array([rc.LEG_JOINTS.index(f"{leg}_HAA") for leg in rc.LEGS])
_FRONT_SIGN = np.array([1.0 if leg[1] == "F" else -1.0 for leg in rc.LEGS])
# Lateral gait (docs/llc.md, "Action"): the wheels cannot roll sideways, so v_y is a
# diagonal trot whose hips sweep the feet across. A gait clock runs all the time (phase in
# [0, 1), one period GAIT_PERIOD_S); the pair LF + RH swings in the first half, RF + LH in
# the second. A swinging leg shortens (HFE +d, KFE -2d at the front, mirrored at the back,
# d = lift sin(pi s) over the swing's progress s) and its HAA goes from -A to +A while the
# stance legs' go back from +A to -A, A = GAIT_HAA_GAIN v_y T / (4 L) for a leg length L,
# clipped to GAIT_MAX_HAA. The lift fades in over |v_y| < GAIT_FULL_SPEED so that the prior
# is continuous in the command. The sideways trot's lift is a policy's own (its layout
# record; the recipe's `gait_lateral_lift`, 0.5 rad for the shipped pair): with GAIT_LIFT
# the swing wheels dragged and zero action moved 0.25 m/s for 0.6, with 0.5 rad 0.53 m/s. A
# higher lift over-turned the turning trot, so the lateral lift blends into GAIT_LIFT as the
# turning trot fades in.
GAIT_PERIOD_S = 0.3
GAIT_LIFT = 0.25  # rad of HFE (twice that of KFE) at mid-swing
GAIT_HAA_GAIN = 3.0
GAIT_MAX_HAA = 0.35  # rad; the HAA range is +-0.6
GAIT_FULL_SPEED = 0.2  # m/s of |v_y| for the full lift
LATERAL_LIFT_WHILE_TURNING = "blends into the turning trot's lift as that fades in"
# Stepping turns. Rolling, the robot turns only by scrubbing its wheels sideways, and
# teachers trained on the skid-steer prior alone learned to cancel most of it instead
# because scrubbing toppled robots. The same trot carries turning: a hip at x along the base
# moves sideways at omega_z x, so each leg's sweep follows its own lateral hip speed
# v_y + omega_z x. Stance feet then need no sideways slip, the wheels only the kinematic
# differential (gain 1) and the hips no scrub bias. The trot fades in between
# |omega_z| = TURN_GAIT_START and TURN_GAIT_FULL; slower turns keep rolling on the
# skid-steer prior, so that course corrections do not make the robot step. With zero action
# (48 randomized robots) it turned 0.94 / -0.97 rad/s for +-1 in place, the skid-steer prior
# alone 0.46 / -0.43.
TURN_GAIT_START = 0.2  # rad/s
TURN_GAIT_FULL = 0.5  # rad/s
LEG_LENGTH = 2 * rc.THIGH_LENGTH * float(np.cos(rc.DEFAULT_LEG_POSITIONS[2] / 2))  # 0.459 m
_HFE = _HAA + 1
_KFE = _HAA + 2
_PAIR_OFFSET = np.array([0.0 if leg in ("LF", "RH") else 0.5 for leg in rc.LEGS])
NOMINAL_BASE_HEIGHT = 0.56  # m, subtracted from the height scan
NUM_HEIGHTS = LLC_NUM_WHEELS * LLC_POINTS_PER_WHEEL  # 208

COMMAND_RANGES = {"v_x": (-2.5, 2.5), "v_y": (-1.2, 1.2), "omega_z": (-1.5, 1.5)}

# (name, size) in order; the student's layout is what the robot can measure.
STUDENT_TERMS = (
    ("imu_linear_acceleration", 3),  # m/s^2, with gravity, noisy
    ("imu_angular_velocity", 3),  # rad/s, noisy
    ("leg_joint_positions", 12),  # rad, minus the default posture
    ("leg_joint_velocities", 12),  # rad/s
    ("wheel_velocities", 4),  # rad/s
    ("previous_actions", NUM_ACTIONS),
    ("command", 3),  # v_x, v_y, omega_z in the base frame
    ("gait_phase", 2),  # sin, cos of 2 pi phase (see GAIT_PERIOD_S)
    ("heights", NUM_HEIGHTS),
)
TEACHER_TERMS = (
    ("angular_velocity", 3),
    ("gravity", 3),  # unit gravity vector in the base frame
    ("leg_joint_positions", 12),
    ("leg_joint_velocities", 12),
    ("wheel_velocities", 4),
    ("previous_actions", NUM_ACTIONS),
    ("command", 3),
    ("gait_phase", 2),
    ("linear_velocity", 3),  # privileged from here on
    ("wheel_contacts", 4),
    ("wheel_contact_forces", 4),  # normal force / body weight
    ("wheel_terrain_normals", 12),
    ("ground_friction", 1),
    ("actuator_friction", 2),  # C1, C2
    ("heights", NUM_HEIGHTS),
)
STUDENT_OBS_DIM = sum(n for _, n in STUDENT_TERMS)
TEACHER_OBS_DIM = sum(n for _, n in TEACHER_TERMS)


def group_terms(group: str) -> tuple:
    """The (name, size) terms of an observation group ("teacher" or "student")."""
    return {"teacher": TEACHER_TERMS, "student": STUDENT_TERMS}[group]


def obs_dim(group: str) -> int:
    return sum(n for _, n in group_terms(group))


def term_slices(terms) -> dict[str, slice]:
    """{name: columns} of each term of a layout's (name, size) terms."""
    slices, start = {}, 0
    for name, size in terms:
        slices[str(name)] = slice(start, start + int(size))
        start += int(size)
    return slices


def turn_gait_fraction(commands: np.ndarray) -> np.ndarray:
    """(n, 3) commands -> (n, 1) share of a turn carried by stepping (see TURN_GAIT_START)."""
    return np.clip((np.abs(commands[:, 2:3]) - TURN_GAIT_START)
                   / (TURN_GAIT_FULL - TURN_GAIT_START), 0.0, 1.0)


def sideways_gait_fraction(commands: np.ndarray) -> np.ndarray:
    """(n, 3) commands -> (n, 1) share of the sideways trot's lift (see GAIT_FULL_SPEED)."""
    return np.clip(np.abs(commands[:, 1:2]) / GAIT_FULL_SPEED, 0.0, 1.0)


def stepping_fraction(commands: np.ndarray) -> np.ndarray:
    """(n, 3) commands -> (n,) how much the prior steps for them: 1 where it trots at full
    lift (sideways or turning), 0 where it only drives."""
    return np.maximum(sideways_gait_fraction(commands), turn_gait_fraction(commands))[:, 0]


def wheel_feedforward(commands: np.ndarray) -> np.ndarray:
    """(n, 3) commands -> (n, 4) wheel speeds (rad/s) that roll the base at v_x and turn it
    at omega_z: a prior, so that the policy learns residuals on top of driving rather than
    driving itself (v_y has no prior on the wheels: it needs the legs). The differential gain
    goes from the skid-steer YAW_WHEEL_GAIN to the kinematic 1 as the stepping turn fades in."""
    v_x, omega = commands[:, 0:1], commands[:, 2:3]
    gain = YAW_WHEEL_GAIN + (1.0 - YAW_WHEEL_GAIN) * turn_gait_fraction(commands)
    return (v_x - gain * omega * WHEEL_Y) / rc.WHEEL_RADIUS


def advance_phase(phase: np.ndarray | float) -> np.ndarray | float:
    """The gait clock one policy step (LLC_DT) on."""
    return (phase + rc.LLC_DT / GAIT_PERIOD_S) % 1.0


def phase_features(phase: np.ndarray) -> np.ndarray:
    """(n,) phases -> (n, 2) observation term (sin, cos)."""
    angle = 2 * np.pi * np.asarray(phase, float)
    return np.stack([np.sin(angle), np.cos(angle)], axis=-1)


def trot_gait(commands: np.ndarray, phase: np.ndarray, lateral_lift: float) -> np.ndarray:
    """(n, 3) commands and (n,) gait phases -> (n, 12) leg offsets of the trot that steps
    sideways and turns (see GAIT_PERIOD_S and TURN_GAIT_START); `lateral_lift` is the
    policy's lift of the sideways trot, which becomes GAIT_LIFT, the turning trot's, as the
    turn is stepped."""
    v_y, stepping_turn = commands[:, 1:2], turn_gait_fraction(commands)
    # (n, 4) sideways speed of each hip, of the turn only where it is stepped
    hip_speed = v_y + stepping_turn * commands[:, 2:3] * WHEEL_X
    sweep = np.clip(GAIT_HAA_GAIN * hip_speed * GAIT_PERIOD_S / (4 * LEG_LENGTH),
                    -GAIT_MAX_HAA, GAIT_MAX_HAA)
    sideways = sideways_gait_fraction(commands)
    sideways_lift = lateral_lift + (GAIT_LIFT - lateral_lift) * stepping_turn
    lift = np.maximum(sideways_lift * sideways, GAIT_LIFT * stepping_turn)
    leg_phase = (np.asarray(phase, float)[:, None] - _PAIR_OFFSET) % 1.0  # (n, 4)
    swing = leg_phase < 0.5
    progress = np.where(swing, leg_phase, leg_phase - 0.5) / 0.5
    offsets = np.zeros((len(commands), 12))
    offsets[:, _HAA] = np.where(swing, -1.0, 1.0) * sweep * (1 - 2 * progress)
    shorten = np.where(swing, lift * np.sin(np.pi * progress), 0.0)
    offsets[:, _HFE] = _FRONT_SIGN * shorten
    offsets[:, _KFE] = -2 * _FRONT_SIGN * shorten
    return offsets


def leg_feedforward(commands: np.ndarray, phase: np.ndarray, lateral_lift: float
                    ) -> np.ndarray:
    """(n, 3) commands and (n,) gait phases -> (n, 12) leg posture: the default, hips biased
    against the wheels' sideways scrub while turning on the wheels (see SCRUB_HAA_BIAS), and
    the trot (see GAIT_PERIOD_S)."""
    legs = np.tile(rc.DEFAULT_LEG_POSITIONS, (len(commands), 1))
    turning = np.clip(commands[:, 2:3] / SCRUB_FULL_RATE, -1.0, 1.0)
    scrubbing = 1.0 - turn_gait_fraction(commands)
    legs[:, _HAA] += SCRUB_HAA_BIAS * turning * scrubbing * _FRONT_SIGN
    return legs + trot_gait(commands, phase, lateral_lift)


def actions_to_targets(actions: np.ndarray, commands: np.ndarray, phase: np.ndarray,
                       lateral_lift: float) -> tuple[np.ndarray, np.ndarray]:
    """(n, 16) policy actions, (n, 3) commands and (n,) gait phases -> (leg position targets
    (n, 12), wheel velocity targets (n, 4)): legs around the prior posture and gait, wheels
    around the skid-steer prior. `lateral_lift` is the policy's (see trot_gait)."""
    legs = leg_feedforward(commands, phase, lateral_lift) + LEG_ACTION_SCALE * actions[:, :12]
    wheels = wheel_feedforward(commands) + WHEEL_ACTION_SCALE * actions[:, 12:]
    return legs, wheels


def concat_terms(terms: tuple, values: dict[str, np.ndarray]) -> np.ndarray:
    """Concatenate named (n, size) arrays in layout order, checking every size."""
    parts = []
    for name, size in terms:
        v = values[name]
        if v.shape[-1] != size:
            raise ValueError(f"observation term {name} has size {v.shape[-1]}, layout says {size}")
        parts.append(v)
    return np.concatenate(parts, axis=-1).astype(np.float32)


def policy_lateral_lift(signature: dict) -> float:
    """The lateral lift a checkpoint's layout record gives its policy (rad of HFE)."""
    return float(signature["leg_feedforward"]["trot_gait"]["lateral_lift"])


def expected_signature(found: dict) -> dict:
    """The code's layout for a checkpoint whose file records `found` (`load_checkpoint`):
    everything must agree but the lateral lift, which is the policy's own."""
    lift = found.get("leg_feedforward", {}).get("trot_gait", {}).get("lateral_lift")
    return layout_signature(GAIT_LIFT if lift is None else lift)


def layout_signature(lateral_lift: float) -> dict:
    """What a checkpoint must agree with to be loaded (see checkpoints.py), for a policy
    whose sideways trot lifts by `lateral_lift`."""
    trot = {"period_s": GAIT_PERIOD_S, "lift": GAIT_LIFT, "haa_gain": GAIT_HAA_GAIN,
            "max_haa": GAIT_MAX_HAA, "full_speed": GAIT_FULL_SPEED,
            "hip_x": WHEEL_X.tolist(), "turn_start": TURN_GAIT_START,
            "turn_full": TURN_GAIT_FULL, "lateral_lift": lateral_lift,
            "lateral_lift_while_turning": LATERAL_LIFT_WHILE_TURNING}
    return {"student_terms": [list(t) for t in STUDENT_TERMS],
            "teacher_terms": [list(t) for t in TEACHER_TERMS],
            "num_actions": NUM_ACTIONS, "leg_action_scale": LEG_ACTION_SCALE,
            "wheel_action_scale": WHEEL_ACTION_SCALE,
            "wheel_feedforward": {"model": "(v_x - gain omega_z y) / r, gain from the "
                                           "skid-steer value to 1 as the turning trot fades in",
                                  "wheel_y": WHEEL_Y.tolist(), "radius": rc.WHEEL_RADIUS,
                                  "gain": YAW_WHEEL_GAIN},
            "leg_feedforward": {"model": "HAA bias x clip(omega_z / full_rate, -1, 1) x (1 - "
                                         "turning trot), front +, hind -",
                                "haa_bias": SCRUB_HAA_BIAS, "full_rate": SCRUB_FULL_RATE,
                                "trot_gait": trot},
            "nominal_base_height": NOMINAL_BASE_HEIGHT,
            "default_leg_positions": rc.DEFAULT_LEG_POSITIONS.tolist(),
            "command_ranges": {k: list(v) for k, v in COMMAND_RANGES.items()},
            "height_scan": layout_metadata()}
