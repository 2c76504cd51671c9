"""Mission statistics from a hand-made telemetry sample."""

import numpy as np
import pytest

from app.autonomy.mission_statistics import summary_figures
from app.autonomy.telemetry import COLUMNS, Telemetry

MASS = 50.0  # kg: m g = 490.5 N


def test_speed_cot_and_tracking_over_the_samples_the_paper_counts():
    tele = Telemetry()
    # t, true position, velocity, command, power: four samples at 10 Hz
    rows = [  # (x, vx, cmd_vx, power W)
        (0.0, 0.1, 0.0, 30.0),    # slow (< 0.2 m/s): no speed, COT or tracking sample
        (0.1, 1.0, 1.2, 98.1),    # COT 98.1 / (490.5 x 1.0) = 0.2; tracking 0.2
        (0.3, 2.0, 2.0, 98.1),    # COT 0.1; tracking 0
        (0.5, 0.4, 0.3, 39.24),   # COT 0.2; commanded < 0.5: no tracking sample
    ]
    for k, (x, vx, cmd, power) in enumerate(rows):
        tele.append({"t": 0.1 * k, "true_x": x, "true_y": 0.0, "true_z": 0.6,
                     "est_x": x + 0.03, "est_y": -0.04, "est_z": 0.6, "true_vx": vx,
                     "true_vy": 0.0, "cmd_vx": cmd, "cmd_vy": 0.0, "power_w": power,
                     "person_clearance_m": 2.0 - k * 0.5})
    figures = summary_figures(tele.array(), MASS)
    assert figures["distance_m"] == pytest.approx(0.5)
    assert figures["duration_s"] == pytest.approx(0.3)
    assert figures["avg_speed_mps"] == pytest.approx((1.0 + 2.0 + 0.4) / 3, abs=1e-3)
    assert figures["cot_mech"] == pytest.approx((0.2 + 0.1 + 0.2) / 3, abs=1e-4)
    assert figures["tracking_error_mps"] == pytest.approx(0.1, abs=1e-3)
    assert figures["loc_ate_mean_m"] == pytest.approx(0.05)  # a 3-4-5 triangle
    assert figures["min_person_clearance_m"] == pytest.approx(0.5)


def test_samples_without_an_estimate_are_left_out_of_the_localization_error():
    tele = Telemetry()
    tele.append({"t": 0.0, "true_x": 0.0, "true_y": 0.0, "true_z": 0.6})  # before localizing
    tele.append({"t": 0.1, "true_x": 0.0, "true_y": 0.0, "true_z": 0.6, "est_x": 0.1,
                 "est_y": 0.0, "est_z": 0.6})
    assert summary_figures(tele.array(), MASS)["loc_ate_mean_m"] == pytest.approx(0.1)


def test_vector_columns_land_in_their_own_cells():
    tele = Telemetry()
    row = tele.append({"t": 1.0, "q": np.arange(16.0), "contact": np.ones(4)})
    assert row[COLUMNS.index("q_LF_HAA")] == 0.0 and row[COLUMNS.index("q_RH_WHEEL")] == 15.0
    assert row[COLUMNS.index("contact_RH")] == 1.0 and np.isnan(row[COLUMNS.index("true_x")])


# --- the full statistics, on the sample of tests/app/telemetry_sample.py ----------------------


def full_statistics(**kwargs):
    from app.autonomy.mission_statistics import mission_statistics
    from tests.app.telemetry_sample import EVENTS, MASS, sample_rows

    return mission_statistics(sample_rows(), MASS, events=EVENTS, **kwargs)


def test_distance_speed_and_cot_over_the_moving_samples():
    s = full_statistics()
    assert s["samples"] == 5 and s["sample_period_s"] == pytest.approx(0.1)
    assert s["distance_m"] == pytest.approx(3.0)  # 0.5 + 0.5 + 1.0 + 1.0
    assert s["duration_s"] == pytest.approx(0.4)
    assert s["moving_samples"] == 4  # tick 0 moves at 0.1 m/s
    assert s["avg_speed_mps"] == pytest.approx(1.1)  # (1.05 + 1.05 + 1.95 + 0.35) / 4
    assert s["speed_std_mps"] == pytest.approx(0.568, abs=1e-3)  # sqrt(1.29 / 4)
    assert s["cot_mech"] == pytest.approx(0.25)  # (0.25 + 0.15 + 0.25 + 0.35) / 4
    assert s["cot_mech_std"] == pytest.approx(0.0707, abs=1e-4)  # sqrt(0.02 / 4)


def test_histograms_count_each_sample_in_its_bin():
    s = full_statistics()
    speed = s["speed_histogram"]  # 0.1 m/s bins from 0.2 to 2.0
    assert speed["edges"][0] == 0.2 and speed["edges"][-1] == pytest.approx(2.0)
    assert len(speed["counts"]) == 18
    assert {i: c for i, c in enumerate(speed["counts"]) if c} == {1: 1, 8: 2, 17: 1}
    cot = s["cot_histogram"]  # 0.02 bins from 0 to 0.5: 0.15, 0.25 (twice), 0.35
    assert len(cot["counts"]) == 25
    assert {i: c for i, c in enumerate(cot["counts"]) if c} == {7: 1, 12: 2, 17: 1}
    tracking = s["tracking"]["histogram"]  # 0.05 m/s bins: errors 0.18, 0.918, 0.07
    assert {i: c for i, c in enumerate(tracking["counts"]) if c} == {1: 1, 3: 1, 18: 1}


def test_tracking_error_over_the_samples_commanded_faster_than_half_a_metre_per_second():
    s = full_statistics()
    # |1.05 - 1.23| = 0.18, hypot(0.63 - 1.0, 0.84) = 0.9179, |1.95 - 2.02| = 0.07;
    # tick 4 (0.4 m/s commanded) and tick 0 are left out
    assert s["tracking"]["samples"] == 3
    assert s["tracking_error_mps"] == pytest.approx(0.389, abs=1e-3)


def test_sum_of_tau_squared_mean_and_integral():
    s = full_statistics()
    assert s["leg_tau_sq"]["mean_nm2"] == pytest.approx(300.0)  # 100 .. 500
    assert s["leg_tau_sq"]["total_nm2s"] == pytest.approx(150.0)  # 1500 Nm^2 x 0.1 s


def test_heat_map_counts_localized_positions_in_metre_cells():
    heat = full_statistics()["heat_map"]
    # tick 0 (no fix: ground truth) and ticks 1, 2 in cell (0, 0); tick 3 at (1.6, 0.8);
    # tick 4's estimate (2.3, 1.2) in cell (2, 1)
    assert (heat["cell_m"], heat["x0"], heat["y0"]) == (1.0, 0.0, 0.0)
    assert heat["counts"] == [[3, 1, 0], [0, 0, 1]]


def test_gait_sequence_and_swing_fractions():
    gait = full_statistics()["gait"]
    assert gait["legs"] == ["LF", "RF", "LH", "RH"]
    assert gait["contact"]["LF"] == [1, 1, 0, 1, 1]
    assert gait["contact"]["RF"] == [1, 1, 1, 0.4, 1]
    assert gait["swing_fraction"] == {"LF": 0.2, "RF": 0.2, "LH": 0.0, "RH": 0.0}
    assert gait["stepping_fraction"] == pytest.approx(0.4)  # ticks 2 and 3 lift a wheel


def test_localization_error_against_ground_truth():
    s = full_statistics()
    loc = s["localization"]
    assert s["loc_ate_mean_m"] == pytest.approx(0.2125)  # (0.05 + 0.1 + 0.2 + 0.5) / 4
    assert s["loc_ate_max_m"] == pytest.approx(0.5)
    assert loc["rmse_m"] == pytest.approx(0.275)  # sqrt(0.3025 / 4)
    assert loc["samples"] == 4
    assert loc["error_m"] == [None, 0.05, 0.1, 0.2, 0.5]
    # 0, 0, 0.1 rad across the +-pi wrap (5.73 deg), 10 deg
    assert loc["yaw_error_mean_deg"] == pytest.approx(3.932, abs=1e-3)
    assert loc["status_samples"] == {"OK": 3, "DEGENERATE": 1, "LOST": 0}


def test_events_replans_clearance_and_series():
    s = full_statistics()
    assert s["replans"] == 1
    assert [e["kind"] for e in s["events"]] == ["start", "replan", "goal_reached"]
    assert s["events"][1]["t"] == 0.2
    assert s["min_person_clearance_m"] == pytest.approx(1.2)
    series = s["series"]
    assert series["speed_mps"] == [0.1, 1.05, 1.05, 1.95, 0.35]
    assert series["cot_mech"] == [None, 0.25, 0.15, 0.25, 0.35]
    assert series["x"] == [0.0, 0.3, 0.6, 1.6, 2.6]


def test_series_are_thinned_evenly_keeping_both_ends():
    s = full_statistics(max_points=3)
    assert s["series"]["t"] == [0.0, 0.2, 0.4]
    assert s["gait"]["contact"]["LF"] == [1, 0, 1]
    assert s["distance_m"] == pytest.approx(3.0)  # figures still use every sample


def test_no_telemetry_gives_empty_statistics():
    from app.autonomy.mission_statistics import mission_statistics

    s = mission_statistics(np.zeros((0, len(COLUMNS))), MASS)
    assert (s["samples"], s["distance_m"], s["avg_speed_mps"]) == (0, 0.0, None)
    assert s["heat_map"]["counts"] == [] and s["series"]["t"] == []


def test_robot_mass_is_the_models():
    from app.autonomy.mission_statistics import robot_mass

    assert 50.0 < robot_mass() < 60.0  # DESIGN.md: about 50-60 kg
