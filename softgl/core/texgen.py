"""Per-vertex texture coordinates: generation (glTexGen) and the texture matrix
(GL 2.1 sections 2.11.4 and 2.12.4). Runs after the vertex stage, over whole arrays.
"""
import numpy as np

GEN_OFF, GEN_OBJECT_LINEAR, GEN_EYE_LINEAR, GEN_SPHERE_MAP, GEN_REFLECTION_MAP, GEN_NORMAL_MAP = range(6)
NEEDS_NORMAL = (GEN_SPHERE_MAP, GEN_REFLECTION_MAP, GEN_NORMAL_MAP)


def reflection(p_eye, n_eye):
    """``r = u - 2 n (n . u)`` with u the unit vector from the eye to the vertex."""
    v = p_eye[:, :3] / np.where(p_eye[:, 3:4] != 0, p_eye[:, 3:4], 1.0)
    length = np.linalg.norm(v, axis=1, keepdims=True)
    u = v / np.where(length > 0, length, 1.0)
    return u - 2.0 * n_eye * np.sum(n_eye * u, axis=1, keepdims=True)


def generate(coords, modes, object_planes, eye_planes, p_object, p_eye, n_eye):
    """Texture coordinates of ``N`` vertices with glTexGen applied.

    Parameters
    ----------
    coords : (N, 4) or (1, 4) float64, the coordinates given (glTexCoord or an array).
    modes : 4 GEN_* values for s, t, r, q.
    object_planes, eye_planes : (4, 4) float64, one plane per coordinate; eye planes are
        already multiplied by the inverse modelview of their glTexGen call.
    p_object : (N, 3) or (N, 4); p_eye : (N, 4); n_eye : (N, 3) or None unless a mode needs it.

    Returns
    -------
    (N, 4) float64
    """
    n = len(p_eye)
    out = np.array(np.broadcast_to(coords, (n, 4)), np.float64)
    if not any(modes):
        return out
    p_obj = np.asarray(p_object, np.float64)
    if p_obj.shape[1] == 3:
        p_obj = np.concatenate([p_obj, np.ones((n, 1))], axis=1)
    refl = None
    for k, mode in enumerate(modes):
        if mode == GEN_OBJECT_LINEAR:
            out[:, k] = p_obj @ object_planes[k]
        elif mode == GEN_EYE_LINEAR:
            out[:, k] = p_eye @ eye_planes[k]
        elif mode == GEN_NORMAL_MAP:
            out[:, k] = n_eye[:, k]
        elif mode in (GEN_SPHERE_MAP, GEN_REFLECTION_MAP):
            if refl is None:
                refl = reflection(p_eye, n_eye)
            if mode == GEN_REFLECTION_MAP:
                out[:, k] = refl[:, k]
            else:
                m = 2.0 * np.sqrt(refl[:, 0] ** 2 + refl[:, 1] ** 2 + (refl[:, 2] + 1.0) ** 2)
                out[:, k] = refl[:, k] / np.where(m > 0, m, 1.0) + 0.5
    return out


def eye_normals(normals, normal_matrix, n, normalize):
    """``n_eye (N, 3)``: the normals through the normal matrix, unit length if ``normalize``."""
    n_eye = np.broadcast_to(np.asarray(normals, np.float64) @ normal_matrix.T, (n, 3))
    if normalize:
        length = np.linalg.norm(n_eye, axis=1, keepdims=True)
        n_eye = n_eye / np.where(length > 0, length, 1.0)
    return np.ascontiguousarray(n_eye)
