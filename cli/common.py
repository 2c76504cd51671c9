"""Shared pieces of the command line: the --maps option, JSON output, one-line failures."""

import json
import logging
import math
import sys
from pathlib import Path
from typing import Annotated, NoReturn

import typer

from sim.site import default_maps_dir

MapsOption = Annotated[
    Path | None,
    typer.Option("--maps", help="Folder of sites (default: CITYNAV_MAPS or the repo's maps/)."),
]
JsonOption = Annotated[bool, typer.Option("--json", help="Print one JSON object on stdout.")]
QuickOption = Annotated[bool, typer.Option("--quick", help="A shorter run with fewer samples.")]

log = logging.getLogger("citynav")


def maps_dir(maps: Path | None) -> Path:
    return maps if maps is not None else default_maps_dir()


def fail(message: str, code: int = 1) -> NoReturn:
    """Exit non-zero with a one-line reason on stderr."""
    typer.echo(f"error: {message}".replace("\n", " "), err=True)
    raise typer.Exit(code)


def _finite_or_null(value):
    """A figure that could not be measured (NaN, e.g. a COT without motion) becomes null:
    strict JSON has no NaN, and Python's json.dumps would write it anyway."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _finite_or_null(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_finite_or_null(v) for v in value]
    return value


def emit(result: dict, as_json: bool) -> None:
    """Print a result: one JSON object, or aligned key: value lines for people."""
    if as_json:
        sys.stdout.write(json.dumps(_finite_or_null(result), allow_nan=False) + "\n")
        return
    width = max((len(k) for k in result), default=0)
    for key, value in result.items():
        if isinstance(value, list) and value and isinstance(value[0], dict):  # a table
            typer.echo(key)
            for row in value:
                typer.echo("  " + "  ".join(f"{k} {v}" for k, v in row.items()))
            continue
        shown = f"{value:.4g}" if isinstance(value, float) else value
        typer.echo(f"{key:<{width}}  {shown}")


def setup_logging(verbose: bool = False) -> None:
    """Logs and progress go to stderr so that --json output stays clean."""
    logging.basicConfig(level=logging.DEBUG if verbose else logging.INFO, stream=sys.stderr,
                        format="%(asctime)s %(name)s %(levelname)s %(message)s")
