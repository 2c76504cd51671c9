"""The shipped HLC recipe: the two stages and their settings, as typed defaults.

Stage 1 ("surrogate") trains from scratch in the surrogate (the LLC's identified response);
stage 2 ("full") fine-tunes its result in MuJoCo with the frozen committed LLC, adding the
LLC's rewards (w_l) and its hidden state (through the zero-initialised encoder). PPO settings
follow the paper's HLC table (discount 0.991, KL target 0.01, clip 0.2, entropy 0.001,
5 epochs, adaptive learning rate); the batch is smaller (12 288 transitions in 4 minibatches
in stage 1, 2 048 in stage 2, instead of 150 000 in 10) to fit two CPU cores.

The shipped policies/checkpoints/hlc.pt is stage 1's result: stage 2 as configured here made
the benchmark's 10-20 m SPL worse (docs/hlc.md, "Shipped").
"""

from dataclasses import dataclass, field

from policies.hlc.training.navigation_env import RewardWeights, TaskConfig


@dataclass
class PPOConfig:
    learning_rate: float = 5e-4
    gamma: float = 0.991
    lam: float = 0.95
    clip_param: float = 0.2
    entropy_coef: float = 0.001
    desired_kl: float = 0.01
    num_learning_epochs: int = 5
    num_mini_batches: int = 4
    max_grad_norm: float = 1.0


@dataclass
class StageConfig:
    name: str
    task: TaskConfig
    iterations: int
    num_steps_per_env: int
    save_interval: int = 25
    hidden_dims: tuple[int, ...] = (256, 128)
    ppo: PPOConfig = field(default_factory=PPOConfig)
    physics_dt: float = 0.005  # stage 2: 200 Hz, the rate the LLC was trained at
    stagger_episode_starts: bool = True

    @property
    def env(self) -> TaskConfig:
        """The name policies/llc/training/runs.py reads the environment's config by."""
        return self.task


def surrogate_stage() -> StageConfig:
    return StageConfig(name="surrogate", iterations=625, num_steps_per_env=24,
                       task=TaskConfig(num_envs=512, dense_decay_steps=(3_000_000,
                                                                        7_000_000)))


def full_stage() -> StageConfig:
    # w_l: the LLC's weighted reward is ~4 per step, 0.05 brings it to ~0.2, the size of
    # the goal term's mean (the paper: "similar magnitude"); the dense reward reached 0 in
    # stage 1 (at 7 M env-steps)
    task = TaskConfig(num_envs=32, world_pool=1, max_boxes=0, dense_decay_steps=(0, 1),
                      world_steps=600, rewards=RewardWeights(llc=0.05))
    return StageConfig(name="full", task=task, iterations=400, num_steps_per_env=64,
                       save_interval=5, ppo=PPOConfig(learning_rate=1e-4),
                       stagger_episode_starts=False)


STAGES = {"surrogate": surrogate_stage, "full": full_stage}
