"""GL primitives as data: what one glBegin/glEnd pair, or one glDrawElements, draws.

GLU's quadrics and GLUT's solids are made of such primitives, in the order and with the
per-vertex attributes their libraries send to GL; :func:`softgl.gl.draw_primitives`
draws them, and :func:`triangles` turns filled ones into a triangle list.
"""
from dataclasses import dataclass

import numpy as np

# GL primitive modes (GL 2.1 table 2.2); the shapes package sits before the GL facade
POINTS, LINES, LINE_LOOP, LINE_STRIP, TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN, QUADS, QUAD_STRIP, POLYGON = range(10)


@dataclass
class Primitive:
    """One GL primitive sequence.

    Attributes
    ----------
    mode : int
        GL primitive mode (GL_POINTS = 0 ... GL_POLYGON = 9).
    positions : (N, 3) float32
    normals : (N, 3) float32 or None
        None: every vertex takes the current normal. A NaN row: that vertex does
        (GLU sends its first normal after some vertices).
    texcoords : (N, 2) float32 or None
        Likewise, for texture unit 0.
    elements : (n,) int32 or None
        Vertex order (glDrawElements); None means 0..N-1 (glBegin/glEnd, glDrawArrays).
    """
    mode: int
    positions: np.ndarray
    normals: np.ndarray = None
    texcoords: np.ndarray = None
    elements: np.ndarray = None

    def order(self):
        """The vertex indices in the order GL receives them."""
        return np.arange(len(self.positions), dtype=np.int32) if self.elements is None else self.elements


class Recorder:
    """Collects immediate-mode calls (glNormal, glTexCoord, glVertex) into primitives,
    each vertex taking the current normal and texture coordinate as GL's do."""

    def __init__(self):
        self.primitives = []
        self.normal = self.texcoord = None
        self._mode = None

    def begin(self, mode):
        self._mode, self._p, self._n, self._t = mode, [], [], []

    def vertex(self, x, y, z):
        self._p.append((x, y, z))
        self._n.append(self.normal)
        self._t.append(self.texcoord)

    def end(self):
        if self._p:
            self.primitives.append(Primitive(self._mode, np.array(self._p, np.float32),
                                             _column(self._n, 3), _column(self._t, 2)))
        self._mode = None


def _column(values, width):
    if all(v is None for v in values):
        return None
    nan = (np.nan,) * width
    return np.array([nan if v is None else v for v in values], np.float32)


def triangles(primitive):
    """``(T, 3) int32`` vertex indices of a filled primitive's triangles, wound as GL winds
    them (GL 2.1 section 2.6.1: every other strip triangle reversed; quads split along
    their first diagonal). Lines and points give none."""
    v = primitive.order()
    n, mode = len(v), primitive.mode
    if mode == TRIANGLES:
        t = v[: n - n % 3].reshape(-1, 3)
    elif mode == TRIANGLE_STRIP:
        i = np.arange(max(n - 2, 0))
        even = (i % 2 == 0)[:, None]
        t = np.where(even, np.stack([v[i], v[i + 1], v[i + 2]], 1), np.stack([v[i + 1], v[i], v[i + 2]], 1))
    elif mode in (TRIANGLE_FAN, POLYGON):
        i = np.arange(1, max(n - 1, 1))
        t = np.stack([np.full_like(i, v[0]) if n else i, v[i], v[i + 1]], 1) if n >= 3 else np.zeros((0, 3), int)
    elif mode == QUADS:
        q = v[: n - n % 4].reshape(-1, 4)
        t = np.concatenate([q[:, [0, 1, 2]], q[:, [0, 2, 3]]])
    elif mode == QUAD_STRIP:
        i = 2 * np.arange(max(n // 2 - 1, 0))
        q = np.stack([v[i], v[i + 1], v[i + 3], v[i + 2]], 1)
        t = np.concatenate([q[:, [0, 1, 2]], q[:, [0, 2, 3]]])
    else:
        t = np.zeros((0, 3), int)
    return np.asarray(t, np.int32).reshape(-1, 3)
