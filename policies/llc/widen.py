"""Carry a teacher's training state into a layout that adds observation terms.

When the observation layout gains a term (the gait clock, in the seventh sitting), a teacher
trained on the old layout still knows everything it knew: its first layers and observation
normalizers get zero-weight inputs for the new terms (normalizer mean 0, variance 1), so the
widened network computes exactly what the old one did, and PPO goes on from there instead of
from scratch. Only additions are allowed: every old term must still be there, in order, with
its size.
"""

import torch

# Tensors that are indexed by the observation: the normalizers' statistics (shape (1, obs))
# and the first linear layer's weight (shape (hidden, obs)), for the actor and the critic.
_NORMALIZER_KEYS = {"obs_normalizer._mean": 0.0, "obs_normalizer._var": 1.0,
                    "obs_normalizer._std": 1.0}
_INPUT_LAYER_KEY = "mlp.0.weight"


class WidenError(ValueError):
    """The new layout does not only add terms to the old one."""


def old_columns(old_terms, new_terms) -> tuple[torch.Tensor, int]:
    """Where each old observation column lies in the new layout, and the new width."""
    old = [(str(name), int(size)) for name, size in old_terms]
    new = [(str(name), int(size)) for name, size in new_terms]
    starts, offset = {}, 0
    for name, size in new:
        starts[name] = (offset, size)
        offset += size
    kept = [t for t in new if t[0] in dict(old)]
    if [t[0] for t in kept] != [t[0] for t in old]:
        missing = [n for n, _ in old if n not in starts]
        raise WidenError(f"old terms missing or reordered in the new layout: {missing or old}")
    columns = []
    for name, size in old:
        start, new_size = starts[name]
        if new_size != size:
            raise WidenError(f"term {name!r} changed size: {size} -> {new_size}")
        columns += range(start, start + size)
    return torch.tensor(columns), offset


def widen_columns(tensor: torch.Tensor, columns: torch.Tensor, width: int,
                  fill: float) -> torch.Tensor:
    """(..., old_width) -> (..., width): old columns moved to their new place, others `fill`."""
    out = torch.full((*tensor.shape[:-1], width), fill, dtype=tensor.dtype)
    out[..., columns] = tensor
    return out


def widen_model(state: dict, columns: torch.Tensor, width: int) -> dict:
    """An actor or critic state dict (rsl-rl MLPModel) for the wider observation."""
    out = dict(state)
    for key, fill in _NORMALIZER_KEYS.items():
        if key in state:
            out[key] = widen_columns(state[key], columns, width, fill)
    out[_INPUT_LAYER_KEY] = widen_columns(state[_INPUT_LAYER_KEY], columns, width, 0.0)
    return out


def widen_training_state(state: dict, old_terms, new_terms) -> dict:
    """An rsl-rl OnPolicyRunner state (actor, critic, Adam moments) for the wider layout; the
    Adam moments of the new inputs start at zero like their weights."""
    columns, width = old_columns(old_terms, new_terms)
    old_width = len(columns)
    found = state["actor_state_dict"][_INPUT_LAYER_KEY].shape[-1]
    if found != old_width:
        raise WidenError(f"the training state has {found} inputs, its layout {old_width}")
    out = dict(state)
    for model in ("actor_state_dict", "critic_state_dict"):
        out[model] = widen_model(state[model], columns, width)
    optimizer = {**state["optimizer_state_dict"], "state": {}}
    for index, moments in state["optimizer_state_dict"]["state"].items():
        optimizer["state"][index] = {
            k: widen_columns(v, columns, width, 0.0)
            if k.startswith("exp_avg") and v.dim() == 2 and v.shape[-1] == old_width else v
            for k, v in moments.items()}
    out["optimizer_state_dict"] = optimizer
    return out
