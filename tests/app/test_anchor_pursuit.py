"""Anchor pursuit on an L-shaped route: (0,0) -> (10,0) -> (10,10), edges 1 and 2."""

import math

import pytest

from app.autonomy.anchor_pursuit import AnchorPursuit, to_robot_frame
from app.autonomy.routing import Route

L_ROUTE = Route(nodes=(7, 8, 9), edges=(1, 2), points=((0.0, 0.0), (10.0, 0.0), (10.0, 10.0)),
                edge_lengths=(10.0, 10.0), edge_costs=(10.0, 20.0),
                edge_unit_times=(10.0, 20.0))  # second edge at half speed


def test_far_from_the_next_node_looks_ahead_along_the_path():
    tracker = AnchorPursuit(L_ROUTE, start=(0.5, 0.0))
    assert tracker.next_index == 1  # already past the first node along the first edge
    wps, progress = tracker.update((2.0, 1.0))  # projection at x = 2; node 8 is 8.06 m away
    assert wps.wp1 == pytest.approx((5.0, 0.0)) and not wps.wp1_is_node
    assert wps.wp2 == pytest.approx((8.0, 0.0))
    assert progress.current_edge == 1 and progress.next_node == 8
    assert progress.distance_remaining_m == pytest.approx(math.hypot(8, 1) + 10)
    assert progress.eta_s == pytest.approx((math.hypot(8, 1) * 1.0 + 20.0) / 1.5)


def test_look_ahead_stops_at_the_anchor():
    tracker = AnchorPursuit(L_ROUTE, start=(0.5, 0.0))
    wps, _ = tracker.update((6.5, 2.0))  # 4.03 m from node 8: look ahead 3 m -> x = 9.5
    assert wps.wp1 == pytest.approx((9.5, 0.0))
    assert wps.wp2 == pytest.approx((10.0, 0.0))  # WP2 may not skip the anchor either


def test_near_node_is_the_waypoint_and_reaching_it_moves_on():
    tracker = AnchorPursuit(L_ROUTE, start=(0.5, 0.0))
    wps, progress = tracker.update((8.0, 0.5))  # 2.06 m from node 8
    assert wps.wp1 == (10.0, 0.0) and wps.wp1_is_node
    assert wps.wp2 == pytest.approx((10.0, 3.0))
    assert progress.next_node == 8
    wps, progress = tracker.update((9.5, 0.5))  # within 1 m: node 8 reached
    assert progress.next_node == 9 and progress.current_edge == 2
    assert wps.wp1 == pytest.approx((10.0, 3.5)) and wps.wp2 == pytest.approx((10.0, 6.5))
    assert progress.distance_remaining_m == pytest.approx(math.hypot(0.5, 9.5))
    # A shortcut past the anchor does not count: never within 1 m of node 8 -> it stays next.
    other = AnchorPursuit(L_ROUTE, start=(0.5, 0.0))
    _, p = other.update((8.5, 2.0))
    assert p.next_node == 8


def test_end_of_route_gives_the_last_node_twice():
    tracker = AnchorPursuit(L_ROUTE, start=(0.5, 0.0))
    tracker.update((9.8, 0.1))
    wps, progress = tracker.update((10.0, 8.0))
    assert wps.wp1 == (10.0, 10.0) and wps.wp2 == (10.0, 10.0)
    assert not progress.finished
    _, progress = tracker.update((10.1, 9.7))
    assert progress.finished and progress.distance_remaining_m == 0 and progress.eta_s == 0


def test_start_behind_the_first_node_goes_to_it_first():
    tracker = AnchorPursuit(L_ROUTE, start=(-6.0, 0.0))
    wps, progress = tracker.update((-6.0, 0.0))
    assert progress.next_node == 7 and progress.current_edge is None
    assert wps.wp1 == (0.0, 0.0) and wps.wp2 == pytest.approx((3.0, 0.0))


def test_robot_frame():
    # Robot at (1, 1) facing +y: a point 2 m north of it is 2 m straight ahead.
    assert to_robot_frame((1.0, 3.0), 1.0, 1.0, math.pi / 2) == pytest.approx((2.0, 0.0))
    assert to_robot_frame((0.0, 1.0), 1.0, 1.0, math.pi / 2) == pytest.approx((0.0, 1.0))
