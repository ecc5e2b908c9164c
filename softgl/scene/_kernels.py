"""Compiled kernels of the scene API (private; :mod:`softgl.scene.result` is the front)."""
import numpy as np
from numba import njit, prange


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
