"""The LLC's training recipe: every setting of the shipped pipeline, as typed dataclasses.

The defaults are the shipped policies' last stages: `TeacherConfig()` is the stage that
produced `policies/checkpoints/llc_teacher.pt`, `StudentConfig()` the one that produced
`llc_student.pt`. `TEACHER_STAGES` and `STUDENT_STAGES` list the whole lineage, stage by
stage, each as the change it makes to the stage before; `citynav train llc-teacher` and
`citynav train llc-student` run them in order (docs/llc.md, "Recipe"). A variant is a new
stage here, or an edited config, not a command-line flag.

Stages run on today's code: where the code changed while the lineage trained (a reward term
charged on other ground, a curriculum weight that did not exist yet), a stage states what
the lineage trained with in today's terms, and docs/llc.md's decisions table says where a
stage differs from its run.
"""

from dataclasses import asdict, dataclass, field, fields, replace

# --- the environment ---------------------------------------------------------------------


@dataclass(frozen=True)
class RewardScales:
    """Weights of the reward terms in rewards.py, by the same names (docs/llc.md, "Rewards")."""

    lin_vel_tracking: float = 1.0
    # at 0.5 the first teachers did not turn; at 1.0 the hip torques of the wheels' scrub cost
    # about what a better turn earned
    ang_vel_tracking: float = 2.0
    lin_vel_error: float = 0.5
    base_motion: float = 0.5
    orientation: float = -1.0
    base_height: float = -2.0
    torque: float = 1e-5
    # on rollable ground only; two stages of the lineage charged it, then it was turned off:
    # under it the policies drove up to 0.2 m/s faster than commanded
    wheel_power_circulation: float = 0.0
    unprompted_stepping: float = 1.0
    wheel_split: float = 0.2
    idle_leg_power: float = 0.004
    joint_motion: float = 5e-5
    action_smoothness: float = 0.1
    joint_constraint: float = 1.0
    body_contact: float = 0.5
    survival: float = 1.0


def reward_term_names() -> frozenset[str]:
    return frozenset(f.name for f in fields(RewardScales))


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
class CurriculumConfig:
    """The terrain-parameter filter (curriculum.py) and the shares drawn beside it."""

    # The paper gives no values. nu counts every command, and lateral and sharp-turn commands
    # fail the 20 % criterion even on flat ground (level 0 of every type scored 0.3-0.56), so
    # with Lee et al.'s t_l = 0.5 almost no level opened. The band sits where flat ground is
    # scored instead.
    t_low: float = 0.25
    t_high: float = 0.8
    ema: float = 0.2  # weight of a new episode in a tile's success estimate
    mastered_weight: float = 0.1
    # An open tile whose estimate is <= t_low. With exploration alone the 8-12 cm stair
    # levels sat below t_low and no harder level ever opened.
    too_hard_weight: float = 0.1
    exploration: float = 0.05  # probability of a uniformly drawn open tile
    # Finished episodes on the flat tile before any other tile opens (~85 PPO iterations):
    # without it, levels opened while most episodes still ended in a fall.
    flat_warmup_episodes: int = 5000
    # Share of the resets, past the warm-up, drawn onto the flat column on top of the
    # filter's own: flat ground is the only ground that charges the driving costs
    # (unprompted_stepping, wheel_split, idle_leg_power), and the filter gave it 19 %.
    flat_share: float = 0.25
    # Share drawn onto the stairs columns, spread by the filter's weights: the filter gave
    # their 8-12 cm levels 1.5 % of the resets, and half the student's falls came there.
    stairs_share: float = 0.15

    def drawn_shares(self) -> float:
        return self.flat_share + self.stairs_share


@dataclass(frozen=True)
class LLCEnvConfig:
    num_envs: int = 512
    # Training physics at 200 Hz (4 steps per policy step), half the twin's 400 Hz: it
    # doubles the samples per hour; `bench llc` evaluates at 400 Hz.
    physics_dt: float = 0.005
    episode_s: float = 10.0
    resample_probability: float = 0.005  # per policy step
    standing_probability: float = 0.1
    # Share of commands with a lateral component: lateral motion needs stepping and is what
    # the navigation policy asks least; with v_y in every command no terrain level opened.
    lateral_probability: float = 0.3
    # Sampled turn rates are capped at this over |v_x| (m/s^2 of centripetal acceleration):
    # the robot tips over sideways at about 4.2 m/s^2 and slides earlier on low friction.
    max_turn_acceleration: float = 2.5
    knee_threshold: float = 0.2  # rad, soft limit distance from straight
    # rad of HFE, the sideways trot's lift (layout.trot_gait): a policy's own, recorded in
    # its checkpoint; a student takes its teacher's.
    gait_lateral_lift: float = 0.5
    # (C1 Nms/rad, C2 Nm) or None: the teacher's actor sees this joint friction for every
    # robot (told.py) while its critic reads each robot's own. The stairs teacher trains so.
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


# --- the training runs -------------------------------------------------------------------


@dataclass(frozen=True)
class TeacherConfig:
    """PPO on the privileged teacher (teacher.py); `iterations` is the stage's end, counted
    over the whole lineage."""

    iterations: int = 2551
    # 48 steps x 512 robots = 24.6k samples per update (4 minibatches of 6k): with fewer,
    # the adaptive schedule drove the learning rate down to 5e-5 to hold the KL target.
    num_steps_per_env: int = 48
    save_interval: int = 10
    hidden_dims: tuple[int, ...] = (512, 256, 128)
    init_std: float = 0.3
    learning_rate: float = 1e-3
    num_learning_epochs: int = 3
    num_mini_batches: int = 4
    gamma: float = 0.99
    lam: float = 0.95
    clip_param: float = 0.2
    entropy_coef: float = 0.001
    desired_kl: float = 0.01
    # The stage's exploration noise as a share of its source's action std (1: unchanged).
    # PPO improves the policy with the noise on, and at the full std a mean that drives 8 %
    # too fast earned more than an exact one; at a smaller std the exact one wins.
    stage_std_scale: float = 0.6
    # Hold the action std where the stage sets it (no gradient, no entropy push): at half
    # the std the std grew back and the cruise drifted with it.
    hold_std: bool = True
    # Left-right mirrored copies of every mini-batch (symmetry.py): without them the
    # teachers turned one way better than the other and never stepped sideways.
    symmetry_augmentation: bool = True
    # The first chunk of a run starts every robot's episode at a random length (rsl-rl's
    # init_at_random_ep_len), so that its first iterations do not hold only episode starts.
    stagger_episode_starts: bool = True
    env: LLCEnvConfig = field(default_factory=LLCEnvConfig)


@dataclass(frozen=True)
class StudentConfig:
    """DAgger on the GRU student (student.py); `iterations` as in TeacherConfig."""

    iterations: int = 10401
    num_steps_per_env: int = 24
    save_interval: int = 20
    rnn_hidden_dim: int = 256
    hidden_dims: tuple[int, ...] = (256, 128)
    learning_rate: float = 1e-4
    # rsl-rl's Distillation steps Adam once per gradient_length steps of each epoch
    gradient_length: int = 24
    num_learning_epochs: int = 4
    # std of the Gaussian noise on the student's actions in the rollouts (DART: wider noise
    # shows the teacher states off the student's path to label)
    rollout_std: float = 0.1
    # share of the robots that step with the teacher's actions, still labelled for the
    # student (distillation.py): the student's own rollouts drifted along postures where
    # the teacher's labels follow the state; the teacher's own states anchor them
    teacher_driven_share: float = 0.25
    stagger_episode_starts: bool = True  # as in TeacherConfig
    env: LLCEnvConfig = field(default_factory=LLCEnvConfig)


@dataclass(frozen=True)
class TellConfig:
    """A teacher told one joint friction for every robot (told.py): exact weight surgery,
    no training."""

    c1: float = 0.15  # Nms/rad (randomized 0-0.2)
    c2: float = 0.45  # Nm (randomized 0-0.6)


@dataclass(frozen=True)
class Stage:
    """One stage of a pipeline: its config, the stage it goes on from and, for a student,
    the teacher stages that label it."""

    name: str
    note: str  # what the stage changes, one line
    config: TeacherConfig | StudentConfig | TellConfig
    source: str | None = None  # the stage it starts from (its training state); None: fresh
    teacher: str | None = None  # a student stage's labelling teacher (a teacher stage)
    stairs_teacher: str | None = None  # ... and the one that labels over the stairs tiles
    ships_as: str | None = None  # the file in policies/checkpoints/ it produces
    ships_training_state: bool = False  # ... with its training state, to start new stages

    @property
    def kind(self) -> str:
        return {TeacherConfig: "teacher", StudentConfig: "student",
                TellConfig: "tell"}[type(self.config)]


# --- the shipped lineage -----------------------------------------------------------------

# reward terms added as the lineage went: the first stages trained without them
_EARLY_REWARDS = RewardScales(lin_vel_error=0.0, unprompted_stepping=0.0, wheel_split=0.0,
                              idle_leg_power=0.0)


def teacher_config(iterations: int, *, rewards: RewardScales = RewardScales(),
                   lateral_lift: float = 0.5, epochs: int = 3, std_scale: float = 1.0,
                   hold_std: bool = False, flat_share: float = 0.0, stairs_share: float = 0.0,
                   too_hard_weight: float = 0.1,
                   told: tuple[float, float] | None = None) -> TeacherConfig:
    """A teacher stage's config: TeacherConfig() with the settings that stages change."""
    default = TeacherConfig()
    env = replace(default.env, rewards=rewards, gait_lateral_lift=lateral_lift,
                  actor_told_friction=told,
                  curriculum=replace(default.env.curriculum, flat_share=flat_share,
                                     stairs_share=stairs_share, too_hard_weight=too_hard_weight))
    return replace(default, iterations=iterations, num_learning_epochs=epochs,
                   stage_std_scale=std_scale, hold_std=hold_std, env=env)


def student_config(iterations: int, *, learning_rate: float = 1e-3, epochs: int = 1,
                   rollout_std: float = 0.05, teacher_driven_share: float = 0.0,
                   flat_share: float = 0.0, stairs_share: float = 0.0,
                   too_hard_weight: float = 0.1) -> StudentConfig:
    """A student stage's config: StudentConfig() with the settings that stages change."""
    default = StudentConfig()
    env = replace(default.env, curriculum=replace(
        default.env.curriculum, flat_share=flat_share, stairs_share=stairs_share,
        too_hard_weight=too_hard_weight))
    return replace(default, iterations=iterations, learning_rate=learning_rate,
                   num_learning_epochs=epochs, rollout_std=rollout_std,
                   teacher_driven_share=teacher_driven_share, env=env)


_STEPPING = replace(_EARLY_REWARDS, unprompted_stepping=1.0)
_SPLIT = replace(_STEPPING, wheel_split=0.2)

TEACHER_STAGES = (
    Stage("fresh", "PPO from the feed-forward prior, 5 epochs, 0.25 rad sideways lift",
          teacher_config(640, rewards=_EARLY_REWARDS, lateral_lift=0.25, epochs=5,
                         too_hard_weight=0.0)),
    Stage("lateral-lift", "sideways trot lift 0.5 rad, 3 epochs",
          teacher_config(929, rewards=_EARLY_REWARDS, too_hard_weight=0.0), source="fresh"),
    Stage("stepping-cost-low", "unprompted_stepping 0.3",
          teacher_config(1049, rewards=replace(_EARLY_REWARDS, unprompted_stepping=0.3),
                         too_hard_weight=0.0), source="lateral-lift"),
    Stage("stepping-cost", "unprompted_stepping 1.0",
          teacher_config(1149, rewards=_STEPPING, too_hard_weight=0.0),
          source="stepping-cost-low"),
    Stage("wheel-split", "wheel_split 0.2",
          teacher_config(1379, rewards=_SPLIT, too_hard_weight=0.0), source="stepping-cost"),
    Stage("circulation", "wheel_power_circulation 0.01",
          teacher_config(1659, rewards=replace(_SPLIT, wheel_power_circulation=0.01),
                         too_hard_weight=0.0), source="wheel-split"),
    Stage("circulation-rollable", "the same, on from there",
          teacher_config(2009, rewards=replace(_SPLIT, wheel_power_circulation=0.01),
                         too_hard_weight=0.0), source="circulation"),
    Stage("circulation-off", "wheel_power_circulation 0",
          teacher_config(2189, rewards=_SPLIT, too_hard_weight=0.0),
          source="circulation-rollable"),
    Stage("tracking-error", "lin_vel_error 0.5, idle_leg_power 0.004",
          teacher_config(2289, too_hard_weight=0.0), source="circulation-off"),
    Stage("flat-share", "too-hard weight 0.1, 25 % of the resets on flat ground, std x 0.5",
          teacher_config(2411, flat_share=0.25, std_scale=0.5), source="tracking-error"),
    Stage("stairs-share", "15 % on the stairs, std x 0.6 held",
          TeacherConfig(), source="flat-share", ships_as="llc_teacher.pt",
          ships_training_state=True),
    Stage("told", "told joint friction C1 0.15, C2 0.45 (weight surgery)", TellConfig(),
          source="stairs-share", ships_as="llc_teacher_told.pt"),
    Stage("stairs", "told PPO, 70 % of the resets on the stairs, std x 2 held",
          teacher_config(2991, stairs_share=0.7, std_scale=2.0, hold_std=True,
                         told=(0.15, 0.45)),
          source="stairs-share", ships_as="stairs_teacher.pt"),
)

_SLOW = {"learning_rate": 3e-4, "epochs": 4}
_SHARES = {"rollout_std": 0.1, "flat_share": 0.25, "stairs_share": 0.15}

STUDENT_STAGES = (
    Stage("fresh", "DAgger from the fresh teacher",
          student_config(1120, too_hard_weight=0.0), teacher="fresh"),
    Stage("fresh-slow", "learning rate 3e-4, 4 epochs",
          student_config(1164, **_SLOW, too_hard_weight=0.0), source="fresh", teacher="fresh"),
    Stage("stepping-cost", "from the stepping-cost teacher",
          student_config(1484, too_hard_weight=0.0), source="fresh-slow",
          teacher="stepping-cost"),
    Stage("wheel-split", "from the wheel-split teacher",
          student_config(1684, too_hard_weight=0.0), source="stepping-cost",
          teacher="wheel-split"),
    Stage("circulation", "from the circulation teacher",
          student_config(2124, too_hard_weight=0.0), source="wheel-split",
          teacher="circulation"),
    Stage("circulation-rollable", "from the circulation-rollable teacher",
          student_config(2604, too_hard_weight=0.0), source="circulation",
          teacher="circulation-rollable"),
    Stage("circulation-off", "from the circulation-off teacher",
          student_config(3104, too_hard_weight=0.0), source="circulation-rollable",
          teacher="circulation-off"),
    Stage("tracking-error", "from the tracking-error teacher",
          student_config(3464, too_hard_weight=0.0), source="circulation-off",
          teacher="tracking-error"),
    Stage("flat-share", "from the flat-share teacher, too-hard weight 0.1",
          student_config(3924), source="tracking-error", teacher="flat-share"),
    Stage("flat-share-slow", "learning rate 3e-4, 4 epochs",
          student_config(4504, **_SLOW), source="flat-share", teacher="flat-share"),
    Stage("stairs-share", "from the shipped teacher",
          student_config(4944, **_SLOW), source="flat-share-slow", teacher="stairs-share"),
    Stage("terrain-shares", "rollout std 0.1, 25 % flat and 15 % stairs resets",
          student_config(6064, **_SLOW, **_SHARES), source="stairs-share",
          teacher="stairs-share"),
    Stage("told", "from the told teacher",
          student_config(8084, **_SLOW, **_SHARES), source="terrain-shares", teacher="told"),
    Stage("told-slow", "learning rate 1e-4",
          student_config(9304, learning_rate=1e-4, epochs=4, **_SHARES), source="told",
          teacher="told"),
    Stage("teacher-driven", "a quarter of the robots driven by the teacher",
          student_config(9981, learning_rate=1e-4, epochs=4, teacher_driven_share=0.25,
                         **_SHARES), source="told-slow", teacher="told"),
    Stage("stairs-labels", "labels over the stairs tiles from the stairs teacher",
          StudentConfig(), source="teacher-driven", teacher="told", stairs_teacher="stairs",
          ships_as="llc_student.pt", ships_training_state=True),
)

PIPELINES = {"teacher": TEACHER_STAGES, "student": STUDENT_STAGES}


def stage_named(stages: tuple[Stage, ...], name: str) -> Stage:
    for stage in stages:
        if stage.name == name:
            return stage
    raise KeyError(f"no stage {name!r}; the stages are {', '.join(s.name for s in stages)}")
