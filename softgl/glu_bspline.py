"""B-spline and NURBS evaluation in NumPy, for GLU's NURBS renderer (:mod:`softgl.glu_nurbs`).

A curve of order ``k`` (degree ``k - 1``) has ``n`` control points and ``n + k`` knots;
it is defined on ``[knots[k-1], knots[n]]`` and is one polynomial piece per non-empty
knot span. Rational maps (GL_MAP*_VERTEX_4, GLU_MAP1_TRIM_3) are evaluated in homogeneous
coordinates and divided afterwards. Algorithms A2.1-A2.3 of Piegl & Tiller, *The NURBS
Book*, 2nd ed., vectorised over parameter values.
"""
import numpy as np


def spans(knots, order, count):
    """The non-empty knot spans of the valid range: a list of ``(index, t0, t1)`` with
    ``knots[index] <= t < knots[index + 1]``."""
    out = []
    for i in range(order - 1, count):
        if knots[i + 1] > knots[i]:
            out.append((i, float(knots[i]), float(knots[i + 1])))
    return out


def basis(knots, order, span, t, derivative=False):
    """The ``order`` basis functions non-zero on ``span`` at parameters ``t``.

    Returns ``(len(t), order)`` float64 values N[span-order+1 .. span](t), and with
    ``derivative`` also their first derivatives.
    """
    t = np.asarray(t, np.float64)
    k = order
    left = np.zeros((k, len(t)))
    right = np.zeros((k, len(t)))
    n = np.zeros((k, k, len(t)))          # n[j][r]: degree-j functions, Piegl & Tiller's ndu
    n[0, 0] = 1.0
    for j in range(1, k):
        left[j] = t - knots[span + 1 - j]
        right[j] = knots[span + j] - t
        saved = np.zeros(len(t))
        for r in range(j):
            den = right[r + 1] + left[j - r]
            tmp = np.divide(n[j - 1, r], den, out=np.zeros(len(t)), where=den != 0)
            n[j, r] = saved + right[r + 1] * tmp
            saved = left[j - r] * tmp
        n[j, j] = saved
    values = n[k - 1].T
    if not derivative:
        return values
    if k == 1:
        return values, np.zeros_like(values)
    d = np.zeros((len(t), k))
    for r in range(k):
        # N'_{i,p} = p (N_{i,p-1} / (u_{i+p} - u_i) - N_{i+1,p-1} / (u_{i+p+1} - u_{i+1}))
        i = span - k + 1 + r
        p = k - 1
        if r >= 1:
            den = knots[i + p] - knots[i]
            if den != 0:
                d[:, r] += p * n[k - 2, r - 1] / den
        if r <= k - 2:
            den = knots[i + p + 1] - knots[i + 1]
            if den != 0:
                d[:, r] -= p * n[k - 2, r] / den
    return values, d


def curve(knots, order, points, span, t, derivative=False):
    """Points (and first derivatives) of the curve piece on ``span`` at ``t``: ``points``
    is ``(n, c)``; returns ``(len(t), c)`` arrays, homogeneous when the points are."""
    rows = points[span - order + 1:span + 1]
    if derivative:
        b, db = basis(knots, order, span, t, True)
        return b @ rows, db @ rows
    return basis(knots, order, span, t) @ rows


def surface(s_knots, s_order, t_knots, t_order, points, s_span, t_span, s, t, derivative=False):
    """The surface piece on spans ``(s_span, t_span)`` on the grid ``s x t``.

    ``points`` is ``(n_s, n_t, c)``; returns ``(len(s), len(t), c)`` values, and with
    ``derivative`` the partial derivatives along s and along t too.
    """
    return _piece(s_knots, s_order, t_knots, t_order, points, s_span, t_span, s, t, derivative, "ai,bj,ijc->abc")


def surface_points(s_knots, s_order, t_knots, t_order, points, s_span, t_span, s, t, derivative=False):
    """Like :func:`surface` at scattered parameters: the points ``(s[k], t[k])`` (``s`` and
    ``t`` of one length N) of the piece on ``(s_span, t_span)``; returns ``(N, c)`` values,
    and with ``derivative`` the partial derivatives along s and along t too."""
    return _piece(s_knots, s_order, t_knots, t_order, points, s_span, t_span, s, t, derivative, "ai,aj,ijc->ac")


def _piece(s_knots, s_order, t_knots, t_order, points, s_span, t_span, s, t, derivative, subscripts):
    """The piece on ``(s_span, t_span)`` at ``s`` and ``t`` combined by ``subscripts``
    (einsum's: the grid ``s x t``, or the points ``(s[k], t[k])``)."""
    block = points[s_span - s_order + 1:s_span + 1, t_span - t_order + 1:t_span + 1]
    bs, dbs = basis(s_knots, s_order, s_span, s, True)
    bt, dbt = basis(t_knots, t_order, t_span, t, True)
    value = np.einsum(subscripts, bs, bt, block)
    if not derivative:
        return value
    return value, np.einsum(subscripts, dbs, bt, block), np.einsum(subscripts, bs, dbt, block)


def bezier_net(knots, order, points, span):
    """The Bezier control points of the curve piece on ``span`` (``(order, c)``): the
    piece sampled at ``order`` points and the Bernstein system solved (exact for the
    polynomial piece, homogeneous coordinates included)."""
    t0, t1 = float(knots[span]), float(knots[span + 1])
    x = (np.arange(order) + 0.5) / order
    values = curve(knots, order, points, span, t0 + x * (t1 - t0))
    return np.linalg.solve(_bernstein(order, x), values)


def _bernstein(order, x):
    from math import comb
    p = order - 1
    return np.stack([comb(p, i) * x ** i * (1 - x) ** (p - i) for i in range(order)], 1)


def bezier_patch_net(s_knots, s_order, t_knots, t_order, points, s_span, t_span, box=None):
    """The ``(s_order, t_order, c)`` Bezier net of the surface piece on the two spans, or
    of its part over ``box = (s0, s1, t0, t1)``."""
    s0, s1 = float(s_knots[s_span]), float(s_knots[s_span + 1])
    t0, t1 = float(t_knots[t_span]), float(t_knots[t_span + 1])
    if box is not None:
        s0, s1, t0, t1 = box
    xs = (np.arange(s_order) + 0.5) / s_order
    xt = (np.arange(t_order) + 0.5) / t_order
    values = surface(s_knots, s_order, t_knots, t_order, points, s_span, t_span,
                     s0 + xs * (s1 - s0), t0 + xt * (t1 - t0))
    bs, bt = np.linalg.inv(_bernstein(s_order, xs)), np.linalg.inv(_bernstein(t_order, xt))
    return np.einsum("ia,jb,abc->ijc", bs, bt, values)
