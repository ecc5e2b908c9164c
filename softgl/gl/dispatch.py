"""How a GL call reaches the current context: display-list recording and the glBegin/glEnd rule."""
import functools

import numpy as np

from . import _enums as E
from .context import CURRENT, current


# Exceptions of arithmetic on the arguments; the facade's own ValueErrors (Python-level
# misuse GL has no code for, see softgl.gl) are not among them and still raise.
NUMERIC_FAILURES = (ArithmeticError, np.linalg.LinAlgError)


def record(c, call, args=()):
    """Append ``call(*args)`` to the display list that ``c`` is compiling, if any.

    Returns True when the caller must do nothing more now (GL_COMPILE), False when it runs
    as well: no list is being compiled, or GL_COMPILE_AND_EXECUTE. A list is replayed with
    nothing being compiled (:func:`softgl.gl.display_lists.glCallList`), so a call that
    records itself simply runs when it is replayed.
    """
    if c.compiling is None:
        return False
    c.compiling.append((call, args))
    return c.compile_mode == E.GL_COMPILE


def glfunc(listable=True, inside_begin=False, queues=False):
    """Make ``impl(ctx, *args)`` a GL entry point ``name(*args)``.

    ``listable`` calls are recorded while a display list is being compiled (and run
    only under GL_COMPILE_AND_EXECUTE); calls not allowed between glBegin and glEnd
    set GL_INVALID_OPERATION there and do nothing, as GL 2.1 section 2.6.3 says.
    Every call first draws the immediate-mode draws the context has queued, except
    ``queues`` calls (glBegin, glEnd), which leave the queue to grow.
    """
    def wrap(impl):
        @functools.wraps(impl)
        def entry(*args):
            c = CURRENT.ctx or current()
            # the test of c.compiling first spares every call outside a list a function call
            if listable and c.compiling is not None and record(c, entry, args):
                return None
            if not inside_begin and c.prim_mode is not None:
                c.set_error(E.GL_INVALID_OPERATION)
                return None
            if c.pending and not queues:
                c.flush()
            try:
                return impl(c, *args)
            except NUMERIC_FAILURES:
                # a backstop: arguments no case above foresaw (an overflow, a singular matrix)
                # are a bad value to GL, never a traceback
                c.set_error(E.GL_INVALID_VALUE)
                return None
        entry.impl = impl
        return entry
    return wrap


def invalid_enum(c):
    c.set_error(E.GL_INVALID_ENUM)


def invalid_value(c):
    c.set_error(E.GL_INVALID_VALUE)


def invalid_operation(c):
    c.set_error(E.GL_INVALID_OPERATION)
