"""Geom meshes: sizes and closed, outward-wound surfaces; the static twin merged by colour;
ray picking against it."""

import mujoco
import numpy as np
import pytest

from frontend.meshes import (
    RayCaster,
    body_meshes,
    box,
    capsule,
    cylinder,
    ray_ground,
    sphere,
    static_meshes,
)
from tests.navsite import TINY_WORLD


def volume(verts: np.ndarray, faces: np.ndarray) -> float:
    """Signed volume by the divergence theorem: positive when faces wind outwards."""
    tri = verts[faces]
    return float(np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])).sum() / 6)


@pytest.mark.parametrize(("shape", "expected"), [
    (box(1.0, 2.0, 3.0), 8 * 1 * 2 * 3),
    (cylinder(1.0, 2.0, segments=64), np.pi * 1 * 4),
    (sphere(1.0, segments=64), 4 / 3 * np.pi),
    (capsule(0.5, 1.0, segments=64), np.pi * 0.25 * 2 + 4 / 3 * np.pi * 0.125),
])
def test_primitive_volumes(shape, expected):
    verts, faces = shape
    assert volume(verts, faces) == pytest.approx(expected, rel=0.02)


@pytest.fixture(scope="module")
def tiny():
    model = mujoco.MjModel.from_xml_string(TINY_WORLD)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def test_static_twin_is_merged_by_colour_and_placed(tiny):
    model, data = tiny
    meshes = static_meshes(model, data)
    colours = sorted(m.rgba for m in meshes)
    assert colours == sorted([(0.3, 0.3, 0.32, 1.0), (0.7, 0.35, 0.25, 1.0),
                              (0.2, 0.6, 0.2, 1.0)])
    brick = next(m for m in meshes if m.rgba == (0.7, 0.35, 0.25, 1.0))
    # house box (5 +- 2, 5 +- 2, 0..6) and the kiosk capsule along y at (15, 8, 2)
    lo, hi = brick.vertices.min(0), brick.vertices.max(0)
    assert lo == pytest.approx([3.0, 3.0, 0.0], abs=1e-5)
    assert hi == pytest.approx([15.5, 9.5, 6.0], abs=1e-5)
    assert body_meshes(model, [1], (0,))[1][0].vertices.max(0)[1] == pytest.approx(1.5, abs=1e-5)


def test_ray_picking_hits_roof_ground_or_nothing(tiny):
    caster = RayCaster(static_meshes(*tiny))
    roof = caster.cast((5.0, 5.0, 50.0), (0.0, 0.0, -1.0))
    assert roof == pytest.approx([5.0, 5.0, 6.0])
    ground = caster.cast((20.0, 0.0, 10.0), (0.0, 0.6, -0.8))
    assert ground == pytest.approx([20.0, 7.5, 0.0])
    assert caster.cast((0.0, 0.0, 10.0), (0.0, 0.0, 1.0)) is None
    assert ray_ground((1.0, 2.0, 4.0), (1.0, 0.0, -1.0)) == pytest.approx([5.0, 2.0, 0.0])
