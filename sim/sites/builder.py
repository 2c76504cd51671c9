"""Small helpers to write a static twin with `mujoco.MjSpec`: boxes, cylinders, ramps, stairs."""

from dataclasses import dataclass, field

import mujoco
import numpy as np

BOX = mujoco.mjtGeom.mjGEOM_BOX
CYLINDER = mujoco.mjtGeom.mjGEOM_CYLINDER
SPHERE = mujoco.mjtGeom.mjGEOM_SPHERE


def yaw_pitch_quat(yaw: float, pitch: float = 0.0) -> list[float]:
    """Quaternion (w, x, y, z) of R_z(yaw) @ R_y(pitch)."""
    qz = np.array([np.cos(yaw / 2), 0, 0, np.sin(yaw / 2)])
    qy = np.array([np.cos(pitch / 2), 0, np.sin(pitch / 2), 0])
    out = np.zeros(4)
    mujoco.mju_mulQuat(out, qz, qy)
    return out.tolist()


@dataclass
class Surface:
    """A ground material: colour and friction (sliding, torsional, rolling)."""

    rgba: tuple[float, float, float, float]
    friction: tuple[float, float, float] = (0.8, 0.02, 0.002)


@dataclass
class TwinBuilder:
    """Geoms of the twin get priority 1, so their friction (grass, gravel) is the one used in
    contacts with the robot instead of MuJoCo's default max of both geoms."""

    spec: mujoco.MjSpec = field(default_factory=mujoco.MjSpec)
    surfaces: dict[str, Surface] = field(default_factory=dict)
    count: int = 0

    def material(self, name: str, surface: Surface) -> None:
        self.surfaces[name] = surface
        self.spec.add_material(name=name, rgba=list(surface.rgba))

    def _name(self, name: str | None, kind: str) -> str:
        self.count += 1
        return name or f"{kind}_{self.count}"

    def box(self, center, half_size, material: str, yaw: float = 0.0, pitch: float = 0.0,
            name: str | None = None) -> None:
        """A box by its centre and half sizes, turned by yaw then pitched."""
        self.spec.worldbody.add_geom(
            name=self._name(name, material), type=BOX, pos=list(map(float, center)),
            size=list(map(float, half_size)), quat=yaw_pitch_quat(yaw, pitch),
            material=material, friction=list(self.surfaces[material].friction), priority=1)

    def slab(self, x0, x1, y0, y1, z_top, material: str, z_bottom: float = -0.2,
             name: str | None = None) -> None:
        """An axis-aligned block from z_bottom up to z_top over [x0, x1] x [y0, y1]."""
        self.box(((x0 + x1) / 2, (y0 + y1) / 2, (z_top + z_bottom) / 2),
                 ((x1 - x0) / 2, (y1 - y0) / 2, (z_top - z_bottom) / 2), material, name=name)

    def cylinder(self, x, y, z_bottom, height, radius, material: str,
                 name: str | None = None) -> None:
        self.spec.worldbody.add_geom(
            name=self._name(name, material), type=CYLINDER,
            pos=[float(x), float(y), float(z_bottom + height / 2)],
            size=[float(radius), float(height / 2), 0.0], material=material,
            friction=list(self.surfaces[material].friction), priority=1)

    def sphere(self, x, y, z, radius, material: str, group: int = 0) -> None:
        self.spec.worldbody.add_geom(name=self._name(None, material), type=SPHERE,
                                     pos=[float(x), float(y), float(z)],
                                     size=[float(radius), 0, 0], material=material, group=group)

    def ramp(self, start_xy, yaw: float, run: float, rise: float, width: float, z0: float,
             material: str, thickness: float = 0.3, name: str | None = None) -> None:
        """A slope whose top surface climbs `rise` over `run` metres from start_xy along yaw."""
        slope = np.arctan2(rise, run)
        length = np.hypot(run, rise)
        direction = np.array([np.cos(yaw), np.sin(yaw), 0.0])
        top_center = np.array([*start_xy, z0]) + direction * run / 2 + [0, 0, rise / 2]
        normal = np.array([-np.sin(slope) * direction[0], -np.sin(slope) * direction[1],
                           np.cos(slope)])
        center = top_center - normal * thickness / 2
        self.box(center, (length / 2, width / 2, thickness / 2), material, yaw=yaw,
                 pitch=-slope, name=name)

    def stairs(self, start_xy, yaw: float, steps: int, rise: float, tread: float, width: float,
               z0: float, material: str, name: str | None = None) -> None:
        """`steps` solid steps climbing along yaw from start_xy, each `rise` high."""
        direction = np.array([np.cos(yaw), np.sin(yaw)])
        for i in range(steps):
            c = np.asarray(start_xy) + direction * tread * (i + 0.5)
            top = z0 + rise * (i + 1)
            self.box((c[0], c[1], (top + z0 - 0.1) / 2), (tread / 2, width / 2,
                     (top - z0 + 0.1) / 2), material, yaw=yaw,
                     name=f"{name}_step{i}" if name else None)
