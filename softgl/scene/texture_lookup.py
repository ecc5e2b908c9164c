"""Texture lookups at arbitrary points for the per-pixel path: GL's wrap modes and
trilinear filtering over the texture's mip levels (GL 2.1 section 3.8.8), in NumPy."""
import numpy as np

from ..core import texture as ct


def _wrap(i, size, mode):
    if mode == ct.WRAP_REPEAT:
        return np.mod(i, size)
    if mode == ct.WRAP_MIRRORED_REPEAT:
        period = np.mod(i, 2 * size)
        return np.where(period < size, period, 2 * size - 1 - period)
    return np.clip(i, 0, size - 1)          # the clamps (borders are dropped, as in the core)


def _bilinear(img, s, t, wrap_s, wrap_t, nearest):
    h, w = img.shape[:2]
    u, v = s * w - 0.5, t * h - 0.5
    if nearest:
        i = _wrap(np.floor(s * w).astype(np.int64), w, wrap_s)
        j = _wrap(np.floor(t * h).astype(np.int64), h, wrap_t)
        return img[j, i].astype(np.float64)
    i0, j0 = np.floor(u).astype(np.int64), np.floor(v).astype(np.int64)
    a, b = (u - i0)[:, None], (v - j0)[:, None]
    i0w, i1w = _wrap(i0, w, wrap_s), _wrap(i0 + 1, w, wrap_s)
    j0w, j1w = _wrap(j0, h, wrap_t), _wrap(j0 + 1, h, wrap_t)
    top = img[j0w, i0w] * (1 - a) + img[j0w, i1w] * a
    bottom = img[j1w, i0w] * (1 - a) + img[j1w, i1w] * a
    return top * (1 - b) + bottom * b


def sample(texture, st, lod=None):
    """RGBA in [0, 1] of ``texture`` (a :class:`softgl.scene.Texture`) at ``st (P, 2)``.

    ``lod (P,)`` is the level of detail (log2 of texels per pixel); None samples level 0.
    Magnification and the mipmap filters follow the texture's ``mag_filter`` / ``min_filter``.
    """
    core = texture.core_texture()
    levels = [img for img in core.levels[0] if img is not None]
    s_mode, t_mode = core.sampler.wrap[0], core.sampler.wrap[1]
    st = st * texture.scale + texture.offset
    s, t = st[:, 0], st[:, 1]
    if lod is None:
        lod = np.zeros(len(st))
    out = np.empty((len(st), 4))
    mag = lod <= 0
    if mag.any():
        out[mag] = _bilinear(levels[0], s[mag], t[mag], s_mode, t_mode, texture.mag_filter == "nearest")
    mini = ~mag
    if mini.any():
        f = texture.min_filter
        near = f.startswith("nearest")
        if "mipmap" not in f:
            out[mini] = _bilinear(levels[0], s[mini], t[mini], s_mode, t_mode, near)
        else:
            lam = np.clip(lod[mini], 0, len(levels) - 1)
            if f.endswith("mipmap_nearest"):
                k = np.rint(lam).astype(int)
                res = np.empty((mini.sum(), 4))
                for level in np.unique(k):
                    sel = k == level
                    res[sel] = _bilinear(levels[level], s[mini][sel], t[mini][sel], s_mode, t_mode, near)
                out[mini] = res
            else:
                k0 = np.floor(lam).astype(int)
                frac = (lam - k0)[:, None]
                res = np.empty((mini.sum(), 4))
                for level in np.unique(k0):
                    sel = k0 == level
                    a = _bilinear(levels[level], s[mini][sel], t[mini][sel], s_mode, t_mode, near)
                    upper = levels[min(level + 1, len(levels) - 1)]
                    b = _bilinear(upper, s[mini][sel], t[mini][sel], s_mode, t_mode, near)
                    res[sel] = a * (1 - frac[sel]) + b * frac[sel]
                out[mini] = res
    return out / 255.0


def level_of_detail(texture, st_image, mask):
    """Per masked pixel, GL's lambda from the screen-space differences of the texture
    coordinates ``st_image (H, W, 2)`` (one-sided differences at the mask's edges)."""
    w, h = texture.size
    st = st_image * texture.scale + texture.offset
    dx = np.zeros_like(st)
    dy = np.zeros_like(st)
    dx[:, :-1] = st[:, 1:] - st[:, :-1]
    dx[:, -1] = dx[:, -2] if st.shape[1] > 1 else 0
    dy[:-1] = st[1:] - st[:-1]
    dy[-1] = dy[-2] if st.shape[0] > 1 else 0
    # where the right / lower neighbour is off the mask, use the left / upper difference
    right_ok = np.zeros(mask.shape, bool)
    right_ok[:, :-1] = mask[:, 1:]
    dx = np.where(right_ok[..., None], dx, np.roll(dx, 1, axis=1))
    down_ok = np.zeros(mask.shape, bool)
    down_ok[:-1] = mask[1:]
    dy = np.where(down_ok[..., None], dy, np.roll(dy, 1, axis=0))
    rho = np.maximum(np.hypot(dx[..., 0] * w, dx[..., 1] * h), np.hypot(dy[..., 0] * w, dy[..., 1] * h))
    return np.log2(np.maximum(rho[mask], 1e-12))
