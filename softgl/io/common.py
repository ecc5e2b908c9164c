"""What the readers share: their errors and warnings (each names the file and the place in
it), texture loading with a fallback, and the one-mesh scene of PLY and STL."""
import os
import warnings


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


def load_texture(path, source, place, **sampler):
    """A :class:`softgl.scene.Texture` for an image a model file names, or None (with a
    warning) when the image is missing or unreadable: the material keeps its colours."""
    from ..scene.texture import Texture
    try:
        return Texture(source, **sampler)
    except (OSError, ValueError) as e:
        warn(path, f"texture {os.path.basename(os.fspath(source))!r} not loaded ({_reason(e)}); "
                   f"drawing without it", place)
        return None


def _reason(e):
    return "no such file" if isinstance(e, FileNotFoundError) else str(e).split(": ", 1)[-1]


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
