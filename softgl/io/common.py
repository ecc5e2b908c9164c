"""What the readers share: their errors and warnings (each names the file and the place in
it), texture loading with a fallback, and the one-mesh scene of PLY and STL."""
import os
import warnings
from contextlib import contextmanager


class LoadError(ValueError):
    """A model or scene file that cannot be read; ``str(e)`` is one line,
    ``"<file>:<place>: <problem>"``."""

    def __init__(self, path, problem, place=None):
        self.path, self.place, self.problem = os.fspath(path), place, problem
        where = self.path if place is None else f"{self.path}:{place}"
        super().__init__(f"{where}: {problem}")


class LoadWarning(UserWarning):
    """Something in a file was skipped or replaced (a missing texture, an unsupported feature)."""


def warn(path, problem, place=None):
    where = os.fspath(path) if place is None else f"{os.fspath(path)}:{place}"
    warnings.warn(f"{where}: {problem}", LoadWarning, stacklevel=3)


def load_texture(path, ref, place, allowed=(), uri=False, **sampler):
    """A :class:`softgl.scene.Texture` for an image the file ``path`` names as ``ref``, or
    None (with a warning) when the image is missing, unreadable or refused by the file
    policy (:mod:`softgl.io.files`): the material keeps its colours."""
    from ..scene.texture import Texture
    from .files import FileRefused, read_image, resolve_reference
    shown = ref.replace("\\", "/").rsplit("/", 1)[-1] if isinstance(ref, str) else ref
    try:
        source = resolve_reference(os.path.dirname(os.fspath(path)), ref, allowed, uri=uri)
        tex = Texture(read_image(source), **sampler)
    except FileRefused as e:
        warn(path, f"texture {shown!r} not loaded ({e}); drawing without it", place)
        return None
    except (OSError, ValueError) as e:
        warn(path, f"texture {shown!r} not loaded ({_reason(e)}); drawing without it", place)
        return None
    tex.source, tex.name = source, os.path.basename(source)
    return tex


def _reason(e):
    if isinstance(e, FileNotFoundError):
        return "no such file"
    if isinstance(e, OSError):
        return f"cannot be read: {e.strerror or type(e).__name__}"
    return " ".join(str(e).split())[:200]


def one_mesh_scene(path, positions, **arrays):
    """A :class:`softgl.scene.Scene` holding one mesh named after the file; a mesh the
    arrays cannot make is a LoadError naming the file."""
    from ..scene import Mesh, Scene
    try:
        mesh = Mesh(positions, name=os.path.splitext(os.path.basename(path))[0], **arrays)
    except ValueError as e:
        raise LoadError(path, str(e)) from None
    scene = Scene(name=os.path.basename(path))
    scene.add(mesh)
    return scene


@contextmanager
def reading(path):
    """Turn what opening a model or scene file can raise into a one-line :class:`LoadError`
    naming ``path``: missing, refused by the file policy, or unreadable."""
    from .files import FileRefused
    try:
        yield
    except FileNotFoundError:
        raise LoadError(path, "no such file") from None
    except FileRefused as e:
        raise LoadError(path, str(e)) from None
    except OSError as e:
        raise LoadError(path, f"cannot be read ({e.strerror})") from None
