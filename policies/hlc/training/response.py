"""The committed LLC's closed-loop response to velocity commands, as the surrogate moves by it.

Per axis (v_x, v_y, omega_z) and terrain class ("flat" 0, "rough" 1), one LLC step (0.02 s):

    c   = gain x the command given `delay_steps` calls ago, clipped to [lower, upper]
    dv  = (c - v) * (1 - exp(-dt / tau_s))                                    (first-order lag)
    dv  = clip(dv, +-accel_down * dt) where it brakes (v * dv < 0), else +-accel_up * dt
    v  += dv

The delay counts from the call that writes a command to the call whose velocity first feels
it: in the recording (identify.py) a command written before an LLC step reaches the policy's
observation one step later, so that step is part of `delay_steps`. Velocities are the
horizontal heading frame's (forward, left, yaw rate), which integrate into the map pose
exactly (integrate_pose); on level ground that is the base frame.

Parameters are fitted (`LLCResponse.fit`) from recordings of the student LLC in MuJoCo and
committed as policies/checkpoints/llc_response.json with the hash of the LLC they describe;
loading refuses them for another LLC, whose response they would misstate.
"""

import hashlib
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from policies.checkpoints import CHECKPOINT_DIR, CheckpointError

AXES = ("v_x", "v_y", "omega_z")
CLASSES = ("flat", "rough")  # terrain_class 0, 1
DT = 0.02  # s, the LLC step (sim.robot.constants.LLC_DT)
RESPONSE_PATH = CHECKPOINT_DIR / "llc_response.json"
LLC_CHECKPOINT = CHECKPOINT_DIR / "llc_student.pt"


def llc_sha256(path: Path = LLC_CHECKPOINT) -> str:
    """The sha256 of the LLC checkpoint file whose response is modelled."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


@dataclass(frozen=True)
class AxisResponse:
    delay_steps: int  # LLC steps from a command to its first effect
    tau_s: float  # first-order time constant
    accel_up: float  # limit (units/s^2) while |v| grows
    accel_down: float  # limit while |v| shrinks (braking)
    lower: float  # saturation: the command is clipped to [lower, upper]
    upper: float
    gain: float = 1.0  # steady state over command: the LLC falls short at speed


@dataclass
class ResponseState:
    """Per robot: velocity (n, 3) (forward, left, yaw rate) and the commands of the last calls,
    queue[:, j] given j calls ago (n, max delay + 1, 3)."""

    velocity: np.ndarray
    queue: np.ndarray


def _stack(params: dict[str, tuple[AxisResponse, ...]], name: str) -> np.ndarray:
    """(classes, axes) array of one parameter."""
    return np.array([[getattr(a, name) for a in params[c]] for c in CLASSES], dtype=float)


@dataclass
class LLCResponse:
    """The fitted response of every class and axis, stepping `num_robots` robots at once."""

    params: dict[str, tuple[AxisResponse, ...]]  # class name -> one AxisResponse per axis
    num_robots: int = 1
    metadata: dict = field(default_factory=dict)  # hash, recording recipe, command, fit figures

    def __post_init__(self) -> None:
        self.delay = _stack(self.params, "delay_steps").astype(int)
        self.tau = _stack(self.params, "tau_s")
        self.accel_up, self.accel_down = (_stack(self.params, k)
                                          for k in ("accel_up", "accel_down"))
        self.lower, self.upper = _stack(self.params, "lower"), _stack(self.params, "upper")
        self.gain = _stack(self.params, "gain")
        n, depth = self.num_robots, int(self.delay.max()) + 1
        self.state = ResponseState(np.zeros((n, 3)), np.zeros((n, depth, 3)))

    # --- stepping -----------------------------------------------------------------------
    def reset(self, ids: np.ndarray | None = None, velocity: np.ndarray | None = None,
              past_commands: np.ndarray | None = None) -> None:
        """Robots `ids` (all if None) at rest with no commands pending, or at `velocity`
        ((k, 3)) with `past_commands` ((k, m, 3), [:, j] given j + 1 calls ago) pending."""
        ids = np.arange(self.num_robots) if ids is None else np.asarray(ids)
        s = self.state
        s.velocity[ids] = 0.0 if velocity is None else velocity
        s.queue[ids] = 0.0
        if past_commands is not None:
            m = min(past_commands.shape[1], s.queue.shape[1] - 1)
            s.queue[ids, 1:m + 1] = past_commands[:, :m]

    def step(self, commands: np.ndarray, terrain_class: np.ndarray, dt: float = DT
             ) -> np.ndarray:
        """Advance one LLC step under `commands` (n, 3) on `terrain_class` (n,) (0 flat,
        1 rough); the delay counts calls, so call it at the LLC rate. Returns the velocity
        (n, 3), the state's own array."""
        s, cls = self.state, np.asarray(terrain_class, dtype=int)
        s.queue[:, 1:] = s.queue[:, :-1]
        s.queue[:, 0] = commands
        delayed = np.take_along_axis(s.queue, self.delay[cls][:, None, :], axis=1)[:, 0]
        target = np.clip(self.gain[cls] * delayed, self.lower[cls], self.upper[cls])
        dv = (target - s.velocity) * -np.expm1(-dt / self.tau[cls])
        limit = np.where(s.velocity * dv < 0, self.accel_down[cls], self.accel_up[cls]) * dt
        s.velocity += np.clip(dv, -limit, limit)
        return s.velocity

    # --- files --------------------------------------------------------------------------
    def to_json(self) -> dict:
        return {"classes": {c: {axis: asdict(a) for axis, a in zip(AXES, self.params[c],
                                                                     strict=True)}
                            for c in CLASSES},
                "axes": list(AXES), "dt": DT, **self.metadata}

    @classmethod
    def from_json(cls, data: dict, num_robots: int = 1) -> "LLCResponse":
        params = {c: tuple(AxisResponse(**data["classes"][c][axis]) for axis in AXES)
                  for c in CLASSES}
        meta = {k: v for k, v in data.items() if k not in ("classes", "axes", "dt")}
        return cls(params, num_robots, meta)

    def save(self, path: Path = RESPONSE_PATH) -> None:
        Path(path).write_text(json.dumps(self.to_json(), indent=2) + "\n")

    @classmethod
    def load(cls, path: Path | None = None, num_robots: int = 1,
             llc_checkpoint: Path = LLC_CHECKPOINT) -> "LLCResponse":
        """The committed response; refuses one fitted to another LLC than `llc_checkpoint`."""
        path = Path(path or RESPONSE_PATH)
        try:
            data = json.loads(path.read_text())
            response = cls.from_json(data, num_robots)
        except (OSError, json.JSONDecodeError, KeyError, TypeError) as err:
            raise CheckpointError(f"{path}: no readable LLC response ({err})") from err
        expected = llc_sha256(llc_checkpoint)
        if data.get("llc_sha256") != expected:
            raise CheckpointError(
                f"{path}: fitted to the LLC with sha256 {data.get('llc_sha256')}, but "
                f"{llc_checkpoint} has {expected}; identify the response again "
                f"({data.get('command', 'python -m policies.hlc.training.identify')})")
        return response

    # --- fitting ------------------------------------------------------------------------
    @classmethod
    def fit(cls, recording: dict, metadata: dict | None = None) -> "LLCResponse":
        """Fit every class and axis to recordings: {class name: identify.Recording}."""
        params, figures, biases = {}, {}, {}
        for c in CLASSES:
            rec = recording[c]
            fitted = [fit_axis(rec.commands[..., i], rec.velocity[..., i], rec.valid,
                               rec.start, AXIS_GRIDS[axis]) for i, axis in enumerate(AXES)]
            params[c] = tuple(p for p, _ in fitted)
            figures[c] = {axis: round(rmse, 4) for axis, (_, rmse) in zip(AXES, fitted,
                                                                          strict=True)}
            biases[c] = {axis: robot_bias_std(rec.commands[..., i], rec.velocity[..., i],
                                              rec.valid, rec.start, p)
                         for i, (axis, (p, _)) in enumerate(zip(AXES, fitted, strict=True))}
        return cls(params, 1, {**(metadata or {}), "fit_rmse": figures,
                               "robot_bias_std": biases})


def simulate_axis(commands: np.ndarray, start: np.ndarray, p: dict[str, np.ndarray]
                  ) -> np.ndarray:
    """(T, n) commands of one axis, (T, n) segment starts (at rest, nothing pending) -> the
    model's (P, T, n) velocities for P parameter sets (`p`: name -> (P,) arrays), as
    LLCResponse.step computes them."""
    steps, n = commands.shape
    delay = p["delay_steps"].astype(int)
    depth = int(delay.max()) + 1
    P = len(delay)
    alpha = -np.expm1(-DT / p["tau_s"])[:, None]
    up, down = (p[k][:, None] * DT for k in ("accel_up", "accel_down"))
    lo, hi, gain = p["lower"][:, None], p["upper"][:, None], p["gain"][:, None]
    history = np.zeros((steps + depth, n))  # commands, zero before each segment
    since = np.zeros(n, dtype=int)  # calls since each robot's segment began
    v = np.zeros((P, n))
    out = np.empty((P, steps, n))
    for k in range(steps):
        since = np.where(start[k], 0, since + 1)
        v[:, start[k]] = 0.0
        history[k + depth - 1] = commands[k]
        lag = delay[:, None]
        delayed = history[k + depth - 1 - lag, np.arange(n)[None]]  # (P, n)
        delayed = np.where(lag > since[None], 0.0, delayed)  # before the segment: at rest
        dv = (np.clip(gain * delayed, lo, hi) - v) * alpha
        limit = np.where(v * dv < 0, down, up)
        v += np.clip(dv, -limit, limit)
        out[:, k] = v
    return out


NAMES = ("delay_steps", "tau_s", "accel_up", "accel_down", "lower", "upper", "gain")
MAX_DELAY = 8  # the delay is scanned over the integers 0..MAX_DELAY
# (start value, scan range) of each other parameter per axis. Saturation is searched inside
# the HLC's bounds only: the commands never leave them, so a limit outside is not observable.
# The yaw rate follows a step within 2-3 LLC steps: its limits reach far.
AXIS_GRIDS = {
    "v_x": {"tau_s": (0.15, (0.01, 1.0)), "accel_up": (2.0, (0.2, 10.0)),
            "accel_down": (2.0, (0.2, 10.0)), "lower": (-1.0, (-1.0, -0.4)),
            "upper": (2.0, (1.0, 2.0)), "gain": (1.0, (0.7, 1.2))},
    "v_y": {"tau_s": (0.15, (0.01, 1.0)), "accel_up": (1.5, (0.2, 10.0)),
            "accel_down": (1.5, (0.2, 10.0)), "lower": (-0.75, (-0.75, -0.3)),
            "upper": (0.75, (0.3, 0.75)), "gain": (1.0, (0.7, 1.2))},
    "omega_z": {"tau_s": (0.05, (0.01, 1.0)), "accel_up": (10.0, (0.5, 80.0)),
                "accel_down": (10.0, (0.5, 80.0)), "lower": (-1.25, (-1.25, -0.5)),
                "upper": (1.25, (0.5, 1.25)), "gain": (1.0, (0.7, 1.2))},
}


def fit_axis(commands: np.ndarray, velocity: np.ndarray, valid: np.ndarray, start: np.ndarray,
             grid: dict, sweeps: int = 6, points: int = 15) -> tuple[AxisResponse, float]:
    """Least squares on the velocity trace by coordinate descent: each parameter in turn is
    scanned (all values simulated at once) with the others held, the scan narrowing every
    sweep; the delay over every integer each sweep. Returns the fit and its RMSE."""
    best = {"delay_steps": 2.0, **{k: v[0] for k, v in grid.items()}}
    width = {k: (hi - lo) for k, (_, (lo, hi)) in grid.items()}

    def loss(candidates: list[dict]) -> np.ndarray:
        p = {k: np.array([c[k] for c in candidates], dtype=float) for k in NAMES}
        err = simulate_axis(commands, start, p) - velocity[None]
        return np.sqrt((err ** 2 * valid[None]).sum((1, 2)) / valid.sum())

    for sweep in range(sweeps):
        for name in NAMES:
            if name == "delay_steps":
                values = np.arange(MAX_DELAY + 1, dtype=float)
            else:
                lo, hi = grid[name][1]
                half = width[name] / 2 / (2 ** sweep)
                values = np.unique(np.clip(np.linspace(best[name] - half, best[name] + half,
                                                       points), lo, hi))
            scores = loss([{**best, name: v} for v in values])
            best[name] = float(values[np.argmin(scores)])
    rmse = float(loss([best])[0])
    return AxisResponse(int(best["delay_steps"]), *(round(best[k], 4) for k in NAMES[1:])), rmse


def robot_bias_std(commands: np.ndarray, velocity: np.ndarray, valid: np.ndarray,
                   start: np.ndarray, fit: AxisResponse) -> float:
    """Std over robots (and rounds) of each one's mean residual from the fitted model: the
    part of the error that a deterministic model cannot follow, since it comes from the
    robot's own randomized payload, friction and gains (a surrogate may draw it per episode).
    Robots with under 4 s of samples in a round are left out."""
    p = {k: np.array([float(getattr(fit, k))]) for k in NAMES}
    residual = (velocity - simulate_axis(commands, start, p)[0]) * valid
    segment = np.cumsum(start, axis=0)  # the round of each sample, per robot
    means = []
    for r in np.unique(segment):
        inside = (segment == r) & valid
        count = inside.sum(0)
        keep = count >= round(4.0 / DT)
        means.extend((np.where(inside, residual, 0.0).sum(0) / np.maximum(count, 1))[keep])
    return round(float(np.std(means)), 4) if means else float("nan")


def integrate_pose(pose: np.ndarray, velocity: np.ndarray, dt: float = DT) -> np.ndarray:
    """Map poses (n, 3) (x, y, yaw) after `dt` at a constant (n, 3) (forward, left, yaw
    rate): the exact arc, so that any step size lands on the same circle."""
    vx, vy, w = velocity[:, 0], velocity[:, 1], velocity[:, 2]
    turn = w * dt
    small = np.abs(turn) < 1e-9
    safe = np.where(small, 1.0, w)
    # displacement in the heading frame at the step's start: sin/(1 - cos) over omega
    s = np.where(small, dt, np.sin(turn) / safe)
    c = np.where(small, 0.5 * w * dt * dt, (1 - np.cos(turn)) / safe)
    dx, dy = vx * s - vy * c, vx * c + vy * s
    yaw = pose[:, 2]
    out = pose.copy()
    out[:, 0] += np.cos(yaw) * dx - np.sin(yaw) * dy
    out[:, 1] += np.sin(yaw) * dx + np.cos(yaw) * dy
    out[:, 2] = np.angle(np.exp(1j * (yaw + turn)))
    return out
