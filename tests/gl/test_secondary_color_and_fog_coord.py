"""Secondary colour (GL_COLOR_SUM, glSecondaryColor*, glSecondaryColorPointer) and fog
coordinates (glFogCoord*, glFogCoordPointer, GL_FOG_COORD_SRC) of GL 1.4 against Mesa
llvmpipe: the sum after texturing and before fog, fog coordinates in every fog mode,
immediate mode, arrays and display lists; their state exact.
"""
import numpy as np
import pytest

from .texture_programs import ortho, make_texture, pattern
from .programs import answers_on_both

FOG_MODES = ["GL_LINEAR", "GL_EXP", "GL_EXP2"]


def ext(gl, name):
    """An EXT_fog_coord / EXT_secondary_color name on softgl; on the reference, the core name
    (OSMesa exports no EXT entry points; the enum values are the same)."""
    if gl.__name__.startswith("softgl"):
        return getattr(gl, name)
    return getattr(gl, name[:-3] if name.startswith("gl") else name[:-4])


def _secondary_quad(gl, secondary=True):
    gl.glBegin(gl.GL_QUADS)
    corners = ((0.05, 0.05), (0.95, 0.05), (0.95, 0.95), (0.05, 0.95))
    colours = ((0.6, 0.2, 0.1), (0.1, 0.5, 0.2), (0.3, 0.3, 0.6), (0.5, 0.1, 0.4))
    seconds = ((0.0, 0.3, 0.6), (0.5, 0.0, 0.2), (0.2, 0.6, 0.0), (0.45, 0.45, 0.45))
    for (x, y), c, s in zip(corners, colours, seconds):
        gl.glColor3f(*c)
        if secondary:
            gl.glSecondaryColor3f(*s)
        gl.glTexCoord2f(x, y)
        gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.parametrize("color_sum", [True, False])
def test_secondary_colour_is_added_when_colour_sum_is_on(compare, color_sum):
    def draw(gl):
        ortho(gl)
        if color_sum:
            gl.glEnable(gl.GL_COLOR_SUM)
        _secondary_quad(gl)
    compare(draw)


@pytest.mark.parametrize("env", ["GL_MODULATE", "GL_REPLACE", "GL_DECAL"])
def test_secondary_colour_is_added_after_texturing(compare, env):
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_COLOR_SUM)
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, pattern(8, 8, 3), gl.GL_LINEAR, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, getattr(gl, env))
        _secondary_quad(gl)
    compare(draw)


@pytest.mark.parametrize("fog_mode", FOG_MODES)
def test_secondary_colour_is_added_before_fog(compare, fog_mode):
    def draw(gl):
        gl.glClearColor(0.1, 0.1, 0.1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-1, 1, -1, 1, 1, 20)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glEnable(gl.GL_COLOR_SUM)
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, getattr(gl, fog_mode))
        gl.glFogf(gl.GL_FOG_START, 1.0)
        gl.glFogf(gl.GL_FOG_END, 12.0)
        gl.glFogf(gl.GL_FOG_DENSITY, 0.15)
        gl.glFogfv(gl.GL_FOG_COLOR, (0.7, 0.6, 0.9, 1))
        gl.glEnable(gl.GL_TEXTURE_2D)
        make_texture(gl, pattern(8, 8, 4, alpha=False), gl.GL_NEAREST, gl.GL_NEAREST)
        gl.glBegin(gl.GL_QUADS)
        for s, t, z, sec in ((0, 0, -1.5, (0.5, 0, 0)), (1, 0, -1.5, (0, 0.5, 0)), (1, 1, -15, (0, 0, 0.7)),
                             (0, 1, -15, (0.4, 0.4, 0))):
            gl.glColor3f(0.5, 0.6, 0.7)
            gl.glSecondaryColor3f(*sec)
            gl.glTexCoord2f(s, t)
            gl.glVertex3f((2 * s - 1) * -z * 0.9, -0.8 * -z + 1.6 * t * -z * 0.9, z)
        gl.glEnd()
    compare(draw)


def test_lit_secondary_colour_is_the_specular_term_not_glSecondaryColor(compare):
    """Lit, the colour sum adds the separate specular term (or nothing with SINGLE_COLOR),
    never the glSecondaryColor value, whatever GL_COLOR_SUM says."""
    def draw(gl):
        ortho(gl, -1, 1, -1, 1)
        gl.glEnable(gl.GL_COLOR_SUM)
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.4, 1.0, 0.0))
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.8, 0.8, 0.8, 1))
        gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 8)
        gl.glSecondaryColor3f(0.0, 0.9, 0.0)
        for k, control in enumerate((gl.GL_SINGLE_COLOR, gl.GL_SEPARATE_SPECULAR_COLOR)):
            gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, control)
            gl.glBegin(gl.GL_TRIANGLE_FAN)
            gl.glNormal3f(0, 0, 1)
            x0 = -0.95 + k
            gl.glVertex2f(x0 + 0.45, 0.0)
            for a in np.linspace(0, 2 * np.pi, 25):
                gl.glNormal3f(0.8 * np.cos(a), 0.8 * np.sin(a), 0.6)
                gl.glVertex2f(x0 + 0.45 + 0.45 * np.cos(a), 0.8 * np.sin(a))
            gl.glEnd()
    compare(draw)


def test_secondary_colour_arrays_flat_shading_and_display_lists(compare):
    def draw(gl):
        ortho(gl)
        gl.glEnable(gl.GL_COLOR_SUM)
        pos = np.array([[0.05, 0.05], [0.45, 0.05], [0.25, 0.45], [0.55, 0.1], [0.95, 0.1], [0.75, 0.5]], np.float32)
        sec = np.array([[200, 0, 0], [0, 200, 0], [0, 0, 200], [90, 90, 0], [0, 90, 90], [90, 0, 90]], np.uint8)
        gl.glColor3f(0.2, 0.2, 0.2)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
        gl.glEnableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
        gl.glSecondaryColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, sec)
        gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glDrawArrays(gl.GL_TRIANGLES, 3, 3)
        gl.glShadeModel(gl.GL_SMOOTH)
        gl.glDisableClientState(gl.GL_SECONDARY_COLOR_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glSecondaryColor3ub(255, 128, 0); gl.glVertex2f(0.1, 0.6)
        gl.glSecondaryColor3us(0, 65535, 32768); gl.glVertex2f(0.5, 0.6)
        gl.glSecondaryColor3fv((0.2, 0.1, 0.9)); gl.glVertex2f(0.3, 0.95)
        gl.glEnd()
        gl.glEndList()
        gl.glSecondaryColor3f(0, 0, 0)
        gl.glCallList(lst)
        gl.glBegin(gl.GL_LINES)                             # lines and points take it too
        gl.glSecondaryColor3f(0.7, 0.0, 0.7); gl.glVertex2f(0.6, 0.7)
        gl.glSecondaryColor3f(0.0, 0.7, 0.0); gl.glVertex2f(0.95, 0.9)
        gl.glEnd()
        gl.glPointSize(5)
        gl.glBegin(gl.GL_POINTS)
        ext(gl, "glSecondaryColor3dEXT")(0.0, 0.5, 0.8); gl.glVertex2f(0.7, 0.6)
        gl.glEnd()
    compare(draw)


def _fog_scene(gl, fog_mode, coords):
    """A strip at one depth whose fog coordinates (``coords`` per vertex pair) alone vary."""
    gl.glClearColor(0.1, 0.1, 0.1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    ortho(gl, clear=(0.1, 0.1, 0.1))
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, getattr(gl, fog_mode))
    gl.glFogf(gl.GL_FOG_START, 0.5)
    gl.glFogf(gl.GL_FOG_END, 6.0)
    gl.glFogf(gl.GL_FOG_DENSITY, 0.35)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.8, 0.7, 0.2, 1))
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)


@pytest.mark.parametrize("fog_mode", FOG_MODES)
def test_fog_coordinates_in_every_fog_mode(compare, fog_mode):
    def draw(gl):
        _fog_scene(gl, fog_mode, None)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for k, f in enumerate((-3.0, 1.0, 2.5, 4.0, 7.5)):   # a negative one too
            gl.glColor3f(0.1 + 0.2 * k, 0.3, 0.9 - 0.15 * k)
            gl.glFogCoordf(f)
            gl.glVertex2f(0.05 + 0.225 * k, 0.1)
            gl.glFogCoordf(f * 0.5)
            gl.glVertex2f(0.05 + 0.225 * k, 0.5)
        gl.glEnd()
        gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FRAGMENT_DEPTH)   # back to the eye distance (0 here)
        gl.glBegin(gl.GL_QUADS)
        gl.glFogCoordf(5.0)
        for x, y in ((0.05, 0.6), (0.95, 0.6), (0.95, 0.9), (0.05, 0.9)):
            gl.glColor3f(x, y, 0.5)
            gl.glVertex2f(x, y)
        gl.glEnd()
    compare(draw)


def test_fog_coordinates_are_perspective_correct_under_a_frustum(compare):
    def draw(gl):
        gl.glClearColor(0.1, 0.1, 0.1, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glFrustum(-1, 1, -0.75, 0.75, 1, 50)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
        gl.glFogf(gl.GL_FOG_START, 0.0)
        gl.glFogf(gl.GL_FOG_END, 10.0)
        gl.glFogfv(gl.GL_FOG_COLOR, (1, 1, 1, 1))
        gl.glFogi(ext(gl, "GL_FOG_COORDINATE_SOURCE_EXT"), ext(gl, "GL_FOG_COORDINATE_EXT"))
        gl.glColor3f(0.1, 0.3, 0.8)
        gl.glBegin(gl.GL_QUADS)
        for x, z, f in ((-3, -1.2, 0.0), (3, -1.2, 0.0), (3, -45, 10.0), (-3, -45, 10.0)):
            ext(gl, "glFogCoordfEXT")(f)
            gl.glVertex3f(x, -1.0, z)
        gl.glEnd()
    compare(draw)


def test_fog_coordinate_arrays_elements_and_lists(compare):
    def draw(gl):
        _fog_scene(gl, "GL_EXP", None)
        pos = np.array([[0.05, 0.05], [0.95, 0.05], [0.95, 0.45], [0.05, 0.45]], np.float64)
        fog = np.array([0.0, 3.0, 5.0, 2.0], np.float32)      # affine over the quad: either split draws it
        gl.glColor3f(0.2, 0.4, 0.9)
        gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
        gl.glVertexPointer(2, gl.GL_DOUBLE, 0, pos)
        gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY)
        gl.glFogCoordPointer(gl.GL_FLOAT, 0, fog)
        gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_INT, np.array([0, 1, 2, 0, 2, 3], np.uint32))
        lst = gl.glGenLists(1)
        gl.glNewList(lst, gl.GL_COMPILE)
        gl.glTranslatef(0, 0.5, 0)
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)
        gl.glEndList()
        fog[:] = 0.0                                          # the list copied the array when compiled
        gl.glCallList(lst)
        gl.glDisableClientState(gl.GL_FOG_COORD_ARRAY)
        gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    compare(draw)


def test_secondary_colour_and_fog_coordinate_together(compare):
    def draw(gl):
        _fog_scene(gl, "GL_LINEAR", None)
        gl.glEnable(gl.GL_COLOR_SUM)
        gl.glBegin(gl.GL_TRIANGLES)
        for (x, y), f, s in (((0.05, 0.05), 0.0, (0.6, 0, 0)), ((0.95, 0.1), 5.0, (0, 0.6, 0)),
                             ((0.4, 0.95), 2.0, (0, 0, 0.6))):
            gl.glColor3f(0.2, 0.2, 0.3)
            gl.glSecondaryColor3f(*s)
            gl.glFogCoordf(f)
            gl.glVertex2f(x, y)
        gl.glEnd()
    compare(draw)


# --- state and errors, exact against Mesa --------------------------------------------

def _state_program(out):
    def draw(gl):
        from .test_texture_3d import _error_of

        def err(call):
            return _error_of(gl, call)

        def vec(pname, n):
            if gl.__name__.startswith("softgl"):
                values = gl.glGetFloatv(pname)
            else:      # PyOpenGL does not know these queries' sizes: it answers into an array given
                values = np.zeros(4, np.float32)
                gl.glGetFloatv(pname, values)
            return [round(float(v), 4) for v in np.asarray(values).reshape(-1)[:n]]
        out["sec default"] = vec(gl.GL_CURRENT_SECONDARY_COLOR, 3)
        gl.glSecondaryColor3f(2.0, -1.0, 0.5)
        out["sec unclamped"] = vec(gl.GL_CURRENT_SECONDARY_COLOR, 3)
        gl.glSecondaryColor3ub(255, 0, 51)
        out["sec ub"] = vec(gl.GL_CURRENT_SECONDARY_COLOR, 3)
        out["fog default"] = vec(gl.GL_CURRENT_FOG_COORD, 1)
        gl.glFogCoordd(3.5)
        out["fog set"] = vec(gl.GL_CURRENT_FOG_COORD, 1)
        out["src default"] = int(gl.glGetIntegerv(gl.GL_FOG_COORD_SRC))
        out["src bad"] = err(lambda: gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_RGBA))
        out["src set"] = (err(lambda: gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)),
                          int(gl.glGetIntegerv(gl.GL_FOG_COORD_SRC)))
        out["color sum"] = bool(gl.glIsEnabled(gl.GL_COLOR_SUM))
        gl.glEnable(gl.GL_COLOR_SUM)
        out["color sum on"] = bool(gl.glIsEnabled(gl.GL_COLOR_SUM))
        out["sec size 2"] = err(lambda: gl.glSecondaryColorPointer(2, gl.GL_FLOAT, 0, None))
        out["sec size 4"] = err(lambda: gl.glSecondaryColorPointer(4, gl.GL_FLOAT, 0, None))
        out["sec stride"] = err(lambda: gl.glSecondaryColorPointer(3, gl.GL_FLOAT, -4, None))
        out["fog type"] = err(lambda: gl.glFogCoordPointer(gl.GL_INT, 0, None))
        out["fog stride"] = err(lambda: gl.glFogCoordPointer(gl.GL_FLOAT, -1, None))
        out["arrays"] = [(err(lambda: gl.glEnableClientState(cap)), bool(gl.glIsEnabled(cap)))
                         for cap in (gl.GL_SECONDARY_COLOR_ARRAY, gl.GL_FOG_COORD_ARRAY)]
        out["color control"] = err(lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL,
                                                            gl.GL_SEPARATE_SPECULAR_COLOR))
        out["last"] = int(gl.glGetError())
    return draw


def _state(GL):
    out = {}
    _state_program(out)(GL)
    return out


def test_state_and_errors_as_mesa(mesa):
    ref, got = answers_on_both(mesa, _state, 8, 8)
    assert got == ref
