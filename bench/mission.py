"""`citynav bench mission`: the delivery benchmark on the default site.

One mission through 13 of the site's 15 named goals in a fixed order (a nearest-neighbour tour
from the spawn; the loading dock is left out because its 0.5 m step is beyond the LLC, the
plaza gravel bed because it lies beside the spawn), with the pedestrians walking, every sensor
and the localizer on, as fast as the machine allows. The summary is `citynav mission`'s, with
the loop's time per stage (`profile_ms_per_tick`: ms of wall-clock per 100 ms tick).
"""

from pathlib import Path

DELIVERY_GOALS = ("Plaza fountain", "Plaza lawn", "Courtyard gate", "Library", "Grocery",
                  "Terrace cafe", "Arcade", "Pharmacy", "Hill park", "Bike shop", "Post office",
                  "Bakery", "School")
QUICK_GOALS = ("Plaza fountain", "Plaza lawn")


def run_mission_bench(maps: Path | None, navigator: str | None = None, quick: bool = False,
                      seed: int = 0) -> dict:
    from cli.mission_command import run_headless

    goals = [{"name": name} for name in (QUICK_GOALS if quick else DELIVERY_GOALS)]
    summary = run_headless("default", maps, goals, navigator, fast=True, seed=seed)
    return {"benchmark": "delivery", "quick": quick, **summary}
