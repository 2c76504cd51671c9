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
