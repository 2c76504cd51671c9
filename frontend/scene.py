"""The 3D scene: the twin, the robot and people, the graph, goals and the route.

Built once from the composed MuJoCo model; every layer keeps its handles and is updated by
assignment (`update_bodies`, `show_graph`, `show_route`, `show_goals`).
Scene paths: /twin/*, /robot/<body>, /people/<body>, /graph/{nodes,two_way,one_way,closed},
/graph/labels/<id>, /route, /goals/*.
"""

import mujoco
import numpy as np
import viser

from app.autonomy.graph import NavGraph
from frontend.meshes import (
    RayCaster,
    body_meshes,
    cylinder,
    ray_ground,
    sphere,
    static_meshes,
)
from sim.robot.constants import GROUP_CANOPY, GROUP_WORLD

NODE_RADIUS = 0.8  # m: nodes must read at city scale
NODE_LIFT = 0.85  # m: centre height, the spheres stand on the ground
EDGE_LIFT = 0.4
LINE_PX = 3.0  # edges and route are drawn in screen pixels, legible at any zoom
COLOURS = {"node": (40, 110, 230), "goal": (245, 140, 20), "selected": (250, 220, 30),
           "two_way": (60, 140, 255), "one_way": (150, 80, 230), "closed": (225, 40, 40),
           "route": (30, 200, 90), "goal_marker": (235, 50, 130)}
ROBOT_GROUPS = (1, 2)  # collision geoms (the body shapes) and visual-only extras
PEOPLE_GROUP = 3


class DashboardScene:
    def __init__(self, server: viser.ViserServer, model: mujoco.MjModel, data: mujoco.MjData,
                 robot_root: str = "base", environment_map: bool = True):
        """`environment_map=False` lights the scene with the default lights only (much
        cheaper for software renderers, e.g. headless browsers without a GPU)."""
        self.server = server
        scene = server.scene
        scene.set_up_direction("+z")
        scene.configure_environment_map("city" if environment_map else None,
                                        environment_intensity=0.35)
        scene.configure_default_lights(enabled=True, cast_shadow=False)
        self.twin = static_meshes(model, data, group=GROUP_WORLD)
        self.caster = RayCaster(self.twin)  # clicks go through the tree crowns to the ground
        canopies = static_meshes(model, data, group=GROUP_CANOPY)
        for i, mesh in enumerate(self.twin + canopies):
            scene.add_mesh_simple(f"/twin/{i}", mesh.vertices, mesh.faces, color=mesh.rgb255,
                                  opacity=None if mesh.rgba[3] >= 1 else mesh.rgba[3],
                                  flat_shading=True, side="double")
        self.bodies: dict[int, viser.FrameHandle] = {}
        self._add_bodies(model, data, robot_root)
        self._z_cache: dict[tuple[float, float], float] = {}
        self._graph_handles: list = []
        self._labels: dict[int, viser.LabelHandle] = {}
        self._nodes: viser.BatchedMeshHandle | None = None
        self._node_ids: list[int] = []
        self._route: viser.LineSegmentsHandle | None = None
        self._goal_handles: list = []
        self._sphere = sphere(NODE_RADIUS, segments=10)

    # --- bodies ---------------------------------------------------------------------------------

    def _add_bodies(self, model: mujoco.MjModel, data: mujoco.MjData, robot_root: str) -> None:
        root = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, robot_root)
        robot = [b for b in range(1, model.nbody) if root >= 0 and model.body_rootid[b] == root]
        people = [b for b in range(1, model.nbody) if b not in robot and np.any(
            model.geom_group[model.geom_bodyid == b] == PEOPLE_GROUP)]
        meshes = body_meshes(model, robot, ROBOT_GROUPS)
        meshes.update(body_meshes(model, people, (PEOPLE_GROUP,)))
        for body, parts in meshes.items():
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, body) or f"body{body}"
            folder = "robot" if body in robot else "people"
            frame = self.server.scene.add_frame(f"/{folder}/{name}", show_axes=False)
            for k, mesh in enumerate(parts):
                self.server.scene.add_mesh_simple(f"/{folder}/{name}/{k}", mesh.vertices,
                                                  mesh.faces, color=mesh.rgb255)
            self.bodies[body] = frame
        if root >= 0:
            self.server.scene.add_label(f"/robot/{robot_root}/label", "robot",
                                        position=(0, 0, 0.6), anchor="bottom-center")
        self.update_bodies(data)

    def update_bodies(self, data: mujoco.MjData) -> None:
        """Place the robot and people bodies from a simulation state (live updates)."""
        with self.server.atomic():
            for body, frame in self.bodies.items():
                frame.position = data.xpos[body]
                frame.wxyz = data.xquat[body]

    # --- picking --------------------------------------------------------------------------------

    def pick(self, origin, direction) -> np.ndarray | None:
        """Where a view ray meets the twin (or the ground plane z = 0 where it meets nothing)."""
        hit = self.caster.cast(origin, direction)
        return hit if hit is not None else ray_ground(origin, direction)

    def ground_z(self, x: float, y: float) -> float:
        key = (round(x, 2), round(y, 2))
        if key not in self._z_cache:
            hit = self.caster.cast((x, y, 500.0), (0.0, 0.0, -1.0))
            self._z_cache[key] = float(hit[2]) if hit is not None else 0.0
        return self._z_cache[key]

    def node_positions(self, graph: NavGraph, ids: list[int]) -> np.ndarray:
        return np.array([(graph.nodes[i].x, graph.nodes[i].y,
                          self.ground_z(graph.nodes[i].x, graph.nodes[i].y)) for i in ids],
                        dtype=float).reshape(-1, 3)

    def nearest_node_on_ray(self, graph: NavGraph, origin, direction,
                            radius: float = 2.5 * NODE_RADIUS) -> int | None:
        """The node whose sphere (enlarged to `radius`) the ray passes closest to, if any."""
        if not self._node_ids:
            return None
        centres = self.node_positions(graph, self._node_ids) + [0, 0, NODE_LIFT]
        o = np.asarray(origin, dtype=float)
        d = np.asarray(direction, dtype=float) / np.linalg.norm(direction)
        rel = centres - o
        along = rel @ d
        off = np.linalg.norm(rel - np.outer(along, d), axis=1)
        off[along <= 0] = np.inf
        k = int(np.argmin(off))
        return self._node_ids[k] if off[k] <= radius else None

    # --- graph ----------------------------------------------------------------------------------

    def show_graph(self, graph: NavGraph, closed: frozenset[int] = frozenset(),
                   selected: tuple[int, ...] = ()) -> None:
        """Redraw nodes, edges (two-way lines, one-way arrows, closed in red) and goal labels."""
        scene = self.server.scene
        ids = sorted(graph.nodes)
        with self.server.atomic():
            for handle in self._graph_handles:
                handle.remove()
            self._graph_handles = []
            pos = self.node_positions(graph, ids)
            self._draw_nodes(graph, ids, pos, selected)
            where = {n: p for n, p in zip(ids, pos, strict=True)}
            pairs = {(e.start, e.end): e for e in graph.edges if e.start != e.end}
            two_way, one_way, shut = [], [], []
            for (a, b), edge in pairs.items():
                seg = (where[a] + [0, 0, EDGE_LIFT], where[b] + [0, 0, EDGE_LIFT])
                if edge.id in closed:
                    shut.append(seg)
                elif (b, a) in pairs and pairs[(b, a)].id not in closed:
                    if a < b:
                        two_way.append(seg)
                else:
                    one_way.append(_shorten(*seg, NODE_RADIUS * 1.2))
            if two_way:
                self._graph_handles.append(scene.add_line_segments(
                    "/graph/two_way", np.array(two_way), COLOURS["two_way"], thickness=LINE_PX,
                    thickness_units="screen"))
            if one_way:
                self._graph_handles.append(scene.add_arrows(
                    "/graph/one_way", np.array(one_way), COLOURS["one_way"], shaft_radius=0.2,
                    head_radius=0.6, head_length=1.4))
            if shut:
                self._graph_handles.append(scene.add_line_segments(
                    "/graph/closed", np.array(shut), COLOURS["closed"], thickness=2 * LINE_PX,
                    thickness_units="screen"))
            self._draw_labels(graph, where)

    def move_node_marker(self, graph: NavGraph, node_id: int) -> None:
        """While a node is dragged: move its sphere only (edges follow on release)."""
        if self._nodes is None or node_id not in self._node_ids:
            return
        positions = np.array(self._nodes.batched_positions)
        k = self._node_ids.index(node_id)
        positions[k] = self.node_positions(graph, [node_id])[0] + [0, 0, NODE_LIFT]
        self._nodes.batched_positions = positions

    def _draw_nodes(self, graph: NavGraph, ids: list[int], pos: np.ndarray,
                    selected: tuple[int, ...]) -> None:
        if self._nodes is not None:
            self._nodes.remove()
            self._nodes = None
        self._node_ids = ids
        if not ids:
            return
        colours = np.array([COLOURS["selected"] if i in selected else
                            COLOURS["goal"] if graph.nodes[i].goal_name else COLOURS["node"]
                            for i in ids], dtype=np.uint8)
        verts, faces = self._sphere
        self._nodes = self.server.scene.add_batched_meshes_simple(
            "/graph/nodes", verts, faces, batched_wxyzs=np.tile([1.0, 0, 0, 0], (len(ids), 1)),
            batched_positions=pos + [0, 0, NODE_LIFT], batched_colors=colours, lod="off")

    def _draw_labels(self, graph: NavGraph, where: dict[int, np.ndarray]) -> None:
        goals = graph.goals()
        for node_id in list(self._labels):
            if node_id not in goals:
                self._labels.pop(node_id).remove()
        for node_id, name in goals.items():
            position = where[node_id] + [0, 0, NODE_LIFT + 1.2]
            if node_id in self._labels:
                self._labels[node_id].text = name
                self._labels[node_id].position = position
            else:
                self._labels[node_id] = self.server.scene.add_label(
                    f"/graph/labels/{node_id}", name, position=position, anchor="bottom-center")

    # --- route and goals ------------------------------------------------------------------------

    def show_route(self, points: list[tuple[float, float]]) -> None:
        """The planned route as a thick line along the ground (empty: hidden)."""
        if self._route is not None:
            self._route.remove()
            self._route = None
        if len(points) < 2:
            return
        xyz = np.array([(x, y, self.ground_z(x, y) + EDGE_LIFT + 0.15) for x, y in points])
        self._route = self.server.scene.add_line_segments(
            "/route", np.stack([xyz[:-1], xyz[1:]], axis=1), COLOURS["route"],
            thickness=2.5 * LINE_PX, thickness_units="screen")

    def show_goals(self, goals: list[tuple[float, float, str]]) -> None:
        """Goal markers: a post and a numbered label at each goal."""
        with self.server.atomic():
            for handle in self._goal_handles:
                handle.remove()
            self._goal_handles = []
            post_verts, post_faces = cylinder(0.4, 1.25, segments=12)
            for k, (x, y, text) in enumerate(goals):
                z = self.ground_z(x, y)
                self._goal_handles.append(self.server.scene.add_mesh_simple(
                    f"/goals/{k}", post_verts, post_faces, color=COLOURS["goal_marker"],
                    position=(x, y, z + 1.25)))
                self.server.scene.add_label(  # a child: removed with its post
                    f"/goals/{k}/label", f"{k + 1}. {text}", position=(0, 0, 1.6),
                    anchor="bottom-center")

    def set_camera(self, look_at: tuple[float, float, float],
                   position: tuple[float, float, float]) -> None:
        self.server.initial_camera.look_at = look_at
        self.server.initial_camera.position = position


def _shorten(a: np.ndarray, b: np.ndarray, by: float) -> tuple[np.ndarray, np.ndarray]:
    """The segment a-b with its end pulled back by `by` (arrow heads stop at the node)."""
    d = b - a
    n = np.linalg.norm(d)
    return (a, b) if n <= 2 * by else (a, b - d / n * by)
