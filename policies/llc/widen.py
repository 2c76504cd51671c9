"""Carry a teacher's or a student's training state into a layout that adds observation terms.

When the observation layout gains a term (the gait clock, in the seventh sitting), a teacher
trained on the old layout still knows everything it knew: its first layers and observation
normalizers get zero-weight inputs for the new terms (normalizer mean 0, variance 1), so the
widened network computes exactly what the old one did, and PPO goes on from there instead of
from scratch. Only additions are allowed: every old term must still be there, in order, with
its size.
"""

import torch

# Tensors that are indexed by the observation: the normalizers' statistics (shape (1, obs))
# and the input layer's weight (shape (hidden, obs)): the first linear layer of an MLP (the
# teacher's actor and critic), the GRU's input weights of a recurrent model (the student).
_NORMALIZER_KEYS = {"obs_normalizer._mean": 0.0, "obs_normalizer._var": 1.0,
                    "obs_normalizer._std": 1.0}
_MLP_INPUT_KEY = "mlp.0.weight"
_RNN_INPUT_KEY = "rnn.rnn.weight_ih_l0"


def input_layer_key(state: dict) -> str:
    return _RNN_INPUT_KEY if _RNN_INPUT_KEY in state else _MLP_INPUT_KEY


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


# A new term that measures what an old one does starts with the old term's normalizer
# statistics (averaged over its columns). The normalizers have counted tens of millions of
# samples, so a new column's mean 0 and variance 1 would hardly move, and the far scan's
# heights (a few cm on flat ground) would reach the network scaled ten times smaller than
# the wheel rings' heights.
SAME_QUANTITY = {"far_heights": "heights"}


def term_slices(terms) -> dict[str, slice]:
    slices, start = {}, 0
    for name, size in terms:
        slices[str(name)] = slice(start, start + int(size))
        start += int(size)
    return slices


def widen_model(state: dict, columns: torch.Tensor, width: int, old_terms=(),
                new_terms=()) -> dict:
    """A model's state dict (rsl-rl MLPModel or RNNModel) for the wider observation."""
    out = dict(state)
    old, new = term_slices(old_terms), term_slices(new_terms)
    for key, fill in _NORMALIZER_KEYS.items():
        if key not in state:
            continue
        out[key] = widen_columns(state[key], columns, width, fill)
        for term, source in SAME_QUANTITY.items():
            if term in new and term not in old and source in old:
                # the std stays the root of the variance
                stat = "obs_normalizer._var" if key.endswith("_std") else key
                value = state[stat][..., old[source]].mean(-1, keepdim=True)
                out[key][..., new[term]] = value.sqrt() if key.endswith("_std") else value
    key = input_layer_key(state)
    out[key] = widen_columns(state[key], columns, width, 0.0)
    return out


def widen_training_state(state: dict, old_terms, new_terms) -> dict:
    """An rsl-rl OnPolicyRunner state (actor, critic, Adam moments) for the wider layout; the
    Adam moments of the new inputs start at zero like their weights."""
    columns, width = old_columns(old_terms, new_terms)
    out = dict(state)
    for model in ("actor_state_dict", "critic_state_dict"):
        out[model] = widen_model(_checked(state[model], len(columns)), columns, width,
                                 old_terms, new_terms)
    out["optimizer_state_dict"] = widen_moments(state["optimizer_state_dict"], columns, width)
    return out


def widen_student_training_state(state: dict, old_terms, new_terms, old_teacher_terms,
                                 new_teacher_terms) -> dict:
    """An rsl-rl DistillationRunner state (student, teacher, Adam moments of the student) for
    the wider layouts of both groups."""
    columns, width = old_columns(old_terms, new_terms)
    teacher_columns, teacher_width = old_columns(old_teacher_terms, new_teacher_terms)
    out = dict(state)
    out["student_state_dict"] = widen_model(_checked(state["student_state_dict"], len(columns)),
                                            columns, width, old_terms, new_terms)
    out["teacher_state_dict"] = widen_model(
        _checked(state["teacher_state_dict"], len(teacher_columns)), teacher_columns,
        teacher_width, old_teacher_terms, new_teacher_terms)
    out["optimizer_state_dict"] = widen_moments(state["optimizer_state_dict"], columns, width)
    return out


def _checked(model_state: dict, old_width: int) -> dict:
    found = model_state[input_layer_key(model_state)].shape[-1]
    if found != old_width:
        raise WidenError(f"the training state has {found} inputs, its layout {old_width}")
    return model_state


def widen_moments(optimizer_state: dict, columns: torch.Tensor, width: int) -> dict:
    """Adam's state for the wider input layers: the new inputs' moments start at zero."""
    old_width = len(columns)
    optimizer = {**optimizer_state, "state": {}}
    for index, moments in optimizer_state["state"].items():
        optimizer["state"][index] = {
            k: widen_columns(v, columns, width, 0.0)
            if k.startswith("exp_avg") and v.dim() == 2 and v.shape[-1] == old_width else v
            for k, v in moments.items()}
    return optimizer
