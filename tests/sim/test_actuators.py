import numpy as np
import pytest

from sim.actuators import ActuatorModel, ActuatorParams, clip_torque_speed, joint_friction
from sim.robot import constants as rc


def test_leg_pd_and_wheel_velocity_torques_hand_computed():
    act = ActuatorModel(1, ActuatorParams(leg_kp=100.0, leg_kd=2.0, wheel_kd=5.0,
                                          coulomb_c1=0.0, stick_c2=0.0))
    legs = np.zeros(12)
    legs[0] = 0.1
    act.set_targets(legs, np.array([10.0, 0, 0, 0]))
    q = np.zeros((1, 16))
    qd = np.zeros((1, 16))
    qd[0, 1] = 0.5  # a leg joint moving at 0.5 rad/s
    qd[0, 12] = 4.0  # the first wheel at 4 rad/s
    tau = act.motor_torques(q, qd)[0]
    assert tau[0] == pytest.approx(100.0 * 0.1)  # kp * (0.1 - 0)
    assert tau[1] == pytest.approx(-2.0 * 0.5)  # kd * (0 - 0.5)
    assert tau[12] == pytest.approx(5.0 * (10.0 - 4.0))  # wheel kd * (10 - 4)
    assert tau[13] == 0.0


def test_torque_limit_and_speed_envelope():
    limit = np.full((1, 3), 80.0)
    tau = np.array([[500.0, 500.0, 500.0]])
    qd = np.array([[0.0, 0.9 * rc.JOINT_SPEED_LIMIT, rc.JOINT_SPEED_LIMIT]])
    out = clip_torque_speed(tau, qd, limit, rc.JOINT_SPEED_LIMIT)
    # full torque at rest; halfway down the 80-100 % fall-off at 90 %; none at the limit
    assert out[0] == pytest.approx([80.0, 40.0, 0.0])
    # braking against the motion is always allowed
    braking = clip_torque_speed(-tau, qd, limit, rc.JOINT_SPEED_LIMIT)
    assert braking[0] == pytest.approx([-80.0, -80.0, -80.0])


def test_friction_is_coulomb_plus_stick():
    qd = np.array([[2.0, -3.0, 0.0]])
    tau = joint_friction(qd, c1=np.full((1, 3), 0.1), c2=np.full((1, 3), 0.5))
    assert tau[0] == pytest.approx([-0.1 * 2.0 - 0.5, 0.1 * 3.0 + 0.5, 0.0])


def test_command_latency_delays_targets_by_whole_physics_steps():
    act = ActuatorModel(1, ActuatorParams(leg_kp=100.0, leg_kd=0.0, latency_steps=2,
                                          coulomb_c1=0.0, stick_c2=0.0))
    zero = np.zeros((1, 16))
    target = rc.DEFAULT_LEG_POSITIONS.copy()
    target[0] += 0.2
    act.set_targets(target, np.zeros(4))
    first = [act.motor_torques(zero, zero)[0, 0] for _ in range(4)]
    held = 100.0 * rc.DEFAULT_LEG_POSITIONS[0]
    assert first == pytest.approx([held, held, held + 20.0, held + 20.0])


def test_wheel_targets_are_clipped_to_the_speed_limit():
    act = ActuatorModel(2)
    act.set_targets(np.tile(rc.DEFAULT_LEG_POSITIONS, (2, 1)), np.full((2, 4), 100.0))
    act.motor_torques(np.zeros((2, 16)), np.zeros((2, 16)))
    assert act.velocity_target.max() == rc.JOINT_SPEED_LIMIT
