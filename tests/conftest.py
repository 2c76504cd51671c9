"""Shared fixtures: small sites written into temporary maps folders."""

import textwrap
from pathlib import Path

import pytest

SITE_TOML = """
[site]
name = "{name}"
description = "test site"
[origin]
lat = 47.0
lon = 8.0
[bounds]
x_min = -20.0
x_max = 20.0
y_min = -20.0
y_max = 20.0
[spawn]
x = 0.0
y = 0.0
yaw = 0.0
"""


def write_site(root: Path, name: str, world_body: str, extra_toml: str = "") -> Path:
    """A site folder with a site.toml and a world.xml holding `world_body` in worldbody."""
    folder = root / name
    folder.mkdir(parents=True)
    (folder / "site.toml").write_text(SITE_TOML.format(name=name) + textwrap.dedent(extra_toml))
    (folder / "world.xml").write_text(
        f'<mujoco model="{name}"><compiler angle="radian"/><worldbody>'
        f'<geom name="ground" type="plane" size="20 20 0.1"/>{world_body}'
        "</worldbody></mujoco>")
    return folder


@pytest.fixture
def maps_dir(tmp_path: Path) -> Path:
    return tmp_path / "maps"


@pytest.fixture
def repo_maps() -> Path:
    return Path(__file__).resolve().parents[1] / "maps"
