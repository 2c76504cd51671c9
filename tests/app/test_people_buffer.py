import numpy as np
import pytest

from app.autonomy.localization import pose_from_xyz_rpy
from app.autonomy.people_buffer import PeopleBuffer, PeopleBufferConfig, base_to_map


def test_buffer_appears_around_a_person_and_fades():
    buffer = PeopleBuffer(PeopleBufferConfig(radius=0.5, height=1.0, hold_s=0.5, fade_s=2.0))
    buffer.update(np.array([[4.0, 1.0]]), stamp=10.0)
    probe = np.array([[4.0, 1.0], [4.45, 1.0], [4.0, 1.55], [6.0, 1.0]])
    np.testing.assert_allclose(buffer.offsets(probe, 10.0), [1.0, 1.0, 0.0, 0.0])
    np.testing.assert_allclose(buffer.offsets(probe, 10.5), [1.0, 1.0, 0.0, 0.0])  # held
    # unseen for 1.5 s: 1 s into a 2 s fade, half height
    np.testing.assert_allclose(buffer.offsets(probe, 11.5), [0.5, 0.5, 0.0, 0.0])
    np.testing.assert_allclose(buffer.offsets(probe, 12.5), 0.0)
    buffer.update(np.zeros((0, 3)), stamp=12.5)  # nothing seen: the faded track is dropped
    assert buffer.tracks == []


def test_a_walking_person_keeps_one_track_and_a_new_one_starts_another():
    buffer = PeopleBuffer()
    for k in range(8):  # walking 1.2 m/s, seen at 10 Hz
        buffer.update(np.array([[0.12 * k, 0.0, 0.9]]), stamp=0.1 * k)
    assert len(buffer.tracks) == 1
    assert buffer.offsets(np.array([0.0, 0.0]), 0.7) == 0.0  # it left where it started
    assert buffer.offsets(np.array([0.84, 0.0]), 0.7) == pytest.approx(1.0)
    buffer.update(np.array([[5.0, 5.0]]), stamp=0.8)
    assert len(buffer.tracks) == 2


def test_detections_go_from_the_base_to_the_map_frame():
    pose = pose_from_xyz_rpy(10.0, 20.0, 0.5, 0.0, 0.0, np.pi / 2)
    np.testing.assert_allclose(base_to_map(np.array([[2.0, 0.0, 0.4]]), pose),
                               [[10.0, 22.0, 0.9]], atol=1e-12)
