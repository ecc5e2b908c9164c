"""An OpenGL 1.x facade with PyOpenGL's names and enum values: ``from softgl import gl``.

A PyOpenGL program runs on softgl by changing only its import. Make a context with
:func:`create_context`, draw with the usual calls, read the image back with
:func:`read_image` (or glReadPixels).

The current context is per thread, as in GL: each thread makes its own current with
:func:`create_context` or :func:`make_current`, and threads drawing into their own
contexts at once give the images each gives alone. A context is current in one thread
at a time; ``make_current(None)`` hands it on.

Errors follow GL: a bad enum, value or call order sets the code that glGetError
returns and the failing call changes nothing. Python-level misuse that GL has no
code for (a sequence of the wrong length, client data shorter than a draw needs)
raises ``ValueError`` naming the problem, before any state changes.
"""
import sys as _sys
import threading

from ._enums import *  # noqa: F401,F403
from .context import Context, GLError, CURRENT
from .immediate import *  # noqa: F401,F403
from .client_arrays import *  # noqa: F401,F403
from .display_lists import *  # noqa: F401,F403
from .primitives import *  # noqa: F401,F403
from .transforms import *  # noqa: F401,F403
from .lighting import *  # noqa: F401,F403
from .pixel_transfer import *  # noqa: F401,F403
from .drawpixels import *  # noqa: F401,F403
from .accum import *  # noqa: F401,F403
from .draw_buffers import *  # noqa: F401,F403
from .framebuffer_objects import *  # noqa: F401,F403
from .raster import *  # noqa: F401,F403
from .queries import *  # noqa: F401,F403
from .textures.objects import *  # noqa: F401,F403
from .textures.images import *  # noqa: F401,F403
from .textures.volumes import *  # noqa: F401,F403
from .textures.parameters import *  # noqa: F401,F403
from .textures.texenv import *  # noqa: F401,F403
from .textures.texgen import *  # noqa: F401,F403
from .bitmap import *  # noqa: F401,F403
from .attrib import *  # noqa: F401,F403
from .stipple import *  # noqa: F401,F403
from .evaluators import *  # noqa: F401,F403
from .feedback import *  # noqa: F401,F403
from .buffers import *  # noqa: F401,F403
from .arrays import *  # noqa: F401,F403
from .occlusion import *  # noqa: F401,F403
from .points import *  # noqa: F401,F403
from .logic_op import *  # noqa: F401,F403
from .multisample import *  # noqa: F401,F403
from .color_index import *  # noqa: F401,F403
from .compressed import *  # noqa: F401,F403
from .imaging import *  # noqa: F401,F403
from .shaders import *  # noqa: F401,F403
from .primitives import draw_primitives  # noqa: F401
from .ctypes_types import *  # noqa: F401,F403
from . import aliases as _aliases

# ctypes' conversion of the integer-typed calls' arguments (glColor3ub(300) is glColor3ub(44))
globals().update(_aliases.integer_calls(_sys.modules[__name__]))

# PyOpenGL's own names (glRotate, glVertexPointerd, glReadPixelsf, GL_TEXTURE0_ARB ...) for
# the calls above; see softgl.gl.aliases. Keep this after every module's import: a name is
# made only for a call already here (glRasterPos once glRasterPos2d ... exist)
for _name, _value in {**_aliases.short_aliases(_sys.modules[__name__]), **_aliases.typed_calls(_sys.modules[__name__]),
                      **_aliases.extension_aliases(_sys.modules[__name__])}.items():
    globals().setdefault(_name, _value)
del _name, _value
glCallLists = _aliases.pyopengl_call_lists(glCallLists)  # noqa: F405


def create_context(width, height, double_buffered=False):
    """Make an offscreen RGBA8 + 24-bit depth + 8-bit stencil + 16-bit accumulation context
    and make it current.

    Parameters
    ----------
    width, height : int
        Framebuffer size in pixels, 1 to 16384 each.
    double_buffered : bool, default False
        Give it a back buffer, drawn into and read from by default and copied to the front
        by :func:`swap_buffers` (a GLUT_DOUBLE window); single-buffered, as OSMesa's
        contexts are, every colour buffer name means the one front buffer.

    Returns
    -------
    Context
        The new current context; the viewport and scissor box cover the whole framebuffer.
    """
    for name, v in (("width", width), ("height", height)):
        if not isinstance(v, (int,)) and not (hasattr(v, "__index__")):
            raise ValueError(f"context {name} must be an integer, got {v!r}")
        if not 1 <= int(v) <= 16384:
            raise ValueError(f"context {name} must be between 1 and 16384, got {v}")
    ctx = Context(int(width), int(height))
    # the pixel-path state exists from the start, so glPushAttrib saves it
    from .draw_buffers import make_double_buffered, color_buffers
    from .pixel_transfer import transfer
    from .drawpixels import zoom
    from .accum import accum_plane
    transfer(ctx), zoom(ctx), accum_plane(ctx)
    make_double_buffered(ctx) if double_buffered else color_buffers(ctx)
    make_current(ctx)
    return ctx


def make_current(ctx):
    """Make an existing :class:`Context` the one this thread's GL calls draw into.

    The current context is per thread, as in GL: each thread has its own, and threads
    drawing into different contexts at once give the images each would give alone. A
    context is current in at most one thread at a time (GLX and WGL refuse the same);
    ``make_current(None)`` releases the calling thread's context so another thread may
    take it, and a context whose thread has ended is free.

    Parameters
    ----------
    ctx : Context or None
        The context to draw into, or None for none.

    Raises
    ------
    GLError
        If ``ctx`` is current in another live thread.
    """
    if ctx is not None and not isinstance(ctx, Context):
        raise ValueError(f"make_current needs a softgl.gl.Context or None, got {type(ctx).__name__}")
    me = threading.current_thread()
    with _OWNERS_LOCK:
        owner = getattr(ctx, "owner_thread", None)
        if ctx is not None and owner is not None and owner is not me and owner.is_alive():
            raise GLError(f"this context is current in thread {owner.name!r}: a context is current "
                          "in one thread at a time; call make_current(None) there first")
        old = CURRENT.ctx
        if old is not None and old is not ctx:
            if old.pending:
                old.flush()
            old.owner_thread = None
        if ctx is not None:
            ctx.owner_thread = me
        CURRENT.ctx = ctx


_OWNERS_LOCK = threading.Lock()


def read_image():
    """The current context's front colour buffer (what a window shows) as an (H, W, 4)
    uint8 array, top row first."""
    from .context import current
    from .draw_buffers import front_plane
    return front_plane(current())[::-1].copy()


def swap_buffers():
    """Copy the current context's back buffer to its front (glutSwapBuffers; nothing for a
    single-buffered context)."""
    from .context import current
    from .draw_buffers import swap_buffers as swap
    swap(current())


# PyOpenGL's module of the glGet* calls, which its `from OpenGL.GL import *` also brings
from . import glget  # noqa: E402,F401
