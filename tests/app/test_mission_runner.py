"""Closed-loop missions in the default site's twin: MuJoCo, the committed LLC, the localizer,
the elevation map and the conventional navigator, with nothing stood in."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from app.autonomy.capabilities import Capabilities
from app.autonomy.graph import load_graph
from app.autonomy.localization import Estimate, Localizer, Status
from app.autonomy.mission_runner import MissionGoal, RunnerConfig
from app.autonomy.telemetry import COLUMNS
from app.mission_setup import MissionSetup
from sim.site import load_site
from sim.world import Roadblock

pytestmark = pytest.mark.slow
FOUNTAIN, NODE_62, NODE_60 = 59, 62, 60
EDGE_62_TO_59 = 10128


@pytest.fixture(scope="module")
def setup():
    return MissionSetup(Capabilities.of_committed_llc())


@pytest.fixture(scope="module")
def site():
    return load_site("default", None)


def column(rows: np.ndarray, name: str) -> np.ndarray:
    return rows[:, COLUMNS.index(name)]


def test_a_two_goal_mission_end_to_end_headless():
    out = subprocess.run([sys.executable, "-m", "cli.main", "mission", "--site", "default",
                          "--goals", "Plaza gravel bed,Plaza fountain", "--fast", "--json"],
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    summary = json.loads(out.stdout)
    assert summary["state"] == "succeeded" and summary["goals_reached"] == 2
    assert summary["falls"] == 0 and summary["interventions"] == 0
    assert 45.0 < summary["distance_m"] < 80.0  # 23.6 m there, 32 m on to the fountain
    assert summary["avg_speed_mps"] > 1.0
    assert summary["loc_ate_mean_m"] < 0.1
    assert summary["navigator"] == "planner"
    for stage in ("physics", "lidar", "localization", "elevation_map", "navigator", "llc"):
        assert summary["profile_ms_per_tick"][stage] > 0.0


def test_the_learned_navigator_drives_a_mission_leg(setup, site):
    """The committed HLC in the closed loop: its scan from the elevation map, the LLC's
    hidden state from the running LLC, the route's anchor-pursuit waypoints."""
    graph = load_graph(site.graph_path)
    runner = setup.runner(site, graph, [MissionGoal(FOUNTAIN, "Plaza fountain")], "hlc",
                          config=RunnerConfig(realtime=False))
    summary = runner.run().summary()
    assert summary["navigator"] == "hlc"
    assert summary["state"] == "succeeded", summary.get("reason")
    assert summary["falls"] == 0


class PutRoadblock:
    """At `t`, a 12 m fence across the edge 62 -> 59, halfway along it (no way round it within
    the 8 m local map)."""

    def __init__(self, t: float):
        self.t, self.placed = t, False

    def tick(self, frame) -> None:
        if frame.t >= self.t and not self.placed:
            (ax, ay), (bx, by) = (-21.5, 0.0), (-27.5, 5.5)  # nodes 62 and 59
            yaw = math.atan2(by - ay, bx - ax) + math.pi / 2
            frame.world.place_roadblock(0, (ax + bx) / 2, (ay + by) / 2, yaw)
            self.placed = True

    def event(self, event) -> None:
        pass

    def close(self, result) -> None:
        pass


def test_a_fence_on_the_planned_edge_closes_it_and_the_goal_is_reached_around(setup, site):
    graph = load_graph(site.graph_path)
    runner = setup.runner(site, graph, [MissionGoal(FOUNTAIN, "Plaza fountain")], "planner",
                          (PutRoadblock(1.0),),
                          RunnerConfig(roadblocks=(Roadblock(length=12.0),)))
    result = runner.run()
    assert result.state == "succeeded", result.reason
    assert result.replans >= 1
    assert str(EDGE_62_TO_59) in result.summary()["closed_edges"]
    # The way round the fountain: the robot passed node 60 (-27.5, -5.5)
    rows = runner.telemetry.array()
    near_60 = np.hypot(column(rows, "true_x") + 27.5, column(rows, "true_y") + 5.5)
    assert near_60.min() < 1.5
    assert result.falls == 0


class FailingLocalizer(Localizer):
    """The localizer as it is, until `after_s` of sweeps: then every scan is LOST."""

    after_s = 4.0

    def update(self, points, timestamps, increment):
        estimate = super().update(points, timestamps, increment)
        self.sweeps = getattr(self, "sweeps", 0) + 1
        if self.sweeps * 0.1 < self.after_s:
            return estimate
        return Estimate(estimate.pose, Status.LOST, estimate.health, accepted=False)


def test_lost_localization_stops_the_robot_and_fails_with_a_reason(setup, site):
    graph = load_graph(site.graph_path)
    runner = setup.runner(site, graph, [MissionGoal(63, "Plaza lawn")], "planner",
                          config=RunnerConfig(lost_timeout_s=6.0))
    runner.perception.localizer_factory = FailingLocalizer
    result = runner.run()
    assert result.state == "failed" and "localization lost" in result.reason
    rows = runner.telemetry.array()
    t = column(rows, "t")
    lost = column(rows, "loc_status") == 2
    first_lost = t[lost][0]
    assert first_lost > 3.0
    # From LOST on: no command, and the robot brakes to a stand within 4.5 s and 5 m (the LLC
    # brakes from 1.8 m/s at about 0.5 m/s^2)
    assert np.all(column(rows, "cmd_vx")[lost] == 0.0)
    speed = np.hypot(column(rows, "true_vx"), column(rows, "true_vy"))
    assert speed[t < first_lost].max() > 0.8  # it was driving
    assert speed[t > first_lost + 4.5].max() < 0.15
    x, y = column(rows, "true_x"), column(rows, "true_y")
    after = t >= first_lost
    assert np.sum(np.hypot(np.diff(x[after]), np.diff(y[after]))) < 5.0
