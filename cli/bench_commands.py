"""`citynav bench ...`: benchmarks that print figures (never pass/fail tests)."""

from pathlib import Path

import typer

from cli.common import JsonOption, MapsOption, QuickOption, emit, fail, maps_dir

bench_app = typer.Typer(no_args_is_help=True, help="Benchmarks that print figures.")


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


@bench_app.command("llc-labels")
def bench_llc_labels(actor: Path = typer.Argument(..., help="Checkpoint that drives."),
                     labeller: Path = typer.Argument(..., help="Checkpoint that labels its "
                                                     "states (the student's teacher)."),
                     as_json: JsonOption = False,
                     seed: int = typer.Option(1, help="Seed of `bench llc` whose cruise at "
                                              "1.5 m/s is replayed.")) -> None:
    """Per action, a policy's mean in the flat cruise and its labeller's on the same states."""
    from bench.llc_labels import run_llc_labels_bench
    from policies.checkpoints import CheckpointError

    try:
        emit(run_llc_labels_bench(actor, labeller, seed), as_json)
    except CheckpointError as err:
        fail(str(err))


@bench_app.command("llc-run")
def bench_llc_run(run_dir: Path = typer.Argument(..., help="Folder of a teacher or student "
                                                 "training run (its model_N.pt)."),
                  like: Path = typer.Option(..., "--like", help="An exported checkpoint of "
                                            "the run (its --out): architecture and gait prior."),
                  every: int = typer.Option(1, help="Probe every K-th saved checkpoint (and "
                                            "the last)."),
                  seed: int = typer.Option(11, help="Seed of the probe's robots (not a "
                                           "seed of `bench llc`'s figures)."),
                  noise: float = typer.Option(0.0, help="Draw the actions around the mean "
                                              "with this share of each checkpoint's action "
                                              "std (1: as PPO's rollouts do)."),
                  as_json: JsonOption = False) -> None:
    """A run's saved checkpoints side by side: flat tracking, yaw, cruise COT, leg power and
    the training reward a step of the cruise."""
    from bench.llc_run import run_llc_run_bench
    from policies.checkpoints import CheckpointError

    try:
        emit(run_llc_run_bench(run_dir, like, every=every, seed=seed, noise=noise), as_json)
    except (CheckpointError, ValueError) as err:
        fail(str(err))
