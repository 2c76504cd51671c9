"""Point clouds in and out: PLY (ascii and binary) and PCD (ascii, binary, binary_compressed).

`read_point_cloud(path)` returns the x, y, z of every point as an (N, 3) float64 array and
raises `PointCloudError` naming the file when it is missing, empty, truncated or not a point
cloud. Other per-point properties (colour, intensity, normals) are read past and dropped.
"""

import re
from pathlib import Path

import numpy as np

_PLY_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2",
              "int16": "i2", "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4",
              "uint": "u4", "uint32": "u4", "float": "f4", "float32": "f4", "double": "f8",
              "float64": "f8"}
_PLY_FORMATS = {"ascii": "", "binary_little_endian": "<", "binary_big_endian": ">"}
_MAX_HEADER = 64 * 1024


class PointCloudError(ValueError):
    """A point cloud file that cannot be used; the message names the file."""


def read_point_cloud(path: str | Path) -> np.ndarray:
    """(N, 3) float64 points of a .ply or .pcd file (N >= 1), finite points only."""
    path = Path(path)
    if not path.is_file():
        raise PointCloudError(f"{path}: no such file")
    raw = path.read_bytes()
    if not raw:
        raise PointCloudError(f"{path}: empty file")
    if raw.startswith(b"ply"):
        points = _read_ply(raw, path)
    elif path.suffix.lower() == ".pcd" or raw.lstrip().startswith((b"#", b"VERSION")):
        points = _read_pcd(raw, path)
    else:
        raise PointCloudError(f"{path}: not a PLY or PCD point cloud")
    points = points[np.isfinite(points).all(axis=1)]
    if len(points) == 0:
        raise PointCloudError(f"{path}: no valid points")
    return points


def write_ply(path: str | Path, points: np.ndarray) -> None:
    """Write (N, 3) points as a binary little-endian float32 PLY with x, y, z."""
    pts = np.ascontiguousarray(np.asarray(points, dtype="<f4").reshape(-1, 3))
    header = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(pts)}\n"
              "property float x\nproperty float y\nproperty float z\nend_header\n")
    Path(path).write_bytes(header.encode("ascii") + pts.tobytes())


def _split_header(raw: bytes, end_marker: bytes, path: Path) -> tuple[list[str], int]:
    """Header lines and the offset of the body; the marker line ends the header."""
    head = raw[:_MAX_HEADER]
    match = re.search(end_marker + rb"[^\n]*\n", head)
    if match is None:
        raise PointCloudError(f"{path}: header not terminated (no {end_marker.decode()!r})")
    lines = head[:match.end()].decode("ascii", errors="replace").splitlines()
    return [ln.strip() for ln in lines if ln.strip()], match.end()


def _read_ply(raw: bytes, path: Path) -> np.ndarray:
    lines, body = _split_header(raw, rb"end_header", path)
    fmt = None
    elements: list[tuple[str, int, list[tuple[str, str]]]] = []  # name, count, (prop, dtype)
    for line in lines[1:]:
        words = line.split()
        if words[0] == "format":
            if len(words) < 2 or words[1] not in _PLY_FORMATS:
                raise PointCloudError(f"{path}: unknown PLY format {line!r}")
            fmt = words[1]
        elif words[0] == "element":
            try:
                elements.append((words[1], int(words[2]), []))
            except (IndexError, ValueError) as err:
                raise PointCloudError(f"{path}: bad PLY element line {line!r}") from err
        elif words[0] == "property":
            if not elements:
                raise PointCloudError(f"{path}: PLY property before any element")
            if words[1] == "list":  # faces and other list properties: only legal after vertex
                elements[-1][2].append((words[-1], "list"))
            elif words[1] in _PLY_TYPES and len(words) == 3:
                elements[-1][2].append((words[2], _PLY_TYPES[words[1]]))
            else:
                raise PointCloudError(f"{path}: bad PLY property line {line!r}")
    if fmt is None:
        raise PointCloudError(f"{path}: PLY header has no format line")
    vertex = next((e for e in elements if e[0] == "vertex"), None)
    if vertex is None or vertex[1] == 0:
        raise PointCloudError(f"{path}: PLY has no vertices")
    if elements[0][0] != "vertex" or any(t == "list" for _, t in vertex[2]):
        raise PointCloudError(f"{path}: PLY vertex element must come first, without lists")
    names = [n for n, _ in vertex[2]]
    if not {"x", "y", "z"} <= set(names):
        raise PointCloudError(f"{path}: PLY vertices lack x, y, z (have {', '.join(names)})")
    count = vertex[1]
    if fmt == "ascii":
        table = _ascii_table(raw[body:], count, len(names), path)
        return table[:, [names.index(k) for k in "xyz"]]
    dtype = np.dtype([(n, _PLY_FORMATS[fmt] + t) for n, t in vertex[2]])
    if len(raw) - body < count * dtype.itemsize:
        raise PointCloudError(f"{path}: truncated PLY: {count} vertices announced, "
                              f"{(len(raw) - body) // dtype.itemsize} present")
    rec = np.frombuffer(raw, dtype=dtype, count=count, offset=body)
    return np.stack([rec[k].astype(np.float64) for k in "xyz"], axis=1)


def _ascii_table(body: bytes, rows: int, cols: int, path: Path) -> np.ndarray:
    try:
        values = np.array(body.split()[: rows * cols], dtype=np.float64)
    except ValueError as err:
        raise PointCloudError(f"{path}: non-numeric value in the point data") from err
    if len(values) < rows * cols:
        raise PointCloudError(f"{path}: truncated: {rows} points announced, "
                              f"{len(values) // max(cols, 1)} present")
    return values.reshape(rows, cols)


def _read_pcd(raw: bytes, path: Path) -> np.ndarray:
    lines, body = _split_header(raw, rb"DATA", path)
    head = {}
    for line in lines:
        if not line.startswith("#"):
            key, _, value = line.partition(" ")
            head[key.upper()] = value.split()
    try:
        fields = head["FIELDS"]
        sizes = [int(s) for s in head["SIZE"]]
        types = head["TYPE"]
        counts = [int(c) for c in head.get("COUNT", ["1"] * len(fields))]
        points = int(head["POINTS"][0]) if "POINTS" in head else (
            int(head["WIDTH"][0]) * int(head.get("HEIGHT", ["1"])[0]))
        data = head["DATA"][0].lower()
    except (KeyError, IndexError, ValueError) as err:
        raise PointCloudError(f"{path}: incomplete PCD header ({err})") from err
    if not {"x", "y", "z"} <= set(fields):
        raise PointCloudError(f"{path}: PCD has no x, y, z fields (have {', '.join(fields)})")
    if not len(fields) == len(sizes) == len(types) == len(counts):
        raise PointCloudError(f"{path}: PCD FIELDS, SIZE, TYPE and COUNT lengths differ")
    if points == 0:
        raise PointCloudError(f"{path}: PCD has no points")
    kinds = {"F": "f", "I": "i", "U": "u"}
    try:
        dtypes = [np.dtype(f"<{kinds[t.upper()]}{s}") for t, s in zip(types, sizes, strict=True)]
    except (KeyError, TypeError) as err:
        raise PointCloudError(f"{path}: unsupported PCD TYPE/SIZE {types}/{sizes}") from err
    # Column index of each field's first value when each point is a flat row.
    starts = np.cumsum([0] + counts[:-1])
    idx = [int(starts[fields.index(k)]) for k in "xyz"]
    if data == "ascii":
        return _ascii_table(raw[body:], points, sum(counts), path)[:, idx]
    if data == "binary":
        dtype = np.dtype([(f"{n}_{i}", d, (c,)) for i, (n, d, c) in
                          enumerate(zip(fields, dtypes, counts, strict=True))])
        if len(raw) - body < points * dtype.itemsize:
            raise PointCloudError(f"{path}: truncated PCD: {points} points announced")
        rec = np.frombuffer(raw, dtype=dtype, count=points, offset=body)
        return np.stack([rec[f"{k}_{fields.index(k)}"][:, 0].astype(np.float64)
                         for k in "xyz"], axis=1)
    if data == "binary_compressed":
        return _read_pcd_compressed(raw[body:], points, fields, dtypes, counts, path)
    raise PointCloudError(f"{path}: unknown PCD DATA {data!r}")


def _read_pcd_compressed(body: bytes, points: int, fields: list[str], dtypes: list[np.dtype],
                         counts: list[int], path: Path) -> np.ndarray:
    """binary_compressed: LZF-compressed columns (field after field, not point after point)."""
    if len(body) < 8:
        raise PointCloudError(f"{path}: truncated compressed PCD")
    packed, size = np.frombuffer(body[:8], dtype="<u4")
    out = _lzf_decompress(body[8:8 + int(packed)], int(size), path)
    offset, columns = 0, {}
    for name, dtype, count in zip(fields, dtypes, counts, strict=True):
        n = points * count * dtype.itemsize
        if offset + n > len(out):
            raise PointCloudError(f"{path}: truncated compressed PCD data")
        columns[name] = np.frombuffer(out[offset:offset + n], dtype=dtype).reshape(points, count)
        offset += n
    return np.stack([columns[k][:, 0].astype(np.float64) for k in "xyz"], axis=1)


def _lzf_decompress(src: bytes, size: int, path: Path) -> bytes:
    """LZF (liblzf) decompression, as PCL writes binary_compressed data."""
    out = bytearray()
    i = 0
    try:
        while i < len(src):
            ctrl = src[i]
            i += 1
            if ctrl < 32:  # literal run of ctrl + 1 bytes
                out += src[i:i + ctrl + 1]
                i += ctrl + 1
                continue
            length = ctrl >> 5
            if length == 7:
                length += src[i]
                i += 1
            ref = len(out) - ((ctrl & 0x1F) << 8) - src[i] - 1
            i += 1
            if ref < 0:
                raise IndexError
            for k in range(length + 2):  # back-references may overlap what they write
                out.append(out[ref + k])
    except IndexError as err:
        raise PointCloudError(f"{path}: corrupt compressed PCD data") from err
    if len(out) != size:
        raise PointCloudError(f"{path}: corrupt compressed PCD data (size mismatch)")
    return bytes(out)
