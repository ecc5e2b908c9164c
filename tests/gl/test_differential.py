"""softgl against Mesa llvmpipe: the same GL program on both, compared pixel by pixel.

Every test passes when at least 99.5% of the pixels either side draws agree within 2/255 per channel.
"""
import math

import numpy as np
import pytest

from .programs import setup_2d, setup_3d, sphere, grid, coloured_shape, torus_arrays

W, H = 96, 72


# --- primitives ---------------------------------------------------------------------

STAR = [(48 + 30 * math.cos(a), 36 + 30 * math.sin(a)) for a in np.linspace(0, 2 * math.pi, 9)[:-1]]
ZIGZAG = [(8 + 10 * k, 16 + 36 * (k % 2)) for k in range(9)]


@pytest.mark.parametrize("mode", ["GL_TRIANGLES", "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS",
                                  "GL_QUAD_STRIP", "GL_POLYGON"])
@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
def test_filled_primitives(compare, mode, shade):
    def draw(gl):
        setup_2d(gl)
        gl.glShadeModel(getattr(gl, shade))
        verts = {"GL_TRIANGLE_FAN": [(48, 36)] + STAR + [STAR[0]], "GL_POLYGON": STAR,
                 "GL_QUADS": [(10, 10), (40, 8), (44, 40), (12, 36), (50, 30), (90, 34), (86, 66), (52, 60)]}
        coloured_shape(gl, getattr(gl, mode), verts.get(mode, ZIGZAG))
    compare(draw)


@pytest.mark.parametrize("mode", ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP"])
@pytest.mark.parametrize("size", [1.0, 3.0])
def test_points_and_lines(compare, mode, size):
    def draw(gl):
        setup_2d(gl)
        gl.glPointSize(size)
        gl.glLineWidth(size)
        coloured_shape(gl, getattr(gl, mode), STAR + ZIGZAG)
    compare(draw)


@pytest.mark.parametrize("mode", ["GL_LINE", "GL_POINT"])
def test_polygon_mode(compare, mode):
    def draw(gl):
        setup_3d(gl)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, getattr(gl, mode))
        gl.glRotatef(30, 1, 1, 0)
        gl.glColor3f(1.0, 0.8, 0.2)
        sphere(gl, 1.3, 6, 8)
    compare(draw)


def test_attribute_forms(compare):
    def draw(gl):
        setup_2d(gl)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3ub(255, 128, 0); gl.glVertex2f(5, 5)
        gl.glColor4f(0.0, 1.0, 0.5, 1.0); gl.glVertex3f(45, 5, 0)
        gl.glColor3fv((0.2, 0.3, 1.0)); gl.glVertex4f(25, 35, 0, 1)
        gl.glColor4ub(10, 200, 250, 255); gl.glVertex2i(50, 10)
        gl.glColor3d(1.0, 0.0, 1.0); gl.glVertex3fv((90, 20, 0))
        gl.glColor3ubv((255, 255, 255)); gl.glVertex4f(140, 130, 0, 2)   # w = 2 halves x and y
        gl.glEnd()
    compare(draw)


# --- vertex arrays and display lists -------------------------------------------------

@pytest.mark.parametrize("index_type", ["GL_UNSIGNED_BYTE", "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT"])
def test_draw_elements_index_types(compare, index_type):
    pos, nrm, col, idx = torus_arrays(nu=12, nv=8)
    dtype = {"GL_UNSIGNED_BYTE": np.uint8, "GL_UNSIGNED_SHORT": np.uint16, "GL_UNSIGNED_INT": np.uint32}[index_type]

    def draw(gl):
        setup_3d(gl)
        gl.glRotatef(40, 1, 0, 0)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
        gl.glColorPointer(3, gl.GL_FLOAT, 0, col)
        gl.glDrawElements(gl.GL_TRIANGLES, len(idx), getattr(gl, index_type), idx.astype(dtype))
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    compare(draw)


def test_interleaved_arrays_with_stride_and_ubyte_colours(compare):
    pos, nrm, col, idx = torus_arrays(nu=16, nv=10)
    inter = np.concatenate([pos, nrm], 1).astype(np.float32).copy()   # 6 floats per vertex
    colours = (col * 255).astype(np.uint8)
    tri = pos[idx].astype(np.float32)

    def draw(gl):
        setup_3d(gl)
        gl.glRotatef(60, 1, 0.3, 0)
        gl.glEnable(gl.GL_LIGHTING); gl.glEnable(gl.GL_LIGHT0); gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY); gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
        gl.glEnableClientState(gl.GL_COLOR_ARRAY)
        gl.glVertexPointer(3, gl.GL_FLOAT, 24, inter)
        gl.glNormalPointer(gl.GL_FLOAT, 24, inter.reshape(-1)[3:])
        gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, colours)
        gl.glDrawElements(gl.GL_TRIANGLES, len(idx), gl.GL_UNSIGNED_INT, idx.astype(np.uint32))
        gl.glDisableClientState(gl.GL_NORMAL_ARRAY); gl.glDisableClientState(gl.GL_COLOR_ARRAY)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glColor3f(1, 1, 1)
        gl.glTranslatef(0, 0, 0.5)
        gl.glScalef(0.3, 0.3, 0.3)
        gl.glVertexPointer(3, gl.GL_FLOAT, 0, tri)
        gl.glDrawArrays(gl.GL_TRIANGLES, 30, 60)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    compare(draw)


def test_display_lists(compare):
    def draw(gl):
        setup_3d(gl)
        gl.glEnable(gl.GL_LIGHTING); gl.glEnable(gl.GL_LIGHT0)
        base = gl.glGenLists(2)
        gl.glNewList(base, gl.GL_COMPILE)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.3, 0.2, 1))
        sphere(gl, 0.6, 10, 14)
        gl.glEndList()
        gl.glNewList(base + 1, gl.GL_COMPILE_AND_EXECUTE)
        gl.glTranslatef(-1.0, 0, 0)
        gl.glCallList(base)
        gl.glEndList()
        gl.glTranslatef(1.8, 0.3, 0)
        gl.glCallList(base + 1)
        gl.glDeleteLists(base, 2)
        gl.glCallList(base)   # deleted: draws nothing
    compare(draw)


# --- transforms, clipping -----------------------------------------------------------

def test_matrix_stack_and_viewports(compare):
    def draw(gl):
        gl.glClearColor(0, 0, 0, 1); gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        for k, (x, y) in enumerate([(0, 0), (48, 0), (0, 36), (48, 36)]):
            gl.glViewport(x, y, 48, 36)
            gl.glMatrixMode(gl.GL_PROJECTION); gl.glLoadIdentity()
            if k % 2:
                # far enough that nothing is clipped: Mesa re-triangulates a quad cut by the far
                # plane, which changes its (non-linear) colours; softgl clips each triangle
                gl.glOrtho(-2, 2, -1.5, 1.5, -10, 10)
            else:
                gl.glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 20)
            gl.glMatrixMode(gl.GL_MODELVIEW); gl.glLoadIdentity()
            gl.glTranslatef(0, 0, -4)
            gl.glPushMatrix()
            gl.glRotatef(20 * k + 10, 0.3, 1, 0.2); gl.glScalef(1.2, 0.8, 1.0)
            coloured_shape(gl, gl.GL_QUADS, [(-1, -1), (1, -1), (1, 1), (-1, 1)])
            gl.glPopMatrix()
            m = np.eye(4); m[3, 0] = 0.5   # column-major: x translation
            gl.glMultMatrixf(m)
            gl.glColor3f(1, 1, 0)
            gl.glBegin(gl.GL_TRIANGLES); gl.glVertex2f(0, 0); gl.glVertex2f(0.5, 0); gl.glVertex2f(0, 0.5); gl.glEnd()
    compare(draw)


def test_depth_range(compare):
    def draw(gl):
        setup_3d(gl)
        gl.glDepthRange(0.2, 0.6)
        coloured_shape(gl, gl.GL_TRIANGLES, [(-1, -1), (1, -1), (0, 1)])
        gl.glDepthRange(0.0, 1.0)
        gl.glDepthFunc(gl.GL_LEQUAL)
        gl.glTranslatef(0.3, 0, -0.5)
        coloured_shape(gl, gl.GL_TRIANGLES, [(-1, -1), (1, -1), (0, 1)], [(0.2, 0.9, 0.2)])
    compare(draw)


def test_near_plane_and_behind_eye_clipping(compare):
    def draw(gl):
        setup_3d(gl)
        gl.glLoadIdentity()
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glBegin(gl.GL_TRIANGLES)   # a floor running from in front of the eye to behind it
        gl.glColor3f(1, 0, 0); gl.glVertex3f(-2, -1, 3)
        gl.glColor3f(0, 1, 0); gl.glVertex3f(2, -1, 3)
        gl.glColor3f(0, 0, 1); gl.glVertex3f(0, -1, -15)
        gl.glColor3f(1, 1, 0); gl.glVertex3f(-3, 0.5, -1)     # crosses the near plane only
        gl.glColor3f(0, 1, 1); gl.glVertex3f(1, 0.8, -6)
        gl.glColor3f(1, 0, 1); gl.glVertex3f(3, 0.2, -2)
        gl.glEnd()
    compare(draw)


def test_user_clip_planes(compare):
    def draw(gl):
        setup_3d(gl)
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.3, 0.0, 0.2))
        gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glRotatef(30, 0, 0, 1)
        gl.glClipPlane(gl.GL_CLIP_PLANE1, (0.0, -1.0, 0.0, 0.6))
        gl.glEnable(gl.GL_CLIP_PLANE1)
        gl.glEnable(gl.GL_LIGHTING); gl.glEnable(gl.GL_LIGHT0)
        sphere(gl, 1.3)
        gl.glDisable(gl.GL_LIGHTING)
        gl.glColor3f(1, 1, 1)
        gl.glBegin(gl.GL_LINES); gl.glVertex3f(-2, -0.2, 0.5); gl.glVertex3f(2, 0.4, 0.5); gl.glEnd()
    compare(draw)


# --- rasterization state --------------------------------------------------------------

@pytest.mark.parametrize("func", ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER",
                                  "GL_NOTEQUAL", "GL_GEQUAL", "GL_ALWAYS"])
def test_depth_funcs(compare, func):
    def draw(gl):
        setup_3d(gl)
        gl.glClearDepth(0.7)
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        gl.glDepthFunc(getattr(gl, func))
        gl.glBegin(gl.GL_QUADS)   # a quad tilted through the cleared depth
        gl.glColor3f(1, 0.5, 0); gl.glVertex3f(-2, -1.5, -1); gl.glVertex3f(2, -1.5, -1)
        gl.glColor3f(0, 0.5, 1); gl.glVertex3f(2, 1.5, 2.2); gl.glVertex3f(-2, 1.5, 2.2)
        gl.glEnd()
    compare(draw, allow_blank=func in ("GL_NEVER", "GL_EQUAL"))


def test_depth_mask_color_mask_scissor(compare):
    def draw(gl):
        setup_3d(gl)
        gl.glDepthMask(gl.GL_FALSE)
        coloured_shape(gl, gl.GL_TRIANGLES, [(-1.5, -1), (1.5, -1), (0, 1.2)], [(1, 0, 0)])
        gl.glDepthMask(gl.GL_TRUE)
        gl.glColorMask(gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
        gl.glTranslatef(0, 0, 0.3)
        coloured_shape(gl, gl.GL_TRIANGLES, [(-1, -1.2), (1.3, -0.5), (-0.2, 1)], [(1, 1, 1)])
        gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(20, 10, 40, 30)
        gl.glClearColor(0.3, 0.3, 0.8, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glTranslatef(0, 0, 0.3)
        coloured_shape(gl, gl.GL_TRIANGLES, [(-2, -0.4), (2, -0.4), (0, 0.3)], [(0.2, 1, 0.2)])
        gl.glDisable(gl.GL_SCISSOR_TEST)
    compare(draw)


@pytest.mark.parametrize("cull", ["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"])
@pytest.mark.parametrize("front", ["GL_CCW", "GL_CW"])
def test_face_culling(compare, cull, front):
    def draw(gl):
        setup_2d(gl)
        gl.glEnable(gl.GL_CULL_FACE)
        gl.glCullFace(getattr(gl, cull))
        gl.glFrontFace(getattr(gl, front))
        coloured_shape(gl, gl.GL_TRIANGLES, [(5, 5), (40, 5), (20, 60)], [(1, 0, 0)])    # CCW
        coloured_shape(gl, gl.GL_TRIANGLES, [(50, 5), (70, 60), (90, 5)], [(0, 1, 0)])   # CW
        gl.glDisable(gl.GL_CULL_FACE)
        coloured_shape(gl, gl.GL_POINTS, [(1, 1)], [(1, 1, 1)])
    compare(draw)


def test_polygon_offset(compare):
    def draw(gl):
        setup_3d(gl)
        gl.glRotatef(50, 1, 0, 0)
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(1.0, 1.0)
        gl.glColor3f(0.2, 0.4, 0.9)
        grid(gl, 3.0, 6, 0.0)
        gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        gl.glColor3f(1, 1, 1)
        grid(gl, 3.0, 6, 0.0)
    compare(draw)


# --- lighting ------------------------------------------------------------------------

def test_eight_lights_every_parameter(compare):
    def draw(gl):
        setup_3d(gl)
        gl.glEnable(gl.GL_LIGHTING)
        for i in range(8):
            L = gl.GL_LIGHT0 + i
            a = 2 * math.pi * i / 8
            gl.glEnable(L)
            gl.glLightfv(L, gl.GL_AMBIENT, (0.02 * i, 0.01, 0.02, 1))
            gl.glLightfv(L, gl.GL_DIFFUSE, (0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.sin(a), 0.4, 1))
            gl.glLightfv(L, gl.GL_SPECULAR, (0.6, 0.6, 0.3 + 0.05 * i, 1))
            gl.glLightfv(L, gl.GL_POSITION, (2.5 * math.cos(a), 2.5 * math.sin(a), 2.0, 1.0 if i % 2 else 0.0))
            if i % 3 == 1:
                gl.glLightfv(L, gl.GL_SPOT_DIRECTION, (-math.cos(a), -math.sin(a), -1.0))
                gl.glLightf(L, gl.GL_SPOT_CUTOFF, 30.0 + 5 * i)
                gl.glLightf(L, gl.GL_SPOT_EXPONENT, 4.0 * i)
            gl.glLightf(L, gl.GL_CONSTANT_ATTENUATION, 1.0 + 0.1 * i)
            gl.glLightf(L, gl.GL_LINEAR_ATTENUATION, 0.05 * i)
            gl.glLightf(L, gl.GL_QUADRATIC_ATTENUATION, 0.02 * i)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.3, 0.2, 0.2, 1))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.7, 0.7, 0.7, 1))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.05, 0.0, 0.1, 1))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 24.0)
        sphere(gl, 1.3, 24, 32)
    compare(draw, 128, 96)


def test_default_light_and_material(compare):
    def draw(gl):
        setup_3d(gl)
        gl.glEnable(gl.GL_LIGHTING); gl.glEnable(gl.GL_LIGHT0)
        sphere(gl)
    compare(draw)


@pytest.mark.parametrize("model", ["local_viewer", "two_side", "separate_specular", "scene_ambient"])
def test_light_model(compare, model):
    def draw(gl):
        setup_3d(gl)
        gl.glEnable(gl.GL_LIGHTING); gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1, 1, 1, 1))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 16)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.1, 0.8, 0.2, 1))
        if model == "local_viewer":
            gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)
        elif model == "two_side":
            gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
        elif model == "separate_specular":
            gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
        else:
            gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.6, 0.1, 0.1, 1))
        gl.glRotatef(70, 1, 0.2, 0)
        grid(gl, 3.0, 16, 0.0)   # seen from both sides as it spins
        gl.glRotatef(180, 1, 0, 0)
        gl.glTranslatef(0.5, 0, 0.5)
        grid(gl, 1.5, 8, 0.3)
    compare(draw)


def test_material_between_begin_end_and_color_material(compare):
    def draw(gl):
        setup_3d(gl)
        gl.glEnable(gl.GL_LIGHTING); gl.glEnable(gl.GL_LIGHT0)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glNormal3f(0, 0, 1)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 0, 0, 1)); gl.glVertex3f(-1.5, -1, 0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0, 1, 0, 1)); gl.glVertex3f(0, -1, 0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0, 0, 1, 1)); gl.glVertex3f(-0.75, 1, 0)
        gl.glEnd()
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColorMaterial(gl.GL_FRONT, gl.GL_DIFFUSE)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1, 1, 0); gl.glVertex3f(0.2, -1, 0)
        gl.glColor3f(0, 1, 1); gl.glVertex3f(1.7, -1, 0)
        gl.glColor3f(1, 0, 1); gl.glVertex3f(0.95, 1, 0)
        gl.glEnd()
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        gl.glTranslatef(0, 0, -1)   # the material keeps the last tracked colour
        sphere(gl, 0.5, 8, 10)
    compare(draw)


@pytest.mark.parametrize("mode", ["none", "GL_NORMALIZE", "GL_RESCALE_NORMAL"])
def test_normal_scaling(compare, mode):
    def draw(gl):
        setup_3d(gl)
        gl.glEnable(gl.GL_LIGHTING); gl.glEnable(gl.GL_LIGHT0)
        if mode != "none":
            gl.glEnable(getattr(gl, mode))
        gl.glScalef(0.5, 0.5, 0.5)
        sphere(gl, 2.4)
    compare(draw)


# --- fog -------------------------------------------------------------------------------

@pytest.mark.parametrize("mode", ["GL_LINEAR", "GL_EXP", "GL_EXP2", "default"])
def test_fog_modes(compare, mode):
    def draw(gl):
        setup_3d(gl, clear=(0.5, 0.5, 0.55))
        gl.glLoadIdentity()
        gl.glEnable(gl.GL_FOG)
        if mode != "default":
            gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode))
            gl.glFogfv(gl.GL_FOG_COLOR, (0.5, 0.5, 0.55, 1))
            gl.glFogf(gl.GL_FOG_START, 2.0); gl.glFogf(gl.GL_FOG_END, 12.0); gl.glFogf(gl.GL_FOG_DENSITY, 0.15)
        gl.glBegin(gl.GL_QUADS)
        gl.glColor3f(0.9, 0.4, 0.1); gl.glVertex3f(-3, -1, -1.6); gl.glVertex3f(3, -1, -1.6)
        gl.glColor3f(0.1, 0.8, 0.3); gl.glVertex3f(3, -1, -25); gl.glVertex3f(-3, -1, -25)
        gl.glEnd()
        gl.glEnable(gl.GL_LIGHTING); gl.glEnable(gl.GL_LIGHT0)
        gl.glTranslatef(0, 0, -6)
        sphere(gl, 1.0)
    compare(draw)


@pytest.mark.parametrize("projection", ["ortho", "perspective"])
@pytest.mark.parametrize("secondary", [False, True])
def test_smooth_colours_are_llvmpipes_bytes(compare, projection, secondary):
    """llvmpipe interpolates colours as it does texture coordinates: float32 planes of c/w
    times 1/(the 1/w plane). A float64 barycentric blend of the same colours puts ~1% of a
    smooth triangle's pixels on the other side of an 8-bit step, so this compares bytes."""
    def draw(gl):
        gl.glClearColor(0.1, 0.1, 0.1, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        if projection == "ortho":
            gl.glOrtho(-1, 1, -1, 1, -1, 1)
        else:
            gl.glFrustum(-1, 1, -1, 1, 1, 10)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        if secondary:
            gl.glEnable(gl.GL_COLOR_SUM)
        for k, angle in enumerate((0.0, 17.0, 41.0, 64.0)):
            gl.glLoadIdentity()
            if projection == "perspective":
                gl.glTranslatef(0.0, 0.0, -2.5)
                gl.glRotatef(angle, 1.0, 0.3, 0.0)
            gl.glTranslatef(-0.5 + (k % 2), -0.5 + (k // 2), 0.0)
            gl.glRotatef(angle, 0.0, 0.0, 1.0)
            gl.glScalef(0.45, 0.45, 0.45)
            gl.glBegin(gl.GL_TRIANGLES)
            for c, s, v in (((1.0, 0.2, 0.1), (0.0, 0.1, 0.3), (-0.9, -0.8, 0.0)),
                            ((0.1, 0.9, 0.3), (0.2, 0.0, 0.1), (0.9, -0.6, 0.3)),
                            ((0.2, 0.3, 1.0), (0.1, 0.3, 0.0), (-0.1, 0.9, -0.2))):
                gl.glColor3f(*c)
                gl.glSecondaryColor3f(*s)
                gl.glVertex3f(*v)
            gl.glEnd()
    compare(draw, 120, 96, tol=0, min_share=0.999)
