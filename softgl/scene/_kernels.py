"""Compiled kernels of the scene API (private; :mod:`softgl.scene.result` is the front)."""
import numpy as np
from numba import njit, prange

from ..core.fragment import fog_factor
from ..core.sampling import level_of_detail, sample


@njit(cache=True, inline="always")
def _solve(px, py, p_clip, i0, i1, i2):
    """Barycentrics of the triangle (i0, i1, i2) of clip-space corners at NDC (px, py): the
    cross product of the rows ``x_i - px w_i`` and ``y_i - py w_i``, normalised to sum 1."""
    a0 = p_clip[i0, 0] - px * p_clip[i0, 3]
    a1 = p_clip[i1, 0] - px * p_clip[i1, 3]
    a2 = p_clip[i2, 0] - px * p_clip[i2, 3]
    e0 = p_clip[i0, 1] - py * p_clip[i0, 3]
    e1 = p_clip[i1, 1] - py * p_clip[i1, 3]
    e2 = p_clip[i2, 1] - py * p_clip[i2, 3]
    b0, b1, b2 = a1 * e2 - a2 * e1, a2 * e0 - a0 * e2, a0 * e1 - a1 * e0
    total = b0 + b1 + b2
    if total == 0.0:
        return 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0
    return b0 / total, b1 / total, b2 / total


@njit(cache=True, parallel=True)
def visible_points(key, width, height, p_clip, z_eye, n_world, tris, tri_object, tri_local,
                   depth, normals, ids, prims):
    """Per pixel with ``key > 0``: the point of triangle ``key - 1`` that the pixel centre sees.

    The point is ``P = sum_i b_i V_i`` over the triangle's clip-space corners with
    ``P.x = x_ndc P.w``, ``P.y = y_ndc P.w`` and ``sum b_i = 1``: ``b`` is the cross product
    of the rows ``x_i - x_ndc w_i`` and ``y_i - y_ndc w_i``, normalised (perspective-correct,
    and valid for corners behind the eye). Writes ``-z_eye`` (linear depth), the unit
    interpolated world normal, the object id and the triangle's index within its mesh.
    """
    for y in prange(height):
        py = 1.0 - (y + 0.5) * (2.0 / height)        # row 0 is the top row
        for x in range(width):
            k = key[y, x]
            if k == 0:
                continue
            t = k - 1
            px = (x + 0.5) * (2.0 / width) - 1.0
            i0, i1, i2 = tris[t, 0], tris[t, 1], tris[t, 2]
            b0, b1, b2 = _solve(px, py, p_clip, i0, i1, i2)
            depth[y, x] = -(b0 * z_eye[i0] + b1 * z_eye[i1] + b2 * z_eye[i2])
            nx = b0 * n_world[i0, 0] + b1 * n_world[i1, 0] + b2 * n_world[i2, 0]
            ny = b0 * n_world[i0, 1] + b1 * n_world[i1, 1] + b2 * n_world[i2, 1]
            nz = b0 * n_world[i0, 2] + b1 * n_world[i1, 2] + b2 * n_world[i2, 2]
            length = np.sqrt(nx * nx + ny * ny + nz * nz)
            if length > 0.0:
                normals[y, x, 0], normals[y, x, 1], normals[y, x, 2] = nx / length, ny / length, nz / length
            ids[y, x] = tri_object[t]
            prims[y, x] = tri_local[t]


@njit(cache=True, parallel=True)
def _barycentrics(xs, ys, tri, width, height, p_clip, tris, out):
    for i in prange(len(xs)):
        px = (xs[i] + 0.5) * (2.0 / width) - 1.0
        py = 1.0 - (ys[i] + 0.5) * (2.0 / height)
        t = tri[i]
        out[i, 0], out[i, 1], out[i, 2] = _solve(px, py, p_clip, tris[t, 0], tris[t, 1], tris[t, 2])


def pixel_barycentrics(xs, ys, tri, width, height, p_clip, tris):
    """``(P, 3)`` perspective-correct barycentrics of triangle ``tri[i]`` at the centre of pixel
    ``(xs[i], ys[i])`` (row 0 the top), solved as in :func:`visible_points`."""
    out = np.empty((len(xs), 3))
    if len(xs):
        _barycentrics(xs.astype(np.int64), ys.astype(np.int64), tri.astype(np.int64), width, height,
                      p_clip, tris, out)
    return out


@njit(cache=True, parallel=True)
def ambient_occlusion(p_eye, n_eye, depth_image, clip_from_eye, dirs, scales, radius, out):
    """For each point, the share of ``dirs`` samples (flipped into the normal's hemisphere,
    ``scales`` long) that land behind the depth image's surface within ``radius`` of it."""
    H, W = depth_image.shape
    k = dirs.shape[0]
    for i in prange(p_eye.shape[0]):
        hits = 0
        for s in range(k):
            dx, dy, dz = dirs[s, 0], dirs[s, 1], dirs[s, 2]
            if dx * n_eye[i, 0] + dy * n_eye[i, 1] + dz * n_eye[i, 2] < 0.0:
                dx, dy, dz = -dx, -dy, -dz
            qx = p_eye[i, 0] + dx * scales[s]
            qy = p_eye[i, 1] + dy * scales[s]
            qz = p_eye[i, 2] + dz * scales[s]
            cx = clip_from_eye[0, 0] * qx + clip_from_eye[0, 1] * qy + clip_from_eye[0, 2] * qz + clip_from_eye[0, 3]
            cy = clip_from_eye[1, 0] * qx + clip_from_eye[1, 1] * qy + clip_from_eye[1, 2] * qz + clip_from_eye[1, 3]
            cw = clip_from_eye[3, 0] * qx + clip_from_eye[3, 1] * qy + clip_from_eye[3, 2] * qz + clip_from_eye[3, 3]
            if cw <= 0.0:
                continue
            x = int((cx / cw + 1.0) * 0.5 * W)
            y = int((1.0 - cy / cw) * 0.5 * H)
            if x < 0 or x >= W or y < 0 or y >= H:
                continue
            scene_depth = depth_image[y, x]
            if scene_depth < -qz - 0.02 * radius and -qz - scene_depth < radius:
                hits += 1
        out[i] = hits / k


@njit(cache=True, parallel=True)
def shadow_lookup(p_world, n_world, clip_from_world, depth, texel, perspective, offset_texels, bias, radius, out):
    """Percentage-closer filtering of one shadow map: per point, the share of the
    ``(2 radius + 1)^2`` texels around its projection that are not nearer the light than it
    (less ``bias``); 1 outside the map. The point is first moved ``offset_texels`` texels
    along its normal (normal offset), a texel being ``texel`` world units (times the
    distance ``w`` for a perspective map)."""
    size = depth.shape[0]
    m = clip_from_world
    taps = (2 * radius + 1) * (2 * radius + 1)
    for i in prange(p_world.shape[0]):
        px, py, pz = p_world[i, 0], p_world[i, 1], p_world[i, 2]
        w0 = m[3, 0] * px + m[3, 1] * py + m[3, 2] * pz + m[3, 3]
        step = offset_texels * texel * (abs(w0) if perspective else 1.0)
        px += n_world[i, 0] * step
        py += n_world[i, 1] * step
        pz += n_world[i, 2] * step
        w = m[3, 0] * px + m[3, 1] * py + m[3, 2] * pz + m[3, 3]
        if w <= 0.0:
            out[i] = 1.0
            continue
        x = (m[0, 0] * px + m[0, 1] * py + m[0, 2] * pz + m[0, 3]) / w
        y = (m[1, 0] * px + m[1, 1] * py + m[1, 2] * pz + m[1, 3]) / w
        if abs(x) > 1.0 or abs(y) > 1.0:
            out[i] = 1.0
            continue
        z = 0.5 * (m[2, 0] * px + m[2, 1] * py + m[2, 2] * pz + m[2, 3]) / w + 0.5 - bias
        ix = int(np.floor((x * 0.5 + 0.5) * size))
        iy = int(np.floor((y * 0.5 + 0.5) * size))
        lit = 0
        for dy in range(-radius, radius + 1):
            yy = min(max(iy + dy, 0), size - 1)
            for dx in range(-radius, radius + 1):
                xx = min(max(ix + dx, 0), size - 1)
                if z <= depth[yy, xx]:
                    lit += 1
        out[i] = lit / taps


@njit(cache=True, parallel=True)
def _interpolate(b, corners, values, out):
    for i in prange(b.shape[0]):
        i0, i1, i2 = corners[i, 0], corners[i, 1], corners[i, 2]
        for k in range(values.shape[1]):
            out[i, k] = b[i, 0] * values[i0, k] + b[i, 1] * values[i1, k] + b[i, 2] * values[i2, k]


def interpolate(b, corners, values):
    """``(P, K)``: per point, ``sum_j b[:, j] values[corners[:, j]]`` (a vertex attribute at
    barycentrics ``b (P, 3)`` of the triangles with corners ``(P, 3)``)."""
    out = np.empty((len(b), values.shape[1]))
    if len(b):
        _interpolate(np.ascontiguousarray(b, np.float64), np.ascontiguousarray(corners, np.int64),
                     np.ascontiguousarray(values, np.float64), out)
    return out


@njit(cache=True, parallel=True)
def equirect_lookup(img, d, out):
    """Bilinear radiance of an equirectangular image along world directions ``d (P, 3)``
    (see :mod:`softgl.scene.environment` for the layout): u wraps, v clamps."""
    h, w = img.shape[0], img.shape[1]
    for i in prange(d.shape[0]):
        x, y, z = d[i, 0], d[i, 1], d[i, 2]
        n = np.sqrt(x * x + y * y + z * z)
        if n > 0.0:
            x, y, z = x / n, y / n, z / n
        u = 0.5 + np.arctan2(x, -z) / (2 * np.pi)
        v = np.arccos(min(max(y, -1.0), 1.0)) / np.pi
        fx, fy = u * w - 0.5, v * h - 0.5
        x0, y0 = int(np.floor(fx)), int(np.floor(fy))
        ax, ay = fx - x0, fy - y0
        x0w, x1w = x0 % w, (x0 + 1) % w
        y0c, y1c = min(max(y0, 0), h - 1), min(max(y0 + 1, 0), h - 1)
        for c in range(3):
            top = img[y0c, x0w, c] * (1 - ax) + img[y0c, x1w, c] * ax
            bottom = img[y1c, x0w, c] * (1 - ax) + img[y1c, x1w, c] * ax
            out[i, c] = top * (1 - ay) + bottom * ay


@njit(cache=True, parallel=True)
def _sample_texture(s, t, dsdx, dtdx, dsdy, dtdy, texels, levels, unit, ui, uf, out):
    for i in prange(s.shape[0]):
        lod = level_of_detail(levels, dsdx[i], dtdx[i], 0.0, dsdy[i], dtdy[i], 0.0, unit, ui, uf)
        r, g, b, a = sample(texels, levels, s[i], t[i], 0.0, lod, unit, ui, uf)
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = r, g, b, a


def sample_texture(s, t, dsdx, dtdx, dsdy, dtdy, texels, levels, ui, uf):
    """``(P, 4)`` RGBA of texture unit 0 of packed units (:func:`softgl.core.texture.pack_units`)
    at ``(s, t)``, the level of detail from the screen-space derivatives."""
    out = np.empty((len(s), 4))
    if len(s):
        # the unit as an argument, not a literal 0: the sampler's border path is one version for all
        _sample_texture(s, t, dsdx, dtdx, dsdy, dtdy, texels, levels, 0, ui, uf, out)
    return out


@njit(cache=True, parallel=True)
def _apply_fog(colour, z_eye, mode, start, end, density, fog_r, fog_g, fog_b):
    for i in prange(colour.shape[0]):
        f = fog_factor(mode, abs(z_eye[i]), start, end, density)
        colour[i, 0] = f * colour[i, 0] + (1.0 - f) * fog_r
        colour[i, 1] = f * colour[i, 1] + (1.0 - f) * fog_g
        colour[i, 2] = f * colour[i, 2] + (1.0 - f) * fog_b


def apply_fog(colour, z_eye, mode, start, end, density, rgb):
    """GL's fog (:func:`softgl.core.fragment.fog_factor`, from ``|z_eye|``) on ``colour (P, 3)``, in place."""
    if len(colour):
        _apply_fog(colour, np.ascontiguousarray(z_eye, np.float64), mode, float(start), float(end), float(density),
                   float(rgb[0]), float(rgb[1]), float(rgb[2]))
    return colour
