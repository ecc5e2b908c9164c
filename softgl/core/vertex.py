"""The vertex stage: object -> eye -> clip space, normals, lighting, fog distance.

One Numba kernel runs over all vertices of a draw (GL 2.1 sections 2.11-2.14) and
writes the clip-space position and the varyings that the rasterizer interpolates
(layout in :mod:`softgl.core.state`).
"""
from dataclasses import dataclass, field

import numpy as np
from numba import njit, prange

from . import scratch
from .lighting import light_vertex, CM_OFF, DEFAULT_MATERIAL, L_COUNT
from .varyings import (V_FRONT, V_BACK, V_FRONT_SPEC, V_BACK_SPEC, V_FOG, PHONG_MATERIAL, PHONG_NORMAL,
                    PHONG_POSITION, PHONG_COUNT, varying_width)


@dataclass
class Lighting:
    """Lighting state of one draw; ``enabled=False`` passes the vertex colour through.

    Attributes
    ----------
    lights : (L, L_COUNT) float64
        Enabled lights, eye space (:func:`softgl.core.lighting.pack_light`).
    materials : (M, 2, M_COUNT) float64
        Material table, front and back; vertices index it with ``material_index``.
    scene_ambient : (4,) float64, GL_LIGHT_MODEL_AMBIENT, default (0.2, 0.2, 0.2, 1).
    color_material : int, a ``CM_*`` mode; ``color_material_faces`` bit 0 front, bit 1 back.
    """
    enabled: bool = False
    lights: np.ndarray = field(default_factory=lambda: np.zeros((0, L_COUNT)))
    materials: np.ndarray = field(default_factory=lambda: np.stack([DEFAULT_MATERIAL, DEFAULT_MATERIAL])[None])
    scene_ambient: tuple = (0.2, 0.2, 0.2, 1.0)
    local_viewer: bool = False
    two_sided: bool = False
    separate_specular: bool = False
    color_material: int = CM_OFF
    color_material_faces: int = 3

    @property
    def long_varyings(self):
        """Whether vertices need the back and secondary colour columns."""
        return self.enabled and (self.two_sided or self.separate_specular)


# Vertices per call of the serial range kernel. A parallel loop's body goes through
# Numba's parfor passes, which copy and simplify it: with the lighting inlined there they
# took 12 of the kernel's 22 s of compile; the serial kernel compiles in 3.
VERTEX_CHUNK = 4096


@njit(cache=True, parallel=True)
def _vertex_kernel(p_obj, n_obj, colors, mat_idx, materials, eye_from_object, clip_from_eye,
                   normal_matrix, normalize, lit, lights, scene_ambient, cm_mode, cm_faces,
                   local_viewer, two_sided, separate, phong_col, per_fragment, p_eye, p_clip, var):
    n = p_obj.shape[0]
    for c in prange((n + VERTEX_CHUNK - 1) // VERTEX_CHUNK):
        _vertex_range(c * VERTEX_CHUNK, min(n, (c + 1) * VERTEX_CHUNK), p_obj, n_obj, colors, mat_idx, materials,
                      eye_from_object, clip_from_eye, normal_matrix, normalize, lit, lights, scene_ambient, cm_mode,
                      cm_faces, local_viewer, two_sided, separate, phong_col, per_fragment, p_eye, p_clip, var)


@njit(cache=True)
def _vertex_range(lo, hi, p_obj, n_obj, colors, mat_idx, materials, eye_from_object, clip_from_eye,
                  normal_matrix, normalize, lit, lights, scene_ambient, cm_mode, cm_faces,
                  local_viewer, two_sided, separate, phong_col, per_fragment, p_eye, p_clip, var):
    """Vertices ``lo`` to ``hi`` of :func:`_vertex_kernel`."""
    has_w = p_obj.shape[1] == 4
    normal_step = 1 if n_obj.shape[0] > 1 else 0   # one row: every vertex has it
    color_step = 1 if colors.shape[0] > 1 else 0
    long_layout = lit and (two_sided or separate)     # as Lighting.long_varyings: the back and secondary colours
    unshadowed = np.ones(max(lights.shape[0], 1))      # every light's visibility (GL has no shadows)
    for i in range(lo, hi):
        # Object -> eye -> clip
        pw = p_obj[i, 3] if has_w else 1.0
        for r in range(4):
            p_eye[i, r] = (eye_from_object[r, 0] * p_obj[i, 0] + eye_from_object[r, 1] * p_obj[i, 1]
                           + eye_from_object[r, 2] * p_obj[i, 2] + eye_from_object[r, 3] * pw)
        for r in range(4):
            p_clip[i, r] = (clip_from_eye[r, 0] * p_eye[i, 0] + clip_from_eye[r, 1] * p_eye[i, 1]
                            + clip_from_eye[r, 2] * p_eye[i, 2] + clip_from_eye[r, 3] * p_eye[i, 3])
        var[i, V_FOG] = abs(p_eye[i, 2])
        ci = i * color_step
        nx = ny = nz = 0.0
        if lit or phong_col > 0:
            ni = i * normal_step
            nx = normal_matrix[0, 0] * n_obj[ni, 0] + normal_matrix[0, 1] * n_obj[ni, 1] + normal_matrix[0, 2] * n_obj[ni, 2]
            ny = normal_matrix[1, 0] * n_obj[ni, 0] + normal_matrix[1, 1] * n_obj[ni, 1] + normal_matrix[1, 2] * n_obj[ni, 2]
            nz = normal_matrix[2, 0] * n_obj[ni, 0] + normal_matrix[2, 1] * n_obj[ni, 1] + normal_matrix[2, 2] * n_obj[ni, 2]
        if phong_col > 0:
            # the eye-space block: Phong shading's fragments light themselves from it
            w = p_eye[i, 3]
            for k in range(3):
                var[i, phong_col + PHONG_POSITION + k] = p_eye[i, k] / w if w != 0.0 else 0.0
            var[i, phong_col + PHONG_NORMAL] = nx
            var[i, phong_col + PHONG_NORMAL + 1] = ny
            var[i, phong_col + PHONG_NORMAL + 2] = nz
            var[i, phong_col + PHONG_MATERIAL] = mat_idx[i]
        if not lit or per_fragment:
            for k in range(4):
                c = min(max(colors[ci, k], 0.0), 1.0)
                var[i, V_FRONT + k] = c
                if long_layout:
                    var[i, V_BACK + k] = c
                    var[i, V_FRONT_SPEC + k] = 0.0
                    var[i, V_BACK_SPEC + k] = 0.0
            continue
        if normalize:
            ln = np.sqrt(nx * nx + ny * ny + nz * nz)
            if ln > 0.0:
                nx, ny, nz = nx / ln, ny / ln, nz / ln
        w = p_eye[i, 3]
        vx, vy, vz = (p_eye[i, 0] / w, p_eye[i, 1] / w, p_eye[i, 2] / w) if w != 0.0 else (0.0, 0.0, 0.0)
        m = mat_idx[i]
        vcolor = (colors[ci, 0], colors[ci, 1], colors[ci, 2], colors[ci, 3])
        for face in range(2 if long_layout else 1):
            # the back face, two-sided, is lit with the flipped normal; one-sided it takes the front's colours
            if face == 0 or two_sided:
                sign = 1.0 - 2.0 * face
                r, g, b, a, sr, sg, sb = light_vertex(vx, vy, vz, sign * nx, sign * ny, sign * nz, materials, m, face,
                                                      vcolor, cm_mode if cm_faces & (1 << face) else CM_OFF,
                                                      lights, unshadowed, scene_ambient, local_viewer, separate)
            col = V_BACK if face else V_FRONT
            var[i, col], var[i, col + 1], var[i, col + 2], var[i, col + 3] = r, g, b, a
            if long_layout:
                spec = V_BACK_SPEC if face else V_FRONT_SPEC
                var[i, spec], var[i, spec + 1], var[i, spec + 2], var[i, spec + 3] = sr, sg, sb, 0.0


def normal_matrix(eye_from_object, rescale=False):
    """The matrix GL applies to normals: the inverse transpose of the modelview's 3x3.

    With ``rescale`` (GL_RESCALE_NORMAL) it is scaled by GL's factor
    ``1 / sqrt(m31^2 + m32^2 + m33^2)`` taken from the inverse's third row.
    """
    m = np.asarray(eye_from_object, np.float64)[:3, :3]
    if not np.isfinite(m).all():      # GL defines no result; pinv of NaN or inf does not converge
        inv = np.eye(3)
    else:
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
                     lighting, normalize=False, rescale=False, n_tex=0, phong=False, secondary_colors=None,
                     fog_coords=None, eye_block=False, n_extra=0):
    """Transform and light ``N`` vertices.

    Parameters
    ----------
    p_object : (N, 3) or (N, 4) float64 (other dtypes and layouts are converted)
    normals : (N, 3) or (1, 3) float64
        One row means every vertex has that normal.
    colors : (N, 4) or (1, 4) float64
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
    phong : bool
        Phong shading: the varyings carry the eye-space position, normal and material
        (columns from the returned ``tex_column - PHONG_COUNT``) and the vertex colour
        unlit, for lighting per fragment.
    eye_block : bool
        The varyings carry the eye-space position, normal and material as with ``phong``,
        lit or not as ``lighting`` says (for a G-buffer).
    n_extra : int
        Columns after the texture coordinates for the caller's own vertex attributes.
    secondary_colors : (N, 3+) or (1, 3+) float64, or None
        The secondary colour (glSecondaryColor) the colour sum adds unlit (GL_COLOR_SUM,
        GL 2.1 section 3.9); ignored when lit, where it is the specular term or zero.
        None: no colour sum.
    fog_coords : (N,) or (1,) float64, or None
        Fog coordinates (glFogCoord, GL_FOG_COORDINATE_SOURCE = GL_FOG_COORDINATE) that
        replace the fog distance |z_eye| (section 3.10), by their magnitude per vertex as
        Mesa takes them; None keeps the distance.

    Returns
    -------
    p_eye, p_clip : (N, 4) float64
    var : (N, K) float64, K from :func:`softgl.core.varyings.varying_width`
    tex_column : int, the first texture-coordinate column of ``var``
    """
    n = len(p_object)
    colour_sum = secondary_colors is not None and not lighting.enabled
    block = phong or eye_block
    width, tex_column = varying_width(lighting.long_varyings or colour_sum, n_tex, block)
    width += n_extra
    p_eye = scratch.array("p_eye", (n, 4))
    # room for the vertices clipping makes: appending them to a full buffer would copy it
    # while the draw still holds the old one, 145 MB more at the peak of a 2M-vertex draw
    room = n // 4 + 64
    p_clip = scratch.array("p_clip", (n, 4), room=room)
    var = scratch.array("var", (n, width), room=room)
    nm = normal_matrix(eye_from_object, rescale and not normalize)
    # one version of the kernel: every input C-ordered float64 / int32, whatever the caller had
    p_object, normals, colors = (np.ascontiguousarray(a, np.float64) for a in (p_object, normals, colors))
    _vertex_kernel(p_object, normals, colors, np.ascontiguousarray(material_index, np.int32),
                   np.ascontiguousarray(lighting.materials, np.float64),
                   np.ascontiguousarray(eye_from_object, np.float64), np.ascontiguousarray(clip_from_eye, np.float64),
                   nm, normalize, lighting.enabled, np.ascontiguousarray(lighting.lights, np.float64),
                   np.asarray(lighting.scene_ambient, np.float64), lighting.color_material,
                   lighting.color_material_faces, lighting.local_viewer, lighting.two_sided,
                   lighting.separate_specular, tex_column - PHONG_COUNT if block else 0, phong, p_eye, p_clip, var)
    if colour_sum:
        # unlit, the kernel leaves the long layout's columns alone: one face, its colour and the secondary
        secondary = np.clip(np.asarray(secondary_colors, np.float64)[:, :3], 0.0, 1.0)
        var[:, V_BACK:V_BACK + 4] = var[:, V_FRONT:V_FRONT + 4]
        for col in (V_FRONT_SPEC, V_BACK_SPEC):
            var[:, col:col + 3] = secondary
            var[:, col + 3] = 0.0
    if fog_coords is not None:
        var[:, V_FOG] = np.abs(np.asarray(fog_coords, np.float64).reshape(-1))
    return p_eye, p_clip, var, tex_column
