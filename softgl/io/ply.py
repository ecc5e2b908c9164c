"""PLY (ASCII and binary) through plyfile, a maintained reader of the format's header and
elements that reports truncated or malformed data by element and row.

Read: vertex ``x y z``, ``nx ny nz``, texture coordinates (``u v``, ``s t`` or
``texture_u texture_v``), colours (``red green blue [alpha]``, 8-bit or float), and faces
(``vertex_indices`` or ``vertex_index`` lists, polygons as fans).
"""
import os

import numpy as np

from .common import LoadError, one_mesh_scene, reading
from .files import open_regular_file

UV_NAMES = (("u", "v"), ("s", "t"), ("texture_u", "texture_v"), ("texture_s", "texture_t"))


def load_ply(path):
    """Read a PLY file into a :class:`softgl.scene.Scene` with one mesh.

    The file is opened through the file policy (:func:`softgl.io.files.open_regular_file`)
    and plyfile reads that open file, not the path."""
    import plyfile
    path = os.fspath(path)
    with reading(path):
        f, size = open_regular_file(path)
    with f:
        _check_counts(path, f, size)
        try:
            ply = plyfile.PlyData.read(f, mmap=False)
        except plyfile.PlyElementParseError as e:
            raise LoadError(path, f"element {e.element.name!r} row {e.row}: {e.message}") from None
        except plyfile.PlyHeaderParseError as e:
            raise LoadError(path, f"header line {e.line}: {e.message}") from None
        except Exception as e:       # plyfile raises ValueError, IndexError ... on other corrupt input
            raise LoadError(path, f"is not a readable PLY file ({type(e).__name__}: {e})") from None
    names = [el.name for el in ply.elements]
    if "vertex" not in names:
        raise LoadError(path, "has no 'vertex' element")
    vert = ply["vertex"].data
    fields = vert.dtype.names

    def columns(*cols):
        return np.stack([np.asarray(vert[c], np.float64) for c in cols], 1) if all(c in fields for c in cols) else None
    pos = columns("x", "y", "z")
    if pos is None:
        raise LoadError(path, "vertex element has no x, y, z properties", "vertex")
    normals = columns("nx", "ny", "nz")
    uv = next((columns(*p) for p in UV_NAMES if columns(*p) is not None), None)
    colors = columns("red", "green", "blue", "alpha")
    if colors is None:
        colors = columns("red", "green", "blue")
    if colors is not None and vert["red"].dtype.kind in "ui":
        colors = colors / 255.0
    tris = np.zeros((0, 3), np.int64)
    if "face" in names:
        face = ply["face"].data
        key = next((k for k in ("vertex_indices", "vertex_index") if k in face.dtype.names), None)
        if key is None:
            raise LoadError(path, "face element has no vertex_indices list", "face")
        tris = _fans(path, face[key])
    return one_mesh_scene(path, pos, indices=tris, normals=normals, texcoords=uv, colors=colors)


def _fans(path, polygons):
    """``(T, 3)`` triangles of the face lists, each polygon as a fan; faces of one size (the
    usual all-triangle or all-quad file) in one array operation."""
    if len(polygons) == 0:
        return np.zeros((0, 3), np.int64)
    sizes = np.fromiter((len(p) for p in polygons), np.int64, len(polygons))
    if sizes.min() < 3:
        i = int(np.argmax(sizes < 3))
        raise LoadError(path, f"face {i} has {sizes[i]} vertices; at least 3 are needed", "face")
    if sizes.min() == sizes.max():
        polys = np.stack(polygons).astype(np.int64)
        k = polys.shape[1]
        fans = np.stack([np.repeat(polys[:, :1], k - 2, 1), polys[:, 1:-1], polys[:, 2:]], 2)
        return fans.reshape(-1, 3)
    rows = [np.stack([np.full(len(p) - 2, p[0]), p[1:-1], p[2:]], 1) for p in map(np.asarray, polygons)]
    return np.concatenate(rows).astype(np.int64)


SIZES = {"char": 1, "uchar": 1, "int8": 1, "uint8": 1, "short": 2, "ushort": 2, "int16": 2, "uint16": 2,
         "int": 4, "uint": 4, "int32": 4, "uint32": 4, "float": 4, "float32": 4, "double": 8, "float64": 8}


def _check_counts(path, f, size):
    """Refuse a header whose element counts need more bytes than the file has, before
    plyfile allocates arrays of those counts: each row takes at least its fixed-size
    properties (binary) or 2 bytes a property (ASCII: a digit and a separator). ``f`` is
    the open file of ``size`` bytes, left at its start."""
    head = f.read(65536)
    f.seek(0)
    end = head.find(b"end_header")
    if end < 0:
        return
    ascii_format = b"format ascii" in head[:end]
    need, counts = 0, []
    for line in head[:end].decode("latin-1").splitlines():
        words = line.split()
        if words[:1] == ["element"] and len(words) == 3 and words[2].isdigit():
            counts.append([words[1], int(words[2]), 0])
        elif words[:1] == ["property"] and counts:
            row = 2 if ascii_format else (SIZES.get(words[2], 1) if words[1] == "list" and len(words) > 2
                                          else SIZES.get(words[1], 1))
            counts[-1][2] += row
    for name, count, row in counts:
        need += count * max(row, 1)
        if need > size + 1:         # the last ASCII value may end the file without a separator
            raise LoadError(path, f"header says {count} {name!r} rows, more than the file's {size} bytes can hold")
