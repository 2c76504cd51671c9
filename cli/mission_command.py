"""`citynav mission`: one closed-loop mission, headless, from the site's spawn."""

import logging
import time
from pathlib import Path
from typing import Annotated

import typer

from cli.common import JsonOption, MapsOption, emit, fail, maps_dir

log = logging.getLogger("citynav.mission")


def register(app: typer.Typer) -> None:
    app.command("mission")(mission)


def parse_goals(text: str) -> list[dict]:
    """Goals as the API takes them. Separated by ';' when any is a point `X,Y`, else by ','
    (`Bakery,Post office`, `64,59`, `Bakery;-14.0,-13.0`); integers are node ids."""
    items = text.split(";") if ";" in text else text.split(",")
    goals = []
    for item in (i.strip() for i in items):
        if not item:
            raise typer.BadParameter(f"empty goal in {text!r}")
        parts = item.split(",")
        if len(parts) == 2 and all(_is_number(p) for p in parts):
            goals.append({"x": float(parts[0]), "y": float(parts[1])})
        elif item.lstrip("-").isdigit():
            goals.append({"node": int(item)})
        else:
            goals.append({"name": item})
    return goals


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


class ProgressLog:
    """Every 10 s of mission time a line on stderr: where the robot is in its mission."""

    def __init__(self, every_s: float = 10.0):
        self.every_s, self.next_t, self.start = every_s, 0.0, time.perf_counter()

    def tick(self, frame) -> None:
        if frame.t < self.next_t or frame.progress is None:
            return
        self.next_t = frame.t + self.every_s
        p = frame.progress
        log.info("t=%5.0f s  next node %d, %.0f m left on this leg (ETA %.0f s), rtf %.2f",
                 frame.t, p.next_node, p.distance_remaining_m, p.eta_s,
                 frame.t / max(time.perf_counter() - self.start, 1e-9))

    def event(self, event) -> None:
        pass

    def close(self, result) -> None:
        pass


def run_headless(site_name: str, maps: Path | None, goals: list[dict], navigator: str | None,
                 fast: bool, seed: int = 0, publishers: tuple = ()) -> dict:
    """Resolve the goals, run the mission, return its summary (raises on bad input)."""
    from app.autonomy.capabilities import Capabilities
    from app.autonomy.graph import read_graph
    from app.autonomy.mission_runner import MissionGoal, RunnerConfig
    from app.autonomy.routing import Router
    from app.mission_setup import MissionSetup
    from app.planning import resolve_goal
    from app.site_graphs import SiteGraph
    from sim.site import load_site

    site = load_site(site_name, maps_dir(maps))
    graph, problems = read_graph(site.graph_path.read_bytes())
    sg = SiteGraph(site, graph, Router(graph), problems, None)
    resolved = [resolve_goal(sg, g, 25.0) for g in goals]
    setup = MissionSetup(Capabilities.of_committed_llc())
    runner = setup.runner(site, graph, [MissionGoal(r.node, r.name) for r in resolved],
                          navigator, (ProgressLog(), *publishers),
                          RunnerConfig(realtime=not fast, seed=seed))
    result = runner.run()
    return {"site": site.name, **result.summary()}


def mission(
    site: Annotated[str, typer.Option("--site", help="Site to run the mission in.")],
    goals: Annotated[str, typer.Option(
        "--goals", help="Goal names, node ids or X,Y points, in order: 'Bakery,Post office', "
        "'64,59' or 'Bakery;-14,-13' (';' separates goals when one is a point).")],
    navigator: Annotated[str | None, typer.Option(
        help="Local navigator: hlc (the learned policy) or planner (the conventional one); "
        "default: the mission runner's.")] = None,
    fast: Annotated[bool, typer.Option("--fast", help="As fast as the machine allows "
                                       "(default: real time).")] = False,
    seed: Annotated[int, typer.Option(help="Seed of the sensor noise.")] = 0,
    mcap: Annotated[Path | None, typer.Option(
        "--mcap", help="Also write the recording (poses, commands, joint states, events, "
        "statistics) to this MCAP file, for Foxglove.", dir_okay=False)] = None,
    maps: MapsOption = None, as_json: JsonOption = False,
) -> None:
    """Run a closed-loop mission headless and print its summary (speed, COT, tracking, ...)."""
    from app.autonomy.graph import GraphError
    from app.mission_records import MemoryRecorder
    from app.mission_setup import MissionSetupError
    from app.planning import GoalError
    from policies.checkpoints import CheckpointError
    from sim.site import SiteError

    recorder = MemoryRecorder() if mcap is not None else None
    start_ns = time.time_ns()
    try:
        summary = run_headless(site, maps, parse_goals(goals), navigator, fast, seed,
                               publishers=(recorder,) if recorder else ())
    except (SiteError, GraphError, GoalError, MissionSetupError, CheckpointError,
            ValueError) as err:
        fail(str(err))
    if recorder is not None:
        summary["mcap"] = str(write_recording(recorder, mcap, summary, goals, start_ns))
    emit(summary, as_json)
    if summary["state"] != "succeeded":
        raise typer.Exit(1)


def write_recording(recorder, path: Path, summary: dict, goals: str, start_ns: int) -> Path:
    """The mission's recording as MCAP at `path` (see app.mcap_export)."""
    metadata = {"site": str(summary.get("site", "")), "goals": goals,
                "state": str(summary.get("state", "")),
                "navigator": str(summary.get("navigator", ""))}
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with path.open("wb") as out:
            recorder.write_mcap(out, metadata, start_ns)
    except OSError as err:
        fail(f"cannot write {path}: {err}")
    log.info("recording written to %s", path)
    return path
