"""The vertex stage: object -> eye -> clip space, normals, lighting, fog distance.

One Numba kernel runs over all vertices of a draw (GL 2.1 sections 2.11-2.14) and
writes the clip-space position and the varyings that the rasterizer interpolates
(layout in :mod:`softgl.core.state`).
"""
from dataclasses import dataclass, field

import numpy as np
from numba import njit, prange

from .lighting import light_vertex, CM_OFF, DEFAULT_MATERIAL, MATERIAL_SIZE
from .state import V_FRONT, V_BACK, V_FRONT_SPEC, V_BACK_SPEC, V_FOG, V_TEX

NORMALS_AS_IS, NORMALS_NORMALIZE = 0, 1


@dataclass
class Lighting:
    """Lighting state of one draw; ``enabled=False`` passes the vertex colour through.

    Attributes
    ----------
    lights : (L, LIGHT_SIZE) float64
        Enabled lights, eye space (:func:`softgl.core.lighting.pack_light`).
    materials : (M, 2, MATERIAL_SIZE) float64
        Material table, front and back; vertices index it with ``material_index``.
    scene_ambient : (4,) float64, GL_LIGHT_MODEL_AMBIENT, default (0.2, 0.2, 0.2, 1).
    color_material : int, a ``CM_*`` mode; ``color_material_faces`` bit 0 front, bit 1 back.
    """
    enabled: bool = False
    lights: np.ndarray = field(default_factory=lambda: np.zeros((0, 24)))
    materials: np.ndarray = field(default_factory=lambda: np.stack([DEFAULT_MATERIAL, DEFAULT_MATERIAL])[None])
    scene_ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    local_viewer: bool = False
    two_sided: bool = False
    separate_specular: bool = False
    color_material: int = CM_OFF
    color_material_faces: int = 3


@njit(cache=True, parallel=True)
def _vertex_kernel(p_obj, n_obj, colors, mat_idx, materials, eye_from_object, clip_from_eye,
                   normal_matrix, normalize, lit, lights, scene_ambient, cm_mode, cm_faces,
                   local_viewer, two_sided, separate, p_eye, p_clip, var):
    n = p_obj.shape[0]
    for i in prange(n):
        # Object -> eye -> clip
        for r in range(4):
            p_eye[i, r] = (eye_from_object[r, 0] * p_obj[i, 0] + eye_from_object[r, 1] * p_obj[i, 1]
                           + eye_from_object[r, 2] * p_obj[i, 2] + eye_from_object[r, 3] * p_obj[i, 3])
        for r in range(4):
            p_clip[i, r] = (clip_from_eye[r, 0] * p_eye[i, 0] + clip_from_eye[r, 1] * p_eye[i, 1]
                            + clip_from_eye[r, 2] * p_eye[i, 2] + clip_from_eye[r, 3] * p_eye[i, 3])
        var[i, V_FOG] = abs(p_eye[i, 2])
        if not lit:
            for k in range(4):
                c = min(max(colors[i, k], 0.0), 1.0)
                var[i, V_FRONT + k] = c
                var[i, V_BACK + k] = c
            for k in range(4):
                var[i, V_FRONT_SPEC + k] = 0.0
                var[i, V_BACK_SPEC + k] = 0.0
            continue
        nx = normal_matrix[0, 0] * n_obj[i, 0] + normal_matrix[0, 1] * n_obj[i, 1] + normal_matrix[0, 2] * n_obj[i, 2]
        ny = normal_matrix[1, 0] * n_obj[i, 0] + normal_matrix[1, 1] * n_obj[i, 1] + normal_matrix[1, 2] * n_obj[i, 2]
        nz = normal_matrix[2, 0] * n_obj[i, 0] + normal_matrix[2, 1] * n_obj[i, 1] + normal_matrix[2, 2] * n_obj[i, 2]
        if normalize:
            ln = np.sqrt(nx * nx + ny * ny + nz * nz)
            if ln > 0.0:
                nx, ny, nz = nx / ln, ny / ln, nz / ln
        w = p_eye[i, 3]
        vx, vy, vz = (p_eye[i, 0] / w, p_eye[i, 1] / w, p_eye[i, 2] / w) if w != 0.0 else (0.0, 0.0, 0.0)
        mat = np.empty(materials.shape[2])
        faces = 2 if two_sided else 1
        for face in range(faces):
            sgn = 1.0 if face == 0 else -1.0
            mat[:] = materials[mat_idx[i], face]
            cm = cm_mode if (cm_faces >> face) & 1 else CM_OFF
            out = var[i, V_FRONT:V_FRONT + 4] if face == 0 else var[i, V_BACK:V_BACK + 4]
            out_spec = var[i, V_FRONT_SPEC:V_FRONT_SPEC + 4] if face == 0 else var[i, V_BACK_SPEC:V_BACK_SPEC + 4]
            light_vertex(vx, vy, vz, sgn * nx, sgn * ny, sgn * nz, mat, colors[i], cm, lights,
                         scene_ambient, local_viewer, out, out_spec, separate)
        if not two_sided:
            for k in range(4):
                var[i, V_BACK + k] = var[i, V_FRONT + k]
                var[i, V_BACK_SPEC + k] = var[i, V_FRONT_SPEC + k]
        if not separate:
            for k in range(4):
                var[i, V_FRONT_SPEC + k] = 0.0
                var[i, V_BACK_SPEC + k] = 0.0


def normal_matrix(eye_from_object, rescale=False):
    """The matrix GL applies to normals: the inverse transpose of the modelview's 3x3.

    With ``rescale`` (GL_RESCALE_NORMAL) it is scaled by GL's factor
    ``1 / sqrt(m31^2 + m32^2 + m33^2)`` taken from the inverse's third row.
    """
    m = np.asarray(eye_from_object, np.float64)[:3, :3]
    try:
        inv = np.linalg.inv(m)
    except np.linalg.LinAlgError:
        inv = np.linalg.pinv(m)
    nm = inv.T
    if rescale:
        norm = np.sqrt((inv[2] ** 2).sum())
        if norm > 0:
            nm = nm / norm
    return np.ascontiguousarray(nm)


def run_vertex_stage(p_object, normals, colors, material_index, eye_from_object, clip_from_eye,
                     lighting, normalize=False, rescale=False, n_tex=0):
    """Transform and light ``N`` vertices.

    Parameters
    ----------
    p_object : (N, 4) float64
    normals : (N, 3) float64
    colors : (N, 4) float64
        Vertex colours (glColor), used unlit or through glColorMaterial.
    material_index : (N,) int32
        Row of ``lighting.materials`` per vertex.
    eye_from_object, clip_from_eye : (4, 4) float64
        The modelview and projection matrices (column vectors, ``p_eye = M @ p``).
    lighting : Lighting
    normalize, rescale : bool
        GL_NORMALIZE and GL_RESCALE_NORMAL.
    n_tex : int
        Texture units whose coordinates the caller fills in after this stage.

    Returns
    -------
    p_eye, p_clip : (N, 4) float64
    var : (N, V_TEX + 4 * n_tex) float64
    """
    n = len(p_object)
    p_eye = np.empty((n, 4))
    p_clip = np.empty((n, 4))
    var = np.zeros((n, V_TEX + 4 * n_tex))
    nm = normal_matrix(eye_from_object, rescale and not normalize)
    _vertex_kernel(p_object, normals, colors, material_index, lighting.materials,
                   np.ascontiguousarray(eye_from_object, np.float64), np.ascontiguousarray(clip_from_eye, np.float64),
                   nm, normalize, lighting.enabled, np.ascontiguousarray(lighting.lights, np.float64),
                   np.asarray(lighting.scene_ambient, np.float64), lighting.color_material,
                   lighting.color_material_faces, lighting.local_viewer, lighting.two_sided,
                   lighting.separate_specular, p_eye, p_clip, var)
    return p_eye, p_clip, var
