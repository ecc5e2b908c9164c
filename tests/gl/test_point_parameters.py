"""glPointParameter (softgl.gl.points): attenuated point sizes drawn as Mesa llvmpipe draws
them, and the parameters' errors and queries."""
import numpy as np
import pytest

from softgl import gl

from .programs import error_code, setup_3d


def _points(gl, attenuation, size=12.0, size_min=0.0, size_max=255.0):
    setup_3d(gl, distance=2.0)
    gl.glPointSize(size)
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, attenuation)
    gl.glPointParameterf(gl.GL_POINT_SIZE_MIN, size_min)
    gl.glPointParameterf(gl.GL_POINT_SIZE_MAX, size_max)
    gl.glBegin(gl.GL_POINTS)
    for k in range(10):
        z = -0.5 - 1.6 * k                     # eye distances 2.5 .. 16.9
        gl.glColor3f(0.3 + 0.07 * k, 1.0 - 0.08 * k, 0.5)
        gl.glVertex3f(-1.2 + 0.27 * k * (1 + 0.1 * k), 0.45 * np.sin(k), z)
    gl.glEnd()


@pytest.mark.parametrize("attenuation, size_min, size_max", [
    ((0.0, 0.0, 0.02), 0.0, 255.0),            # quadratic: size / (d * sqrt(0.02))
    ((0.0, 0.15, 0.0), 0.0, 255.0),            # linear
    ((1.0, 0.0, 0.01), 3.0, 9.0),              # clamped to [3, 9]
    ((0.5, 0.0, 0.0), 0.0, 255.0),             # constant: every point sqrt(2) times larger
])
def test_attenuated_points(compare, attenuation, size_min, size_max):
    compare(lambda g: _points(g, attenuation, size_min=size_min, size_max=size_max))


def test_attenuated_sizes_follow_the_formula():
    """Each point covers the square of its derived size, rounded as aliased points are."""
    gl.create_context(64, 64)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-32, 32, -32, 32, 0, 100)
    gl.glPointSize(20.0)
    gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.0, 1.0 / 16))   # size / (d / 4)
    for d, side in ((8.0, 10), (20.0, 4), (40.0, 2)):
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex3f(0.5, 0.5, -d)
        gl.glEnd()
        assert (gl.read_image()[..., 0] > 0).sum() == side * side


def point_script(GL):
    rows = []

    def get(name):
        rows.append((name, np.round(np.asarray(GL.glGetFloatv(getattr(GL, name)), np.float64), 4).tolist()))

    for name in ("GL_POINT_SIZE_MIN", "GL_POINT_SIZE_MAX", "GL_POINT_FADE_THRESHOLD_SIZE",
                 "GL_POINT_DISTANCE_ATTENUATION", "GL_POINT_SPRITE_COORD_ORIGIN"):
        get(name)
    for label, call, *args in [
        ("min -1", GL.glPointParameterf, GL.GL_POINT_SIZE_MIN, -1.0),
        ("max -1", GL.glPointParameterf, GL.GL_POINT_SIZE_MAX, -1.0),
        ("fade -1", GL.glPointParameterf, GL.GL_POINT_FADE_THRESHOLD_SIZE, -1.0),
        ("a bad pname", GL.glPointParameterf, GL.GL_TEXTURE_2D, 1.0),
        ("origin lower left", GL.glPointParameteri, GL.GL_POINT_SPRITE_COORD_ORIGIN, GL.GL_LOWER_LEFT),
        ("origin, a bad value", GL.glPointParameteri, GL.GL_POINT_SPRITE_COORD_ORIGIN, GL.GL_TEXTURE_2D),
        ("attenuation", GL.glPointParameterfv, GL.GL_POINT_DISTANCE_ATTENUATION, [1.0, 0.5, 0.25]),
        ("attenuation iv", GL.glPointParameteriv, GL.GL_POINT_DISTANCE_ATTENUATION, [2, 1, 0]),
        ("min above max", GL.glPointParameterf, GL.GL_POINT_SIZE_MIN, 300.0),
        ("max", GL.glPointParameteri, GL.GL_POINT_SIZE_MAX, 7),
        ("fade", GL.glPointParameterf, GL.GL_POINT_FADE_THRESHOLD_SIZE, 2.5),
    ]:
        rows.append((label, error_code(GL, call, *args)))
    for name in ("GL_POINT_SIZE_MIN", "GL_POINT_SIZE_MAX", "GL_POINT_FADE_THRESHOLD_SIZE",
                 "GL_POINT_DISTANCE_ATTENUATION", "GL_POINT_SPRITE_COORD_ORIGIN", "GL_POINT_SIZE_GRANULARITY"):
        get(name)
    return rows


def test_point_parameter_errors_and_state_match_mesa(mesa):
    expected = []
    mesa.render(lambda GL: expected.extend(point_script(GL)), 8, 8)
    gl.create_context(8, 8)
    assert point_script(gl) == expected


def nonfinite_script(GL):
    nan, inf = float("nan"), float("inf")
    rows = []
    for label, call, *args in [
        ("min NaN", GL.glPointParameterf, GL.GL_POINT_SIZE_MIN, nan),
        ("max inf", GL.glPointParameterf, GL.GL_POINT_SIZE_MAX, inf),
        ("attenuation NaN, inf", GL.glPointParameterfv, GL.GL_POINT_DISTANCE_ATTENUATION, [nan, inf, 0.0]),
        ("coverage NaN", GL.glSampleCoverage, nan, GL.GL_FALSE),
        ("clear index NaN", GL.glClearIndex, nan),
        ("clear index -3", GL.glClearIndex, -3.0),
        ("index inf", GL.glIndexf, inf),
    ]:
        rows.append((label, error_code(GL, call, *args)))
    for name in ("GL_POINT_SIZE_MIN", "GL_POINT_SIZE_MAX", "GL_POINT_DISTANCE_ATTENUATION",
                 "GL_SAMPLE_COVERAGE_VALUE", "GL_INDEX_CLEAR_VALUE", "GL_CURRENT_INDEX"):
        rows.append((name, [str(v) for v in np.asarray(GL.glGetFloatv(getattr(GL, name))).reshape(-1)]))
    GL.glBegin(GL.GL_POINTS)                  # and a draw with them neither raises nor sets an error
    GL.glVertex3f(0.0, 0.0, 0.0)
    GL.glEnd()
    rows.append(("draw", int(GL.glGetError())))
    return rows


def test_nonfinite_parameters_match_mesa(mesa):
    expected = []
    mesa.render(lambda GL: expected.extend(nonfinite_script(GL)), 8, 8)
    gl.create_context(8, 8)
    assert nonfinite_script(gl) == expected


def _sprite_texture(gl):
    """An 8 x 8 texture whose texels all differ, with mipmaps, so that the coordinates and the
    level chosen across a sprite both show."""
    img = np.zeros((8, 8, 3), np.uint8)
    img[..., 0] = np.arange(8)[None, :] * 32 + 16
    img[..., 1] = np.arange(8)[:, None] * 32 + 16
    img[..., 2] = 200
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 8, 8, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img)
    gl.glEnable(gl.GL_TEXTURE_2D)


@pytest.mark.parametrize("origin, replace, attenuated", [
    ("GL_UPPER_LEFT", True, False), ("GL_LOWER_LEFT", True, False), ("GL_UPPER_LEFT", True, True),
    ("GL_UPPER_LEFT", False, False)])
def test_point_sprites(compare, origin, replace, attenuated):
    def draw(gl):
        setup_3d(gl, distance=2.0)
        _sprite_texture(gl)
        gl.glEnable(gl.GL_POINT_SPRITE)
        gl.glTexEnvi(gl.GL_POINT_SPRITE, gl.GL_COORD_REPLACE, gl.GL_TRUE if replace else gl.GL_FALSE)
        gl.glPointParameteri(gl.GL_POINT_SPRITE_COORD_ORIGIN, getattr(gl, origin))
        if attenuated:
            gl.glPointParameterfv(gl.GL_POINT_DISTANCE_ATTENUATION, (0.0, 0.0, 0.01))
        gl.glPointSize(16.0)
        gl.glBegin(gl.GL_POINTS)
        for k in range(5):
            gl.glColor3f(1.0, 1.0 - 0.1 * k, 0.8)
            gl.glTexCoord2f(0.1 * k, 0.7)
            gl.glVertex3f(-1.3 + 0.6 * k, 0.4 * np.cos(k), -0.5 - 2.0 * k)
        gl.glEnd()
        gl.glDisable(gl.GL_POINT_SPRITE)
        gl.glDisable(gl.GL_TEXTURE_2D)
    compare(draw)


def test_coord_replace_state_and_errors(mesa):
    def script(GL):
        rows = [int(np.asarray(GL.glGetTexEnviv(GL.GL_POINT_SPRITE, GL.GL_COORD_REPLACE)).reshape(-1)[0])]
        rows.append(error_code(GL, GL.glTexEnvi, GL.GL_POINT_SPRITE, GL.GL_COORD_REPLACE, 7))
        rows.append(error_code(GL, GL.glTexEnvi, GL.GL_POINT_SPRITE, GL.GL_TEXTURE_ENV_MODE, GL.GL_REPLACE))
        rows.append(error_code(GL, GL.glTexEnvi, GL.GL_POINT_SPRITE, GL.GL_COORD_REPLACE, GL.GL_TRUE))
        rows.append(int(np.asarray(GL.glGetTexEnviv(GL.GL_POINT_SPRITE, GL.GL_COORD_REPLACE)).reshape(-1)[0]))
        GL.glActiveTexture(GL.GL_TEXTURE1)                  # per texture unit
        rows.append(int(np.asarray(GL.glGetTexEnviv(GL.GL_POINT_SPRITE, GL.GL_COORD_REPLACE)).reshape(-1)[0]))
        GL.glActiveTexture(GL.GL_TEXTURE0)
        return rows

    expected = []
    mesa.render(lambda GL: expected.extend(script(GL)), 8, 8)
    gl.create_context(8, 8)
    assert script(gl) == expected
