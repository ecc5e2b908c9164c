"""STL (binary and ASCII) through numpy-stl, a maintained reader of both encodings.

STL has no shared vertices: each facet keeps its three corners and its facet normal, so
the mesh is drawn flat-looking (a normal per face) as CAD viewers show it. A binary file
shorter than its header's triangle count says is an error (numpy-stl would read what is
there).
"""
import os
import struct

import numpy as np

from .common import LoadError, one_mesh_scene


def _encoding(path):
    """"binary" or "ascii"; a binary file whose size disagrees with its triangle count is an error."""
    size = os.path.getsize(path)
    with open(path, "rb") as f:
        head = f.read(84)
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
    """Read an STL file into a :class:`softgl.scene.Scene` with one mesh."""
    from stl import mesh as stl_mesh, Mode
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise LoadError(path, "no such file")
    kind = _encoding(path)
    try:
        data = stl_mesh.Mesh.from_file(path, mode=Mode.ASCII if kind == "ascii" else Mode.BINARY,
                                       calculate_normals=False)
    except (AssertionError, ValueError, RuntimeError, struct.error, IndexError) as e:
        raise LoadError(path, f"is not a readable STL file ({e})") from None
    tris = np.asarray(data.vectors, np.float64).reshape(-1, 3, 3)
    if kind == "ascii" and not _ascii_complete(path, len(tris)):
        raise LoadError(path, f"ASCII STL ends before 'endsolid' after {len(tris)} facets (truncated?)")
    a, b, c = tris[:, 0], tris[:, 1], tris[:, 2]
    n = np.cross(b - a, c - a)
    length = np.linalg.norm(n, axis=1, keepdims=True)
    given = np.asarray(data.normals, np.float64)
    n = np.where(length > 0, n / np.maximum(length, 1e-300), given)
    return one_mesh_scene(path, tris.reshape(-1, 3), normals=np.repeat(n, 3, axis=0))


def _ascii_complete(path, facets):
    with open(path, "rb") as f:
        text = f.read()
    return b"endsolid" in text[-4096:] and text.count(b"endfacet") == facets
