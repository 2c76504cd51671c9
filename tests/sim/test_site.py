import pytest

from sim.site import GeoOrigin, SiteError, list_sites, load_site, site_folder
from sim.world import build_model
from tests.conftest import write_site


def test_repo_sites_load(repo_maps):
    assert {"default", "flat"} <= set(list_sites(repo_maps))
    site = load_site("default", repo_maps)
    assert site.bounds.x_max - site.bounds.x_min >= 200
    assert site.bounds.y_max - site.bounds.y_min >= 150
    assert site.bounds.contains(site.spawn.x, site.spawn.y)
    assert len(site.pedestrians) >= 4


def test_geo_origin_round_trip_and_scale():
    origin = GeoOrigin(47.4125, 8.5625)
    x, y = origin.to_map(47.4125 + 0.001, 8.5625)  # 0.001 deg of latitude is ~111.3 m
    assert x == pytest.approx(0.0, abs=1e-9) and y == pytest.approx(111.32, abs=0.05)
    lat, lon = origin.to_geo(123.0, -45.0)
    assert origin.to_map(lat, lon) == pytest.approx((123.0, -45.0), abs=1e-6)


@pytest.mark.parametrize("bad", ["../etc", "a/b", "", ".hidden", "x" * 80])
def test_site_names_cannot_escape_the_maps_folder(bad, maps_dir):
    with pytest.raises(SiteError, match="invalid site name"):
        site_folder(bad, maps_dir)


def test_missing_site_names_the_file(maps_dir):
    with pytest.raises(SiteError, match=r"nowhere.*site\.toml"):
        load_site("nowhere", maps_dir)


@pytest.mark.parametrize(("replace", "message"), [
    (("lat = 47.0", 'lat = "north"'), "origin.lat must be a finite number"),
    (("[bounds]", "[limits]"), r"missing table \[bounds\]"),
    (("x_max = 20.0", "x_max = -30.0"), "bounds is empty"),
    (("x = 0.0\n", "x = 99.0\n"), "spawn .* outside bounds"),
    (("[site]", "[site"), "not valid TOML"),
])
def test_malformed_site_toml_names_file_and_field(maps_dir, replace, message):
    folder = write_site(maps_dir, "broken", "")
    toml = folder / "site.toml"
    toml.write_text(toml.read_text().replace(*replace, 1))
    with pytest.raises(SiteError, match=message) as err:
        load_site("broken", maps_dir)
    assert str(toml) in str(err.value)


def test_malformed_pedestrian_route_is_named(maps_dir):
    write_site(maps_dir, "peds", "", "[[pedestrians]]\nwaypoints = [[0, 0]]\n")
    with pytest.raises(SiteError, match=r"pedestrians\[0\]\.waypoints"):
        load_site("peds", maps_dir)


def test_malformed_world_xml_names_the_file(maps_dir):
    folder = write_site(maps_dir, "badxml", "")
    (folder / "world.xml").write_text("<mujoco><worldbody><geom type='box' size='1'")
    with pytest.raises(SiteError, match="invalid MJCF") as err:
        build_model(load_site("badxml", maps_dir))
    assert str(folder / "world.xml") in str(err.value)
