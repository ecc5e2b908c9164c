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

from .common import LoadError, LoadWarning

READERS = {".obj": "obj", ".gltf": "gltf", ".glb": "gltf", ".ply": "ply", ".stl": "stl",
           ".toml": "scenefile", ".json": "scenefile"}
MODEL_SUFFIXES = (".obj", ".gltf", ".glb", ".ply", ".stl")


def load(path, pbr=False):
    """Read a model (OBJ, glTF/GLB, PLY, STL) or scene file (TOML, JSON) into a Scene.

    ``pbr=True`` keeps glTF materials physically based (:func:`softgl.io.gltf.load_gltf`).

    A model file gives a scene with its meshes (and, for glTF, its camera and lights); one
    without a camera is framed when rendered, one without lights gets default lights.
    """
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    if ext not in READERS:
        raise LoadError(path, f"unknown file type {ext or '(none)'!r}; softgl reads "
                              f"{', '.join(sorted(READERS))}")
    if os.path.isdir(path):
        raise LoadError(path, "is a folder, not a file")
    if not os.path.exists(path):
        raise LoadError(path, "no such file")
    if READERS[ext] == "obj":
        from .obj import load_obj
        return load_obj(path)
    if READERS[ext] == "gltf":
        from .gltf import load_gltf
        return load_gltf(path, pbr=pbr)
    if READERS[ext] == "ply":
        from .ply import load_ply
        return load_ply(path)
    if READERS[ext] == "stl":
        from .stl import load_stl
        return load_stl(path)
    from .scenefile import load_scene_file
    return load_scene_file(path)


__all__ = ["load", "LoadError", "LoadWarning", "MODEL_SUFFIXES"]
