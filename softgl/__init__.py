"""softgl: the OpenGL 1.x fixed-function pipeline on the CPU, in NumPy and Numba.

``from softgl import gl`` is a PyOpenGL-compatible facade; ``softgl.glu`` and
``softgl.glut`` add the GLU and GLUT helpers a course's programs use.
``softgl.Scene``, ``softgl.Mesh`` ... and ``softgl.render`` are the Python scene API
(:mod:`softgl.scene`), and ``softgl.load(path)`` reads OBJ, glTF/GLB, PLY, STL and scene
files (:mod:`softgl.io`).
"""
_SCENE_NAMES = {"Scene", "Node", "Mesh", "Material", "Texture", "Fog", "Camera", "PerspectiveCamera",
                "OrthographicCamera", "IntrinsicsCamera", "DirectionalLight", "PointLight", "SpotLight",
                "AmbientLight", "RenderResult", "render", "transform", "Environment", "AmbientOcclusion",
                "ShadowSettings"}


def __getattr__(name):
    # the scene API and loaders import on first use, so ``from softgl import gl`` stays light
    if name in _SCENE_NAMES:
        from . import scene
        return getattr(scene, name)
    if name == "load":
        from .io import load
        return load
    raise AttributeError(f"module 'softgl' has no attribute {name!r}")
import os as _os
import sys as _sys

__version__ = "0.1.0"


def kernel_cache_dir():
    """Where softgl's compiled Numba kernels are cached: ``$SOFTGL_CACHE_DIR``, else
    ``$XDG_CACHE_HOME/softgl`` (default ``~/.cache/softgl``), per Python version.

    Not inside the installed package: a package folder may be read-only, and cache files
    left there by pip's uninstall would shadow a later (editable) install of softgl.
    ``NUMBA_CACHE_DIR``, when set, wins, as does any setting made before Numba was imported.
    """
    base = _os.environ.get("SOFTGL_CACHE_DIR") or _os.path.join(
        _os.environ.get("XDG_CACHE_HOME") or _os.path.join(_os.path.expanduser("~"), ".cache"), "softgl")
    return _os.path.join(base, f"numba-py{_sys.version_info[0]}{_sys.version_info[1]}")


if "numba" not in _sys.modules:
    _os.environ.setdefault("NUMBA_CACHE_DIR", kernel_cache_dir())


def sample_file(name):
    """The path of a sample file shipped with softgl (its ``data`` folder): models, textures and
    scene files such as ``"pedestal.glb"``, ``"bricks.png"`` or ``"still_life.toml"``.

    Raises ``FileNotFoundError`` naming the files there when ``name`` is not one of them.
    """
    from importlib import resources
    folder = resources.files("softgl") / "data"
    path = folder / str(name)
    if "/" in str(name) or "\\" in str(name) or not path.is_file():
        names = ", ".join(sorted(p.name for p in folder.iterdir() if p.is_file()))
        raise FileNotFoundError(f"softgl has no sample file {name!r}; it has: {names}")
    return str(path)


def set_num_threads(n):
    """Run the pipeline's parallel kernels on ``n`` threads (default: one per core).

    ``n`` may be at most the thread count the process started with, which the
    environment variable ``NUMBA_NUM_THREADS`` sets (default: the number of cores).
    """
    import numba
    limit = numba.config.NUMBA_NUM_THREADS
    if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= limit:
        raise ValueError(f"set_num_threads: n must be an integer from 1 to {limit} "
                         f"(NUMBA_NUM_THREADS), not {n!r}")
    numba.set_num_threads(n)


def get_num_threads():
    """The number of threads the pipeline's parallel kernels run on."""
    import numba
    return numba.get_num_threads()
