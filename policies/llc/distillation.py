"""The student's distillation: rsl-rl's Distillation with optional extras.

- A belief decoder (policies/llc/belief.py): the GRU state also reconstructs privileged
  terms of the teacher, as in the paper's student (Miki et al. 2022).
- Fall weighting: the samples of a robot in the last `fall_horizon` steps before its own
  fall weigh 1 + `fall_weight` in the action loss. About half the committed student's bench
  falls are robots its teacher keeps up (thirty-eighth sitting, docs/llc.md), and its
  imitation error over the half second before them is 7-12 times its mean; those samples
  are about one in a thousand of a rollout, so the plain mean hardly asks for them.
- Teacher-driven robots (DAgger's mixture, Ross et al. 2011): a share of the robots step
  with the teacher's actions while the student is still run and labelled on their states.
  The student's own rollouts drift along postures where the teacher's labels follow the
  state (forty-second sitting, docs/llc.md: the front hips 0.2 rad off the teacher's own
  cruise, and the labels there drive 1.5 % fast); the teacher's own states anchor them.
- The posture anchor (policies/llc/posture.py): on flat ground the student-driven robots'
  leg labels are shifted by `posture_anchor` times their offset from the teacher-driven
  robots' near the same command, so that the posture the labels follow is pulled back to the
  teacher's. It needs teacher-driven robots.
With all four at 0 the update is Distillation's (rsl-rl-lib 5): the paper's loss, the
actions alone, on the student's own rollouts.

The decoder is a linear map of the GRU state with its own Adam, so that the student's
weights and optimizer state keep their layout: a student trained with it exports and
resumes like any other, and the decoder lives in the training state only.
"""

import torch
from rsl_rl.algorithms import Distillation
from torch import nn

from policies.llc.belief import column_scale
from policies.llc.posture import (
    LOGGED_COLUMNS,
    LOGGED_JOINTS,
    anchored_labels,
    offset_at,
    on_flat_ground,
)


def steps_to_own_fall(falls: torch.Tensor, dones: torch.Tensor) -> torch.Tensor:
    """(steps, robots): how many steps on from each sample the robot falls in this rollout
    (0: the step that ends in the fall), or -1 where it does not (no fall before the rollout's
    end or before another end of its episode, a time-out)."""
    ahead = torch.full(falls.shape, -1, dtype=torch.long)
    next_ahead = torch.full(falls.shape[1:], -1, dtype=torch.long)
    for t in range(falls.shape[0] - 1, -1, -1):
        carried = torch.where(next_ahead >= 0, next_ahead + 1, next_ahead)
        next_ahead = torch.where(falls[t], 0, torch.where(dones[t], -1, carried))
        ahead[t] = next_ahead
    return ahead


def fall_weights(falls: torch.Tensor, dones: torch.Tensor, horizon: int,
                 weight: float) -> torch.Tensor:
    """(steps, robots) sample weights: 1 + `weight` within `horizon` steps of an own fall,
    1 elsewhere."""
    ahead = steps_to_own_fall(falls, dones)
    return 1.0 + weight * ((ahead >= 0) & (ahead < horizon)).float()


def weighted_action_loss(actions: torch.Tensor, labels: torch.Tensor, weights: torch.Tensor,
                         mean_weight: float) -> torch.Tensor:
    """MSE over the actions, each robot's weighted, in units of the rollout's mean weight: at
    weight 1 everywhere, nn.functional.mse_loss."""
    per_robot = ((actions - labels) ** 2).mean(dim=-1)
    return (weights * per_robot).mean() / mean_weight


class StudentDistillation(Distillation):
    """Distillation whose update adds the belief decoder's loss (`reconstruction_weight`
    times the MSE of its reading of the GRU state against the standardized privileged terms)
    and weighs the samples before each robot's own falls (`fall_weight`)."""

    def __init__(self, student, teacher, storage, reconstruction_weight: float = 0.0,
                 reconstruction_columns: list[int] | None = None, rnn_hidden_dim: int = 256,
                 decoder_learning_rate: float = 3e-3, fall_weight: float = 0.0,
                 fall_horizon: int = 25, teacher_driven_share: float = 0.0,
                 posture_anchor: float = 0.0, height_columns: list[int] | None = None,
                 command_columns: list[int] | None = None, **kwargs):
        super().__init__(student, teacher, storage, **kwargs)
        self.reconstruction_weight = reconstruction_weight
        self.columns = torch.as_tensor(reconstruction_columns or [], dtype=torch.long)
        self.decoder = self.decoder_optimizer = None
        if reconstruction_weight > 0:
            self.decoder = nn.Linear(rnn_hidden_dim, len(self.columns)).to(self.device)
            # faster than the student, so that a fresh linear readout follows the state (it
            # gets only a few Adam steps an iteration) rather than send the GRU its noise
            self.decoder_optimizer = torch.optim.Adam(self.decoder.parameters(),
                                                      lr=decoder_learning_rate)
        self.fall_weight, self.fall_horizon = fall_weight, fall_horizon
        # which robots' steps ended in a fall (not a time-out), as the storage fills
        self.falls = torch.zeros(storage.dones.shape[:2], dtype=torch.bool)
        self.fall_samples = 0.0  # share of the last update's samples weighted up
        # the first robots step with the teacher's actions (the same robots every rollout:
        # each episode draws its robot and tile anew)
        robots = storage.dones.shape[1]
        self.teacher_driven = torch.arange(robots) < round(teacher_driven_share * robots)
        if posture_anchor > 0 and not (self.teacher_driven.any() and height_columns
                                       and command_columns):
            raise ValueError("the posture anchor needs teacher-driven robots and the columns "
                             "of the teacher's height samples and command")
        self.posture_anchor = posture_anchor
        self.height_columns = torch.as_tensor(height_columns or [], dtype=torch.long)
        self.command_columns = torch.as_tensor(command_columns or [], dtype=torch.long)

    def act(self, obs) -> torch.Tensor:
        actions = super().act(obs)
        if not self.teacher_driven.any():
            return actions
        return torch.where(self.teacher_driven[:, None], self.transition.privileged_actions,
                           actions)

    def process_env_step(self, obs, rewards, dones, extras) -> None:
        time_outs = extras.get("time_outs", torch.zeros_like(dones)).bool()
        # the student's own falls: not those of the robots the teacher drives
        self.falls[self.storage.step] = dones.bool().view(-1) & ~time_outs.view(-1) & \
            ~self.teacher_driven
        super().process_env_step(obs, rewards, dones, extras)

    def reconstruction_loss(self, hidden: torch.Tensor, teacher_obs: torch.Tensor,
                            scale: tuple[torch.Tensor, torch.Tensor]) -> torch.Tensor:
        """MSE of the decoder's reading against the terms, standardized by `scale`."""
        mean, std = scale
        target = (teacher_obs[..., self.columns] - mean) / std
        return nn.functional.mse_loss(self.decoder(hidden), target)

    def anchor_posture(self) -> torch.Tensor | None:
        """Shift the stored leg labels of the student-driven robots on flat ground by the
        posture anchor (policies/llc/posture.py); the offset at the cruise command before
        the shift, None where unmeasured."""
        if self.posture_anchor <= 0:
            return None
        teacher_obs = self.storage.observations["teacher"]
        flat = on_flat_ground(teacher_obs[..., self.height_columns])
        commands = teacher_obs[..., self.command_columns]
        labels = self.storage.privileged_actions
        cruise = offset_at(labels, flat, self.teacher_driven, commands)
        labels.copy_(anchored_labels(labels, flat, self.teacher_driven, commands,
                                     self.posture_anchor))
        return cruise

    def update(self) -> dict[str, float]:
        # as Distillation.update (rsl-rl-lib 5), the action loss weighted per sample and the
        # reconstruction term added per step; the behaviour loss logged is against the
        # teacher's own labels, the loss minimized against the anchored ones
        self.num_updates += 1
        teacher_labels = self.storage.privileged_actions.clone()
        offset = self.anchor_posture()
        decoding = self.decoder is not None
        scale = column_scale(self.storage.observations["teacher"][..., self.columns]) \
            if decoding else None
        weights = fall_weights(self.falls, self.storage.dones.view(self.falls.shape).bool(),
                               self.fall_horizon, self.fall_weight)
        mean_weight = float(weights.mean())
        self.fall_samples = float((weights > 1).float().mean())
        behavior_sum = reconstruction_sum = 0.0
        loss, count = 0, 0
        for _ in range(self.num_learning_epochs):
            self.student.reset(hidden_state=self.last_student_hidden_state)
            self.student.detach_hidden_state()
            for t, batch in enumerate(self.storage.generator()):
                actions = self.student(batch.observations)
                behavior = nn.functional.mse_loss(actions, teacher_labels[t])
                loss = loss + weighted_action_loss(actions, batch.privileged_actions,
                                                   weights[t], mean_weight)
                behavior_sum += behavior.item()
                if decoding:
                    # the GRU's last layer after this step; a copy, as the reset of the
                    # robots done below zeroes the state in place
                    hidden = self.student.get_hidden_state()[-1].clone()
                    reconstruction = self.reconstruction_loss(
                        hidden, batch.observations["teacher"], scale)
                    loss = loss + self.reconstruction_weight * reconstruction
                    reconstruction_sum += reconstruction.item()
                count += 1
                if count % self.gradient_length == 0:
                    self.optimizer.zero_grad()
                    if decoding:
                        self.decoder_optimizer.zero_grad()
                    loss.backward()
                    if self.max_grad_norm:
                        nn.utils.clip_grad_norm_(self.student.parameters(), self.max_grad_norm)
                    self.optimizer.step()
                    if decoding:
                        self.decoder_optimizer.step()
                    self.student.detach_hidden_state()
                    loss = 0
                self.student.reset(batch.dones.view(-1))
                self.student.detach_hidden_state(batch.dones.view(-1))
        self.last_student_hidden_state = self.student.get_hidden_state()
        self.student.detach_hidden_state()
        self.student.update_normalization(self.storage.observations.flatten(0, 1))
        self.storage.clear()
        losses = {"behavior": behavior_sum / count}
        if decoding:
            losses["reconstruction"] = reconstruction_sum / count
        if self.fall_weight > 0:
            losses["fall_weighted_samples"] = self.fall_samples
        if offset is not None:
            # the posture walk as training goes: the offset at bench llc-labels' cruise, the
            # front hips' (action units) and its norm over the legs
            for name, value in zip(LOGGED_JOINTS, offset[LOGGED_COLUMNS].tolist(), strict=True):
                losses[f"posture_offset_{name}"] = value
            losses["posture_offset_norm"] = float(offset.norm())
        return losses

    def save(self) -> dict:
        if self.decoder is None:
            return super().save()
        return {**super().save(), "decoder_state_dict": self.decoder.state_dict(),
                "decoder_optimizer_state_dict": self.decoder_optimizer.state_dict()}

    def load(self, loaded_dict: dict, load_cfg: dict | None, strict: bool) -> bool:
        # a training state without a decoder (a student distilled without it) starts a fresh one
        # and so does one whose decoder read other terms
        iteration = super().load(loaded_dict, load_cfg, strict)
        saved = loaded_dict.get("decoder_state_dict")
        fits = saved is not None and self.decoder is not None and \
            saved["weight"].shape == self.decoder.weight.shape
        if fits:
            self.decoder.load_state_dict(loaded_dict["decoder_state_dict"])
            self.decoder_optimizer.load_state_dict(loaded_dict["decoder_optimizer_state_dict"])
        return iteration
