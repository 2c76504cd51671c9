import numpy as np
import pytest

from sim import metrics


def test_cot_hand_computed():
    # Two joints: +10 W and -4 W (the negative power does not count), 50 kg at 1 m/s.
    tau = np.array([[10.0, 2.0]])
    qd = np.array([[1.0, -2.0]])
    cot = metrics.cot_mech(tau, qd, np.array([[0.6, 0.8]]), mass=50.0)
    assert cot[0] == pytest.approx(10.0 / (50.0 * 9.81 * 1.0))


def test_cot_ignores_slow_samples():
    tau = np.ones((3, 1))
    qd = np.ones((3, 1))
    v = np.array([[0.1, 0.0], [2.0, 0.0], [0.0, 0.19]])
    cot = metrics.cot_mech(tau, qd, v, mass=1.0)
    assert np.isnan(cot[0]) and np.isnan(cot[2])
    assert cot[1] == pytest.approx(1.0 / (9.81 * 2.0))
    assert metrics.mean_cot_mech(tau, qd, v, 1.0) == pytest.approx(1.0 / (9.81 * 2.0))


def test_sum_tau_squared_and_tracking_error():
    assert metrics.sum_tau_squared(np.array([[1.0, -2.0, 3.0]]))[0] == 14.0
    err = metrics.tracking_error(np.array([[1.0, 1.0]]), np.array([[1.0, 0.0]]))
    assert err[0] == pytest.approx(1.0)
    assert metrics.speed(np.array([[3.0, 4.0, 9.0]]))[0] == pytest.approx(5.0)


def test_lowpass_keeps_slow_signals_and_removes_fast_ones():
    fs = 400.0
    t = np.arange(0, 4, 1 / fs)
    slow = np.sin(2 * np.pi * 0.5 * t)
    fast = np.sin(2 * np.pi * 50.0 * t)
    out = metrics.lowpass(slow + fast, fs)
    inner = slice(200, -200)
    assert np.abs(out[inner] - slow[inner]).max() < 0.03
    assert np.std(metrics.lowpass(fast, fs)[inner]) < 0.02 * np.std(fast)
    # at the cutoff a Butterworth applied forward and backward passes 1/sqrt(2)^2 = 0.5
    at_cut = metrics.lowpass(np.sin(2 * np.pi * 5.0 * t), fs)
    assert np.abs(at_cut[inner]).max() == pytest.approx(0.5, abs=0.03)
