"""Physical metrics of a run, as the paper defines them (Results; Statistical Analysis).

All functions take time series: torques and joint speeds (T, J), velocities (T, 2 or 3).
"""

import numpy as np
from scipy.signal import butter, filtfilt

GRAVITY = 9.81
MIN_SPEED = 0.2  # m/s: COT is only counted while the base moves faster than this
LOWPASS_CUTOFF_HZ = 5.0


def positive_power(tau: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """(T,) sum over all joints of [tau * qdot]^+ (W): positive mechanical power."""
    return np.clip(tau * qd, 0.0, None).sum(axis=-1)


def circulating_power(tau: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """(T,) power that some joints push and others absorb at the same time (W): the smaller of
    sum [tau qdot]^+ and sum [tau qdot]^-. For the wheels it is the fight of hind wheels
    driving against braking front ones, which flows through the ground and is lost; zero
    while every wheel drives, or every wheel brakes."""
    p = tau * qd
    return np.minimum(np.clip(p, 0.0, None).sum(axis=-1), np.clip(-p, 0.0, None).sum(axis=-1))


def cot_mech(tau: np.ndarray, qd: np.ndarray, v_xy: np.ndarray, mass: float,
             min_speed: float = MIN_SPEED) -> np.ndarray:
    """(T,) mechanical cost of transport sum_j [tau qdot]^+ / (m g |v_xy|); NaN while slow."""
    speed = np.linalg.norm(np.atleast_2d(v_xy)[..., :2], axis=-1)
    cot = np.full(speed.shape, np.nan)
    moving = speed > min_speed
    cot[moving] = positive_power(tau, qd)[moving] / (mass * GRAVITY * speed[moving])
    return cot


def mean_cot_mech(tau, qd, v_xy, mass, min_speed: float = MIN_SPEED) -> float:
    """Mean COT over the samples where the base moves (NaN if it never does)."""
    cot = cot_mech(tau, qd, v_xy, mass, min_speed)
    return float(np.nanmean(cot)) if np.isfinite(cot).any() else float("nan")


def sum_tau_squared(tau_legs: np.ndarray) -> np.ndarray:
    """(T,) sum of squared leg-joint torques (Nm^2), the paper's heat-loss proxy."""
    return np.square(tau_legs).sum(axis=-1)


def speed(v: np.ndarray) -> np.ndarray:
    """(T,) horizontal speed |v_xy|."""
    return np.linalg.norm(np.asarray(v)[..., :2], axis=-1)


def tracking_error(v_xy: np.ndarray, cmd_xy: np.ndarray) -> np.ndarray:
    """(T,) |v_xy - cmd_xy|: the norm of the horizontal velocity error."""
    return np.linalg.norm(np.asarray(v_xy)[..., :2] - np.asarray(cmd_xy)[..., :2], axis=-1)


def lowpass(x: np.ndarray, sample_rate_hz: float, cutoff_hz: float = LOWPASS_CUTOFF_HZ,
            axis: int = 0) -> np.ndarray:
    """Zero-phase 2nd-order Butterworth low-pass (5 Hz by default) along `axis`."""
    b, a = butter(2, cutoff_hz, fs=sample_rate_hz)
    x = np.asarray(x, dtype=float)
    if x.shape[axis] <= 3 * max(len(a), len(b)):
        return x.copy()  # too short to filter without edge artefacts
    return filtfilt(b, a, x, axis=axis)
