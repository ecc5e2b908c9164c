"""Texture lookups at arbitrary points for the per-pixel path, through the core's sampler
(:mod:`softgl.core.sampling`: GL's wrap modes, filters, LOD and mip selection), so a
texture reads the same here as in the rasterizer."""
import numpy as np

from ..core.texture import pack_units
from . import _kernels


def screen_derivatives(st, ys, xs):
    """``(dsdx, dtdx, dsdy, dtdy)`` per point from the texture coordinates ``st (P, 2)`` of
    the points at pixels ``(ys, xs)`` (one mesh's pixels): differences to the right and lower
    neighbours, to the left and upper ones where those are not the mesh's."""
    y0, x0 = ys.min(), xs.min()
    h, w = ys.max() - y0 + 1, xs.max() - x0 + 1
    img = np.zeros((h + 2, w + 2, 2))
    mask = np.zeros((h + 2, w + 2), bool)
    y, x = ys - y0 + 1, xs - x0 + 1
    img[y, x] = st
    mask[y, x] = True

    def difference(dy, dx):
        ahead = mask[y + dy, x + dx]
        forward = img[y + dy, x + dx] - st
        backward = st - img[y - dy, x - dx]
        behind = mask[y - dy, x - dx]
        return np.where(ahead[:, None], forward, np.where(behind[:, None], backward, 0.0))
    ddx = difference(0, 1)
    ddy = difference(1, 0)
    return ddx[:, 0], ddx[:, 1], ddy[:, 0], ddy[:, 1]


def sample(texture, st, derivatives=None):
    """RGBA in [0, 1] of ``texture`` (a :class:`softgl.scene.Texture`) at ``st (P, 2)``.

    ``derivatives`` (from :func:`screen_derivatives`) give the level of detail; None
    samples as magnified (level 0, the mag filter).
    """
    texels, levels, ui, uf, _ = pack_units([texture.unit()])
    st = st * texture.scale + texture.offset          # the unit's texture matrix
    if derivatives is None:
        zero = np.zeros(len(st))
        derivatives = (zero, zero, zero, zero)
    else:
        derivatives = tuple(d * k for d, k in zip(derivatives, (texture.scale[0], texture.scale[1]) * 2))
    return _kernels.sample_texture(np.ascontiguousarray(st[:, 0]), np.ascontiguousarray(st[:, 1]),
                                   *(np.ascontiguousarray(d, np.float64) for d in derivatives),
                                   texels, levels, ui, uf)
