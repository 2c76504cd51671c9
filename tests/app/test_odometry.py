import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from app.autonomy.odometry import GRAVITY, Odometry, WheelKinematics
from sim.robot import constants as rc


def test_constant_turn_follows_the_arc():
    # 1 m/s forward, 0.5 rad/s: after 2 s the heading is 1 rad and the base sits on a circle
    # of radius 2 m: x = 2 sin(1) = 1.682942, y = 2 (1 - cos(1)) = 0.919395
    odom = Odometry()
    for _ in range(200):
        odom.update(gyro=np.array([0.0, 0.0, 0.5]), velocity=np.array([1.0, 0.0, 0.0]), dt=0.01)
    assert odom.position[0] == pytest.approx(1.682942, abs=1e-4)
    assert odom.position[1] == pytest.approx(0.919395, abs=1e-4)
    yaw = Rotation.from_matrix(odom.rotation).as_euler("xyz")[2]
    assert yaw == pytest.approx(1.0, abs=1e-9)


def test_increments_compose_to_the_pose_and_grow_covariance():
    odom = Odometry()
    total = np.eye(4)
    for _ in range(3):
        for _ in range(10):
            odom.update(np.array([0.0, 0.0, 0.3]), np.array([0.8, 0.1, 0.0]), dt=0.01)
        inc = odom.increment()
        total = total @ inc.delta
        assert inc.dt == pytest.approx(0.1)
        # 10 samples of (0.05 m/s * 0.01 s)^2, plus (3 % of the distance travelled)^2
        distance = np.linalg.norm(inc.delta[:3, 3])
        assert inc.covariance[0, 0] == pytest.approx(10 * 2.5e-7 + (0.03 * distance) ** 2)
    np.testing.assert_allclose(total, odom.pose, atol=1e-12)


def test_accelerometer_levels_the_attitude():
    # Standing pitched by 0.1 rad: the accelerometer reads gravity tilted in the base frame
    tilt = Rotation.from_euler("y", 0.1).as_matrix()
    accel = tilt.T @ np.array([0.0, 0.0, GRAVITY])
    odom = Odometry()
    for _ in range(1000):  # 10 s at 100 Hz with a 1/s gain
        odom.update(np.zeros(3), np.zeros(3), dt=0.01, accel=accel)
    pitch = Rotation.from_matrix(odom.rotation).as_euler("xyz")[1]
    assert pitch == pytest.approx(0.1, abs=1e-3)


def test_wheel_kinematics_rolling_and_turning():
    kin = WheelKinematics()
    q = np.concatenate([rc.DEFAULT_LEG_POSITIONS, np.zeros(4)])
    spin = np.concatenate([np.zeros(12), np.full(4, 10.0)])  # all wheels at 10 rad/s
    v = kin.base_velocity(q, spin, gyro=np.zeros(3))
    np.testing.assert_allclose(v, [10.0 * rc.WHEEL_RADIUS, 0.0, 0.0], atol=1e-9)
    # Turning in place at 1 rad/s: each wheel rolls at -omega * y / R (left ones backwards)
    # and skids sideways, which cancels between front and hind: the base does not move
    centres = kin.wheel_centers(q)
    turning = np.concatenate([np.zeros(12), -centres[:, 1] / rc.WHEEL_RADIUS])
    v = kin.base_velocity(q, turning, gyro=np.array([0.0, 0.0, 1.0]))
    np.testing.assert_allclose(v[:2], [0.0, 0.0], atol=1e-9)


def test_wheel_kinematics_ignores_wheels_in_the_air():
    kin = WheelKinematics()
    q = np.concatenate([rc.DEFAULT_LEG_POSITIONS, np.zeros(4)])
    qd = np.concatenate([np.zeros(12), [5.0, 5.0, 5.0, 40.0]])  # RH spins freely in the air
    v = kin.base_velocity(q, qd, np.zeros(3), contacts=np.array([True, True, True, False]))
    assert v[0] == pytest.approx(5.0 * rc.WHEEL_RADIUS)
