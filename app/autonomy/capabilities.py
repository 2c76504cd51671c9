"""What the committed LLC measurably handles, and the graph edges that ask for more.

The limits come from the shipped student's metadata (`capabilities`, measured by
`citynav bench llc` over several seeds, the minimum over seeds). Both navigators and the router
read them: the router closes edges whose metadata exceed them (`step_height_m` on a stairs edge
against the stair riser limit, elsewhere against the step limit; `slope_deg` against the slope
limit), the conventional planner derives its traversability thresholds from them.
"""

from dataclasses import dataclass
from pathlib import Path

from app.autonomy.graph import Edge, NavGraph
from policies.checkpoints import CHECKPOINT_DIR, CheckpointError
from policies.llc.policy import capabilities


@dataclass(frozen=True)
class Capabilities:
    max_step_up_m: float
    max_step_down_m: float
    max_slope_deg: float
    max_stair_riser_m: float
    source: str = ""

    @classmethod
    def of_committed_llc(cls, folder: Path = CHECKPOINT_DIR) -> "Capabilities":
        """The limits in the committed student's metadata; ValueError when they are missing."""
        try:
            return cls(**capabilities(Path(folder)))
        except CheckpointError as err:
            raise ValueError(str(err)) from err


def exceeded_limit(edge: Edge, caps: Capabilities) -> str | None:
    """Why the LLC cannot take this edge, or None when it can."""
    meta = edge.metadata
    step = meta.get("step_height_m")
    if isinstance(step, int | float):
        stairs = meta.get("surface") == "stairs"
        limit = caps.max_stair_riser_m if stairs else caps.max_step_up_m
        if step > limit:
            kind = "stair riser" if stairs else "step"
            return f"{kind} {step:g} m > the LLC's {limit:g} m"
    slope = meta.get("slope_deg")
    if isinstance(slope, int | float) and slope > caps.max_slope_deg:
        return f"slope {slope:g} deg > the LLC's {caps.max_slope_deg:g} deg"
    return None


def edges_beyond(graph: NavGraph, caps: Capabilities) -> dict[int, str]:
    """{edge id: reason} for every edge the LLC cannot take."""
    return {e.id: reason for e in graph.edges if (reason := exceeded_limit(e, caps))}
