"""Point cloud files and voxel filtering shared by the survey and its readers.

PLY is written as binary little-endian float32 x, y, z (the prescan format of DESIGN.md).
"""

from pathlib import Path

import numpy as np


class PointCloudError(ValueError):
    """A point cloud file that is missing, empty or corrupt; the message names the file."""


def voxel_downsample(points: np.ndarray, voxel: float) -> np.ndarray:
    """One point per occupied voxel (the first one met), order-independent of duplicates."""
    if len(points) == 0:
        return points.reshape(0, 3)
    cells = np.floor(points / voxel).astype(np.int64)
    cells -= cells.min(axis=0)
    if (cells.max(axis=0) >= 1 << 21).any():  # too wide to pack: fall back to row-unique
        _, first = np.unique(cells, axis=0, return_index=True)
    else:  # pack the three cell indices into one int64 key: a 1-D unique is much faster
        keys = (cells[:, 0] << 42) | (cells[:, 1] << 21) | cells[:, 2]
        _, first = np.unique(keys, return_index=True)
    return points[np.sort(first)]


def write_ply(path: Path, points: np.ndarray) -> None:
    """Binary little-endian PLY with float32 x, y, z, written atomically."""
    pts = np.ascontiguousarray(points, dtype="<f4").reshape(-1, 3)
    header = ("ply\nformat binary_little_endian 1.0\ncomment citynav prescan\n"
              f"element vertex {len(pts)}\nproperty float x\nproperty float y\n"
              "property float z\nend_header\n").encode()
    tmp = path.with_suffix(path.suffix + ".tmp")
    with open(tmp, "wb") as f:
        f.write(header)
        f.write(pts.tobytes())
    tmp.replace(path)


def read_ply_xyz(path: Path) -> np.ndarray:
    """Read x, y, z of a PLY written by `write_ply` (float32 binary LE, xyz first)."""
    path = Path(path)
    if not path.is_file():
        raise PointCloudError(f"{path}: file not found")
    raw = path.read_bytes()
    end = raw.find(b"end_header\n")
    if not raw.startswith(b"ply") or end < 0:
        raise PointCloudError(f"{path}: not a PLY file (no 'ply' magic or header end)")
    header = raw[:end].decode("ascii", "replace").splitlines()
    if "format binary_little_endian 1.0" not in header:
        raise PointCloudError(f"{path}: only binary little-endian PLY is read here")
    count = next((int(h.split()[2]) for h in header if h.startswith("element vertex")), None)
    props = [h.split()[-1] for h in header if h.startswith("property float")]
    if count is None or props[:3] != ["x", "y", "z"] or len(props) != sum(
            h.startswith("property") for h in header):
        raise PointCloudError(f"{path}: expected float32 x, y, z vertex properties")
    body = raw[end + len(b"end_header\n"):]
    stride = 4 * len(props)
    if len(body) < count * stride:
        raise PointCloudError(f"{path}: truncated: {count} vertices declared, "
                              f"{len(body) // stride} present")
    if count == 0:
        raise PointCloudError(f"{path}: the point cloud is empty")
    data = np.frombuffer(body[:count * stride], dtype="<f4").reshape(count, len(props))
    pts = data[:, :3].astype(np.float64)
    if not np.isfinite(pts).all():
        raise PointCloudError(f"{path}: contains non-finite coordinates")
    return pts
