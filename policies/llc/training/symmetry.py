"""Left-right mirror of the LLC's observations and actions, for rsl-rl-lib's symmetry data
augmentation (Mittal et al., ICRA 2024): every PPO mini-batch is trained on its samples and
on their mirror images, so a left turn teaches the right turn and a step to the left the
step to the right.

The mirror is the reflection of the whole world about its x-z plane (y -> -y). The robot
(sim/robot/robot.xml) is symmetric about its sagittal plane, so the reflected robot is the
robot with its left and right legs swapped; base-frame vectors then reflect like world
vectors (v_y flips), angular velocities are axial (omega_x and omega_z flip), HAA angles
(axis x) flip while HFE, KFE and wheel angles (axis y) keep their sign, and the world-frame
terrain normals flip their y component. A ring point of the height scan at angle a goes to
the point at -a of the mirrored wheel's ring, and the gait clock is half a period on (the
trot's diagonal pairs swap).
"""

import numpy as np
import torch
from tensordict import TensorDict

from policies.llc import layout
from policies.llc.training.told import TOLD_TEACHER_GROUP
from policies.observations import LLC_POINTS_PER_WHEEL, LLC_RING_POINTS
from sim.robot import constants as rc

MIRRORED_LEG = [rc.LEGS.index(leg.translate(str.maketrans("LR", "RL"))) for leg in rc.LEGS]
POLAR = np.array([1.0, -1.0, 1.0])  # a vector: its y component flips
AXIAL = np.array([-1.0, 1.0, -1.0])  # a rotation rate: its x and z components flip
JOINT_SIGN = np.array([-1.0 if j == "HAA" else 1.0 for j in rc.LEG_JOINT_TYPES])


def _per_wheel(width: int, sign: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """A block of `width` values per leg, in rc.LEGS order: legs swapped, signs per value."""
    index = np.concatenate([np.arange(width) + width * m for m in MIRRORED_LEG])
    return index, np.tile(np.ones(width) if sign is None else sign, len(rc.LEGS))


def _ring_mirror(points=LLC_RING_POINTS) -> np.ndarray:
    """Index of the mirror image (angle -a) of every point of one wheel's ring pattern."""
    index, start = [], 0
    for count in points:
        index.extend(start + (-np.arange(count)) % count)
        start += count
    return np.array(index)


def _heights() -> tuple[np.ndarray, np.ndarray]:
    ring = _ring_mirror()
    index = np.concatenate([ring + LLC_POINTS_PER_WHEEL * m for m in MIRRORED_LEG])
    return index, np.ones(len(index))


def _actions() -> tuple[np.ndarray, np.ndarray]:
    legs, leg_sign = _per_wheel(3, JOINT_SIGN)
    wheels, wheel_sign = _per_wheel(1)
    return np.r_[legs, 12 + wheels], np.r_[leg_sign, wheel_sign]


def _identity(size: int) -> tuple[np.ndarray, np.ndarray]:
    return np.arange(size), np.ones(size)


TERM_MIRRORS = {
    "angular_velocity": lambda: (np.arange(3), AXIAL),
    "imu_angular_velocity": lambda: (np.arange(3), AXIAL),
    "gravity": lambda: (np.arange(3), POLAR),
    "linear_velocity": lambda: (np.arange(3), POLAR),
    "imu_linear_acceleration": lambda: (np.arange(3), POLAR),
    "command": lambda: (np.arange(3), np.array([1.0, -1.0, -1.0])),  # v_x, v_y, omega_z
    # the mirror swaps the trot's diagonal pairs: half a period on, (sin, cos) -> -(sin, cos)
    "gait_phase": lambda: (np.arange(2), np.array([-1.0, -1.0])),
    "leg_joint_positions": lambda: _per_wheel(3, JOINT_SIGN),
    "leg_joint_velocities": lambda: _per_wheel(3, JOINT_SIGN),
    "wheel_velocities": lambda: _per_wheel(1),
    "wheel_contacts": lambda: _per_wheel(1),
    "wheel_contact_forces": lambda: _per_wheel(1),
    "wheel_terrain_normals": lambda: _per_wheel(3, POLAR),
    "previous_actions": _actions,
    "ground_friction": lambda: _identity(1),
    "actuator_friction": lambda: _identity(2),
    "heights": _heights,
}


def mirror_map(terms: tuple) -> tuple[np.ndarray, np.ndarray]:
    """(index, sign) over a whole layout: mirrored = x[..., index] * sign."""
    indices, signs, start = [], [], 0
    for name, size in terms:
        index, sign = TERM_MIRRORS[name]()
        if len(index) != size:
            raise ValueError(f"mirror of {name} has {len(index)} values, layout says {size}")
        indices.append(index + start)
        signs.append(sign)
        start += size
    return np.concatenate(indices), np.concatenate(signs)


def _torch_map(terms: tuple) -> tuple[torch.Tensor, torch.Tensor]:
    index, sign = mirror_map(terms)
    return torch.as_tensor(index), torch.as_tensor(sign, dtype=torch.float32)


_MAPS = {"teacher": _torch_map(layout.TEACHER_TERMS),
         TOLD_TEACHER_GROUP: _torch_map(layout.TEACHER_TERMS),
         "student": _torch_map(layout.STUDENT_TERMS)}
_ACTION_MAP = tuple(torch.as_tensor(x) for x in _actions())


def mirror(x: torch.Tensor, group: str) -> torch.Tensor:
    """Mirror a batch of observations of one group ("teacher", "student") or "actions"."""
    index, sign = _ACTION_MAP if group == "actions" else _MAPS[group]
    return x[..., index] * sign.to(x.dtype)


def augment(env=None, obs: TensorDict | None = None, actions: torch.Tensor | None = None):
    """rsl-rl-lib's data augmentation function: each batch followed by its mirror image."""
    if obs is not None:
        obs = TensorDict({k: torch.cat([v, mirror(v, k)]) for k, v in obs.items()},
                         batch_size=[2 * obs.batch_size[0]])
    if actions is not None:
        actions = torch.cat([actions, mirror(actions, "actions")])
    return obs, actions


# rsl-rl-lib's Symmetry.compute_loss runs the actor, with autograd, on the whole augmented
# mini-batch even when the mirror loss is off and its value is only logged: 3.3 of 18 s of a
# PPO update here (512-256-128, 5 epochs, 4 mini-batches). Logged from a slice of this many
# samples without autograd it costs nothing noticeable.
LOGGED_MIRROR_SAMPLES = 512


def log_mirror_error_cheaply(symmetry) -> None:
    """Replace `symmetry.compute_loss` (an rsl-rl `Symmetry` with data augmentation and no
    mirror loss) by the same mirror error on the first `LOGGED_MIRROR_SAMPLES` samples of the
    mini-batch and their mirror images, computed without autograd. The loss is detached in
    that case anyway, so the update's gradients do not change."""
    if symmetry is None or symmetry.use_mirror_loss or not symmetry.use_data_augmentation:
        return

    def compute_loss(actor, batch, original_batch_size: int) -> torch.Tensor:
        k = min(LOGGED_MIRROR_SAMPLES, original_batch_size)
        obs = batch.observations
        with torch.no_grad():
            means = actor(torch.cat([obs[:k], obs[original_batch_size:original_batch_size + k]]))
            _, mirrored = augment(actions=means[:k])
            return torch.nn.functional.mse_loss(means[k:], mirrored[k:])

    symmetry.compute_loss = compute_loss
