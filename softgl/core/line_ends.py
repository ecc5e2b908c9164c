"""Where an aliased line's first and last pixels are, as Mesa's llvmpipe decides them.

GL 2.1 section 3.4.1 draws a line's pixels by the diamond-exit rule. llvmpipe (Mesa's
``lp_setup_line.c``, softgl's reference) approximates it per end point: it tests whether
the end point lies in its pixel's diamond, or on which side of it the line leaves, and
then lengthens or shortens the line along itself to the pixel edge so that a half-open
span along the major axis includes the first pixel and excludes the last exactly when
the rule says so. :func:`llvmpipe_line_ends` makes those moved end points (as new
vertices, their depth and varyings extended along the line), so softgl's line kernel,
which draws the pixels whose centres lie in ``[start, end)`` along the major axis, draws
the same pixels. The tests are evaluated in float32, as llvmpipe does.
"""
import numpy as np


SUBPIXEL = 256         # llvmpipe's FIXED_ONE: window positions on a 1/256-pixel grid


def snap(xy):
    """Window x, y on the 1/256-pixel grid (llvmpipe's subpixel_snap)."""
    return np.floor(xy * SUBPIXEL + 0.5) / SUBPIXEL


def _sign(v):
    return v >= 0


def _frac(v):
    return v - np.floor(v)


def llvmpipe_line_ends(win, var, segs, height=None):
    """Segments with llvmpipe's end points.

    Parameters
    ----------
    win : (N, 4) float64, window x, y, z and 1 / w_clip per vertex
    var : (N, K) float64, varyings per vertex
    segs : (S, 2) int32, vertex indices of each segment
    height : int, optional
        The framebuffer's height. llvmpipe counts y down from the top of a window-system
        buffer (Mesa's y-flipped viewport), and its tests are not symmetric in y (the
        fraction of y, the half-pixel ties), so where it is given the tests run on
        ``height - y``, as llvmpipe sees the line.

    Returns
    -------
    win, var : the inputs with 2 S rows appended (each segment's moved end points)
    segs : (S, 2) int64, indices of those rows (int64, as the kernels index vertices)
    x_major : (S,) uint8, 1 where llvmpipe draws the segment x-major: ``|dx| >= |dy|`` of its
        float32 end points before they move. Moved and snapped, a line within a rounding
        error of 45 degrees can lean the other way; the major axis decides which pixels the
        rest of its length draws (a 2-pixel-wide line's run is two rows, or two columns).
    """
    a, b = segs[:, 0].astype(np.int64), segs[:, 1].astype(np.int64)
    y_win = win[:, 1] if height is None else height - win[:, 1]
    x1, y1 = win[a, 0].astype(np.float32), y_win[a].astype(np.float32)
    x2, y2 = win[b, 0].astype(np.float32), y_win[b].astype(np.float32)
    dx, dy = x1 - x2, y1 - y2                      # llvmpipe's direction: from v2 to v1
    x1d, y1d = x1 - np.floor(x1) - np.float32(0.5), y1 - np.floor(y1) - np.float32(0.5)
    x2d, y2d = x2 - np.floor(x2) - np.float32(0.5), y2 - np.floor(y2) - np.float32(0.5)
    with np.errstate(divide="ignore", invalid="ignore"):
        dydx, dxdy = dy / dx, dx / dy
    half = np.float32(0.5)
    x_major = np.abs(dx) >= np.abs(dy)

    # X-major lines
    y2dx = np.where((y2d == -half) & (dy < 0), half, y2d)
    yint1 = _frac(y1) + x1d * dydx
    start_x = np.where(np.abs(x1d) + np.abs(y1d) < half, True,
                       np.where(_sign(x1d) == _sign(-dx), False,
                                np.where(_sign(-y1d) != _sign(dy), True, (yint1 < 1) & (yint1 > 0))))
    yint2 = _frac(y2) + x2d * dydx
    end_x = np.where(np.abs(x2d) + np.abs(y2dx) < half, False,
                     np.where(_sign(x2d) != _sign(-dx), False,
                              np.where(_sign(-y2dx) == _sign(dy), True, (yint2 < 1) & (yint2 > 0))))
    will_start_x = _sign(-x1d) != _sign(dx)
    will_end_x = (_sign(x2d) == _sign(-dx)) | (x2d == 0)
    step = np.where(dx < 0, -half, half)
    off1_x = np.where(will_start_x != start_x, -x1d + step, 0)
    off2_x = np.where(will_end_x != end_x, -x2d + step, 0)

    # Y-major lines
    x2dy = np.where((x2d == -half) & (dx < 0), half, x2d)
    xint1 = _frac(x1) + y1d * dxdy
    start_y = np.where(np.abs(x1d) + np.abs(y1d) < half, True,
                       np.where(_sign(-y1d) == _sign(dy), False,
                                np.where(_sign(x1d) != _sign(-dx), True, (xint1 < 1) & (xint1 > 0))))
    xint2 = _frac(x2) + y2d * dxdy
    end_y = np.where(np.abs(x2dy) + np.abs(y2d) < half, False,
                     np.where(_sign(-y2d) != _sign(dy), False,
                              np.where(_sign(x2dy) == _sign(-dx), True, (xint2 < 1) & (xint2 >= 0))))
    will_start_y = _sign(y1d) == _sign(dy)
    will_end_y = (_sign(-y2d) == _sign(dy)) | (y2d == 0)
    step = np.where(dy > 0, half, -half)
    off1_y = np.where(will_start_y != start_y, -y1d + step, 0)
    off2_y = np.where(will_end_y != end_y, -y2d + step, 0)

    # each end moved along the line by its offset on the major axis, then put on the
    # 1/256-pixel grid (llvmpipe snaps the moved ends); depth, 1/w and the varyings are those
    # of the original line at the moved end, as llvmpipe's planes come from the original
    # vertices: two copies of an edge drawn in opposite directions keep equal depths
    snapped = snap(win[:, :2])
    sa, sb = snapped[a], snapped[b]
    major = np.where(x_major, 0, 1)
    rows = np.arange(len(segs))
    du = sb[rows, major] - sa[rows, major]
    ends = []
    for p, off in ((np.stack([x1, y1], 1), np.where(x_major, off1_x, off1_y)),
                   (np.stack([x2, y2], 1), np.where(x_major, off2_x, off2_y))):
        slope = np.where(x_major, dydx, dxdy)
        off = off.astype(np.float64)
        moved = p.astype(np.float64) + np.where(x_major[:, None], np.stack([off, off * slope], 1),
                                                np.stack([off * slope, off], 1))
        moved = np.where(np.isfinite(moved), moved, p)
        if height is not None:
            moved[:, 1] = height - moved[:, 1]
        xy = snap(moved)
        t = np.where(du != 0, (xy[rows, major] - sa[rows, major]) / np.where(du != 0, du, 1), 0.0)
        q = win[a] + t[:, None] * (win[b] - win[a])       # z and 1/w are linear in window space
        q[:, :2] = xy
        ia, ib = (1.0 - t)[:, None] * win[a, 3:4], t[:, None] * win[b, 3:4]
        total = ia + ib
        v = (ia * var[a] + ib * var[b]) / np.where(total != 0, total, 1.0)   # perspective-correct
        ends.append((q, v))
    n, count = len(win), len(segs)
    win2 = np.concatenate([win, ends[0][0], ends[1][0]])
    var2 = np.concatenate([var, ends[0][1], ends[1][1]])
    segs2 = np.stack([np.arange(n, n + count), np.arange(n + count, n + 2 * count)], axis=1).astype(np.int64)
    return win2, var2, segs2, x_major.astype(np.uint8)


def llvmpipe_line_z_planes(win, segs, height):
    """Window z of each segment as llvmpipe's line set-up makes it (lp_setup_line.c,
    setup_line_coefficients): a plane ``z = a0 + dzdx * px + dzdy * py`` at the integer
    pixel index (px, py), py counted down from the top of the ``height``-row buffer, from
    the original float32 end points (not the moved ones), in float32 throughout.

    The plane steps along the major axis only ("the preferred wide-lines formula":
    ``dx * (1 + (dy/dx)^2) / (dx^2 + dy^2)``, which is ``1 / dx``) and starts from an end
    point: ``a0 = z1 - (dzdx * (x1 - 0.5) + dzdy * (y1 - 0.5))``. Two copies of an edge
    drawn in opposite directions (a wire shape's faces) so differ in the last bits, and the
    24-bit depth test keeps one copy or the other where llvmpipe does. Measured against
    freeglut's wire shapes on llvmpipe (not read from the source, where both cases start
    from the first vertex): an x-major line starts from its first vertex, a y-major one
    from its upper end (its copies then tie, and the first drawn stays).

    Returns ``(S, 3) float32``: a0, dzdx, dzdy per segment.
    """
    f = np.float32
    a, b = segs[:, 0].astype(np.int64), segs[:, 1].astype(np.int64)
    x1, y1, z1 = win[a, 0].astype(f), (height - win[a, 1]).astype(f), win[a, 2].astype(f)
    x2, y2, z2 = win[b, 0].astype(f), (height - win[b, 1]).astype(f), win[b, 2].astype(f)
    x_major = np.abs(x1 - x2) >= np.abs(y1 - y2)
    lower_first = ~x_major & (y1 > y2)
    x1, x2 = np.where(lower_first, x2, x1), np.where(lower_first, x1, x2)
    y1, y2 = np.where(lower_first, y2, y1), np.where(lower_first, y1, y2)
    z1, z2 = np.where(lower_first, z2, z1), np.where(lower_first, z1, z2)
    dx, dy = x1 - x2, y1 - y2
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        one_over_area = f(1.0) / (dx * dx + dy * dy)
        dydx, dxdy = dy / dx, dx / dy
        info_dx = np.where(x_major, dx * (f(1.0) + dydx * dydx), f(0.0)).astype(f)
        info_dy = np.where(x_major, f(0.0), dy * (f(1.0) + dxdy * dxdy)).astype(f)
        dz21 = z1 - z2
        dzdx = dz21 * info_dx * one_over_area
        dzdy = dz21 * info_dy * one_over_area
        a0 = z1 - (dzdx * (x1 - f(0.5)) + dzdy * (y1 - f(0.5)))
    planes = np.stack([a0, dzdx, dzdy], 1).astype(f)
    return np.where(np.isfinite(planes), planes, f(0.0)).astype(f)
