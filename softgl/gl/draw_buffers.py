"""The colour buffers of the default framebuffer: front and back, glDrawBuffer and
glReadBuffer (GL 2.1 sections 4.2.1 and 4.3.3), and swapping.

A single-buffered context (an offscreen context, as OSMesa's; a GLUT window without
GLUT_DOUBLE) has one colour buffer, the front one: every name of a left buffer
(GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LEFT, GL_FRONT_LEFT, GL_BACK_LEFT) draws into
and reads from it, as Mesa's OSMesa does. A double-buffered context draws into and
reads from the back buffer initially, and :func:`swap_buffers` copies the back buffer
to the front. There are no right (stereo) or auxiliary buffers: naming one is
GL_INVALID_OPERATION, as in Mesa with 0 aux buffers; GL_NONE discards colour writes.

``Framebuffer.color`` is always the plane being drawn into, so the rest of the pipeline
draws without knowing about buffers. GL_FRONT_AND_BACK of a double-buffered context draws
each fragment into both (GL 2.1 section 4.2.1: blending, logic ops and masks against each
buffer's own colour, the depth and stencil tests and writes once): every write of colour
goes through :func:`each_draw_plane`, which draws into the back, puts depth and stencil
back as they were and draws the same into the front. Depth and stencil results never
depend on the colour buffer, so the second pass gives the same fragments and the same
depth and stencil, as Mesa's one pass into two colour buffers does.
"""
import numpy as np

from . import _enums as E
from .dispatch import glfunc, invalid_enum, invalid_operation, invalid_value

FRONT_NAMES = (E.GL_FRONT, E.GL_FRONT_LEFT)
BACK_NAMES = (E.GL_BACK, E.GL_BACK_LEFT)
BOTH_NAMES = (E.GL_FRONT_AND_BACK, E.GL_LEFT)
MISSING_NAMES = (E.GL_RIGHT, E.GL_FRONT_RIGHT, E.GL_BACK_RIGHT) + tuple(E.GL_AUX0 + i for i in range(4))
BUFFER_NAMES = (E.GL_NONE,) + FRONT_NAMES + BACK_NAMES + BOTH_NAMES + MISSING_NAMES


class ColorBuffers:
    """The front plane, the back plane (double-buffered only) and the plane GL_NONE draws
    into. Which buffers are drawn and read is context state, ``c.draw_buffer`` and
    ``c.read_buffer`` (GL_COLOR_BUFFER_BIT and GL_PIXEL_MODE_BIT state);
    :func:`select_buffers` points the framebuffer at the draw plane."""

    def __init__(self, fb, double=False):
        self.double = double
        self.front = fb.color
        self.back = fb.color.copy() if double else None
        self.discard = None          # the plane GL_NONE draws into
        self.selected = None         # the draw buffer fb.color was last pointed for

    def plane(self, name):
        """The plane a buffer name draws into or reads from (None for GL_NONE)."""
        if name == E.GL_NONE:
            return None
        if not self.double or name in FRONT_NAMES:
            return self.front
        return self.back


def color_buffers(c):
    """The context's colour buffers, made (single-buffered) on first use."""
    b = getattr(c, "color_buffers", None)
    if b is None or b.front.shape != c._fb.color.shape:
        b = c.color_buffers = ColorBuffers(c._fb)
        c.draw_buffer = c.read_buffer = E.GL_FRONT
        b.selected = E.GL_FRONT
    return b


def make_double_buffered(c):
    """Give context ``c`` a back buffer and make it the draw and read buffer (a GLUT_DOUBLE window)."""
    b = c.color_buffers = ColorBuffers(c.fb, double=True)
    c.draw_buffer = c.read_buffer = E.GL_BACK
    select_buffers(c)
    return b


def select_buffers(c):
    """Point the framebuffer's colour plane at ``c.draw_buffer`` (after glDrawBuffer, or
    after glPopAttrib puts an older choice back)."""
    fb = c.fb
    b = color_buffers(c)
    name = c.draw_buffer
    if name == b.selected:
        return
    target = b.plane(name)
    if target is None:
        if b.discard is None or b.discard.shape != b.front.shape:
            b.discard = np.zeros_like(b.front)
        target = b.discard
    fb.color = target
    b.selected = name


def draw_planes(c):
    """``[(plane, output)]``: the colour planes a draw writes, each with the fragment shader
    output it takes (``gl_FragData[output]``; everything else writes the same colour to
    each): the draw buffers glDrawBuffers named, in order, less those that are GL_NONE or
    name an attachment point with nothing attached; GL_FRONT_AND_BACK of a double-buffered
    window is its back and its front plane."""
    b = color_buffers(c)
    fbo = c.fbo.installed if c.fbo is not None else None
    if fbo is not None:
        return fbo.draw_planes()
    out = []
    for k, name in enumerate((c.draw_buffer,) + c.more_draw_buffers):
        if name == E.GL_NONE:
            continue
        if b.double and name in BOTH_NAMES:
            out += [(b.back, k), (b.front, k)]
        else:
            out.append((b.plane(name), k))
    return out


def each_draw_plane(c, draw):
    """Run ``draw()``, which writes colour into ``c.fb.color``, once into every plane of
    :func:`draw_planes`, with ``c.draw_output`` the shader output that plane takes, and
    return the first pass's result. Each pass after the first starts from the depth and
    stencil the first did (GL 2.1 section 4.2.1: the depth and stencil tests and writes
    happen once per fragment, and their results never depend on the colour buffer), so
    the last leaves them as one pass into every buffer would. With no plane, a single pass
    into ``c.fb.color`` (a plane nothing reads) still tests and writes depth and stencil."""
    planes = draw_planes(c)
    fb = c._fb
    if not planes:
        planes = [(fb.color, 0)]
    if len(planes) == 1 and planes[0] == (fb.color, 0):
        return draw()
    first = fb.color
    saved = (fb.depth.copy(), fb.stencil.copy()) if len(planes) > 1 else None
    result = None
    try:
        for k, (plane, output) in enumerate(planes):
            if k:
                fb.depth[...], fb.stencil[...] = saved
            fb.color, c.draw_output = plane, output
            done = draw()
            if k == 0:
                result = done
    finally:
        fb.color, c.draw_output = first, 0
    return result


def _check(c, name):
    if E.GL_COLOR_ATTACHMENT0 <= name < E.GL_COLOR_ATTACHMENT0 + 8:
        invalid_operation(c)            # an object's buffer named for the window (Mesa)
        return False
    if name not in BUFFER_NAMES:
        invalid_enum(c)
        return False
    if name in MISSING_NAMES:
        invalid_operation(c)
        return False
    return True


@glfunc()
def glDrawBuffer(c, mode):
    """Choose the colour buffer(s) drawn into: GL_FRONT, GL_BACK, GL_FRONT_AND_BACK, GL_LEFT,
    GL_FRONT_LEFT, GL_BACK_LEFT or GL_NONE (a right or aux buffer: GL_INVALID_OPERATION)."""
    if c.fbo is not None and c.fbo.installed is not None:
        from .framebuffer_objects import set_buffer
        set_buffer(c, "draw", mode)
    elif _check(c, mode):
        color_buffers(c)
        c.draw_buffer, c.more_draw_buffers = mode, ()
        select_buffers(c)


@glfunc()
def glReadBuffer(c, mode):
    """Choose the colour buffer glReadPixels, glCopyPixels, glCopyTexImage and glAccum read."""
    if c.fbo is not None and c.fbo.installed is not None:
        from .framebuffer_objects import set_buffer
        set_buffer(c, "read", mode)
    elif _check(c, mode):
        color_buffers(c)
        c.read_buffer = mode


MAX_DRAW_BUFFERS = 8        # as Mesa's llvmpipe
_DRAW_BUFFERS_NAMES = (E.GL_NONE, E.GL_FRONT_LEFT, E.GL_FRONT_RIGHT, E.GL_BACK_LEFT, E.GL_BACK_RIGHT,
                       *(E.GL_AUX0 + i for i in range(4)), *(E.GL_COLOR_ATTACHMENT0 + i for i in range(16)))
_COLOR_ATTACHMENTS = tuple(E.GL_COLOR_ATTACHMENT0 + i for i in range(MAX_DRAW_BUFFERS))


@glfunc()
def glDrawBuffers(c, *args):
    """glDrawBuffers(n, bufs) or (bufs): the colour buffers fragments are written to, at most
    GL_MAX_DRAW_BUFFERS (8): buffer k takes a fragment shader's ``gl_FragData[k]``, and
    everything else (``gl_FragColor``, the fixed-function pipeline, glClear) writes the same
    colour into each (GL 2.1 section 4.2.1). A framebuffer object's buffers are its colour
    attachment points, the window's GL_FRONT_LEFT and GL_BACK_LEFT; GL_NONE writes nowhere.
    The names glDrawBuffer takes for several buffers (GL_FRONT, GL_LEFT, GL_FRONT_AND_BACK;
    GL_BACK but as the window's one buffer) are GL_INVALID_ENUM; a buffer named twice, an
    attachment point for the window or a window buffer for an object is
    GL_INVALID_OPERATION, as in Mesa."""
    bufs = args[-1]
    names = [int(bufs)] if isinstance(bufs, (int, np.integer)) else [int(b) for b in np.asarray(bufs).reshape(-1)]
    n = int(args[0]) if len(args) == 2 else len(names)
    if n < 0 or n > MAX_DRAW_BUFFERS or n > len(names):
        return invalid_value(c)
    names = names[:n]
    fbo = c.fbo is not None and c.fbo.installed is not None
    b = color_buffers(c)
    seen = []
    for name in names:
        if name == E.GL_BACK and not fbo:       # the window's back buffer, alone (GL 4.5 section 17.4.1)
            if n != 1:
                return invalid_operation(c)
            continue
        if name not in _DRAW_BUFFERS_NAMES:
            return invalid_enum(c)
        if name == E.GL_NONE:
            continue
        attachment = name >= E.GL_COLOR_ATTACHMENT0
        if attachment != fbo or (attachment and name not in _COLOR_ATTACHMENTS) or name in MISSING_NAMES:
            return invalid_operation(c)
        # a buffer named twice; in a single-buffered window GL_FRONT_LEFT and GL_BACK_LEFT are one
        same = name if fbo else id(b.plane(name))
        if same in seen:
            return invalid_operation(c)
        seen.append(same)
    names = tuple(names) or (E.GL_NONE,)
    if fbo:
        from .framebuffer_objects import set_buffer
        set_buffer(c, "draw", names)
    else:
        color_buffers(c)
        c.draw_buffer, c.more_draw_buffers = names[0], names[1:]
        select_buffers(c)


def read_color_plane(c):
    """The ``(H, W, 4) uint8`` plane of the read buffer (zeros under GL_NONE), of the
    framebuffer object bound for reading if one is (:mod:`softgl.gl.framebuffer_objects`)."""
    fb = c.fb
    if c.fbo is not None:
        from .framebuffer_objects import read_plane
        plane = read_plane(c)
        if plane is not None:
            return plane
    b = color_buffers(c)
    plane = b.plane(c.read_buffer)
    return np.zeros_like(fb.color) if plane is None else plane


def reads_nothing(c):
    """Whether the read buffer is GL_NONE (glReadPixels and glCopyPixels of colour then set
    GL_INVALID_OPERATION, as in Mesa)."""
    color_buffers(c)
    s = c.fbo
    if s is not None and s.read != s.draw:
        return (s.objects[s.read].read_buffer if s.read else s.window.read_buffer) == E.GL_NONE
    return c.read_buffer == E.GL_NONE


def front_plane(c):
    """The front buffer's plane: what a window shows (whatever framebuffer object is bound)."""
    c.fb
    if c.fbo is not None and c.fbo.window is not None:
        return c.fbo.window.buffers.front
    return color_buffers(c).front


def swap_buffers(c):
    """Copy the back buffer to the front (the back keeps its contents, as Mesa's swap leaves
    them); a single-buffered context has nothing to swap."""
    fb = c.fb
    b = color_buffers(c)
    if b.double:
        b.front[...] = b.back
    return fb


def buffer_state_values(c, pname):
    b = color_buffers(c)
    read = c.read_buffer
    s = c.fbo
    if s is not None and s.read != s.draw:          # the read framebuffer's own choice
        read = s.objects[s.read].read_buffer if s.read else s.window.read_buffer
    if E.GL_DRAW_BUFFER0 <= pname < E.GL_DRAW_BUFFER0 + MAX_DRAW_BUFFERS:
        names = (c.draw_buffer,) + c.more_draw_buffers
        k = pname - E.GL_DRAW_BUFFER0
        return (names[k] if k < len(names) else E.GL_NONE,)
    return {E.GL_DRAW_BUFFER: (c.draw_buffer,),
            E.GL_MAX_DRAW_BUFFERS: (MAX_DRAW_BUFFERS,), E.GL_READ_BUFFER: (read,), E.GL_DOUBLEBUFFER: (int(b.double),),
            E.GL_AUX_BUFFERS: (0,), E.GL_STEREO: (0,)}.get(pname)


__all__ = ["glDrawBuffer", "glReadBuffer", "glDrawBuffers"]
