"""Analytic checks: the picture a formula predicts, pixel by pixel (no reference renderer).

Lit GL_POINTS carry exactly their vertex's colour to one pixel, so lighting and fog
can be read back one vertex per pixel and compared with GL 2.1's equations.
"""
import math

import numpy as np
import pytest

from softgl import gl

W, H = 64, 8


def _ctx(w=W, h=H):
    gl.create_context(w, h)
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _lit_ctx(w=W, h=H, diffuse=(1, 1, 1, 1)):
    """A context with lighting on, LIGHT0 enabled, no scene ambient and a white diffuse material."""
    _ctx(w, h)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, diffuse)


def _pixel_x(i, w=W):
    return -1.0 + (2 * i + 1) / w     # NDC x of pixel column i's centre


def _read(w=W, h=H):
    """The pixels as ``[column, row]`` (rows bottom first)."""
    return gl.glReadPixels(0, 0, w, h, gl.GL_RGBA, gl.GL_FLOAT).reshape(h, w, 4).transpose(1, 0, 2)


def _points_lit(vertices, normals, row=0):
    """Draw one lit point per column: vertex k (eye space, identity matrices) to column k."""
    gl.glBegin(gl.GL_POINTS)
    for k, (v, n) in enumerate(zip(vertices, normals)):
        gl.glNormal3f(*n)
        gl.glVertex4f(_pixel_x(k) * v[3], _pixel_x(row, H) * v[3], v[2], v[3])
    gl.glEnd()
    img = gl.read_image()[::-1]          # bottom row first
    return img[row, :len(vertices), :3].astype(float) / 255.0


def test_lambert_diffuse_is_kd_times_n_dot_l():
    kd = np.array([0.9, 0.6, 0.3])
    _lit_ctx(diffuse=(*kd, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 1.0, 0.0))
    angles = np.linspace(0, math.pi, 40)
    normals = [(math.sin(a), 0.0, math.cos(a)) for a in angles]
    got = _points_lit([(0, 0, 0, 1)] * len(angles), normals)
    want = kd[None] * np.maximum(0, np.cos(angles))[:, None]
    assert np.abs(got - want).max() <= 0.5 / 255 + 1e-9


def test_spot_cutoff_and_exponent():
    """piglit-style: (max(-l.s, 0))^e inside the cone, 0 outside, for a spot looking down -z."""
    _lit_ctx()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 0, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0, 0, -1))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 30.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 4.0)
    # vertices on a unit sphere around the light at angle a from the spot axis; normals face the light
    angles = np.radians(np.linspace(0, 60, 48))
    verts = [(math.sin(a), 0, -math.cos(a), 1) for a in angles]
    normals = [(-math.sin(a), 0, math.cos(a)) for a in angles]
    got = _eye_space_points(verts, normals)
    want = np.where(angles <= np.radians(30.0), np.cos(angles) ** 4, 0.0)
    ok = np.abs(np.degrees(angles) - 30.0) > 0.7      # a vertex right at the cutoff may go either way
    assert np.abs(got[ok, 0] - want[ok]).max() <= 0.5 / 255 + 1e-9


def _eye_space_points(verts, normals):
    """Light vertices given in eye space and put each on its own pixel: the colour is read
    from the lighting, the window position from a projection that ignores x, y, z."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    out = []
    for k, (v, n) in enumerate(zip(verts, normals)):
        # a projection that sends this eye-space vertex to pixel k: replaces x, y, z by constants
        m = np.zeros((4, 4))
        m[0, 3], m[1, 3], m[2, 3], m[3, 3] = _pixel_x(k), _pixel_x(0, H), 0.0, 1.0
        gl.glLoadMatrixd(m.T.reshape(-1))
        gl.glBegin(gl.GL_POINTS)
        gl.glNormal3f(*n)
        gl.glVertex4f(*v)
        gl.glEnd()
    img = gl.read_image()[::-1]
    return img[0, :len(verts), :3].astype(float) / 255.0


def test_spot_factor_applies_to_directional_light():
    """piglit infinite-spot-light: a spot cone on a w = 0 light still cuts the light off."""
    seen = []
    for direction in ((0, 0, -1), (0, 1, 0)):   # -l . s = 1 (inside), 0 < cos 20° (outside)
        _lit_ctx()
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))     # l = +z at every vertex
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, direction)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 20.0)
        seen.append(_eye_space_points([(0, 0, 0, 1)], [(0, 0, 1)])[0, 0])
    assert seen[0] == pytest.approx(1.0, abs=0.5 / 255)
    assert seen[1] == 0.0


def test_attenuation():
    _lit_ctx()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 0, 1))
    kc, kl, kq = 0.5, 0.3, 0.2
    gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, kc)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, kl)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, kq)
    d = np.linspace(0.6, 6.0, 40)
    got = _eye_space_points([(0, 0, -x, 1) for x in d], [(0, 0, 1)] * len(d))[:, 0]
    want = np.minimum(1.0, 1.0 / (kc + kl * d + kq * d * d))
    assert np.abs(got - want).max() <= 0.5 / 255 + 1e-9


@pytest.mark.parametrize("separate", [False, True])
def test_two_sided_lighting_with_and_without_separate_specular(separate):
    """A back-facing triangle uses the back material and -n; separate specular still adds the
    specular term after (no texturing here), so both modes give the same clamped sum."""
    _ctx(16, 16)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    if separate:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1, 0, 0, 1))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0, 0.5, 0, 1))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_SPECULAR, (0.25, 0.25, 0.25, 1))
    gl.glMaterialf(gl.GL_BACK, gl.GL_SHININESS, 10)
    gl.glBegin(gl.GL_TRIANGLES)          # clockwise: back-facing, normal pointing away from the light
    gl.glNormal3f(0, 0, -1)
    gl.glVertex2f(-1, -1); gl.glVertex2f(-1, 3); gl.glVertex2f(3, -1)
    gl.glEnd()
    px = gl.read_image()[12, 3, :3].astype(int)
    # back: -n = +z faces the light: diffuse (0, 0.5, 0) + specular 0.25 * (n.h = 1)^10
    assert np.abs(px - np.round(255 * np.array([0.25, 0.75, 0.25]))).max() <= 1


def test_rescale_normal_restores_unit_normals():
    results = []
    for mode in ("unit", "GL_RESCALE_NORMAL", "none"):
        _lit_ctx(diffuse=(0.8, 0.8, 0.8, 1))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0, 0, 1, 0))
        if mode != "unit":
            gl.glScalef(0.5, 0.5, 0.5)        # uniform scale: normals grow by 2 without rescaling
            if mode != "none":
                gl.glEnable(gl.GL_RESCALE_NORMAL)
        angles = np.linspace(0, 1.2, 16)
        normals = [(math.sin(a), 0, math.cos(a)) for a in angles]
        results.append(_eye_space_points([(0, 0, 0, 1)] * 16, normals)[:, 0])
    unit, rescaled, none = results
    assert np.abs(unit - rescaled).max() <= 1 / 255
    assert (none >= unit - 1e-9).all() and (none > unit + 0.05).any()   # unnormalised normals overbrighten


@pytest.mark.parametrize("mode", ["GL_LINEAR", "GL_EXP", "GL_EXP2"])
def test_fog_factor_per_pixel(mode):
    """An unlit white floor fogged to black: each pixel is 255 * f(|z_eye|) at its centre."""
    w, h = 8, 64
    gl.create_context(w, h)
    gl.glViewport(0, 0, w, h)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.1, 0.1, -0.1, 0.1, 1, 100)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, getattr(gl, mode))
    start, end, density = 2.0, 30.0, 0.08
    gl.glFogf(gl.GL_FOG_START, start); gl.glFogf(gl.GL_FOG_END, end); gl.glFogf(gl.GL_FOG_DENSITY, density)
    gl.glFogfv(gl.GL_FOG_COLOR, (0, 0, 0, 0))
    gl.glColor3f(1, 1, 1)
    gl.glBegin(gl.GL_QUADS)
    gl.glVertex3f(-50, -1, -1); gl.glVertex3f(50, -1, -1); gl.glVertex3f(50, -1, -99); gl.glVertex3f(-50, -1, -99)
    gl.glEnd()
    img = gl.read_image()[::-1, :, 0].astype(float)
    rows = np.arange(h)
    y_ndc = -1 + (2 * rows + 1) / h                   # pixel centres
    # the floor at y_eye = -1 projects to y_ndc = (2 n / (t - b)) * y_eye / |z| = -10 / |z|
    drawn = (y_ndc < -10.0 / 99 - 0.01) & (y_ndc > -10.0)
    c = -10.0 / y_ndc[drawn]
    f = {"GL_LINEAR": (end - c) / (end - start), "GL_EXP": np.exp(-density * c),
         "GL_EXP2": np.exp(-(density * c) ** 2)}[mode]
    want = 255 * np.clip(f, 0, 1)
    assert np.abs(img[drawn, w // 2] - want).max() <= 1.0


def test_triangle_fan_touches_every_pixel_once():
    """A fan of 64 thin triangles around the centre covers a 64x64 window: with additive
    blending of 1/255 per fragment every pixel must read exactly 1."""
    n = 64
    gl.create_context(n, n)
    gl.glViewport(0, 0, n, n)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glColor4ub(1, 1, 1, 1)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glVertex2f(0.0137, -0.0291)
    for a in np.linspace(0, 2 * np.pi, 65):
        r = 3.0
        gl.glVertex2f(r * math.cos(a), r * math.sin(a))
    gl.glEnd()
    img = gl.read_image()
    assert (img[..., 0] == 1).all(), np.unique(img[..., 0], return_counts=True)


def test_fill_rule_exact_on_random_meshes():
    """Random jittered grids, with vertices on pixel centres and edges through them: every
    covered pixel is covered exactly once, and the union is exactly the mesh's outline."""
    rng = np.random.default_rng(7)
    n = 48
    for trial in range(4):
        gl.create_context(n, n)
        gl.glViewport(0, 0, n, n)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glOrtho(0, n, 0, n, -1, 1)
        gl.glEnable(gl.GL_BLEND)
        gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
        gl.glColor4ub(1, 1, 1, 1)
        k = 6
        xs = np.linspace(0, n, k + 1)
        gx, gy = np.meshgrid(xs, xs, indexing="ij")
        inner = (slice(1, -1), slice(1, -1))
        jitter = rng.integers(-6, 7, size=(2, k - 1, k - 1)) * 0.5   # half-pixel steps: many exact ties
        gx[inner] += jitter[0]
        gy[inner] += jitter[1]
        gl.glBegin(gl.GL_TRIANGLES)
        for i in range(k):
            for j in range(k):
                a, b, c, d = (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)
                quad = (a, b, c, a, c, d) if (i + j + trial) % 2 else (a, b, d, b, c, d)
                for p in quad:
                    gl.glVertex2f(gx[p], gy[p])
        gl.glEnd()
        img = gl.read_image()
        assert (img[..., 0] == 1).all(), f"trial {trial}: counts {np.unique(img[..., 0], return_counts=True)}"


def test_final_colour_rounds_to_nearest():
    gl.create_context(4, 1)
    gl.glViewport(0, 0, 4, 1)
    for i, v in enumerate((0.5, 0.3, 0.9, 0.7)):
        gl.glColor3f(v, v, v)
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(-1 + (2 * i + 1) / 4, 0)
        gl.glEnd()
    assert list(gl.read_image()[0, :, 0]) == [128, 76, 230, 178]   # as llvmpipe: float32, half to even
