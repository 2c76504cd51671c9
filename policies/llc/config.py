"""Typed configuration of the LLC training environment and its training runs."""

from dataclasses import asdict, dataclass, field, fields

from policies.llc import layout
from policies.llc.curriculum import CurriculumConfig


@dataclass(frozen=True)
class RewardScales:
    """Weights of the reward terms in rewards.py, by the same names."""

    lin_vel_tracking: float = 1.0
    # the paper gives no scales; at 0.5 the first teacher did not turn (0.95 rad/s error at
    # +-1 rad/s); 2.0 (tried for 70 iterations in the third sitting, on a turning prior that
    # fell within 2 s) made it try harder and fall more without turning better. At 1.0 the
    # fifth sitting's teacher, on the scrub-compensating prior, turned at 0.3 rad/s for +-1
    # after 260 iterations where zero action turns at ~0.5: the hip torques of the scrub
    # (1e-5 x ~60^2 Nm^2 per HAA) cost about what the better turn earned. 2.0 from there on.
    ang_vel_tracking: float = 2.0
    # Per m/s of horizontal velocity error (reward/lin_vel_error), beside lin_vel_tracking:
    # off by default, as every term added after the committed pair's stages.
    lin_vel_error: float = 0.0
    base_motion: float = 0.5
    orientation: float = -1.0
    base_height: float = -2.0
    torque: float = 1e-5
    # Per W of positive mechanical power (reward/mechanical_power), not in the paper's list.
    # The ninth teacher spent 125 W at 1.5 m/s on flat ground (COT 0.19), about 60 W of it in
    # the randomized wheel friction and ~40 W in hind wheels pushing against braking front
    # ones. A fresh teacher with 1e-3 (tenth sitting, docs/llc.md) spent 79 W there after 150
    # iterations but 146 W after 720, and its student lost the yaw target: off by default.
    mechanical_power: float = 0.0
    # Per W of wheel power circulating from driving to braking wheels
    # (reward/wheel_power_circulation): the part of the flat-ground COT that no other term
    # costs, on rollable ground only. Off by default: the twenty-first and twenty-second
    # sittings' stages used 0.01 (the first charged it on all ground), and under it the
    # policies drove up to 0.2 m/s faster than commanded (docs/llc.md).
    wheel_power_circulation: float = 0.0
    # Per wheel in the air on ground it can roll on, where the prior does not step
    # (reward/unprompted_stepping). Off by default, like the power terms: the sixteenth
    # sitting's teacher stage used 0.3, then 1.0 (on flat ground and slopes), the
    # seventeenth's, which made the committed teacher, 1.0 (on flat ground only).
    unprompted_stepping: float = 0.0
    # Per (rad/s)^2 of front-hind wheel target split on a side (reward/wheel_split). Off by
    # default, like the others; the committed teacher's last stage (seventeenth sitting)
    # used 0.2.
    wheel_split: float = 0.0
    # Per W of positive leg power where the prior only drives, on rollable ground
    # (reward/idle_leg_power). Off by default, like the other power terms.
    idle_leg_power: float = 0.0
    joint_motion: float = 5e-5
    action_smoothness: float = 0.1
    joint_constraint: float = 1.0
    body_contact: float = 0.5
    survival: float = 1.0


def reward_term_names() -> frozenset[str]:
    return frozenset(f.name for f in fields(RewardScales))


def known_reward_scales(scales: dict) -> dict[str, float]:
    """The entries of a saved `rewards` record that name a term of this code's RewardScales:
    a checkpoint's metadata may carry terms that were removed since."""
    return {k: v for k, v in scales.items() if k in reward_term_names()}


@dataclass(frozen=True)
class Randomization:
    friction: tuple[float, float] = (0.4, 1.1)
    payload_kg: tuple[float, float] = (-3.0, 7.0)
    coulomb_c1: tuple[float, float] = (0.0, 0.2)  # Nms/rad
    stick_c2: tuple[float, float] = (0.0, 0.6)  # Nm
    pd_gain_scale: tuple[float, float] = (0.8, 1.2)
    latency_s: tuple[float, float] = (0.0, 0.01)  # command latency, whole physics steps
    push_interval_s: float = 6.0
    push_speed: float = 0.8  # m/s, added to the base velocity


@dataclass(frozen=True)
class ObservationNoise:
    """Student observation noise (standard deviations)."""

    accel: float = 0.2
    gyro: float = 0.03
    joint_position: float = 0.01
    joint_velocity: float = 0.3
    wheel_velocity: float = 0.3
    heights: float = 0.02
    height_offset: float = 0.02  # per-episode offset of the whole scan (map drift)


@dataclass(frozen=True)
class LLCEnvConfig:
    num_envs: int = 512
    # Training physics runs at 200 Hz (4 steps per policy step), half the twin's 400 Hz: it
    # doubles the samples per hour on this machine; `bench llc` evaluates at 400 Hz.
    physics_dt: float = 0.005
    episode_s: float = 10.0
    resample_probability: float = 0.005  # per policy step
    standing_probability: float = 0.1
    # Share of commands with a lateral component. Lateral motion needs stepping (the wheels
    # cannot roll sideways) and is what the navigation policy asks least; with v_y in every
    # command, the success score stayed near 0.15 and no terrain level ever opened.
    # `--lateral-share` sets it for a run: the eighteenth sitting's candidate pair trained on
    # 0.5 (two bench-grid commands in three are sideways) and tracked better, 0.22 against
    # 0.26 m/s, and the nineteenth's 0.21-0.23 (docs/llc.md).
    lateral_probability: float = 0.3
    # Sampled turn rates are capped at this over |v_x| (m/s^2 of centripetal acceleration).
    # Uniform samples reach 3.75 m/s^2 (2.5 m/s at 1.5 rad/s); the robot tips over sideways
    # at about g * 0.26 m track half-width / 0.6 m CoM height = 4.2 m/s^2, and low friction
    # (0.4 g) slides earlier, so such commands only taught that turning at speed falls.
    # 2.5 keeps the bench grid's corners (2.5 m/s at 1 rad/s).
    max_turn_acceleration: float = 2.5
    knee_threshold: float = 0.2  # rad, soft limit distance from straight
    # rad, the lateral trot's lift (layout.trot_gait): a policy's own, so the bench, a student
    # and a resumed run take it from the checkpoint. 0.5 moved zero action at 0.53 m/s for
    # 0.6 sideways where GAIT_LIFT moved it at 0.25 (docs/llc.md, "Lateral lift").
    gait_lateral_lift: float = layout.GAIT_LIFT
    # Heights on rings around the base out to 1.5 m as well (layout.FAR_HEIGHTS_TERM), in
    # both observation groups: a policy's own, like the lateral lift. Off for the committed
    # pair; `citynav train llc-teacher --far-scan` widens a teacher into it.
    far_scan: bool = False
    # (C1 Nms/rad, C2 Nm) or None: the teacher's actor sees this joint friction for every
    # robot (the observation group layout.TOLD_TEACHER_GROUP) while its critic reads each
    # robot's own: PPO on a teacher told one friction (policies/llc/told.py), so that it
    # learns to be robust to what the student cannot read. Off for the committed teacher.
    actor_told_friction: tuple[float, float] | None = None
    # Command curriculum: commands are drawn from scale x the full ranges; the scale grows by
    # a step whenever finished episodes track well on average, and shrinks when they do not.
    command_scale_start: float = 0.5
    command_scale_step: float = 0.01
    command_success_up: float = 0.3
    command_success_down: float = 0.1
    terrain_seed: int = 0
    seed: int = 0
    num_threads: int = 2
    rewards: RewardScales = field(default_factory=RewardScales)
    randomization: Randomization = field(default_factory=Randomization)
    noise: ObservationNoise = field(default_factory=ObservationNoise)
    curriculum: CurriculumConfig = field(default_factory=CurriculumConfig)

    def to_dict(self) -> dict:
        return asdict(self)
