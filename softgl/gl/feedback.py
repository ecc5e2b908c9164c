"""Selection and feedback: glRenderMode, the name stack, glSelectBuffer, glFeedbackBuffer,
glPassThrough (GL 2.1 sections 5.2-5.3), with PyOpenGL's return values.

In GL_SELECT and GL_FEEDBACK mode a draw rasterizes nothing: :func:`record` takes the
primitives :func:`softgl.core.feedback.feedback_primitives` gives and writes hit records
or feedback tokens, as Mesa writes them (depths in hit records are ``z * (2**32 - 1)``
computed in float32, as Mesa's select.c does).
"""
import numpy as np

from ..core.feedback import feedback_primitives, selection_depths, POINT_EVENT, LINE_EVENT, RESET_EVENT
from . import _enums as E
from .dispatch import glfunc, invalid_enum, invalid_value, invalid_operation
from .queries import EXTRA_STATE

MAX_NAME_STACK_DEPTH = 64       # as Mesa
FEEDBACK_TYPES = {E.GL_2D: (2, False, False), E.GL_3D: (3, False, False), E.GL_3D_COLOR: (3, True, False),
                  E.GL_3D_COLOR_TEXTURE: (3, True, True), E.GL_4D_COLOR_TEXTURE: (4, True, True)}


class Selection:
    """A selection buffer and the name stack's state."""

    def __init__(self, buffer):
        self.buffer = buffer            # (size,) uint32, the caller's
        self.count = 0                  # values written, or that would have been
        self.hits = 0
        self.names = []
        self.hit = False
        self.min_z, self.max_z = 1.0, 0.0

    def write(self, value):
        if self.count < len(self.buffer):
            self.buffer[self.count] = value
        self.count += 1

    def update(self, z):
        self.hit = True
        self.min_z, self.max_z = min(self.min_z, z), max(self.max_z, z)

    def flush_hit(self):
        """Write the pending hit record: name count, min and max depth, the names."""
        if not self.hit:
            return
        scale = np.float32(4294967295.0)       # (GLfloat) ~0u, 2**32 in float32
        self.write(len(self.names))
        for z in (self.min_z, self.max_z):
            self.write(int(np.float64(scale * np.float32(z))) & 0xFFFFFFFF)
        for name in self.names:
            self.write(name & 0xFFFFFFFF)
        self.hits += 1
        self.hit = False
        self.min_z, self.max_z = 1.0, 0.0


class Feedback:
    """A feedback buffer and its vertex layout."""

    def __init__(self, buffer, type):
        self.buffer = buffer            # (size,) float32, the caller's
        self.type = type
        self.count = 0
        self.reset = False              # the next line token is GL_LINE_RESET_TOKEN

    def write(self, value):
        if self.count < len(self.buffer):
            self.buffer[self.count] = value
        self.count += 1

    def vertex(self, win, color, texcoord):
        size, has_color, has_tex = FEEDBACK_TYPES[self.type]
        for v in win[:size]:
            self.write(v)
        if has_color:
            for v in color:
                self.write(v)
        if has_tex:
            for v in texcoord:
                self.write(v)


def record(c, call, materials=None):
    """Select or feed back a draw call instead of drawing it."""
    if c.render_mode == E.GL_SELECT:
        z = selection_depths(call, c.geometry_state(), c.lighting_state(materials), c.texture_units())
        if len(z):
            z = z.astype(np.float32)
            c.select.update(float(z.min()))
            c.select.update(float(z.max()))
        return
    events = feedback_primitives(call, c.geometry_state(), c.lighting_state(materials), c.texture_units())
    fb = c.feedback
    for ev in events:
        if ev.kind == RESET_EVENT:
            fb.reset = True
            continue
        if ev.kind == POINT_EVENT:
            fb.write(E.GL_POINT_TOKEN)
        elif ev.kind == LINE_EVENT:
            fb.write(E.GL_LINE_RESET_TOKEN if fb.reset else E.GL_LINE_TOKEN)
            fb.reset = False
        else:
            fb.write(E.GL_POLYGON_TOKEN)
            fb.write(len(ev.win))
        for k in range(len(ev.win)):
            fb.vertex(ev.win[k], ev.color[k], ev.texcoord[k])


def feed_raster_position(c, token, window=None):
    """In GL_FEEDBACK mode: ``token`` (GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN or
    GL_COPY_PIXEL_TOKEN) and the raster position as a vertex, its colour and texture unit
    0's coordinates (GL 2.1 section 5.3), as Mesa writes them; ``window`` replaces the
    position's (a glBitmap run's position before each move). Nothing for an invalid
    position, or in another render mode."""
    from .bitmap import raster
    r = raster(c)
    if c.render_mode != E.GL_FEEDBACK or not r.valid:
        return
    c.feedback.write(token)
    c.feedback.vertex(r.window if window is None else window, r.color, r.texcoords[0])


# --- PyOpenGL's records ------------------------------------------------------------

class GLSelectRecord(tuple):
    """A hit record as PyOpenGL gives it: ``(near, far, names)`` with depths in [0, 1]
    (the buffer's values over 2**32 - 1); also ``.near``, ``.far``, ``.names``."""

    def __new__(cls, near, far, names):
        return super().__new__(cls, (near / 4294967295.0, far / 4294967295.0, list(names)))

    near = property(lambda self: self[0])
    far = property(lambda self: self[1])
    names = property(lambda self: self[2])


class Vertex:
    """A feedback vertex as PyOpenGL gives it: ``vertex``, ``color`` and ``texture`` (None
    where the buffer type has none)."""
    __slots__ = ("vertex", "color", "texture")

    def __init__(self, vertex, color=None, texture=None):
        self.vertex, self.color, self.texture = vertex, color, texture

    def __repr__(self):
        return f"Vertex({self.vertex!r}, {self.color!r}, {self.texture!r})"


def select_records(buffer, hits):
    out, i = [], 0
    for _ in range(hits):
        if i + 2 >= len(buffer):
            break
        count = int(buffer[i])
        out.append(GLSelectRecord(int(buffer[i + 1]), int(buffer[i + 2]), [int(v) for v in buffer[i + 3:i + 3 + count]]))
        i += 3 + count
    return out


def feedback_records(buffer, count, type):
    """PyOpenGL's parseFeedback: tuples of a token and its vertices (or its value)."""
    size, has_color, has_tex = FEEDBACK_TYPES[type]
    width = size + 4 * has_color + 4 * has_tex

    def vertex(i):
        v = buffer[i:i + size]
        col = buffer[i + size:i + size + 4] if has_color else None
        tex = buffer[i + size + 4 * has_color:i + width] if has_tex else None
        return Vertex(v, col, tex), i + width

    out, i = [], 0
    while i < count:
        token = int(buffer[i])
        i += 1
        if token in (E.GL_POINT_TOKEN, E.GL_BITMAP_TOKEN, E.GL_DRAW_PIXEL_TOKEN, E.GL_COPY_PIXEL_TOKEN):
            v, i = vertex(i)
            out.append((token, v))
        elif token in (E.GL_LINE_TOKEN, E.GL_LINE_RESET_TOKEN):
            a, i = vertex(i)
            b, i = vertex(i)
            out.append((token, a, b))
        elif token == E.GL_PASS_THROUGH_TOKEN:
            out.append((token, buffer[i]))
            i += 1
        elif token == E.GL_POLYGON_TOKEN:
            n = int(buffer[i])
            i += 1
            rec = [token]
            for _ in range(n):
                v, i = vertex(i)
                rec.append(v)
            out.append(tuple(rec))
        else:
            raise ValueError(f"unrecognised token {token} in the feedback buffer")
    return out


# --- entry points ------------------------------------------------------------------

@glfunc(listable=False)
def glRenderMode(c, mode):
    """Switch between GL_RENDER, GL_SELECT and GL_FEEDBACK.

    Returns, as PyOpenGL does: leaving GL_SELECT, the hit records (:class:`GLSelectRecord`
    list); leaving GL_FEEDBACK, the parsed feedback (tuples of a token and :class:`Vertex`);
    leaving GL_RENDER, 0. Where the buffer overflowed, -1 (GL's value; PyOpenGL raises).
    """
    if mode not in (E.GL_RENDER, E.GL_SELECT, E.GL_FEEDBACK):
        invalid_enum(c)
        return 0
    # no buffer, or one of size 0: an error, and the mode changes all the same, as in Mesa
    # (nothing is recorded)
    if mode == E.GL_SELECT and (c.select is None or not len(c.select.buffer)):
        invalid_operation(c)
        c.select = c.select or Selection(np.zeros(0, np.uint32))
    if mode == E.GL_FEEDBACK and (c.feedback is None or not len(c.feedback.buffer)):
        invalid_operation(c)
        c.feedback = c.feedback or Feedback(np.zeros(0, np.float32), E.GL_2D)
    result = 0
    if c.render_mode == E.GL_SELECT:
        s = c.select
        s.flush_hit()
        result = -1 if s.count > len(s.buffer) else select_records(s.buffer, s.hits)
        s.count = s.hits = 0
        s.names = []
    elif c.render_mode == E.GL_FEEDBACK:
        f = c.feedback
        result = -1 if f.count > len(f.buffer) else feedback_records(f.buffer, f.count, f.type)
        f.count = 0
        f.reset = False
    c.render_mode = mode
    return result


@glfunc(listable=False)
def glSelectBuffer(c, size, buffer=None):
    """The selection buffer: ``size`` GLuint values, a new ``(size,) uint32`` array unless one
    is given; returns it (PyOpenGL's convention). GL_INVALID_OPERATION in GL_SELECT mode."""
    if size < 0:                        # Mesa checks the size before the mode
        return invalid_value(c)
    if c.render_mode == E.GL_SELECT:
        return invalid_operation(c)
    if buffer is None:
        buffer = np.zeros(int(size), np.uint32)
    elif not isinstance(buffer, np.ndarray) or buffer.dtype != np.uint32 or buffer.size < size:
        raise ValueError(f"glSelectBuffer needs a uint32 NumPy array of at least {size} values")
    c.select = Selection(buffer.reshape(-1)[:int(size)])
    return buffer


@glfunc(listable=False)
def glFeedbackBuffer(c, size, type, buffer=None):
    """The feedback buffer: ``size`` floats of vertex layout ``type`` (GL_2D, GL_3D, GL_3D_COLOR,
    GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE); a new ``(size,) float32`` array unless one is
    given; returns it."""
    if c.render_mode == E.GL_FEEDBACK:
        return invalid_operation(c)
    if size < 0:                        # Mesa checks the size before the type
        return invalid_value(c)
    if type not in FEEDBACK_TYPES:
        return invalid_enum(c)
    if buffer is None:
        buffer = np.zeros(int(size), np.float32)
    elif not isinstance(buffer, np.ndarray) or buffer.dtype != np.float32 or buffer.size < size:
        raise ValueError(f"glFeedbackBuffer needs a float32 NumPy array of at least {size} values")
    c.feedback = Feedback(buffer.reshape(-1)[:int(size)], type)
    return buffer


def _names(c):
    """The selection state, where the name-stack calls act (they are ignored unless selecting)."""
    return c.select if c.render_mode == E.GL_SELECT else None


@glfunc()
def glInitNames(c):
    s = _names(c)
    if s is not None:
        s.flush_hit()
        s.names = []


@glfunc()
def glPushName(c, name):
    s = _names(c)
    if s is None:
        return
    s.flush_hit()
    if len(s.names) >= MAX_NAME_STACK_DEPTH:
        return c.set_error(E.GL_STACK_OVERFLOW)
    s.names.append(int(name))


@glfunc()
def glPopName(c):
    s = _names(c)
    if s is None:
        return
    s.flush_hit()
    if not s.names:
        return c.set_error(E.GL_STACK_UNDERFLOW)
    s.names.pop()


@glfunc()
def glLoadName(c, name):
    s = _names(c)
    if s is None:
        return
    if not s.names:
        return invalid_operation(c)
    s.flush_hit()
    s.names[-1] = int(name)


@glfunc()
def glPassThrough(c, token):
    """A marker in the feedback buffer: GL_PASS_THROUGH_TOKEN then ``token``."""
    if c.render_mode == E.GL_FEEDBACK:
        c.feedback.write(E.GL_PASS_THROUGH_TOKEN)
        c.feedback.write(float(token))


def feedback_state_values(c, pname):
    table = {E.GL_RENDER_MODE: (c.render_mode,), E.GL_MAX_NAME_STACK_DEPTH: (MAX_NAME_STACK_DEPTH,),
             E.GL_NAME_STACK_DEPTH: (len(c.select.names) if c.select is not None and c.render_mode == E.GL_SELECT
                                     else 0,),
             E.GL_SELECTION_BUFFER_SIZE: (len(c.select.buffer) if c.select is not None else 0,),
             E.GL_FEEDBACK_BUFFER_SIZE: (len(c.feedback.buffer) if c.feedback is not None else 0,),
             E.GL_FEEDBACK_BUFFER_TYPE: (c.feedback.type if c.feedback is not None else E.GL_2D,)}
    return table.get(pname)


EXTRA_STATE.append(feedback_state_values)

__all__ = ["glRenderMode", "glSelectBuffer", "glFeedbackBuffer", "glInitNames", "glPushName", "glPopName",
           "glLoadName", "glPassThrough", "GLSelectRecord"]
