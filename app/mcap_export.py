"""A mission's recording as MCAP, to replay in Foxglove: JSON messages with JSON schemas.

Poses, transforms, waypoints and events use the Foxglove schemas (`foxglove.PoseInFrame`,
`foxglove.FrameTransforms`, `foxglove.PosesInFrame`, `foxglove.Log`); velocities and joints
the ROS 2 message layouts (`geometry_msgs/msg/TwistStamped`, `sensor_msgs/msg/JointState`);
the rest of the telemetry and the statistics have citynav schemas. One message per topic per
telemetry row (10 Hz), log time = `start_ns` + the mission time. docs/dashboard.md lists the
topics. LiDAR scans are not in the telemetry, so they are not in the file.
"""

import json
import math
from collections.abc import Iterable, Sequence
from typing import Any, BinaryIO, Protocol

import numpy as np
from mcap.writer import CompressionType, Writer

from app.autonomy.telemetry import STATUS_CODES
from sim.robot import constants as rc

MAP_FRAME, BASE_FRAME, ESTIMATE_FRAME = "map", "base_link", "base_link_estimate"
LOG_LEVELS = {"UNKNOWN": 0, "DEBUG": 1, "INFO": 2, "WARNING": 3, "ERROR": 4, "FATAL": 5}
EVENT_LEVELS = {"replan": "WARNING", "localization_degenerate": "WARNING",
                "localization_lost": "ERROR"}


class TimedEvent(Protocol):
    t: float | None
    kind: str
    message: str


# --- schemas ------------------------------------------------------------------------------------

NUMBER = {"type": "number"}
NULLABLE = {"type": ["number", "null"]}
TIME = {"type": "object", "title": "time", "properties": {
    "sec": {"type": "integer", "minimum": 0},
    "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}}}
VECTOR3 = {"type": "object", "title": "foxglove.Vector3",
           "properties": {"x": NUMBER, "y": NUMBER, "z": NUMBER}}
QUATERNION = {"type": "object", "title": "foxglove.Quaternion",
              "properties": {"x": NUMBER, "y": NUMBER, "z": NUMBER, "w": NUMBER}}
POSE = {"type": "object", "title": "foxglove.Pose",
        "properties": {"position": VECTOR3, "orientation": QUATERNION}}
FRAME_TRANSFORM = {"type": "object", "title": "foxglove.FrameTransform", "properties": {
    "timestamp": TIME, "parent_frame_id": {"type": "string"},
    "child_frame_id": {"type": "string"}, "translation": VECTOR3, "rotation": QUATERNION}}
ROS_HEADER = {"type": "object", "properties": {
    "stamp": {"type": "object", "properties": {"sec": {"type": "integer"},
                                                "nanosec": {"type": "integer"}}},
    "frame_id": {"type": "string"}}}
NUMBERS = {"type": "array", "items": NUMBER}

SCHEMAS: dict[str, dict] = {
    "foxglove.PoseInFrame": {
        "title": "foxglove.PoseInFrame", "description": "A timestamped pose in a named frame",
        "type": "object", "properties": {"timestamp": TIME, "frame_id": {"type": "string"},
                                         "pose": POSE}},
    "foxglove.PosesInFrame": {
        "title": "foxglove.PosesInFrame", "description": "Timestamped poses in a named frame",
        "type": "object", "properties": {"timestamp": TIME, "frame_id": {"type": "string"},
                                         "poses": {"type": "array", "items": POSE}}},
    "foxglove.FrameTransforms": {
        "title": "foxglove.FrameTransforms", "description": "An array of FrameTransform",
        "type": "object", "properties": {
            "transforms": {"type": "array", "items": FRAME_TRANSFORM}}},
    "foxglove.Log": {
        "title": "foxglove.Log", "description": "A log message", "type": "object",
        "properties": {"timestamp": TIME, "level": {"type": "integer", "enum": [0, 1, 2, 3, 4,
                                                                                5]},
                       "message": {"type": "string"}, "name": {"type": "string"},
                       "file": {"type": "string"}, "line": {"type": "integer", "minimum": 0}}},
    "geometry_msgs/msg/TwistStamped": {
        "title": "geometry_msgs/msg/TwistStamped", "type": "object", "properties": {
            "header": ROS_HEADER, "twist": {"type": "object", "properties": {
                "linear": VECTOR3, "angular": VECTOR3}}}},
    "sensor_msgs/msg/JointState": {
        "title": "sensor_msgs/msg/JointState", "type": "object", "properties": {
            "header": ROS_HEADER, "name": {"type": "array", "items": {"type": "string"}},
            "position": NUMBERS, "velocity": NUMBERS, "effort": NUMBERS}},
    "citynav.RobotState": {
        "title": "citynav.RobotState", "description": "The rest of a telemetry row",
        "type": "object", "properties": {
            "timestamp": TIME, "speed_mps": NULLABLE, "power_w": NULLABLE,
            "cot_mech": NULLABLE, "leg_tau_sq": NULLABLE,
            "wheel_contact": {"type": "object", "properties": {
                leg: NULLABLE for leg in rc.LEGS}},
            "loc_status": {"type": ["string", "null"],
                           "enum": [*STATUS_CODES, None]},
            "loc_std_m": NULLABLE, "loc_fitness": NULLABLE, "loc_error_m": NULLABLE,
            "goal_index": NULLABLE, "next_node": NULLABLE, "remaining_m": NULLABLE,
            "eta_s": NULLABLE, "blocked": {"type": ["boolean", "null"]},
            "person_clearance_m": NULLABLE}},
    "citynav.MissionStatistics": {
        "title": "citynav.MissionStatistics",
        "description": "The mission's statistics (docs/dashboard.md, Mission statistics)",
        "type": "object"},
}

TOPICS = {  # topic: schema
    "/tf": "foxglove.FrameTransforms",
    "/robot/pose": "foxglove.PoseInFrame",
    "/robot/pose_estimate": "foxglove.PoseInFrame",
    "/robot/velocity": "geometry_msgs/msg/TwistStamped",
    "/cmd_vel": "geometry_msgs/msg/TwistStamped",
    "/joint_states": "sensor_msgs/msg/JointState",
    "/robot/state": "citynav.RobotState",
    "/route/waypoints": "foxglove.PosesInFrame",
    "/events": "foxglove.Log",
    "/statistics": "citynav.MissionStatistics",
}


# --- the file -----------------------------------------------------------------------------------


def write_mcap(out: BinaryIO, columns: Sequence[str], rows: np.ndarray,
               events: Iterable[TimedEvent], statistics: dict, start_ns: int = 0,
               metadata: dict[str, str] | None = None) -> None:
    """Write a mission (telemetry rows of `columns`, events, statistics) to `out` as MCAP."""
    writer = Writer(out, compression=CompressionType.ZSTD)
    writer.start(profile="", library="citynav")
    schema_ids = {name: writer.register_schema(name, "jsonschema", json.dumps(s).encode())
                  for name, s in SCHEMAS.items()}
    channels = {topic: writer.register_channel(topic, "json", schema_ids[schema])
                for topic, schema in TOPICS.items()}
    sequence = dict.fromkeys(TOPICS, 0)

    def put(topic: str, t: float, message: dict) -> None:
        ns = start_ns + max(0, round(t * 1e9))
        writer.add_message(channels[topic], ns, json.dumps(message, allow_nan=False).encode(),
                           ns, sequence[topic])
        sequence[topic] += 1

    mass = statistics.get("mass_kg") or 0.0
    index = {name: i for i, name in enumerate(columns)}
    for row in np.asarray(rows, dtype=float):
        r = Row(row, index)
        for topic, message in row_messages(r, start_ns, mass):
            put(topic, r["t"], message)
    last_t = float(rows[-1, index["t"]]) if len(rows) else 0.0
    for event in sorted(events, key=lambda e: e.t if e.t is not None else math.inf):
        t = event.t if event.t is not None else last_t
        put("/events", t, {"timestamp": stamp(start_ns, t), "level": event_level(event),
                           "message": event.message, "name": event.kind, "file": "", "line": 0})
    put("/statistics", last_t, statistics)
    writer.add_metadata("mission", {**(metadata or {}),
                                    "lidar": "not recorded (the telemetry keeps no scans)"})
    writer.finish()


class Row:
    """One telemetry row by column name (NaN where the column is missing)."""

    def __init__(self, values: np.ndarray, index: dict[str, int]):
        self.values, self.index = values, index

    def __getitem__(self, name: str) -> float:
        i = self.index.get(name)
        return float(self.values[i]) if i is not None else math.nan

    def has(self, *names: str) -> bool:
        return all(math.isfinite(self[n]) for n in names)


def row_messages(r: Row, start_ns: int, mass: float) -> list[tuple[str, dict]]:
    """The messages of one telemetry row, by topic."""
    t = r["t"]
    ts = stamp(start_ns, t)
    header = {"stamp": {"sec": ts["sec"], "nanosec": ts["nsec"]}, "frame_id": BASE_FRAME}
    true_pose = pose(r["true_x"], r["true_y"], r["true_z"], r["true_yaw"])
    transforms = [transform(ts, BASE_FRAME, true_pose)]
    out: list[tuple[str, dict]] = [
        ("/robot/pose", {"timestamp": ts, "frame_id": MAP_FRAME, "pose": true_pose})]
    if r.has("est_x", "est_y", "est_z", "est_yaw"):
        est_pose = pose(r["est_x"], r["est_y"], r["est_z"], r["est_yaw"])
        transforms.append(transform(ts, ESTIMATE_FRAME, est_pose))
        out.append(("/robot/pose_estimate", {"timestamp": ts, "frame_id": MAP_FRAME,
                                             "pose": est_pose}))
    out.append(("/tf", {"transforms": transforms}))
    out.append(("/robot/velocity", twist(header, r["true_vx"], r["true_vy"], r["true_wz"])))
    out.append(("/cmd_vel", twist(header, r["cmd_vx"], r["cmd_vy"], r["cmd_wz"])))
    out.append(("/joint_states", {
        "header": header, "name": list(rc.ALL_JOINTS),
        "position": [_value(r[f"q_{j}"]) for j in rc.ALL_JOINTS],
        "velocity": [_value(r[f"qd_{j}"]) for j in rc.ALL_JOINTS],
        "effort": [_value(r[f"tau_{j}"]) for j in rc.ALL_JOINTS]}))
    out.append(("/robot/state", robot_state(r, ts, mass)))
    if r.has("wp1_x", "wp1_y", "wp2_x", "wp2_y"):
        z = r["true_z"] if r.has("true_z") else 0.0
        out.append(("/route/waypoints", {"timestamp": ts, "frame_id": MAP_FRAME, "poses": [
            pose(r["wp1_x"], r["wp1_y"], z, 0.0), pose(r["wp2_x"], r["wp2_y"], z, 0.0)]}))
    return out


def robot_state(r: Row, ts: dict, mass: float) -> dict:
    speed = math.hypot(r["true_vx"], r["true_vy"])
    moving = math.isfinite(speed) and speed > 0.2 and mass > 0
    cot = r["power_w"] / (mass * 9.81 * speed) if moving else math.nan
    loc_error = math.dist((r["est_x"], r["est_y"], r["est_z"]),
                          (r["true_x"], r["true_y"], r["true_z"]))
    status = {code: name for name, code in STATUS_CODES.items()}.get(
        int(r["loc_status"])) if r.has("loc_status") else None
    return {"timestamp": ts, "speed_mps": _value(speed), "power_w": _value(r["power_w"]),
            "cot_mech": _value(cot), "leg_tau_sq": _value(r["leg_tau_sq"]),
            "wheel_contact": {leg: _value(r[f"contact_{leg}"]) for leg in rc.LEGS},
            "loc_status": status, "loc_std_m": _value(r["loc_std_m"]),
            "loc_fitness": _value(r["loc_fitness"]), "loc_error_m": _value(loc_error),
            "goal_index": _value(r["goal_index"]), "next_node": _value(r["next_node"]),
            "remaining_m": _value(r["remaining_m"]), "eta_s": _value(r["eta_s"]),
            "blocked": bool(r["blocked"]) if r.has("blocked") else None,
            "person_clearance_m": _value(r["person_clearance_m"])}


def event_level(event: TimedEvent) -> int:
    level = EVENT_LEVELS.get(event.kind, "INFO")
    if "failed" in event.message and event.kind in ("end", "state"):
        level = "ERROR"
    return LOG_LEVELS[level]


def stamp(start_ns: int, t: float) -> dict:
    ns = start_ns + max(0, round(t * 1e9))
    return {"sec": ns // 1_000_000_000, "nsec": ns % 1_000_000_000}


def pose(x: float, y: float, z: float, yaw: float) -> dict:
    """A pose from a position and a heading (roll and pitch are not in the telemetry)."""
    yaw = yaw if math.isfinite(yaw) else 0.0
    return {"position": {"x": _value(x, 0.0), "y": _value(y, 0.0), "z": _value(z, 0.0)},
            "orientation": {"x": 0.0, "y": 0.0, "z": math.sin(yaw / 2), "w": math.cos(yaw / 2)}}


def transform(ts: dict, child: str, p: dict) -> dict:
    return {"timestamp": ts, "parent_frame_id": MAP_FRAME, "child_frame_id": child,
            "translation": p["position"], "rotation": p["orientation"]}


def twist(header: dict, vx: float, vy: float, wz: float) -> dict:
    return {"header": header, "twist": {
        "linear": {"x": _value(vx, 0.0), "y": _value(vy, 0.0), "z": 0.0},
        "angular": {"x": 0.0, "y": 0.0, "z": _value(wz, 0.0)}}}


def _value(v: float, missing: Any = None) -> Any:
    return round(float(v), 6) if math.isfinite(v) else missing
