"""STL (binary and ASCII) through numpy-stl, a maintained reader of both encodings.

STL has no shared vertices: each facet keeps its three corners and its facet normal, so
the mesh is drawn flat-looking (a normal per face) as CAD viewers show it. A binary file
shorter than its header's triangle count says is an error (numpy-stl would read what is
there).
"""
import io
import os
import struct

import numpy as np

from .common import LoadError, one_mesh_scene, reading
from .files import read_regular_file


def _encoding(path, data):
    """"binary" or "ascii"; a binary file whose size disagrees with its triangle count is an error."""
    size, head = len(data), data[:84]
    count = struct.unpack("<I", head[80:84])[0] if len(head) == 84 else None
    if count is not None and size == 84 + 50 * count:
        return "binary"
    if head.lstrip()[:5].lower() == b"solid":
        return "ascii"
    if count is None:
        raise LoadError(path, f"is {size} bytes: too short for a binary STL header (84 bytes)")
    raise LoadError(path, f"header says {count} triangles ({84 + 50 * count} bytes) but the file has "
                          f"{size} bytes (truncated?)")


def load_stl(path):
    """Read an STL file into a :class:`softgl.scene.Scene` with one mesh.

    The file is read through the file policy (:func:`softgl.io.files.read_regular_file`)
    and numpy-stl parses those bytes, not the path."""
    from stl import mesh as stl_mesh, Mode
    path = os.fspath(path)
    with reading(path):
        data = read_regular_file(path)
    kind = _encoding(path, data)
    try:
        parsed = stl_mesh.Mesh.from_file(os.path.basename(path), fh=io.BytesIO(data),
                                         mode=Mode.ASCII if kind == "ascii" else Mode.BINARY,
                                         calculate_normals=False)
    except (AssertionError, ValueError, RuntimeError, struct.error, IndexError) as e:
        raise LoadError(path, f"is not a readable STL file ({e})") from None
    tris = np.asarray(parsed.vectors, np.float64).reshape(-1, 3, 3)
    if kind == "ascii" and not (b"endsolid" in data[-4096:] and data.count(b"endfacet") == len(tris)):
        raise LoadError(path, f"ASCII STL ends before 'endsolid' after {len(tris)} facets (truncated?)")
    a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
    n = np.cross(b - a, c - a)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    given = np.asarray(parsed.normals, np.float64)
    n = np.where(length > 0, n / np.maximum(length, 1e-300), given)
    return one_mesh_scene(path, tris.reshape(-1, 3), normals=np.repeat(n, 3, axis=0))
