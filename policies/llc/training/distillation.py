"""The student's distillation: rsl-rl's Distillation with teacher-driven robots.

DAgger's mixture (Ross et al. 2011): a share of the robots step with the teacher's actions
while the student is still run and labelled on their states. The student's own rollouts
drift along postures where the teacher's labels follow the state (its front hips 0.2 rad
off the teacher's own cruise, and the labels there drive 1.5 % fast); the teacher's own
states anchor them. With a share of 0 the recipe uses rsl-rl's Distillation itself: the
paper's DAgger, the student driving every robot.
"""

import torch
from rsl_rl.algorithms import Distillation


class StudentDistillation(Distillation):
    """Distillation whose first `teacher_driven_share` of the robots step with the
    teacher's actions (the same robots every rollout: each episode draws its robot and tile
    anew); the loss is Distillation's, over every robot."""

    def __init__(self, student, teacher, storage, teacher_driven_share: float = 0.0,
                 **kwargs):
        super().__init__(student, teacher, storage, **kwargs)
        robots = storage.dones.shape[1]
        self.teacher_driven = torch.arange(robots) < round(teacher_driven_share * robots)

    def act(self, obs) -> torch.Tensor:
        actions = super().act(obs)
        return torch.where(self.teacher_driven[:, None], self.transition.privileged_actions,
                           actions)
