"""PyOpenGL's Python-side checks of gluNurbsCurve and gluNurbsSurface (``OpenGL/GLU/glunurbs.py``).

PyOpenGL's GLU raises :class:`~softgl.pyopengl.errors.GLUError` in one place only: its
wrappers of the two NURBS calls look at the arrays before libGLU sees them.

==============================================  ==========================================
check                                           when
==============================================  ==========================================
``control`` is 2-D (curve) or 3-D (surface)     always
order (``len(knots) - len(control)``) in 1..8   ``OpenGL.ERROR_CHECKING`` (read at the call)
and ``len(knots) >= 2 * order``
no knot below the first one                     ``OpenGL.ERROR_CHECKING``
a surface's knots cover its control net         always
==============================================  ==========================================

The knot check is PyOpenGL's as written: it compares each knot with the first only, so
``[0, 0, 1, 0.5]`` passes (libGLU then reports it through the NURBS error callback, as
softgl.glu does). Each message is PyOpenGL's. Everything else GLU reports as libGLU does:
a return code (gluBuild2DMipmaps), the error callback (quadrics, tessellators, NURBS),
``ValueError("Projection failed!")``-style errors (gluProject), and no GL error check.
"""
import functools

import numpy as np

from .errors import GLUError

MAX_ORDER = 8


def check_order(order, knot_count, name):
    if order < 1:
        raise GLUError(f"{name} should be 1 or more, is {order}")
    if order > MAX_ORDER:
        raise GLUError(f"{name} should be {MAX_ORDER} or less, is {order}")
    if knot_count < 2 * order:
        raise GLUError(f"Knotcount must be at least 2x {name} is {knot_count} should be at least {2 * order}")


def check_knots(knots, name):
    first = knots[0] if len(knots) else None
    for knot in knots[1:]:
        if knot < first:
            raise GLUError(f"{name} has decreasing knot {knot} after {first}")


def _floats(values):
    return np.asarray(values, np.float32)


def checked_curve(base, checking):
    """``gluNurbsCurve(nurb, knots, control, type)`` with PyOpenGL's checks first;
    ``checking()`` says whether ``OpenGL.ERROR_CHECKING`` is on."""
    @functools.wraps(base)
    def gluNurbsCurve(nurb, knots, control, type):
        knots_ = _floats(knots).reshape(-1)
        control_ = _floats(control)
        if control_.ndim != 2:
            raise GLUError("Need a 2-dimensional control array")
        order = knots_.size - control_.shape[0]
        if checking():
            check_order(order, knots_.size, "order of NURBS curve")
            check_knots(knots_, "knots of NURBS curve")
        return base(nurb, knots, control, type)
    return gluNurbsCurve


def checked_surface(base, checking):
    """``gluNurbsSurface(nurb, sKnots, tKnots, control, type)`` with PyOpenGL's checks first."""
    @functools.wraps(base)
    def gluNurbsSurface(nurb, sKnots, tKnots, control, type):
        s_knots, t_knots = _floats(sKnots).reshape(-1), _floats(tKnots).reshape(-1)
        control_ = _floats(control)
        if control_.ndim != 3:
            raise GLUError("Need a 3-dimensional control array")
        length, width = control_.shape[:2]
        s_order, t_order = s_knots.size - length, t_knots.size - width
        if checking():
            check_order(s_order, s_knots.size, "sOrder of NURBS surface")
            check_order(t_order, t_knots.size, "tOrder of NURBS surface")
            check_knots(s_knots, "sKnots of NURBS surface")
            check_knots(t_knots, "tKnots of NURBS surface")
        if (s_knots.size - s_order) * (t_knots.size - t_order) != length * width:
            raise GLUError("Invalid NURB structure")
        return base(nurb, sKnots, tKnots, control, type)
    return gluNurbsSurface
