import struct

import numpy as np
import pytest

from app.autonomy.pointcloud_io import (
    PointCloudError,
    _lzf_decompress,
    read_point_cloud,
    write_ply,
)

POINTS = np.array([[1.0, 2.0, 3.0], [-0.5, 0.25, 10.0], [4.0, -4.0, 0.0]])


def test_ply_round_trip(tmp_path):
    path = tmp_path / "cloud.ply"
    write_ply(path, POINTS)
    np.testing.assert_allclose(read_point_cloud(path), POINTS)


def test_ascii_ply_with_extra_properties_and_faces(tmp_path):
    path = tmp_path / "mesh.ply"
    path.write_text("ply\nformat ascii 1.0\ncomment from a mesh tool\nelement vertex 3\n"
                    "property float y\nproperty uchar red\nproperty float x\nproperty float z\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                    "2 255 1 3\n0.25 0 -0.5 10\n-4 7 4 0\n3 0 1 2\n")
    np.testing.assert_allclose(read_point_cloud(path), POINTS)


def test_big_endian_double_ply(tmp_path):
    path = tmp_path / "be.ply"
    header = (b"ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\n"
              b"property double y\nproperty double z\nproperty int id\nend_header\n")
    body = b"".join(struct.pack(">dddi", *p, i) for i, p in enumerate(POINTS))
    path.write_bytes(header + body)
    np.testing.assert_allclose(read_point_cloud(path), POINTS)


def _pcd_header(data: str, fields="x y z intensity", size="4 4 4 4", typ="F F F F") -> str:
    return (f"# .PCD v0.7\nVERSION 0.7\nFIELDS {fields}\nSIZE {size}\nTYPE {typ}\n"
            f"COUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\n"
            f"DATA {data}\n")


def test_pcd_ascii_and_binary(tmp_path):
    ascii_path = tmp_path / "a.pcd"
    ascii_path.write_text(_pcd_header("ascii")
                          + "".join(f"{x} {y} {z} 7\n" for x, y, z in POINTS))
    np.testing.assert_allclose(read_point_cloud(ascii_path), POINTS)
    binary_path = tmp_path / "b.pcd"
    rows = np.hstack([POINTS, np.full((3, 1), 7.0)]).astype("<f4")
    binary_path.write_bytes(_pcd_header("binary").encode() + rows.tobytes())
    np.testing.assert_allclose(read_point_cloud(binary_path), POINTS)


def _lzf_literals(data: bytes) -> bytes:
    """A valid LZF stream made of literal runs only (at most 32 bytes each)."""
    return b"".join(bytes([len(c) - 1]) + c for c in
                    (data[i:i + 32] for i in range(0, len(data), 32)))


def test_pcd_binary_compressed(tmp_path):
    columns = np.hstack([POINTS.T.ravel(), np.full(3, 7.0)]).astype("<f4").tobytes()
    packed = _lzf_literals(columns)
    path = tmp_path / "c.pcd"
    path.write_bytes(_pcd_header("binary_compressed").encode()
                     + struct.pack("<II", len(packed), len(columns)) + packed)
    np.testing.assert_allclose(read_point_cloud(path), POINTS)


def test_lzf_back_reference_by_hand(tmp_path):
    # literal "abc" (ctrl 2), then copy 6 bytes from 3 back: ctrl (6-2)<<5 | 0, offset 3-1
    assert _lzf_decompress(b"\x02abc\x80\x02", 9, tmp_path) == b"abcabcabc"


@pytest.mark.parametrize("name, content, reason", [
    ("missing.ply", None, "no such file"),
    ("empty.ply", b"", "empty file"),
    ("text.ply", b"hello world\n", "not a PLY or PCD"),
    ("noend.ply", b"ply\nformat ascii 1.0\nelement vertex 2\n", "header not terminated"),
    ("noxyz.ply", b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float a\nend_header\n1\n",
     "lack x, y, z"),
    ("zero.ply", b"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                 b"property float z\nend_header\n", "no vertices"),
    ("short.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty float x\n"
                  b"property float y\nproperty float z\nend_header\n" + b"\0" * 20, "truncated"),
    ("words.pcd", _pcd_header("ascii").encode() + b"1 2 x 4\n", "non-numeric"),
    ("nofields.pcd", b"VERSION 0.7\nSIZE 4\nDATA ascii\n1\n", "incomplete PCD header"),
])
def test_bad_files_name_the_file(tmp_path, name, content, reason):
    path = tmp_path / name
    if content is not None:
        path.write_bytes(content)
    with pytest.raises(PointCloudError) as err:
        read_point_cloud(path)
    assert str(path) in str(err.value) and reason in str(err.value)
