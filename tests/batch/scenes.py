"""Scenes for the batch tests, made in the worker by these module-level functions (which
pickle by name): one plain, one that raises, one whose worker dies once."""
import os

from softgl.scene import Mesh, Scene


def plain():
    s = Scene(background=(0.1, 0.1, 0.1, 1.0))
    s.add(Mesh.sphere(1.0, 16, 8))
    return s


def raises():
    raise ValueError("this scene cannot be made")


class DiesOnSecondView(Scene):
    """Kills its worker process at the second view it frames, unless ``marker`` exists (it
    makes the marker first, so that the retry lives)."""

    def __init__(self, marker):
        super().__init__(background=(0.1, 0.1, 0.1, 1.0))
        self.marker = marker
        self.framed = [0]       # shared by the shallow copies each view makes

    def frame(self, *args, **kwargs):
        self.framed[0] += 1
        if self.framed[0] == 2 and not os.path.exists(self.marker):
            open(self.marker, "w").close()
            os._exit(3)
        return super().frame(*args, **kwargs)


def dies_once(marker):
    s = DiesOnSecondView(marker)
    s.add(Mesh.torus(0.3, 1.0, 8, 16))
    return s
