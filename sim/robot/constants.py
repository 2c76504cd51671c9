"""Every MJCF name of the robot, its physical constants and its rates, in one place."""

import numpy as np

LEGS = ("LF", "RF", "LH", "RH")
LEG_JOINT_TYPES = ("HAA", "HFE", "KFE")

ROOT_JOINT = "root"
BASE_BODY = "base"
LEG_JOINTS = tuple(f"{leg}_{j}" for leg in LEGS for j in LEG_JOINT_TYPES)  # 12
WHEEL_JOINTS = tuple(f"{leg}_WHEEL" for leg in LEGS)  # 4
ALL_JOINTS = LEG_JOINTS + WHEEL_JOINTS  # actuator order: 12 legs, then 4 wheels
ACTUATORS = tuple(f"{j}_motor" for j in ALL_JOINTS)
WHEEL_GEOMS = tuple(f"{leg}_wheel_geom" for leg in LEGS)
WHEEL_BODIES = tuple(f"{leg}_wheel" for leg in LEGS)
BASE_GEOMS = ("base_geom", "box_geom")  # touching the ground with these is a fall

# Sites (mounting points of the sensors).
IMU_SITE = "imu"
TOP_LIDAR_SITE = "top_lidar"
FRONT_DOME_SITE = "front_dome_lidar"
REAR_DOME_SITE = "rear_dome_lidar"
FRONT_CAMERA_SITE = "front_camera"

# MuJoCo sensors.
ACCEL_SENSOR = "imu_accel"
GYRO_SENSOR = "imu_gyro"

# Geom groups: the LiDARs see groups 0 (the static twin), 3 (people) and 4 (canopies: tree
# crowns, seen but never stood on), never the robot. Ground probes look at group 0 only.
GROUP_WORLD = 0
GROUP_ROBOT_COLLISION = 1
GROUP_ROBOT_VISUAL = 2
GROUP_PEOPLE = 3
GROUP_CANOPY = 4
LIDAR_GEOMGROUP = np.array([1, 0, 0, 1, 1, 0], dtype=np.uint8)

# Physical constants.
WHEEL_RADIUS = 0.14
JOINT_SPEED_LIMIT = 45.0  # rad/s, all 16 joints (6.3 m/s at the wheel)
LEG_TORQUE_LIMIT = 80.0  # Nm
WHEEL_TORQUE_LIMIT = 30.0  # Nm
THIGH_LENGTH = 0.3
SHANK_LENGTH = 0.3

# Rates (DESIGN.md).
PHYSICS_DT = 0.0025  # 400 Hz
LLC_DT = 0.02  # 50 Hz
HLC_DT = 0.1  # 10 Hz
SUBSTEPS_PER_LLC = round(LLC_DT / PHYSICS_DT)  # 8

# Nominal standing posture, per leg (HAA, HFE, KFE): front knees point back, hind knees forward.
_FRONT = (0.0, 0.7, -1.4)
_HIND = (0.0, -0.7, 1.4)
DEFAULT_LEG_POSITIONS = np.array(_FRONT + _FRONT + _HIND + _HIND)
STANDING_BASE_HEIGHT = 0.14 + 0.6 * float(np.cos(0.7))  # 0.599 m: hips over wheels, unloaded
