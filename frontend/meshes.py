"""Triangle meshes from a compiled MuJoCo model, for the 3D view and for picking.

Each geom becomes vertices and faces by its type and size (planes, boxes, spheres, capsules,
ellipsoids, cylinders, height fields and meshes). Static geometry is placed in the world and
merged by colour, so the whole twin is a handful of meshes; robot and people geoms stay in
their body frames so that bodies can be moved by pose later.
"""

from collections import defaultdict
from dataclasses import dataclass

import mujoco
import numpy as np

SEGMENTS = 20  # around cylinders, capsules and spheres
INFINITE_PLANE_HALF = 200.0  # m, for planes declared with size 0 (infinite)
G = mujoco.mjtGeom


@dataclass
class Mesh:
    vertices: np.ndarray  # (V, 3) float32
    faces: np.ndarray  # (F, 3) uint32
    rgba: tuple[float, float, float, float]

    @property
    def rgb255(self) -> tuple[int, int, int]:
        return tuple(int(round(c * 255)) for c in self.rgba[:3])


# --- primitives in the geom frame ---------------------------------------------------------------


def box(hx: float, hy: float, hz: float) -> tuple[np.ndarray, np.ndarray]:
    """Four vertices per face, so that every face shades flat; faces wound outwards."""
    verts, faces = [], []
    for axis in range(3):
        u, v = (axis + 1) % 3, (axis + 2) % 3  # u x v points along +axis
        for sign in (-1.0, 1.0):
            base = len(verts)
            for cu, cv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = np.zeros(3)
                p[axis], p[u], p[v] = sign, cu, cv
                verts.append(p)
            quad = [(0, 1, 2), (0, 2, 3)] if sign > 0 else [(0, 2, 1), (0, 3, 2)]
            faces += [(base + a, base + b, base + c) for a, b, c in quad]
    return np.array(verts) * [hx, hy, hz], np.array(faces)


def sphere(radius: float, segments: int = SEGMENTS) -> tuple[np.ndarray, np.ndarray]:
    return _revolve(radius, -radius, radius, segments, lambda z: np.sqrt(
        np.maximum(radius**2 - z**2, 0.0)), rings=segments // 2)


def cylinder(radius: float, half: float, segments: int = SEGMENTS) -> tuple[np.ndarray,
                                                                             np.ndarray]:
    ring = _ring(radius, segments)
    bottom = np.c_[ring, np.full(segments, -half)]
    top = np.c_[ring, np.full(segments, half)]
    verts = np.vstack([bottom, top, [[0, 0, -half], [0, 0, half]]])
    i = np.arange(segments)
    j = (i + 1) % segments
    side = np.r_[np.c_[i, j, j + segments], np.c_[i, j + segments, i + segments]]
    cb, ct = 2 * segments, 2 * segments + 1
    caps = np.r_[np.c_[np.full(segments, cb), j, i],
                 np.c_[np.full(segments, ct), i + segments, j + segments]]
    return verts, np.r_[side, caps]


def capsule(radius: float, half: float, segments: int = SEGMENTS) -> tuple[np.ndarray,
                                                                            np.ndarray]:
    """A cylinder of half-length `half` with hemispherical ends."""
    def r_of(z: np.ndarray) -> np.ndarray:
        dz = np.maximum(np.abs(z) - half, 0.0)
        return np.sqrt(np.maximum(radius**2 - dz**2, 0.0))

    zs = np.r_[-half - radius * np.cos(np.linspace(0, np.pi / 2, segments // 4 + 1)),
               half + radius * np.sin(np.linspace(0, np.pi / 2, segments // 4 + 1))]
    return _revolve_at(zs, r_of(zs), segments)


def plane(hx: float, hy: float) -> tuple[np.ndarray, np.ndarray]:
    hx = hx or INFINITE_PLANE_HALF
    hy = hy or INFINITE_PLANE_HALF
    verts = np.array([[-hx, -hy, 0], [hx, -hy, 0], [hx, hy, 0], [-hx, hy, 0]], dtype=float)
    return verts, np.array([[0, 1, 2], [0, 2, 3]])


def _ring(radius: float, segments: int) -> np.ndarray:
    angles = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    return radius * np.c_[np.cos(angles), np.sin(angles)]


def _revolve(radius: float, z0: float, z1: float, segments: int, r_of, rings: int):
    zs = np.linspace(z0, z1, rings + 1)
    return _revolve_at(zs, r_of(zs), segments)


def _revolve_at(zs: np.ndarray, rs: np.ndarray, segments: int) -> tuple[np.ndarray, np.ndarray]:
    """A surface of revolution about z through the profile (rs[k], zs[k]), bottom to top."""
    unit = _ring(1.0, segments)
    verts = np.concatenate([np.c_[unit * r, np.full(segments, z)] for z, r in zip(
        zs, rs, strict=True)])
    faces = []
    i = np.arange(segments)
    j = (i + 1) % segments
    for k in range(len(zs) - 1):
        a, b = k * segments, (k + 1) * segments
        faces.append(np.c_[a + i, a + j, b + j])
        faces.append(np.c_[a + i, b + j, b + i])
    return verts, np.concatenate(faces)


def _hfield(model: mujoco.MjModel, hid: int) -> tuple[np.ndarray, np.ndarray]:
    nrow, ncol = int(model.hfield_nrow[hid]), int(model.hfield_ncol[hid])
    sx, sy, sz, base = model.hfield_size[hid]
    adr = int(model.hfield_adr[hid])
    heights = model.hfield_data[adr:adr + nrow * ncol].reshape(nrow, ncol) * sz
    gx, gy = np.meshgrid(np.linspace(-sx, sx, ncol), np.linspace(-sy, sy, nrow))
    verts = np.c_[gx.ravel(), gy.ravel(), heights.ravel()]
    r, c = np.meshgrid(np.arange(nrow - 1), np.arange(ncol - 1), indexing="ij")
    a = (r * ncol + c).ravel()
    faces = np.r_[np.c_[a, a + 1, a + ncol + 1], np.c_[a, a + ncol + 1, a + ncol]]
    return verts, faces


def geom_shape(model: mujoco.MjModel, gid: int) -> tuple[np.ndarray, np.ndarray] | None:
    """Vertices (geom frame) and faces of one geom; None for types that have no surface."""
    kind = int(model.geom_type[gid])
    size = model.geom_size[gid]
    if kind == G.mjGEOM_PLANE:
        return plane(size[0], size[1])
    if kind == G.mjGEOM_BOX:
        return box(*size)
    if kind == G.mjGEOM_SPHERE:
        return sphere(size[0])
    if kind == G.mjGEOM_ELLIPSOID:
        verts, faces = sphere(1.0)
        return verts * size, faces
    if kind == G.mjGEOM_CYLINDER:
        return cylinder(size[0], size[1])
    if kind == G.mjGEOM_CAPSULE:
        return capsule(size[0], size[1])
    if kind == G.mjGEOM_HFIELD:
        return _hfield(model, int(model.geom_dataid[gid]))
    if kind == G.mjGEOM_MESH:
        mid = int(model.geom_dataid[gid])
        va, vn = int(model.mesh_vertadr[mid]), int(model.mesh_vertnum[mid])
        fa, fn = int(model.mesh_faceadr[mid]), int(model.mesh_facenum[mid])
        return model.mesh_vert[va:va + vn].astype(float), model.mesh_face[fa:fa + fn].copy()
    return None


def geom_rgba(model: mujoco.MjModel, gid: int) -> tuple[float, float, float, float]:
    mat = int(model.geom_matid[gid])
    rgba = model.mat_rgba[mat] if mat >= 0 else model.geom_rgba[gid]
    return tuple(round(float(c), 3) for c in rgba)


# --- placing and merging ----------------------------------------------------------------------


def _transform(verts: np.ndarray, pos: np.ndarray, rot: np.ndarray) -> np.ndarray:
    return verts @ rot.T + pos


def _quat_to_mat(quat: np.ndarray) -> np.ndarray:
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, quat)
    return mat.reshape(3, 3)


def static_meshes(model: mujoco.MjModel, data: mujoco.MjData, group: int = 0) -> list[Mesh]:
    """The world-fixed geoms of a group, in world coordinates, merged by colour."""
    parts: dict[tuple, list[tuple[np.ndarray, np.ndarray]]] = defaultdict(list)
    for gid in range(model.ngeom):
        if model.geom_group[gid] != group or model.body_weldid[model.geom_bodyid[gid]] != 0:
            continue
        rgba = geom_rgba(model, gid)
        shape = geom_shape(model, gid)
        if shape is None or rgba[3] == 0:
            continue
        verts, faces = shape
        parts[rgba].append((_transform(verts, data.geom_xpos[gid],
                                       data.geom_xmat[gid].reshape(3, 3)), faces))
    return [_merge(parts[rgba], rgba) for rgba in sorted(parts)]


def body_meshes(model: mujoco.MjModel, body_ids: list[int],
                groups: tuple[int, ...]) -> dict[int, list[Mesh]]:
    """Meshes of the geoms of each body in its own frame, merged by colour per body."""
    out: dict[int, list[Mesh]] = {}
    for body in body_ids:
        parts: dict[tuple, list] = defaultdict(list)
        for gid in np.flatnonzero(model.geom_bodyid == body):
            if int(model.geom_group[gid]) not in groups:
                continue
            shape = geom_shape(model, int(gid))
            if shape is None:
                continue
            verts, faces = shape
            rot = _quat_to_mat(model.geom_quat[gid])
            parts[geom_rgba(model, int(gid))].append(
                (_transform(verts, model.geom_pos[gid], rot), faces))
        if parts:
            out[body] = [_merge(parts[rgba], rgba) for rgba in sorted(parts)]
    return out


def _merge(pieces: list[tuple[np.ndarray, np.ndarray]], rgba: tuple) -> Mesh:
    verts, faces, offset = [], [], 0
    for v, f in pieces:
        verts.append(v)
        faces.append(f + offset)
        offset += len(v)
    return Mesh(np.concatenate(verts).astype(np.float32),
                np.concatenate(faces).astype(np.uint32), rgba)


# --- picking ------------------------------------------------------------------------------------


class RayCaster:
    """First hit of a ray on a set of triangles (Moller-Trumbore, vectorized)."""

    def __init__(self, meshes: list[Mesh]):
        tris = [m.vertices[m.faces] for m in meshes if len(m.faces)]
        self.tris = np.concatenate(tris).astype(float) if tris else np.zeros((0, 3, 3))
        self.v0 = self.tris[:, 0]
        self.e1 = self.tris[:, 1] - self.v0
        self.e2 = self.tris[:, 2] - self.v0

    def cast(self, origin, direction) -> np.ndarray | None:
        """The nearest hit point in front of the origin, or None."""
        o = np.asarray(origin, dtype=float)
        d = np.asarray(direction, dtype=float)
        d = d / np.linalg.norm(d)
        p = np.cross(d, self.e2)
        det = np.einsum("ij,ij->i", self.e1, p)
        ok = np.abs(det) > 1e-12
        inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
        s = o - self.v0
        u = np.einsum("ij,ij->i", s, p) * inv
        q = np.cross(s, self.e1)
        v = (q @ d) * inv
        t = np.einsum("ij,ij->i", self.e2, q) * inv
        hit = ok & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 1e-9)
        if not hit.any():
            return None
        return o + d * t[hit].min()


def ray_ground(origin, direction, z: float = 0.0) -> np.ndarray | None:
    """Hit of a ray on the horizontal plane at height z (a fallback when nothing is hit)."""
    o = np.asarray(origin, dtype=float)
    d = np.asarray(direction, dtype=float)
    if abs(d[2]) < 1e-9:
        return None
    t = (z - o[2]) / d[2]
    return o + t * d if t > 0 else None
