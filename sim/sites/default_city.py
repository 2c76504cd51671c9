"""The default site: a 220 m x 160 m city quarter modelled on an urban delivery area.

A 4 x 3 grid of blocks (45 m x 43 m) separated by 10 m streets. Every block carries a raised
sidewalk (curbs 6-15 cm) around its buildings. Special blocks hold what the robot must master:
a plaza (fountain, benches, planters, bollards, grass and gravel beds), a terrace with stairs
(6 x 16.7 cm) and a 15 deg ramp, a post-office podium with stairs (5 x 17 cm) and an 18 deg
ramp, a 30 m x 2.5 m covered arcade (degenerate for LiDAR), a hill park with 10 deg and 20 deg
slopes, a yard with a 50 cm loading dock and a 20 cm step, and a door-width gate (0.77 m).

Seeded and deterministic: `python -m sim.sites.default_city [MAPS_DIR]` writes site.toml,
world.xml and graph.geojson into MAPS_DIR/default (the committed files).
"""

import sys
from pathlib import Path

import mujoco
import numpy as np

from sim.robot.constants import GROUP_CANOPY
from sim.sites.builder import Surface, TwinBuilder
from sim.sites.nav_graph import NavGraphBuilder

SEED = 7
COLS = ((-105.0, -60.0), (-50.0, -5.0), (5.0, 50.0), (60.0, 105.0))
ROWS = ((-75.0, -32.0), (-22.0, 22.0), (32.0, 75.0))
BOUNDS = (-110.0, 110.0, -80.0, 80.0)
SIDEWALK = 4.0
PATH_OFFSET = 2.0  # graph runs along the middle of the sidewalk
ROBOT_WIDTH = 0.57  # wheel to wheel, from sim/robot
GATE_WIDTH = ROBOT_WIDTH + 0.2
CAR_OCCUPANCY = 0.6  # share of the kerbside parking slots taken

SURFACES = {
    "asphalt": Surface((0.22, 0.23, 0.25, 1), (0.9, 0.02, 0.002)),
    "sidewalk": Surface((0.62, 0.62, 0.6, 1), (0.8, 0.02, 0.002)),
    "paving": Surface((0.7, 0.66, 0.58, 1), (0.8, 0.02, 0.002)),
    "grass": Surface((0.3, 0.55, 0.25, 1), (0.45, 0.02, 0.004)),
    "gravel": Surface((0.66, 0.6, 0.48, 1), (0.55, 0.02, 0.004)),
    "concrete": Surface((0.55, 0.55, 0.55, 1)),
    "stone": Surface((0.5, 0.47, 0.43, 1)),
    "metal": Surface((0.3, 0.3, 0.32, 1), (0.6, 0.02, 0.002)),
    "wood": Surface((0.5, 0.35, 0.2, 1)),
    "foliage": Surface((0.2, 0.45, 0.2, 1)),
    "water": Surface((0.3, 0.5, 0.75, 1)),
    **{f"car{i}": Surface(c, (0.6, 0.02, 0.002)) for i, c in enumerate(
        [(0.7, 0.1, 0.1, 1), (0.15, 0.2, 0.45, 1), (0.85, 0.85, 0.85, 1), (0.1, 0.1, 0.1, 1)])},
    **{f"facade{i}": Surface(c) for i, c in enumerate(
        [(0.82, 0.76, 0.65, 1), (0.7, 0.72, 0.75, 1), (0.78, 0.62, 0.52, 1),
         (0.9, 0.88, 0.82, 1), (0.6, 0.55, 0.5, 1)])},
}


class City:
    """Builds the twin and its navigation graph side by side, so that they agree."""

    def __init__(self, seed: int = SEED):
        self.rng = np.random.default_rng(seed)
        self.twin = TwinBuilder()
        for name, surface in SURFACES.items():
            self.twin.material(name, surface)
        self.graph = NavGraphBuilder(name="default")
        self.rings: dict[tuple[int, int], dict[str, int]] = {}
        self.curbs: dict[tuple[int, int], float] = {}

    # --- generic pieces -------------------------------------------------------------------
    def facade(self) -> str:
        return f"facade{self.rng.integers(0, 5)}"

    def building(self, x0, x1, y0, y1, z0, split_axis: int = 0) -> None:
        """A building as 2-3 volumes with varied setbacks and heights (facade relief)."""
        parts = int(self.rng.integers(2, 4))
        edges = np.linspace(x0 if split_axis == 0 else y0, x1 if split_axis == 0 else y1,
                            parts + 1)
        for a, b in zip(edges, edges[1:], strict=False):
            inset = float(self.rng.choice([0.0, 0.6, 1.2]))
            height = float(self.rng.uniform(10.0, 25.0))
            if split_axis == 0:
                box = (a, b, y0 + inset, y1 - inset)
            else:
                box = (x0 + inset, x1 - inset, a, b)
            self.twin.slab(*box, z0 + height, self.facade(), z_bottom=z0 - 0.1)

    def block_base(self, ci: int, ri: int) -> tuple[float, float, float, float, float]:
        (x0, x1), (y0, y1) = COLS[ci], ROWS[ri]
        curb = float(self.rng.choice([0.06, 0.08, 0.1, 0.12, 0.15]))
        self.curbs[(ci, ri)] = curb
        self.twin.slab(x0, x1, y0, y1, curb, "sidewalk", z_bottom=-0.1,
                       name=f"block_{ci}_{ri}")
        self.street_furniture(x0, x1, y0, y1, curb)
        return x0, x1, y0, y1, curb

    def street_furniture(self, x0, x1, y0, y1, z0) -> None:
        """What lines a real street, clear of the corners where the crossings are: lamp posts
        and trees 0.6 m in from the curb (alternating every 7.5 m) and cars parked at the curb.
        It also gives the LiDAR something to hold on to along flat facades."""
        t = self.twin
        for along, fixed, horizontal in ((np.arange(x0 + 7.5, x1 - 5.0, 7.5), (y0, y1), True),
                                         (np.arange(y0 + 7.5, y1 - 5.0, 7.5), (x0, x1), False)):
            for k, a in enumerate(along):
                for edge, inward in ((fixed[0], 1.0), (fixed[1], -1.0)):
                    b = edge + inward * 0.6
                    x, y = (a, b) if horizontal else (b, a)
                    if k % 2 == 0:
                        t.cylinder(x, y, z0, 5.0, 0.08, "metal")
                    else:
                        t.cylinder(x, y, z0, 3.0, 0.15, "wood")
                        t.sphere(x, y, z0 + 4.2, 1.2, "foliage", group=GROUP_CANOPY)
            for edge, outward in ((fixed[0], -1.0), (fixed[1], 1.0)):
                for a in np.arange(along[0] if len(along) else 0, along[-1] if len(along) else 0,
                                   6.5):
                    if self.rng.random() > CAR_OCCUPANCY:
                        continue
                    b = edge + outward * 1.2
                    cx, cy = (a, b) if horizontal else (b, a)
                    t.box((cx, cy, 0.75), (2.25, 0.9, 0.75) if horizontal else (0.9, 2.25, 0.75),
                          f"car{self.rng.integers(0, 4)}")

    def ring(self, ci: int, ri: int, goal_side: str | None = None, goal_name: str = "",
             extra: dict[str, list[tuple[float, float, dict]]] | None = None) -> dict[str, int]:
        """Nodes around the block's sidewalk (corners and side midpoints), chained both ways.

        `extra` inserts nodes after a named ring node (e.g. the gate after "E").
        """
        (x0, x1), (y0, y1) = COLS[ci], ROWS[ri]
        p = PATH_OFFSET
        xm, ym = (x0 + x1) / 2, (y0 + y1) / 2
        spots = {"SW": (x0 + p, y0 + p), "S": (xm, y0 + p), "SE": (x1 - p, y0 + p),
                 "E": (x1 - p, ym), "NE": (x1 - p, y1 - p), "N": (xm, y1 - p),
                 "NW": (x0 + p, y1 - p), "W": (x0 + p, ym)}
        ids: dict[str, int] = {}
        order: list[int] = []
        for key, (x, y) in spots.items():
            if key == goal_side:
                ids[key] = self.graph.goal(x, y, goal_name, surface="sidewalk")
            else:
                ids[key] = self.graph.node(x, y, surface="sidewalk")
            order.append(ids[key])
            for ex, ey, meta in (extra or {}).get(key, []):
                order.append(self.graph.node(ex, ey, **meta))
        self.graph.chain(order, closed=True, surface="sidewalk")
        self.rings[(ci, ri)] = ids
        return ids

    def crossings(self) -> None:
        """Zebra crossings between neighbouring blocks' corners (down a curb and up one)."""
        for (ci, ri), ids in self.rings.items():
            if (ci + 1, ri) in self.rings:
                right = self.rings[(ci + 1, ri)]
                self.graph.connect(ids["SE"], right["SW"], surface="crossing")
                self.graph.connect(ids["NE"], right["NW"], surface="crossing")
            if (ci, ri + 1) in self.rings:
                up = self.rings[(ci, ri + 1)]
                self.graph.connect(ids["NW"], up["SW"], surface="crossing")
                self.graph.connect(ids["NE"], up["SE"], surface="crossing")

    # --- the blocks ---------------------------------------------------------------------
    def plain_block(self, ci: int, ri: int, goal_side: str, name: str) -> None:
        x0, x1, y0, y1, z = self.block_base(ci, ri)
        s = SIDEWALK
        self.building(x0 + s, x1 - s, y0 + s, y1 - s, z, split_axis=int(self.rng.integers(2)))
        self.ring(ci, ri, goal_side, name)

    def plaza(self, ci: int, ri: int) -> None:
        (x0, x1), (y0, y1) = COLS[ci], ROWS[ri]
        curb = 0.1
        self.curbs[(ci, ri)] = curb
        t, g = self.twin, self.graph
        t.slab(x0, x1, y0, y1, curb, "paving", z_bottom=-0.1, name="plaza")
        self.street_furniture(x0, x1, y0, y1, curb)
        cx = (x0 + x1) / 2
        t.cylinder(cx, 0.0, curb, 0.6, 3.0, "stone", name="fountain")
        t.cylinder(cx, 0.0, curb + 0.6, 0.05, 2.7, "water")
        t.slab(-46, -36, 8, 18, curb + 0.02, "grass", z_bottom=curb - 0.05, name="plaza_grass")
        t.slab(-19, -9, -18, -8, curb + 0.03, "gravel", z_bottom=curb - 0.05,
               name="plaza_gravel")
        for bx, by in ((-34, 10.5), (-21, 10), (-34, -10.5), (-22, -15)):
            t.box((bx, by, curb + 0.225), (0.9, 0.25, 0.225), "wood")
        for px, py in ((-44, -16), (-11, 16), (-44, -2)):
            t.slab(px - 0.6, px + 0.6, py - 0.6, py + 0.6, curb + 0.6, "concrete",
                   z_bottom=curb)
            t.sphere(px, py, curb + 0.9, 0.5, "foliage")
        for bx in np.arange(-40.0, -30.0, 1.5):
            t.cylinder(bx, y0 + 0.8, curb, 0.9, 0.1, "metal")
        for tx, ty in ((-44, 6), (-11, -4)):
            t.cylinder(tx, ty, curb, 3.0, 0.15, "wood")
            t.sphere(tx, ty, curb + 4.0, 1.5, "foliage", group=GROUP_CANOPY)
        ring = self.ring(ci, ri)
        fn = g.goal(cx, 5.5, "Plaza fountain", surface="paving")
        fs = g.node(cx, -5.5, surface="paving")
        fw = g.node(cx - 6.0, 0.0, surface="paving")
        fe = g.node(cx + 6.0, 0.0, surface="paving")
        g.chain([fn, fw, fs, fe], closed=True, surface="paving")
        for a, b in ((ring["W"], fw), (ring["E"], fe), (ring["N"], fn), (ring["S"], fs)):
            g.connect(a, b, surface="paving")
        lawn = g.goal(-41.0, 13.0, "Plaza lawn", surface="grass")
        g.connect(lawn, ring["NW"], surface="grass")
        g.connect(lawn, fn, surface="grass")
        bed = g.goal(-14.0, -13.0, "Plaza gravel bed", surface="gravel")
        g.connect(bed, ring["SE"], surface="gravel")
        g.connect(bed, fs, surface="gravel")

    def terrace(self, ci: int, ri: int) -> None:
        """A 1 m terrace reached by 6 stairs of 16.7 cm and a 15 deg ramp beside them."""
        x0, x1, y0, y1, z = self.block_base(ci, ri)
        t = self.twin
        self.building(30.0, x1 - SIDEWALK, y0 + SIDEWALK, y1 - SIDEWALK, z, split_axis=1)
        top = z + 1.0
        t.slab(14.0, 28.0, -12.0, 12.0, top, "stone", z_bottom=z - 0.05, name="terrace")
        t.stairs((12.2, -4.5), 0.0, 6, 1.0 / 6, 0.3, 3.0, z, "stone", name="terrace_stairs")
        run = 1.0 / np.tan(np.radians(15.0))
        t.ramp((14.0 - run, 3.5), 0.0, run, 1.0, 3.0, z, "concrete", name="terrace_ramp")
        ring = self.ring(ci, ri)
        self.stairs_and_ramp_paths(ring["W"], ((11.4, -4.5), (15.0, -4.5)),
                                   ((9.6, 3.5), (15.0, 3.5)), (21.0, 0.0), "Terrace cafe",
                                   riser=round(1.0 / 6, 3), slope_deg=15.0)

    def stairs_and_ramp_paths(self, entry: int, stairs, ramp, goal_xy, goal_name: str,
                              riser: float, slope_deg: float) -> None:
        """Two ways up from a sidewalk node to a goal: (bottom, top) of stairs and of a ramp."""
        g = self.graph
        sb, st = g.node(*stairs[0], surface="sidewalk"), g.node(*stairs[1], surface="stone")
        rb, rt = g.node(*ramp[0], surface="sidewalk"), g.node(*ramp[1], surface="stone")
        goal = g.goal(*goal_xy, goal_name, surface="stone")
        g.connect(entry, sb, surface="sidewalk")
        g.connect(entry, rb, surface="sidewalk")
        g.connect(sb, st, surface="stairs", step_height_m=riser)
        g.connect(rb, rt, surface="ramp", slope_deg=slope_deg)
        g.connect(st, goal, surface="stone")
        g.connect(rt, goal, surface="stone")

    def podium(self, ci: int, ri: int) -> None:
        """A post office on a 0.85 m podium: 5 stairs of 17 cm and an 18 deg ramp."""
        x0, x1, y0, y1, z = self.block_base(ci, ri)
        t = self.twin
        self.building(x0 + SIDEWALK, x1 - SIDEWALK, y0 + SIDEWALK, -45.0, z)
        top = z + 0.85
        t.slab(-40.0, -15.0, -45.0, -40.0, top, "stone", z_bottom=z - 0.05, name="podium")
        t.stairs((-30.0, -38.5), -np.pi / 2, 5, 0.17, 0.3, 3.0, z, "stone",
                 name="podium_stairs")
        run = 0.85 / np.tan(np.radians(18.0))
        t.ramp((-22.5, -40.0 + run), -np.pi / 2, run, 0.85, 3.0, z, "concrete",
               name="podium_ramp")
        ring = self.ring(ci, ri)
        self.stairs_and_ramp_paths(ring["N"], ((-30.0, -37.6), (-30.0, -41.5)),
                                   ((-22.5, -36.6), (-22.5, -41.5)), (-27.5, -43.0),
                                   "Post office", riser=0.17, slope_deg=18.0)

    def arcade(self, ci: int, ri: int) -> None:
        """A 30 m long, 2.5 m wide covered passage between smooth walls."""
        x0, x1, y0, y1, z = self.block_base(ci, ri)
        t, g = self.twin, self.graph
        ym, half = (y0 + y1) / 2, 1.25
        xa, xb = 12.5, 42.5
        for ya, yb in ((ym + half, y1 - SIDEWALK), (y0 + SIDEWALK, ym - half)):
            t.slab(xa, xb, ya, yb, z + 14.0, "facade3", z_bottom=z - 0.1)
        t.slab(xa, xb, ym - half, ym + half, z + 4.4, "concrete", z_bottom=z + 4.0,
               name="arcade_roof")
        ring = self.ring(ci, ri)
        west = g.node(xa - 2.0, ym, surface="sidewalk")
        middle = g.goal((xa + xb) / 2, ym, "Arcade", surface="arcade")
        east = g.node(xb + 2.0, ym, surface="sidewalk")
        g.chain([ring["W"], west, middle, east, ring["E"]], surface="arcade")

    def hill_park(self, ci: int, ri: int) -> None:
        """A 1.2 m lawn mound with a 10 deg ramp on the west and a 20 deg slope on the east."""
        x0, x1, y0, y1, z = self.block_base(ci, ri)
        t, g = self.twin, self.graph
        top = z + 1.2
        t.slab(75.0, 95.0, -10.0, 10.0, top, "grass", z_bottom=z - 0.05, name="hill")
        west_run = 1.2 / np.tan(np.radians(10.0))
        east_run = 1.2 / np.tan(np.radians(20.0))
        t.ramp((75.0 - west_run, 0.0), 0.0, west_run, 1.2, 3.0, z, "grass", name="hill_10deg")
        t.ramp((95.0 + east_run, 0.0), np.pi, east_run, 1.2, 3.0, z, "grass",
               name="hill_20deg")
        for ty in (6.0, -6.0):
            t.cylinder(85.0, ty, top, 3.0, 0.15, "wood")
            t.sphere(85.0, ty, top + 4.0, 1.6, "foliage", group=GROUP_CANOPY)
        ring = self.ring(ci, ri)
        wb = g.node(75.0 - west_run - 1.0, 0.0, surface="sidewalk")
        wt = g.node(76.5, 0.0, surface="grass")
        park = g.goal(85.0, 0.0, "Hill park", surface="grass")
        et = g.node(93.5, 0.0, surface="grass")
        eb = g.node(95.0 + east_run + 1.0, 0.0, surface="sidewalk")
        g.connect(ring["W"], wb, surface="sidewalk")
        g.connect(wb, wt, surface="ramp", slope_deg=10.0)
        g.chain([wt, park, et], surface="grass")
        g.connect(et, eb, surface="ramp", slope_deg=20.0)
        g.connect(eb, ring["E"], surface="sidewalk")

    def dock_yard(self, ci: int, ri: int) -> None:
        """A gravel yard with a 50 cm loading dock and a 20 cm step platform."""
        x0, x1, y0, y1, z = self.block_base(ci, ri)
        t, g = self.twin, self.graph
        self.building(x0 + SIDEWALK, x1 - SIDEWALK, 50.0, y1 - SIDEWALK, z)
        t.slab(66.0, 99.0, 37.0, 43.5, z + 0.02, "gravel", z_bottom=z - 0.05, name="yard")
        t.slab(70.0, 85.0, 44.0, 50.0, z + 0.5, "concrete", z_bottom=z - 0.05,
               name="dock_50cm")
        t.slab(88.0, 96.0, 44.0, 50.0, z + 0.2, "concrete", z_bottom=z - 0.05,
               name="step_20cm")
        ring = self.ring(ci, ri)
        yw = g.node(77.5, 40.0, surface="gravel")
        dock = g.goal(77.5, 47.0, "Loading dock", surface="concrete")
        ye = g.node(92.0, 40.0, surface="gravel")
        step = g.node(92.0, 47.0, surface="concrete")
        g.connect(ring["S"], yw, surface="gravel")
        g.connect(yw, dock, surface="step", step_height_m=0.5)
        g.connect(yw, ye, surface="gravel")
        g.connect(ye, step, surface="step", step_height_m=0.2)
        g.connect(ye, ring["SE"], surface="gravel")

    def gated_block(self, ci: int, ri: int) -> None:
        """A courtyard gate across the east sidewalk, one robot width + 20 cm wide."""
        x0, x1, y0, y1, z = self.block_base(ci, ri)
        s = SIDEWALK
        self.building(x0 + s, x1 - s, y0 + s, y1 - s, z)
        xc, yg, half = x1 - PATH_OFFSET, 10.0, GATE_WIDTH / 2
        for a, b in ((x1 - s, xc - half), (xc + half, x1)):
            self.twin.slab(a, b, yg - 0.1, yg + 0.1, z + 2.0, "metal", z_bottom=z,
                           name=f"gate_wall_{'w' if a < xc else 'e'}")
        extra = {"E": [(xc, yg - 3.0, {"surface": "sidewalk"}),
                       (xc, yg, {"surface": "gate", "goal": True, "name": "Courtyard gate",
                                 "width_m": round(GATE_WIDTH, 2)}),
                       (xc, yg + 3.0, {"surface": "sidewalk"})]}
        self.ring(ci, ri, "W", "School", extra=extra)

    def build(self) -> None:
        x0, x1, y0, y1 = BOUNDS
        self.twin.spec.worldbody.add_light(pos=[0, 0, 80], dir=[0.3, 0.2, -1],
                                         type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL)
        self.twin.slab(x0, x1, y0, y1, 0.0, "asphalt", z_bottom=-0.3, name="ground")
        self.plain_block(0, 0, "N", "Bakery")
        self.podium(1, 0)
        self.arcade(2, 0)
        self.plain_block(3, 0, "W", "Pharmacy")
        self.gated_block(0, 1)
        self.plaza(1, 1)
        self.terrace(2, 1)
        self.hill_park(3, 1)
        self.plain_block(0, 2, "E", "Library")
        self.plain_block(1, 2, "S", "Grocery")
        self.plain_block(2, 2, "N", "Bike shop")
        self.dock_yard(3, 2)
        self.crossings()


PEDESTRIANS = [  # name, speed, loop, waypoints
    ("plaza_stroller", 1.0, True, [(-48, -20), (-7, -20), (-7, 20), (-48, 20)]),
    ("arcade_walker", 1.3, False, [(7, -53.5), (48, -53.5)]),
    ("street_crosser", 1.4, False, [(0, -60), (0, 60)]),
    ("gate_visitor", 0.8, False, [(-62, -20), (-62, 20)]),
    ("jogger", 1.5, True, [(-52, -28), (52, -28), (52, 28), (-52, 28)]),
    ("terrace_neighbour", 1.1, False, [(7, 20), (48, 20)]),
    ("dog_walker", 0.6, False, [(-103, -34), (-62, -34)]),
    ("shopper", 0.9, False, [(7, 34), (48, 34)]),
]
SPAWN = (-15.0, 0.0, 0.0)


def site_toml() -> str:
    x0, x1, y0, y1 = BOUNDS
    peds = "\n".join(
        f'\n[[pedestrians]]\nname = "{n}"\nspeed = {v}\nloop = {str(loop).lower()}\n'
        f"waypoints = [{', '.join(f'[{x:.1f}, {y:.1f}]' for x, y in pts)}]"
        for n, v, loop, pts in PEDESTRIANS)
    return f"""# Generated by sim/sites/default_city.py (seed {SEED}); regenerate rather than edit.
[site]
name = "default"
description = "City quarter modelled on an urban delivery area (Glattpark-like), 220 m x 160 m"

[origin]
lat = 47.41250
lon = 8.56250
alt = 432.0

[bounds]
x_min = {x0}
x_max = {x1}
y_min = {y0}
y_max = {y1}

[spawn]
x = {SPAWN[0]}
y = {SPAWN[1]}
yaw = {SPAWN[2]}

[files]
world = "world.xml"
graph = "graph.geojson"
prescan = "prescan.ply"
{peds}
"""


def generate(maps_dir: Path) -> Path:
    """Write the default site into maps_dir/default and return that folder."""
    folder = maps_dir / "default"
    folder.mkdir(parents=True, exist_ok=True)
    city = City()
    city.build()
    city.twin.spec.modelname = "default_city"
    city.twin.spec.compiler.degree = False
    (folder / "world.xml").write_text(city.twin.spec.to_xml())
    city.graph.write(folder / "graph.geojson")
    (folder / "site.toml").write_text(site_toml())
    return folder


if __name__ == "__main__":
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parents[2] / "maps"
    print(generate(root))  # noqa: T201

