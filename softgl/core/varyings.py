"""Varyings: the per-vertex attributes the rasterizer interpolates, their column layout and
their interpolation (GL 2.1 section 3.5.1's perspective-correct attribute interpolation).

The vertex stage (:mod:`softgl.core.vertex`) writes ``var (N, K) float64``, one row per
vertex; the rasterizer weights three rows by a fragment's barycentrics.
"""
from numba import njit

# Columns of the Phong block (from ISTATE[I_PHONG_COLUMN]): eye-space position, normal, material row.
PHONG_POSITION, PHONG_NORMAL, PHONG_MATERIAL, PHONG_COUNT = 0, 3, 6, 7

# Varying columns that every vertex carries after the vertex stage. The short layout
# (V_SHORT columns) has the front colour and the fog distance; the long one (V_LONG)
# adds the back colour and the secondary colours, for two-sided lighting or separate
# specular. Texture coordinates follow, 4 per unit, from column ISTATE[I_VAR_TEX].
V_FRONT = 0          # front primary colour, RGBA
V_FOG = 4            # fog distance |z_eye|
V_BACK = 5           # back primary colour (two-sided lighting), RGBA
V_FRONT_SPEC = 9     # front secondary colour, RGB + unused
V_BACK_SPEC = 13     # back secondary colour
V_SHORT = 5
V_LONG = 17


def varying_width(long_layout, n_tex, phong=False):
    """Columns of the varyings array, and the first texture-coordinate column (after the
    Phong block when ``phong``; the block starts at ``V_LONG`` or ``V_SHORT``)."""
    base = (V_LONG if long_layout else V_SHORT) + (PHONG_COUNT if phong else 0)
    return base + 4 * n_tex, base


@njit(cache=True, forceinline=True)
def interpolate(var, ia, ib, ic, w, col):
    """Four varying columns from ``col`` on, weighted by the 3-tuple ``w`` over vertex rows ia, ib, ic."""
    wa, wb, wc = w
    return (wa * var[ia, col] + wb * var[ib, col] + wc * var[ic, col],
            wa * var[ia, col + 1] + wb * var[ib, col + 1] + wc * var[ic, col + 1],
            wa * var[ia, col + 2] + wb * var[ib, col + 2] + wc * var[ic, col + 2],
            wa * var[ia, col + 3] + wb * var[ib, col + 3] + wc * var[ic, col + 3])


@njit(cache=True, forceinline=True)
def vertex_rgba(var, v, col):
    """Four varying columns from ``col`` on of vertex row v (a flat-shaded or point colour)."""
    return var[v, col], var[v, col + 1], var[v, col + 2], var[v, col + 3]
