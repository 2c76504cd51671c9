"""Authoring selections, one per browser: the last two nodes a browser clicked, shown to that
browser only (markers on the nodes and the drag gizmo in its own scene, the list in its own
line of the authoring panel), so that two people authoring at once do not take each other's
nodes. Calls made without a browser (tests, scripts) have a selection of their own, drawn for
everyone.

Scene paths: /author/<client id>/{selected,gizmo} in each browser's own scene, and
/author/local/{selected,gizmo} in the shared scene for the local selection.
"""

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import viser

from app.autonomy.graph import NavGraph
from frontend.meshes import sphere
from frontend.scene import COLOURS, NODE_LIFT, NODE_RADIUS, DashboardScene

MARKER_RADIUS = 1.25 * NODE_RADIUS  # around the node's own sphere


@dataclass
class Selection:
    """One browser's selection and the handles that show it."""

    scene: viser.SceneApi
    """Where it is drawn: the browser's own scene (the server's for the local selection)."""
    text: viser.GuiMarkdownHandle | None
    """Its line in the authoring panel (None for the local selection)."""
    prefix: str = "/author/local"
    nodes: list[int] = field(default_factory=list)
    gizmo: viser.TransformControlsHandle | None = None
    markers: viser.BatchedMeshHandle | None = None

    def pick(self, node_id: int) -> None:
        """Select a node: the selection is the last two nodes picked, in order."""
        self.nodes = [n for n in self.nodes if n != node_id][-1:] + [node_id]

    def clear(self) -> None:
        self.nodes = []

    def keep(self, graph: NavGraph) -> None:
        """Forget nodes the graph no longer has."""
        self.nodes = [n for n in self.nodes if n in graph.nodes]

    def show(self, scene: DashboardScene, graph: NavGraph | None,
             on_drag: Callable[[str], None]) -> None:
        """Draw the selection on `graph` (the draft being authored), or hide it (None)."""
        if graph is not None:
            self.keep(graph)
        shown = self.nodes if graph is not None else []
        if self.text is not None:
            self.text.visible = graph is not None
            chosen = ", ".join(str(n) for n in shown) or "none"
            hint = ("(click a node to select it)", "(click another to make a pair)",
                    "(a one-way edge goes from the first to the second)")[len(shown)]
            self.text.content = f"Selected nodes: {chosen} {hint}"
        self.draw_markers(scene, graph)
        if not shown:
            if self.gizmo is not None:
                self.gizmo.remove()
                self.gizmo = None
            return
        node = graph.nodes[shown[-1]]
        position = (node.x, node.y, scene.ground_z(node.x, node.y) + 0.4)
        if self.gizmo is None:
            self.gizmo = self.scene.add_transform_controls(
                f"{self.prefix}/gizmo", scale=2.0, active_axes=(True, True, False),
                disable_rotations=True, position=position)
            self.gizmo.on_update(lambda event: on_drag(event.phase))
        else:
            self.gizmo.position = position

    def draw_markers(self, scene: DashboardScene, graph: NavGraph | None) -> None:
        """Yellow spheres around the selected nodes (redrawn while a node is dragged)."""
        if self.markers is not None:
            self.markers.remove()
            self.markers = None
        if graph is None or not self.nodes:
            return
        positions = scene.node_positions(graph, self.nodes) + [0, 0, NODE_LIFT]
        verts, faces = sphere(MARKER_RADIUS, segments=10)
        self.markers = self.scene.add_batched_meshes_simple(
            f"{self.prefix}/selected", verts, faces,
            batched_wxyzs=np.tile([1.0, 0, 0, 0], (len(self.nodes), 1)),
            batched_positions=positions, batched_colors=np.array(
                [COLOURS["selected"]] * len(self.nodes), dtype=np.uint8),
            opacity=0.6, lod="off")
