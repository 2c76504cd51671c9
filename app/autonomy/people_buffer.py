"""People buffer: the safety layer the paper adds around detected humans ("Human Detection").

Each detection (map frame) refreshes a track: a new one, or the nearest track within
`merge_radius`, which moves to the detection. Within `radius` of a track the terrain reads
`height` higher, so both policies see a person as a tall obstacle with a margin. A track
keeps its full height for `hold_s` after it was last seen (the detector misses frames), then
fades linearly to nothing over `fade_s`, and is dropped.
"""

from dataclasses import dataclass

import numpy as np
from pydantic import BaseModel


class PeopleBufferConfig(BaseModel):
    radius: float = 0.5
    """m: around each person."""
    height: float = 1.0
    """m: added to the terrain height inside the radius."""
    merge_radius: float = 1.0
    """m: a detection this close to a track is the same person."""
    hold_s: float = 0.5
    fade_s: float = 2.0


@dataclass
class Track:
    xy: np.ndarray
    last_seen: float


class PeopleBuffer:
    def __init__(self, config: PeopleBufferConfig | None = None):
        self.config = config or PeopleBufferConfig()
        self.tracks: list[Track] = []

    def snapshot(self) -> "PeopleBuffer":
        copy = PeopleBuffer(self.config)
        copy.tracks = [Track(t.xy.copy(), t.last_seen) for t in self.tracks]
        return copy

    def update(self, detections_xy: np.ndarray, stamp: float) -> None:
        """Map-frame (k, 2 or 3) person positions seen at `stamp`."""
        cfg = self.config
        detections = np.asarray(detections_xy, dtype=float)
        for xy in detections.reshape(len(detections), -1)[:, :2] if detections.size else ():
            near = [t for t in self.tracks if np.linalg.norm(t.xy - xy) <= cfg.merge_radius]
            if near:
                track = min(near, key=lambda t: np.linalg.norm(t.xy - xy))
                track.xy, track.last_seen = xy.copy(), stamp
            else:
                self.tracks.append(Track(xy.copy(), stamp))
        self.tracks = [t for t in self.tracks if self.weight(t, stamp) > 0.0]

    def weight(self, track: Track, stamp: float) -> float:
        """1 while recently seen, fading linearly to 0."""
        unseen = stamp - track.last_seen - self.config.hold_s
        return float(np.clip(1.0 - unseen / self.config.fade_s, 0.0, 1.0))

    def offsets(self, xy: np.ndarray, stamp: float) -> np.ndarray:
        """Height to add at map-frame points (..., 2): the strongest track covering each."""
        xy = np.asarray(xy, dtype=float)
        out = np.zeros(xy.shape[:-1])
        for track in self.tracks:
            inside = np.linalg.norm(xy - track.xy, axis=-1) <= self.config.radius
            out = np.maximum(out, inside * self.config.height * self.weight(track, stamp))
        return out


def base_to_map(points_base: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """(k, 3) base-frame points -> map frame with a (4, 4) base pose."""
    points = np.asarray(points_base, dtype=float).reshape(-1, 3)
    return points @ pose[:3, :3].T + pose[:3, 3]
