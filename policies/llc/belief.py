"""Distillation with a belief decoder: the student's GRU state also reconstructs privileged terms.

The paper's student is the GRU of Miki et al. (2022), whose belief state is trained with two
losses: the teacher's actions, and a decoder that reconstructs the privileged state from it.
rsl-rl's Distillation has the first only. The committed student's COT gap to its teacher lies
in the robots with stiff joints, which the teacher observes (C1, C2) and a linear probe does
not find in the student's state (thirty-sixth sitting, docs/llc.md): this loss asks for them.

The decoder is a linear map of the GRU state with its own Adam, so that the student's
weights and optimizer state keep their layout: a student trained with it exports and
resumes like any other, and the decoder lives in the training state only.
"""

import torch
from rsl_rl.algorithms import Distillation
from torch import nn

from policies.llc import layout
from policies.llc.widen import term_slices

# the teacher's privileged terms the decoder reconstructs: joint friction (what the gap
# follows), the ground's grip, the base velocity and which wheels are down
RECONSTRUCTED_TERMS = ("actuator_friction", "ground_friction", "linear_velocity",
                       "wheel_contacts")


def privileged_terms(far_scan: bool = False) -> tuple[str, ...]:
    """The teacher's terms that the student does not observe: what a decoder may reconstruct."""
    student = {name for name, _ in layout.group_terms("student", far_scan)}
    return tuple(name for name, _ in layout.group_terms("teacher", far_scan)
                 if name not in student)


def reconstruction_columns(far_scan: bool = False,
                           terms: tuple[str, ...] = RECONSTRUCTED_TERMS) -> list[int]:
    """Columns of the teacher observation that the decoder reconstructs."""
    unknown = [t for t in terms if t not in privileged_terms(far_scan)]
    if unknown or not terms:
        raise ValueError(f"cannot reconstruct {', '.join(unknown) or 'no terms'}: expected "
                         f"some of the teacher's privileged terms "
                         f"({', '.join(privileged_terms(far_scan))})")
    slices = term_slices(layout.group_terms("teacher", far_scan))
    return [i for t in terms for i in range(slices[t].start, slices[t].stop)]


def column_scale(all_targets: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Mean and spread of each column over a rollout (a constant column: spread 1), so that
    a friction in Nm and a contact flag weigh alike once standardized."""
    flat = all_targets.reshape(-1, all_targets.shape[-1])
    return flat.mean(dim=0), flat.std(dim=0).clamp_min(1e-6)


def standardized(targets: torch.Tensor, all_targets: torch.Tensor) -> torch.Tensor:
    """`targets` in units of the rollout's own spread of each column."""
    mean, std = column_scale(all_targets)
    return (targets - mean) / std


class BeliefDistillation(Distillation):
    """rsl-rl's Distillation, its update with one more term: `reconstruction_weight` times the
    MSE of the decoder's reading of the GRU state against the standardized privileged terms."""

    def __init__(self, student, teacher, storage, reconstruction_weight: float = 1.0,
                 reconstruction_columns: list[int] | None = None, rnn_hidden_dim: int = 256,
                 decoder_learning_rate: float = 3e-3, **kwargs):
        super().__init__(student, teacher, storage, **kwargs)
        self.reconstruction_weight = reconstruction_weight
        self.columns = torch.as_tensor(reconstruction_columns or [], dtype=torch.long)
        self.decoder = nn.Linear(rnn_hidden_dim, len(self.columns)).to(self.device)
        # faster than the student, so that a fresh linear readout follows the state (it gets
        # only a few Adam steps an iteration) rather than send the GRU its noise
        self.decoder_optimizer = torch.optim.Adam(self.decoder.parameters(),
                                                  lr=decoder_learning_rate)

    def reconstruction_loss(self, hidden: torch.Tensor, teacher_obs: torch.Tensor,
                            scale: tuple[torch.Tensor, torch.Tensor]) -> torch.Tensor:
        """MSE of the decoder's reading against the terms, standardized by `scale`."""
        mean, std = scale
        target = (teacher_obs[..., self.columns] - mean) / std
        return nn.functional.mse_loss(self.decoder(hidden), target)

    def update(self) -> dict[str, float]:
        # as Distillation.update (rsl-rl-lib 5), with the reconstruction term added per step
        self.num_updates += 1
        scale = column_scale(self.storage.observations["teacher"][..., self.columns])
        behavior_sum = reconstruction_sum = 0.0
        loss, count = 0, 0
        for _ in range(self.num_learning_epochs):
            self.student.reset(hidden_state=self.last_student_hidden_state)
            self.student.detach_hidden_state()
            for batch in self.storage.generator():
                actions = self.student(batch.observations)
                behavior = self.loss_fn(actions, batch.privileged_actions)
                # the GRU's last layer after this step; a copy, as the reset of the robots
                # done below zeroes the state in place
                hidden = self.student.get_hidden_state()[-1].clone()
                reconstruction = self.reconstruction_loss(
                    hidden, batch.observations["teacher"], scale)
                loss = loss + behavior + self.reconstruction_weight * reconstruction
                behavior_sum += behavior.item()
                reconstruction_sum += reconstruction.item()
                count += 1
                if count % self.gradient_length == 0:
                    self.optimizer.zero_grad()
                    self.decoder_optimizer.zero_grad()
                    loss.backward()
                    if self.max_grad_norm:
                        nn.utils.clip_grad_norm_(self.student.parameters(), self.max_grad_norm)
                    self.optimizer.step()
                    self.decoder_optimizer.step()
                    self.student.detach_hidden_state()
                    loss = 0
                self.student.reset(batch.dones.view(-1))
                self.student.detach_hidden_state(batch.dones.view(-1))
        self.last_student_hidden_state = self.student.get_hidden_state()
        self.student.detach_hidden_state()
        self.student.update_normalization(self.storage.observations.flatten(0, 1))
        self.storage.clear()
        return {"behavior": behavior_sum / count, "reconstruction": reconstruction_sum / count}

    def save(self) -> dict:
        return {**super().save(), "decoder_state_dict": self.decoder.state_dict(),
                "decoder_optimizer_state_dict": self.decoder_optimizer.state_dict()}

    def load(self, loaded_dict: dict, load_cfg: dict | None, strict: bool) -> bool:
        # a training state without a decoder (a student distilled without it) starts a fresh one
        # and so does one whose decoder read other terms
        iteration = super().load(loaded_dict, load_cfg, strict)
        saved = loaded_dict.get("decoder_state_dict")
        if saved is not None and saved["weight"].shape == self.decoder.weight.shape:
            self.decoder.load_state_dict(loaded_dict["decoder_state_dict"])
            self.decoder_optimizer.load_state_dict(loaded_dict["decoder_optimizer_state_dict"])
        return iteration
