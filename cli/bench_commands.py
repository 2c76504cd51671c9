"""`citynav bench ...`: benchmarks that print figures (never pass/fail tests)."""

from pathlib import Path

import typer

from cli.common import JsonOption, MapsOption, QuickOption, emit, fail, maps_dir

bench_app = typer.Typer(no_args_is_help=True, help="Benchmarks that print figures. The LLC's: "
                        "`llc` (its figures against the targets) and the diagnostic `llc-falls` "
                        "(the student's falls beside its teacher's).")


@bench_app.command("sim")
def bench_sim(maps: MapsOption = None, quick: QuickOption = False, as_json: JsonOption = False,
              site: str = typer.Option("default", help="Site to simulate.")) -> None:
    """Physics real-time factor and LiDAR costs on a site, robot standing."""
    from bench.sim import run_sim_bench

    emit(run_sim_bench(site, maps_dir(maps), quick=quick), as_json)


@bench_app.command("route")
def bench_route(quick: QuickOption = False, as_json: JsonOption = False,
                maps: MapsOption = None) -> None:
    """Route query times on generated street graphs of 1k, 10k and 100k nodes."""
    from bench.route import run_route_bench

    emit(run_route_bench(quick=quick), as_json)


@bench_app.command("localization")
def bench_localization(maps: MapsOption = None, quick: QuickOption = False,
                       as_json: JsonOption = False,
                       site: str = typer.Option("default", help="Site to drive through.")) -> None:
    """Localization against the prescan along a scripted route: ATE, timing, health flags,
    against odometry alone and plain KISS-ICP; and the elevation map's accuracy."""
    from bench.localization import run_localization_bench
    from sim.site import SiteError

    try:
        emit(run_localization_bench(site, maps_dir(maps), quick=quick), as_json)
    except SiteError as err:
        fail(str(err))


@bench_app.command("mission")
def bench_mission(maps: MapsOption = None, quick: QuickOption = False,
                  as_json: JsonOption = False,
                  navigator: str | None = typer.Option(
                      None, help="Local navigator: hlc or planner (default: the mission "
                      "runner's)."),
                  seed: int = typer.Option(0, help="Seed of the sensor noise.")) -> None:
    """The delivery benchmark: 13 named goals of the default site as one mission."""
    from app.mission_setup import MissionSetupError
    from bench.mission import run_mission_bench
    from policies.checkpoints import CheckpointError
    from sim.site import SiteError

    try:
        emit(run_mission_bench(maps, navigator, quick, seed), as_json)
    except (SiteError, MissionSetupError, CheckpointError, ValueError) as err:
        fail(str(err))


@bench_app.command("spl")
def bench_spl(quick: QuickOption = False, as_json: JsonOption = False,
              navigator: str = typer.Option("hlc", help="Navigator: hlc or planner."),
              episodes: int | None = typer.Option(
                  None, min=1, help="Held-out episodes (default 200; --quick: 8)."),
              ablation: str | None = typer.Option(
                  None, help="HLC ablation: memoryless (position buffer zeroed)."),
              ray_address: str | None = typer.Option(
                  None, "--ray-address", help="Run the worlds as tasks on this Ray cluster "
                  "(needs `pip install ray`); default: local processes."),
              workers: int | None = typer.Option(
                  None, min=1, help="Local processes (default: one per CPU)."),
              checkpoint: Path | None = typer.Option(
                  None, "--checkpoint", help="An HLC checkpoint to bench (default: the "
                  "committed policies/checkpoints/hlc.pt).")) -> None:
    """SPL and success rate (5-10 m, 10-20 m paths) on held-out generated worlds, in full
    simulation with the committed LLC; for the HLC also in its surrogate."""
    from bench.spl import SplBenchError, run_spl_bench
    from policies.checkpoints import CheckpointError

    try:
        emit(run_spl_bench(navigator, episodes, quick, ablation, ray_address, workers,
                           hlc_checkpoint=checkpoint), as_json)
    except (SplBenchError, CheckpointError) as err:
        fail(str(err))


@bench_app.command("surrogate")
def bench_surrogate(quick: QuickOption = False, as_json: JsonOption = False,
                    seed: int = typer.Option(2, help="Robot seed of the held-out command "
                                             "sequences (the fit's is 1).")) -> None:
    """The surrogate's identified LLC response against MuJoCo + the LLC on held-out command
    sequences: position and heading error after 1, 2 and 3 s open loop, flat and rough."""
    from bench.surrogate import run_surrogate_bench
    from policies.checkpoints import CheckpointError

    try:
        emit(run_surrogate_bench(quick=quick, seed=seed), as_json)
    except CheckpointError as err:
        fail(str(err))


@bench_app.command("api")
def bench_api(maps: MapsOption = None, as_json: JsonOption = False,
              seconds: float = typer.Option(30.0, min=1.0, help="How long to poll."),
              port: int = typer.Option(8765, help="Port the service under test listens on.")
              ) -> None:
    """REST latency (p50, p95, max) while the service runs a mission in real time."""
    from bench.service import run_api_bench

    try:
        emit(run_api_bench(maps, seconds, port), as_json)
    except (TimeoutError, OSError) as err:
        fail(str(err))


@bench_app.command("live-view")
def bench_live_view(maps: MapsOption = None, as_json: JsonOption = False,
                    viewers: str = typer.Option("0,5", help="Browser counts to measure with, "
                                                "comma-separated."),
                    seconds: float = typer.Option(30.0, min=1.0, help="Mission seconds "
                                                  "measured per run."),
                    baseline: bool = typer.Option(True, help="Also run without the live "
                                                  "view."),
                    clients: int = typer.Option(0, min=0, help="Also run with this many "
                                                "websocket clients of the view (no "
                                                "renderer).")) -> None:
    """The mission loop's real-time factor with the live 3D view watched by browsers."""
    from bench.live_view import run_live_view_bench

    try:
        counts = tuple(int(v) for v in viewers.split(",") if v.strip())
    except ValueError:
        fail(f"--viewers takes counts like 0,5 (got {viewers!r})")
    try:
        emit(run_live_view_bench(maps_dir(maps) if maps else None, counts, seconds,
                                 baseline=baseline, clients=clients), as_json)
    except (RuntimeError, OSError) as err:
        fail(str(err))


@bench_app.command("llc")
def bench_llc(quick: QuickOption = False, as_json: JsonOption = False,
              controller: str = typer.Option("llc", help="llc (student) or llc-teacher."),
              seed: int = typer.Option(1, help="Seed of the robots' randomization, noise and "
                                       "commands (the terrain stays the held-out one)."),
              checkpoints: Path | None = typer.Option(
                  None, "--checkpoints", help="Folder of llc_student.pt and llc_teacher.pt "
                  "(default: the committed ones in policies/checkpoints).")) -> None:
    """Tracking, fall rate, step/slope limits, COT of the trained LLC on held-out terrain."""
    from bench.llc import run_llc_bench
    from policies.checkpoints import CheckpointError

    try:
        emit(run_llc_bench(controller, quick=quick, seed=seed, folder=checkpoints), as_json)
    except CheckpointError as err:
        fail(str(err))


@bench_app.command("llc-falls")
def bench_llc_falls(as_json: JsonOption = False,
                    seed: int = typer.Option(1, help="Seed of `bench llc` whose fall-rate "
                                             "rollout is replayed."),
                    checkpoints: Path | None = typer.Option(
                        None, "--checkpoints", help="Folder of llc_student.pt (and "
                        "llc_teacher.pt; default: the committed ones)."),
                    teacher: Path | None = typer.Option(
                        None, "--teacher", help="The student's teacher checkpoint (default: "
                        "llc_teacher.pt beside the student).")) -> None:
    """The student's falls beside its teacher's on the same robots, and how far it strays
    from its teacher's actions before them."""
    from bench.llc_falls import run_llc_falls_bench
    from policies.checkpoints import CheckpointError

    try:
        emit(run_llc_falls_bench(seed, checkpoints, teacher), as_json)
    except CheckpointError as err:
        fail(str(err))
