"""softgl: the OpenGL 1.x fixed-function pipeline on the CPU, in NumPy and Numba.

``from softgl import gl`` is a PyOpenGL-compatible facade; ``softgl.glu`` and
``softgl.glut`` add the GLU and GLUT helpers a course's programs use.
``softgl.Scene``, ``softgl.Mesh`` ... and ``softgl.render`` are the Python scene API
(:mod:`softgl.scene`), and ``softgl.load(path)`` reads OBJ, glTF/GLB, PLY, STL and scene
files (:mod:`softgl.io`).
"""
_SCENE_NAMES = {"Scene", "Node", "Mesh", "Material", "Texture", "Fog", "Camera", "PerspectiveCamera",
                "OrthographicCamera", "IntrinsicsCamera", "DirectionalLight", "PointLight", "SpotLight",
                "AmbientLight", "RenderResult", "render", "transform"}


def __getattr__(name):
    # the scene API and loaders import on first use, so ``from softgl import gl`` stays light
    if name in _SCENE_NAMES:
        from . import scene
        return getattr(scene, name)
    if name == "load":
        from .io import load
        return load
    raise AttributeError(f"module 'softgl' has no attribute {name!r}")
__version__ = "0.1.0"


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
