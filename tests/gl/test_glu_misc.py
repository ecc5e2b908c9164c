"""GLU's strings, picking and unprojection helpers, quadric error callbacks and mipmap
builders, each against Mesa's libGLU (PyOpenGL on OSMesa): the same answers, the same
error codes, the same texture levels.
"""
import numpy as np
import pytest

from softgl import glu as sglu

from ..conftest import render_softgl

CODES = ([0, 1, 12345, 0x500, 0x501, 0x502, 0x503, 0x504, 0x505, 0x506, 0x8031, 100150, 100288]
         + list(range(100900, 100905)) + list(range(100151, 100157)) + list(range(100251, 100288)))


def test_error_strings_are_libglus():
    from OpenGL import GLU
    for code in CODES:
        assert sglu.gluErrorString(code) == GLU.gluErrorString(code), code


def test_version_and_extension_strings_are_libglus():
    from OpenGL import GLU
    for name in (GLU.GLU_VERSION, GLU.GLU_EXTENSIONS, 5):
        assert sglu.gluGetString(name) == GLU.gluGetString(name)
    ext = GLU.gluGetString(GLU.GLU_EXTENSIONS)
    for name, names in ((b"GLU_EXT_nurbs_tessellator", ext), (b"GLU_EXT", ext), (b"GLU_EXT_object_space_tess", ext),
                        (b"b", b"a b c"), (b"", b"a b"), (b"a b", b"a b")):
        assert sglu.gluCheckExtension(name, names) == GLU.gluCheckExtension(name, names), (name, names)


def _matrix_after(gl, glu, call):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    call(gl, glu)
    return np.asarray(gl.glGetDoublev(gl.GL_PROJECTION_MATRIX), float).reshape(4, 4)


@pytest.mark.parametrize("args", [(40, 30, 5, 5, (0, 0, 96, 72)), (10.5, 60.25, 2, 8, (8, 4, 80, 60)),
                                  (40, 30, 0, 5, (0, 0, 96, 72)), (40, 30, 5, -1, (0, 0, 96, 72))])
def test_gluPickMatrix_matches_libglu(mesa, args):
    def call(gl, glu):
        glu.gluPickMatrix(*args)
        glu.gluPerspective(40.0, 96 / 72, 1.0, 10.0)
    ref = []
    mesa.render(lambda gl: ref.append(_matrix_after(gl, __import__("OpenGL.GLU").GLU, call)), 96, 72)
    got = []
    render_softgl(lambda gl: got.append(_matrix_after(gl, sglu, call)), 96, 72)
    assert np.allclose(got[0], ref[0], rtol=1e-6, atol=1e-9)


def test_gluUnProject4_matches_libglu():
    import ctypes
    from OpenGL.raw import GLU as raw   # PyOpenGL's own wrapper drops clipW, near and far
    model = np.array([[1, 0, 0, 0], [0, 0.8, 0.6, 0], [0, -0.6, 0.8, 0], [0.3, -0.2, -6, 1]], float)
    proj = np.array([[1.5, 0, 0, 0], [0, 2, 0, 0], [0, 0, -1.2, -1], [0, 0, -2.2, 0]], float)
    view = (0, 0, 96, 72)
    for win in ((10, 20, 0.3, 1.0), (48, 36, 0.9, 2.5), (0, 72, 0.0, 0.7)):
        out = [ctypes.c_double() for _ in range(4)]
        assert raw.gluUnProject4(*win, model.reshape(-1), proj.reshape(-1), (ctypes.c_int * 4)(*view), 0.1, 0.9,
                                 *[ctypes.byref(o) for o in out])
        ref = [o.value for o in out]
        got = sglu.gluUnProject4(*win, model, proj, view, 0.1, 0.9)
        assert np.allclose(got, ref, rtol=1e-9, atol=1e-9)


QUADRIC_SCRIPTS = {
    "bad_draw_style": lambda g, q: g.gluQuadricDrawStyle(q, 12345),
    "bad_normals": lambda g, q: g.gluQuadricNormals(q, 12345),
    "bad_orientation": lambda g, q: g.gluQuadricOrientation(q, 12345),
    "sphere_one_slice": lambda g, q: g.gluSphere(q, 1.0, 1, 4),
    "sphere_negative_radius": lambda g, q: g.gluSphere(q, -1.0, 8, 4),
    "cylinder_no_stacks": lambda g, q: g.gluCylinder(q, 1.0, 1.0, 1.0, 8, 0),
    "cylinder_negative_height": lambda g, q: g.gluCylinder(q, 1.0, 1.0, -1.0, 8, 2),
    "disk_inner_above_outer": lambda g, q: g.gluDisk(q, 2.0, 1.0, 8, 2),
    "partial_disk_zero_outer": lambda g, q: g.gluPartialDisk(q, 0.0, 0.0, 8, 2, 0.0, 90.0),
    "good_calls": lambda g, q: (g.gluSphere(q, 1.0, 8, 4), g.gluDisk(q, 0.0, 1.0, 8, 1)),
}


class _RawQuadrics:
    """libGLU's quadric calls through ctypes: PyOpenGL's gluQuadricCallback cannot set a
    callback on the quadric its gluNewQuadric returns."""

    def __init__(self):
        import ctypes
        from OpenGL import GLU
        self.lib = lib = ctypes.CDLL("libGLU.so.1")
        self.GLU_ERROR = GLU.GLU_ERROR
        self.callback_type = ctypes.CFUNCTYPE(None, ctypes.c_uint)
        lib.gluNewQuadric.restype = ctypes.c_void_p
        lib.gluQuadricCallback.argtypes = [ctypes.c_void_p, ctypes.c_uint, self.callback_type]
        d, i, p = ctypes.c_double, ctypes.c_int, ctypes.c_void_p
        for name, args in (("gluQuadricDrawStyle", [p, ctypes.c_uint]), ("gluQuadricNormals", [p, ctypes.c_uint]),
                           ("gluQuadricOrientation", [p, ctypes.c_uint]), ("gluSphere", [p, d, i, i]),
                           ("gluCylinder", [p, d, d, d, i, i]), ("gluDisk", [p, d, d, i, i]),
                           ("gluPartialDisk", [p, d, d, i, i, d, d])):
            getattr(lib, name).argtypes = args
        self.keep = []

    def gluNewQuadric(self):
        return self.lib.gluNewQuadric()

    def gluQuadricCallback(self, q, which, function):
        cb = self.callback_type(function)
        self.keep.append(cb)
        self.lib.gluQuadricCallback(q, which, cb)

    def __getattr__(self, name):
        return getattr(self.lib, name)


@pytest.mark.parametrize("name", list(QUADRIC_SCRIPTS))
def test_quadric_errors_reach_the_callback_as_in_libglu(mesa, name):
    def run(glu):
        errs = []
        q = glu.gluNewQuadric()
        glu.gluQuadricCallback(q, glu.GLU_ERROR, lambda e: errs.append(int(e)))
        QUADRIC_SCRIPTS[name](glu, q)
        return errs
    ref = []
    mesa.render(lambda gl: ref.append(run(_RawQuadrics())), 8, 8)
    got = []
    render_softgl(lambda gl: got.append(run(sglu)), 8, 8)
    assert got[0] == ref[0]
    if name != "good_calls":
        assert got[0], "no error reported"


def _levels(gl, glu, build, dims=2):
    """Build mipmaps with ``build(gl, glu)``; its result, the GL error, and each level's
    width, height and texels as GL reads them back."""
    target = gl.GL_TEXTURE_2D if dims == 2 else gl.GL_TEXTURE_1D
    tex = gl.glGenTextures(1)
    gl.glBindTexture(target, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    result = build(gl, glu)
    error = gl.glGetError()
    levels = []
    for level in range(8):
        w = int(gl.glGetTexLevelParameteriv(target, level, gl.GL_TEXTURE_WIDTH))
        h = int(gl.glGetTexLevelParameteriv(target, level, gl.GL_TEXTURE_HEIGHT))
        px = None
        if w:
            px = np.frombuffer(bytes(gl.glGetTexImage(target, level, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)), np.uint8)
        levels.append((w, h, None if px is None else px.copy()))
    return result, error, levels


_IMG = np.random.RandomState(7).randint(0, 256, (8, 16, 4)).astype(np.uint8)
_ROW = np.random.RandomState(8).randint(0, 256, (1, 16, 4)).astype(np.uint8)
_NPOT = np.ascontiguousarray(np.random.RandomState(9).randint(0, 256, (65, 100, 4)).astype(np.uint8))
BUILDS = {
    "2d_levels_1_to_3_of_chain_from_1": (2, lambda gl, glu: glu.gluBuild2DMipmapLevels(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 16, 8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 1, 1, 3, _IMG)),
    "2d_levels_all": (2, lambda gl, glu: glu.gluBuild2DMipmapLevels(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 16, 8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 0, 0, 4, _IMG)),
    "2d_levels_base_above_level": (2, lambda gl, glu: glu.gluBuild2DMipmapLevels(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 16, 8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 0, 2, 4, _IMG)),
    "2d_levels_not_power_of_two": (2, lambda gl, glu: glu.gluBuild2DMipmapLevels(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 12, 8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 0, 0, 3, _IMG)),
    "2d_levels_max_past_chain": (2, lambda gl, glu: glu.gluBuild2DMipmapLevels(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 16, 8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 0, 0, 9, _IMG)),
    "2d_levels_base_below_level": (2, lambda gl, glu: glu.gluBuild2DMipmapLevels(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 16, 8, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 2, 1, 3, _IMG)),
    "2d_levels_bad_format": (2, lambda gl, glu: glu.gluBuild2DMipmapLevels(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 16, 8, 0x1234, gl.GL_UNSIGNED_BYTE, 0, 0, 3, _IMG)),
    "1d_levels": (1, lambda gl, glu: glu.gluBuild1DMipmapLevels(
        gl.GL_TEXTURE_1D, gl.GL_RGBA, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 0, 1, 3, _ROW)),
    "1d_levels_zero_width": (1, lambda gl, glu: glu.gluBuild1DMipmapLevels(
        gl.GL_TEXTURE_1D, gl.GL_RGBA, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, 0, 0, 3, _ROW)),
    "1d_whole_chain": (1, lambda gl, glu: glu.gluBuild1DMipmaps(
        gl.GL_TEXTURE_1D, gl.GL_RGBA, 16, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, _ROW)),
    # sides that are not powers of two go to libGLU's nearestPower (3 -> 4, 5 -> 4, 6 -> 8,
    # 100 -> 128), scaled by scale_internal_<type> in 2D and scale_internal in 1D
    "2d_3x5_to_4x4": (2, lambda gl, glu: glu.gluBuild2DMipmaps(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 3, 5, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(_NPOT[:5, :3]))),
    "2d_6x7_rgb_to_8x8": (2, lambda gl, glu: glu.gluBuild2DMipmaps(
        gl.GL_TEXTURE_2D, gl.GL_RGB, 6, 7, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, _NPOT[:7, :6, :3].copy())),
    "2d_100x3_to_128x4": (2, lambda gl, glu: glu.gluBuild2DMipmaps(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 100, 3, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(_NPOT[:3, :100]))),
    "2d_33x65_to_32x64": (2, lambda gl, glu: glu.gluBuild2DMipmaps(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 33, 65, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(_NPOT[:65, :33]))),
    "2d_16x6_halved_one_way": (2, lambda gl, glu: glu.gluBuild2DMipmaps(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 16, 6, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(_NPOT[:6, :16]))),
    "2d_5x12_float": (2, lambda gl, glu: glu.gluBuild2DMipmaps(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 5, 12, gl.GL_RGBA, gl.GL_FLOAT, (_NPOT[:12, :5] / 255.0).astype(np.float32))),
    "2d_7x3_ushort": (2, lambda gl, glu: glu.gluBuild2DMipmaps(
        gl.GL_TEXTURE_2D, gl.GL_RGBA, 7, 3, gl.GL_RGBA, gl.GL_UNSIGNED_SHORT, _NPOT[:3, :7].astype(np.uint16) * 257)),
    "1d_7_to_8": (1, lambda gl, glu: glu.gluBuild1DMipmaps(
        gl.GL_TEXTURE_1D, gl.GL_RGBA, 7, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(_NPOT[:1, :7]))),
    "1d_12_to_16": (1, lambda gl, glu: glu.gluBuild1DMipmaps(
        gl.GL_TEXTURE_1D, gl.GL_RGBA, 12, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(_NPOT[:1, :12]))),
}


@pytest.mark.parametrize("name", list(BUILDS))
def test_mipmap_builders_make_libglus_levels(mesa, name):
    dims, build = BUILDS[name]
    from OpenGL import GLU
    ref = []
    mesa.render(lambda gl: ref.append(_levels(gl, GLU, build, dims)), 8, 8)
    got = []
    render_softgl(lambda gl: got.append(_levels(gl, sglu, build, dims)), 8, 8)
    (r_res, r_err, r_levels), (g_res, g_err, g_levels) = ref[0], got[0]
    assert g_res == r_res and g_err == r_err
    for k, ((rw, rh, rpx), (gw, gh, gpx)) in enumerate(zip(r_levels, g_levels)):
        assert (gw, gh) == (rw, rh), f"level {k}"
        if rpx is not None:      # libGLU's arithmetic (its types, rounding and box filters): exact
            assert np.array_equal(rpx, gpx), f"level {k} texels differ by up to " \
                f"{np.abs(rpx.astype(int) - gpx.astype(int)).max()}"


def test_3d_mipmap_builders_check_as_libglu():
    """Bad arguments get libGLU's codes and upload nothing; good ones return 0 and upload
    the chain (its texels are checked against libGLU in tests/gl/test_texture_3d.py)."""
    from softgl import gl
    gl.create_context(8, 8)
    data = bytes(4 * 4 * 4 * 4)
    assert sglu.gluBuild3DMipmaps(gl.GL_TEXTURE_3D, gl.GL_RGBA, 4, 4, 4, 0x1234, gl.GL_UNSIGNED_BYTE, data) \
        == sglu.GLU_INVALID_ENUM
    assert sglu.gluBuild3DMipmaps(gl.GL_TEXTURE_3D, gl.GL_RGBA, 4, 0, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data) \
        == sglu.GLU_INVALID_VALUE
    assert sglu.gluBuild3DMipmapLevels(gl.GL_TEXTURE_3D, gl.GL_RGBA, 4, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                       2, 1, 3, data) == sglu.GLU_INVALID_VALUE
    assert gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_3D, 0, gl.GL_TEXTURE_WIDTH) == 0
    assert sglu.gluBuild3DMipmaps(gl.GL_TEXTURE_3D, gl.GL_RGBA, 4, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data) == 0
    assert [gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_3D, k, gl.GL_TEXTURE_DEPTH) for k in range(4)] == [4, 2, 1, 0]
    assert sglu.gluBuild3DMipmapLevels(gl.GL_TEXTURE_3D, gl.GL_RGBA, 4, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                       1, 2, 3, data) == 0     # the image is level 1: levels 2 and 3 are 2^3 and 1
    assert [gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_3D, k, gl.GL_TEXTURE_WIDTH) for k in (2, 3)] == [2, 1]
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_gluScaleImage_halving_matches_libglu(mesa):
    from OpenGL import GLU
    out = {}
    for name, glu, run in (("ref", GLU, mesa.render), ("got", sglu, render_softgl)):
        buf = np.zeros(8 * 4 * 4, np.uint8)
        run(lambda gl: out.setdefault(name + "_rc", glu.gluScaleImage(
            gl.GL_RGBA, 16, 8, gl.GL_UNSIGNED_BYTE, _IMG, 8, 4, gl.GL_UNSIGNED_BYTE, buf)), 8, 8)
        out[name] = buf
    assert out["got_rc"] == out["ref_rc"] == 0
    assert np.abs(out["ref"].astype(int) - out["got"].astype(int)).max() <= 1


_VOLUME = np.random.RandomState(3).randint(0, 256, (8, 8, 8, 4)).astype(np.uint8)


def _volume_levels(gl, glu, dims):
    w, h, d = dims
    gl.glBindTexture(gl.GL_TEXTURE_3D, gl.glGenTextures(1))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    result = glu.gluBuild3DMipmaps(gl.GL_TEXTURE_3D, gl.GL_RGBA, w, h, d, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                   np.ascontiguousarray(_VOLUME[:d, :h, :w]))
    levels = []
    for level in range(5):
        size = tuple(int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_3D, level, p))
                     for p in (gl.GL_TEXTURE_WIDTH, gl.GL_TEXTURE_HEIGHT, gl.GL_TEXTURE_DEPTH))
        texels = np.frombuffer(bytes(gl.glGetTexImage(gl.GL_TEXTURE_3D, level, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)),
                               np.uint8).copy() if size[0] else None
        levels.append((size, texels))
    return result, levels


@pytest.mark.parametrize("dims", [(4, 4, 4), (8, 2, 4), (1, 1, 8), (4, 1, 2), (2, 8, 1),
                                  (3, 5, 6), (5, 2, 3), (7, 6, 5), (6, 3, 7)], ids=str)
def test_3d_mipmaps_are_libglus_texel_for_texel(mesa, dims):
    """gluBuild3DMipmaps as libGLU: a side that is no power of two scaled to its nearestPower
    in GLushort (scaleInternal3D), each level halveImage3D's truncated mean of 8 (of 4 or 2
    for a slice, halveImage_ubyte's (sum + 2) / 4 once one plane deep)."""
    from OpenGL import GLU
    ref = []
    mesa.render(lambda gl: ref.append(_volume_levels(gl, GLU, dims)), 8, 8)
    got = []
    render_softgl(lambda gl: got.append(_volume_levels(gl, sglu, dims)), 8, 8)
    assert got[0][0] == ref[0][0] == 0
    for k, ((r_size, r_px), (g_size, g_px)) in enumerate(zip(ref[0][1], got[0][1])):
        assert g_size == r_size, f"level {k}"
        if r_px is not None:
            assert np.array_equal(g_px, r_px), f"level {k}: up to {np.abs(g_px.astype(int) - r_px.astype(int)).max()}"
