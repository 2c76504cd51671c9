import numpy as np
import pytest

from policies.observations import (
    HLC_SCAN_SHAPE,
    LLC_POINTS_PER_WHEEL,
    ScanHistory,
    hlc_base_scan_offsets,
    layout_metadata,
    llc_wheel_scan_offsets,
    to_map_frame,
    wheel_ring_offsets,
)


def test_wheel_rings():
    rings = wheel_ring_offsets()
    assert rings.shape == (52, 2) and LLC_POINTS_PER_WHEEL == 52
    radii = np.linalg.norm(rings, axis=1)
    np.testing.assert_allclose(radii[:6], 0.08)
    np.testing.assert_allclose(radii[-16:], 0.48)
    np.testing.assert_allclose(rings[0], [0.08, 0.0])  # each ring starts straight ahead
    np.testing.assert_allclose(rings[1], [0.04, 0.08 * np.sqrt(3) / 2])  # 60 degrees on
    wheels = np.array([[0.3, 0.2, -0.5], [0.3, -0.2, -0.5], [-0.3, 0.2, -0.5], [-0.3, -0.2, -0.5]])
    scan = llc_wheel_scan_offsets(wheels)
    assert scan.shape == (4, 52, 2)
    np.testing.assert_allclose(scan.mean(axis=1), wheels[:, :2], atol=1e-12)


def test_hlc_grid_reaches_3m_ahead_and_1p5m_elsewhere():
    grid = hlc_base_scan_offsets()
    assert HLC_SCAN_SHAPE == (31, 21) and grid.shape == (31 * 21, 2)
    assert grid[:, 0].min() == pytest.approx(-1.5) and grid[:, 0].max() == pytest.approx(3.0)
    assert grid[:, 1].min() == pytest.approx(-1.5) and grid[:, 1].max() == pytest.approx(1.5)
    rows = grid.reshape(*HLC_SCAN_SHAPE, 2)
    np.testing.assert_allclose(rows[0, 0], [-1.5, -1.5])  # back right first, row-major
    np.testing.assert_allclose(rows[1, 0] - rows[0, 0], [0.15, 0.0])
    np.testing.assert_allclose(rows[0, 1] - rows[0, 0], [0.0, 0.15])


def test_yaw_aligned_placement():
    # facing +y: 1 m ahead is +y in the map, 1 m to the left is -x
    np.testing.assert_allclose(to_map_frame(np.array([[1.0, 0.0], [0.0, 1.0]]), 5.0, 2.0,
                                            np.pi / 2), [[5.0, 3.0], [4.0, 2.0]], atol=1e-12)


def test_scan_history_newest_first():
    history = ScanHistory()
    first = history.push(np.full(3, 1.0))
    np.testing.assert_allclose(first, np.ones((3, 3)))  # filled with the first scan
    history.push(np.full(3, 2.0))
    stacked = history.push(np.full(3, 3.0))
    np.testing.assert_allclose(stacked[:, 0], [3.0, 2.0, 1.0])
    assert layout_metadata()["hlc_scan_shape"] == [31, 21]
