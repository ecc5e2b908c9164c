"""Model and scene files: ``softgl.load(path)`` returns a :class:`softgl.scene.Scene`.

============================  ==================  ============================================
file                          reader              why this reader
============================  ==================  ============================================
``.obj`` (+ ``.mtl``)         :mod:`.obj`         a small line parser: every MTL key kept,
                                                  every error with its line
``.gltf``, ``.glb``           :mod:`.gltf`        pygltflib (the document and GLB container)
``.ply``                      :mod:`.ply`         plyfile
``.stl``                      :mod:`.stl`         numpy-stl
``.toml``, ``.json``          :mod:`.scenefile`   tomllib / json + jsonschema
============================  ==================  ============================================

Errors are :class:`LoadError` (a ValueError) whose message is one line naming the file and
the place; a missing texture is a :class:`LoadWarning` and the material keeps its colours.
"""
import os

from .common import LoadError, LoadWarning, reading

READERS = {".obj": "obj", ".gltf": "gltf", ".glb": "gltf", ".ply": "ply", ".stl": "stl",
           ".toml": "scenefile", ".json": "scenefile"}
MODEL_SUFFIXES = (".obj", ".gltf", ".glb", ".ply", ".stl")


def load(path, pbr=False, allow=None):
    """Read a model (OBJ, glTF/GLB, PLY, STL) or scene file (TOML, JSON) into a Scene.

    ``pbr=True`` keeps glTF materials physically based (:func:`softgl.io.gltf.load_gltf`).

    The files a model names (MTL libraries, textures, glTF buffers and images, a scene
    file's objects) are read only from the model's own folder and the folders in ``allow``
    (a list of paths), only when they are regular files, and only within the size limits
    of :mod:`softgl.io.files`.

    A model file gives a scene with its meshes (and, for glTF, its camera and lights); one
    without a camera is framed when rendered, one without lights gets default lights.
    """
    if isinstance(allow, (str, os.PathLike)):
        allow = [allow]
    return _load(path, pbr, tuple(os.fspath(a) for a in allow or ()), ())


def _load(path, pbr, allowed, parents):
    """:func:`load` with the folders ``allowed`` and the scene files ``parents`` that led here."""
    from .files import MAX_FILE_BYTES, check_regular_file
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    if ext not in READERS:
        raise LoadError(path, f"unknown file type {ext or '(none)'!r}; softgl reads "
                              f"{', '.join(sorted(READERS))}")
    with reading(path):
        check_regular_file(path, MAX_FILE_BYTES)
    if READERS[ext] == "obj":
        from .obj import load_obj
        return load_obj(path, allow=allowed)
    if READERS[ext] == "gltf":
        from .gltf import load_gltf
        return load_gltf(path, pbr=pbr, allow=allowed)
    if READERS[ext] == "ply":
        from .ply import load_ply
        return load_ply(path)
    if READERS[ext] == "stl":
        from .stl import load_stl
        return load_stl(path)
    from .scenefile import load_scene_file
    return load_scene_file(path, allow=allowed, _parents=parents)


__all__ = ["load", "LoadError", "LoadWarning", "MODEL_SUFFIXES"]
