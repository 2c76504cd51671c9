"""Each LLC reward term against a value computed by hand."""

import numpy as np
import pytest

from policies.llc import layout
from policies.llc.training import rewards


def test_lin_vel_tracking_moving_and_standing():
    v = np.array([[1.0, 0.0], [0.02, 0.0]])
    cmd = np.array([[1.5, 0.0], [0.0, 0.0]])
    out = rewards.lin_vel_tracking(v, cmd)
    # moving: exp(-2 * 0.5^2) + 1.5 * 1.0 ; standing: 2 exp(-2 * 0.02^2)
    assert out == pytest.approx([np.exp(-0.5) + 1.5, 2 * np.exp(-2 * 0.0004)])


def test_lin_vel_tracking_costs_overshooting_as_much_as_undershooting():
    # 2 and 1 m/s for a 1.5 m/s command: progress is 2.25 - |1.5 v - 2.25| = 1.5 either way,
    # and the exp term is exp(-2 * 0.5^2) either way; tracking exactly earns 1 + 2.25
    cmd = np.array([[1.5, 0.0], [1.5, 0.0], [1.5, 0.0]])
    out = rewards.lin_vel_tracking(np.array([[2.0, 0.0], [1.0, 0.0], [1.5, 0.0]]), cmd)
    assert out == pytest.approx([np.exp(-0.5) + 1.5, np.exp(-0.5) + 1.5, 1.0 + 2.25])


def test_lin_vel_error_is_the_benchs_error_in_every_direction():
    # the ninth-stage teacher's sideways trot: (1.3, 0.7) m/s for (1, 0.6) is 0.3 ahead and 0.1
    # across, |(0.3, 0.1)| = 0.316; across the command only (0.2 of v_x for (0, 0.6)) costs
    # 0.2, which lin_vel_tracking's progress term does not see; on the command it costs nothing
    v = np.array([[1.3, 0.7], [0.2, 0.6], [1.0, 0.6]])
    cmd = np.array([[1.0, 0.6], [0.0, 0.6], [1.0, 0.6]])
    assert rewards.lin_vel_error(v, cmd) == pytest.approx([-np.sqrt(0.1), -0.2, 0.0])


def test_ang_vel_tracking_and_base_motion():
    assert rewards.ang_vel_tracking(np.array([0.5]), np.array([1.0]))[0] == pytest.approx(
        np.exp(-0.5))
    out = rewards.base_motion(np.array([0.2]), np.array([-0.5]), np.array([0.25]))
    assert out[0] == pytest.approx(-1.25 * 0.04 - 0.4 * 0.5 - 0.4 * 0.25)


def test_orientation_and_base_height():
    tilt = np.radians(30.0)
    assert rewards.orientation(np.array([np.cos(tilt)]))[0] == pytest.approx(tilt**2)
    h = rewards.base_height(np.array([0.55, 0.58, 0.65, 0.42]))
    assert h == pytest.approx([0.0, 0.0, 0.05, 0.08])


def test_regularization_terms():
    assert rewards.torque(np.array([[1.0, 2.0, -3.0]]))[0] == -14.0
    qd, qdd = np.array([[1.0, -2.0]]), np.array([[10.0, 0.0]])
    assert rewards.joint_motion(qd, qdd)[0] == pytest.approx(-(1 + 4 + 0.01 * 100))
    t0, t1, t2 = np.array([[0.3]]), np.array([[0.2]]), np.array([[0.0]])
    # first difference 0.1, second difference 0.3 - 0.4 + 0.0 = -0.1
    assert rewards.action_smoothness(t0, t1, t2)[0] == pytest.approx(-(0.01 + 0.01))


def test_wheel_power_circulation_is_what_driving_wheels_push_into_braking_ones():
    # hind wheels drive 4 Nm at 11 rad/s (44 W each), front ones
    # brake -0.8 and -1.0 Nm at 11 rad/s (8.8 and 11 W): 19.8 W flow from the hind wheels
    # through the ground into the front ones
    tau, qd = np.array([[-0.8, -1.0, 4.0, 4.0]]), np.full((1, 4), 11.0)
    assert rewards.wheel_power_circulation(tau, qd)[0] == pytest.approx(-19.8)
    # braking harder than the others drive: only what they drive circulates (88 W)
    assert rewards.wheel_power_circulation(np.array([[-5.0, -5.0, 4.0, 4.0]]), qd)[0] == (
        pytest.approx(-88.0))
    # all four driving, or all four braking: no fight
    assert rewards.wheel_power_circulation(np.full((1, 4), 4.0), qd)[0] == 0.0
    assert rewards.wheel_power_circulation(np.full((1, 4), -4.0), qd)[0] == 0.0


def test_idle_leg_power_is_charged_where_the_prior_only_drives_on_rollable_ground():
    # 30 W in the legs: all of it while driving straight on flat ground, a quarter off for a
    # command the prior steps a quarter of (0.25), none on a tile it cannot roll on
    leg_power = np.full(3, 30.0)
    charged = rewards.idle_leg_power(leg_power, np.array([0.0, 0.25, 0.0]),
                                     np.array([1.0, 1.0, 0.0]))
    assert charged.tolist() == pytest.approx([-30.0, -22.5, 0.0])


def test_knee_constraint_only_past_the_threshold():
    thresholds = np.array([-0.2, 0.2])  # a front knee (bends negative), a hind knee
    bent = rewards.joint_constraint(np.array([[-1.4, 1.4]]), thresholds)
    flipping = rewards.joint_constraint(np.array([[0.1, -0.1]]), thresholds)
    assert bent[0] == 0.0
    assert flipping[0] == pytest.approx(-(0.3**2 + 0.3**2))


def test_body_contact_and_survival():
    assert rewards.body_contact(np.array([[True, False, True]]))[0] == -2.0
    assert rewards.survival(3).tolist() == [1.0, 1.0, 1.0]


def test_unprompted_stepping_counts_lifted_wheels_where_the_prior_only_drives():
    # straight at 1.5 m/s, v_y 0.1 (half the sideways lift: GAIT_FULL_SPEED 0.2 m/s),
    # omega_z 0.35 (half the stepped turn: 0.2-0.5 rad/s), sideways at 0.6 m/s
    commands = np.array([[1.5, 0.0, 0.0], [0.0, 0.1, 0.0], [0.0, 0.0, 0.35], [0.0, 0.6, 0.0]])
    share = layout.stepping_fraction(commands)
    assert share == pytest.approx([0.0, 0.5, 0.5, 1.0])
    contact = np.array([[True, False, False, True], [False, False, False, False],
                        [True, True, True, False], [False, True, False, True]])
    out = rewards.unprompted_stepping(contact, share, np.ones(4))
    assert out == pytest.approx([-2.0, -2.0, -0.5, 0.0])
    # on ground that asks for steps (rollable 0) lifting a wheel costs nothing
    assert rewards.unprompted_stepping(contact, share, np.zeros(4)) == pytest.approx(np.zeros(4))


def test_wheel_split_costs_front_hind_differences_of_rolling_pairs():
    # wheel targets LF, RF, LH, RH (rad/s): hind 0.8 above front on both sides; a skid-steer
    # turn (left slower than right, no split); the left hind wheel lifted
    targets = np.array([[10.5, 10.5, 11.3, 11.3], [8.0, 12.0, 8.0, 12.0],
                        [10.0, 10.0, 13.0, 11.0]])
    contact = np.array([[True] * 4, [True] * 4, [True, True, False, True]])
    out = rewards.wheel_split(targets, contact, np.ones(3))
    # 2 x 0.8^2 = 1.28; 0; only the right pair rolls: 1^2
    assert out == pytest.approx([-1.28, 0.0, -1.0])
    assert rewards.wheel_split(targets, contact, np.zeros(3)) == pytest.approx(np.zeros(3))
