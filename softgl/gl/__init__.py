"""An OpenGL 1.x facade with PyOpenGL's names and enum values: ``from softgl import gl``.

A PyOpenGL program runs on softgl by changing only its import. Make a context with
:func:`create_context`, draw with the usual calls, read the image back with
:func:`read_image` (or glReadPixels).

Errors follow GL: a bad enum, value or call order sets the code that glGetError
returns and the failing call changes nothing. Python-level misuse that GL has no
code for (a sequence of the wrong length, client data shorter than a draw needs)
raises ``ValueError`` naming the problem, before any state changes.
"""
from ._enums import *  # noqa: F401,F403
from .context import Context, GLError, CURRENT
from .vertices import *  # noqa: F401,F403
from .transforms import *  # noqa: F401,F403
from .lighting import *  # noqa: F401,F403
from .raster import *  # noqa: F401,F403
from .queries import *  # noqa: F401,F403
from .textures import *  # noqa: F401,F403
from .vertices import draw_primitives  # noqa: F401


def create_context(width, height):
    """Make an offscreen RGBA8 + 24-bit depth + 8-bit stencil context and make it current.

    Parameters
    ----------
    width, height : int
        Framebuffer size in pixels, 1 to 16384 each.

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
    if CURRENT[0] is not None and CURRENT[0] is not ctx and CURRENT[0].pending:
        CURRENT[0].flush()
    CURRENT[0] = ctx
    return ctx


def make_current(ctx):
    """Make an existing :class:`Context` the one GL calls draw into."""
    if not isinstance(ctx, Context):
        raise ValueError(f"make_current needs a softgl.gl.Context, got {type(ctx).__name__}")
    if CURRENT[0] is not None and CURRENT[0] is not ctx and CURRENT[0].pending:
        CURRENT[0].flush()
    CURRENT[0] = ctx


def read_image():
    """The current framebuffer's colour as an (H, W, 4) uint8 array, top row first."""
    from .context import current
    return current().fb.image()
