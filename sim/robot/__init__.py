"""The wheeled-legged robot: its MJCF, every name in it, and its actuators."""

from importlib.resources import files


def robot_xml_path() -> str:
    """Path of the robot's MJCF, shipped inside the package."""
    return str(files("sim.robot") / "robot.xml")
