"""Read-backs as PyOpenGL 3.1.10 returns them: glReadPixels, glGetTexImage and their typed
forms (glReadPixelsf, glGetTexImageub, ...), with and without PyOpenGL's ``array`` and
``outputType`` arguments, compared with real PyOpenGL on Mesa: the class returned
(bytes or ndarray), its dtype, shape and values, for each format and type."""
import ctypes

import numpy as np
import pytest

from softgl import gl
from softgl.pyopengl import gl_namespace

from ..gl.programs import answers_on_both


class Namespace:
    def __init__(self, names):
        self.__dict__.update(names)


CHECKED = Namespace(gl_namespace(True))
READ_FORMATS = ("GL_RGBA", "GL_RGB", "GL_RED", "GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_BGRA",
                "GL_DEPTH_COMPONENT")
TYPES = ("GL_UNSIGNED_BYTE", "GL_FLOAT", "GL_UNSIGNED_SHORT", "GL_BYTE", "GL_SHORT", "GL_INT", "GL_UNSIGNED_INT")
SUFFIXES = ("f", "ub", "b", "s", "us", "i", "ui", "d")
TEX_FORMATS = ("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_ALPHA", "GL_RED")


def _calls():
    calls = []
    for fmt in READ_FORMATS:
        calls += [(f"glReadPixels {fmt} {t}", lambda GL, f=fmt, t=t: GL.glReadPixels(
            1, 0, 3, 2, getattr(GL, f), getattr(GL, t))) for t in TYPES]
        calls += [(f"glReadPixels{s} {fmt}", lambda GL, f=fmt, s=s: getattr(GL, "glReadPixels" + s)(
            1, 0, 3, 2, getattr(GL, f))) for s in SUFFIXES]
    for fmt in TEX_FORMATS:
        calls += [(f"glGetTexImage {fmt} {t}", lambda GL, f=fmt, t=t: GL.glGetTexImage(
            GL.GL_TEXTURE_2D, 0, getattr(GL, f), getattr(GL, t))) for t in TYPES[:4]]
        calls += [(f"glGetTexImage{s} {fmt}", lambda GL, f=fmt, s=s: getattr(GL, "glGetTexImage" + s)(
            GL.GL_TEXTURE_2D, 0, getattr(GL, f))) for s in SUFFIXES]
    ub, fl = "GL_UNSIGNED_BYTE", "GL_FLOAT"
    calls += [
        ("outputType None", lambda GL: GL.glReadPixels(1, 0, 3, 2, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, outputType=None)),
        ("outputType str", lambda GL: GL.glReadPixels(1, 0, 3, 2, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, outputType=str)),
        ("float, outputType None", lambda GL: GL.glReadPixels(1, 0, 3, 2, GL.GL_RGBA, GL.GL_FLOAT, outputType=None)),
        ("type by keyword", lambda GL: GL.glReadPixels(1, 0, 3, 2, GL.GL_RGBA, type=GL.GL_UNSIGNED_BYTE)),
        ("into a uint8 array", lambda GL: GL.glReadPixels(1, 0, 3, 2, GL.GL_RGBA, getattr(GL, ub),
                                                         array=np.zeros((2, 3, 4), np.uint8))),
        ("into a flat array", lambda GL: GL.glReadPixels(1, 0, 3, 2, GL.GL_RGBA, getattr(GL, ub),
                                                        array=np.zeros(24, np.uint8))),
        ("into a float32 array", lambda GL: GL.glReadPixels(1, 0, 3, 2, GL.GL_RGBA, getattr(GL, fl),
                                                           array=np.zeros((2, 3, 4), np.float32))),
        ("into a float64 array, converted", lambda GL: GL.glReadPixels(1, 0, 3, 2, GL.GL_RGBA, getattr(GL, fl),
                                                                      array=np.zeros((2, 3, 4)))),
        ("into a list", lambda GL: GL.glReadPixels(1, 0, 3, 2, GL.GL_RGB, getattr(GL, ub), array=[0] * 18)),
        ("glReadPixelsf into an array", lambda GL: GL.glReadPixelsf(1, 0, 3, 2, GL.GL_RGB,
                                                                   array=np.zeros((2, 3, 3), np.float32))),
        ("glReadPixelsub, outputType None", lambda GL: GL.glReadPixelsub(1, 0, 3, 2, GL.GL_RGB, outputType=None)),
        ("glReadPixelsf, outputType None", lambda GL: GL.glReadPixelsf(1, 0, 3, 2, GL.GL_RGB, outputType=None)),
        ("glGetTexImage, outputType None", lambda GL: GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA,
                                                                      GL.GL_UNSIGNED_BYTE, outputType=None)),
        ("glGetTexImage into an array: its bytes", lambda GL: GL.glGetTexImage(
            GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, array=np.zeros((4, 2, 4), np.uint8))),
        ("glGetTexImageub into an array: the array", lambda GL: GL.glGetTexImageub(
            GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, array=np.zeros((4, 2, 4), np.uint8))),
        ("glGetTexImage 1D", lambda GL: GL.glGetTexImage(GL.GL_TEXTURE_1D, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)),
        ("glGetTexImage 1D, outputType None", lambda GL: GL.glGetTexImage(GL.GL_TEXTURE_1D, 0, GL.GL_RGBA,
                                                                         GL.GL_UNSIGNED_BYTE, outputType=None)),
        ("glGetTexImagef 1D", lambda GL: GL.glGetTexImagef(GL.GL_TEXTURE_1D, 0, GL.GL_RGBA)),
    ]
    return calls


CALLS = _calls()


def set_up(GL):
    """A cleared colour buffer (R + G + B < 1: luminance reads stay in range) and 2D and 1D textures."""
    GL.glClearColor(0.1, 0.2, 0.3, 0.8)
    GL.glClearDepth(0.25)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    texels = (np.arange(2 * 4 * 4) * 13 % 256).astype(np.uint8)
    GL.glBindTexture(GL.GL_TEXTURE_1D, GL.glGenTextures(1))
    GL.glTexImage1D(GL.GL_TEXTURE_1D, 0, GL.GL_RGBA, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, texels[:16])
    GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA, 2, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, texels)


def results(GL):
    set_up(GL)
    out = []
    for _, call in CALLS:
        try:
            out.append(call(GL))
        except Exception as e:   # noqa: BLE001 - PyOpenGL's GLError (GL_DOUBLE reads): its code compared
            out.append(("raised", type(e).__name__, int(e.err)))
        assert GL.glGetError() == 0
    return out


def test_read_backs_return_what_pyopengl_returns(mesa):
    theirs, ours = answers_on_both(mesa, results, api=CHECKED)
    for (name, _), want, have in zip(CALLS, theirs, ours):
        if isinstance(want, ctypes.Array):      # a list given: a ctypes array of the type, filled
            assert isinstance(have, ctypes.Array) and have._type_ is want._type_, name
            assert list(have) == list(want), name
            continue
        assert type(have) is type(want), name
        if "DEPTH" in name and not ("GL_FLOAT" in name or name.startswith("glReadPixelsf")):
            # depth to an integer type: Mesa's FLOAT_TO_UBYTE/USHORT truncate, softgl rounds
            # (not PyOpenGL's doing): the class, dtype and shape are compared
            assert np.shape(have) == np.shape(want) and getattr(have, "dtype", None) == getattr(want, "dtype", None)
            continue
        if isinstance(want, (bytes, tuple)):
            assert have == want, name
            continue
        assert (have.dtype, have.shape) == (want.dtype, want.shape), name
        # 32-bit integers: Mesa converts through float32, softgl exactly (within 1e-6)
        np.testing.assert_allclose(have.astype(np.float64), want.astype(np.float64), rtol=1e-6, atol=0,
                                   err_msg=name)


@pytest.mark.parametrize("fmt, expected", [("GL_LUMINANCE", (0.6,)), ("GL_LUMINANCE_ALPHA", (0.6, 0.8))])
def test_luminance_reads_sum_the_colour(fmt, expected):
    """GL 2.1 section 4.3.2: a read's L is R + G + B (clamped), analytic for a cleared buffer."""
    gl.create_context(4, 4)
    gl.glClearColor(0.1, 0.2, 0.3, 0.8)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    px = gl.glReadPixels(0, 0, 1, 1, getattr(gl, fmt), gl.GL_FLOAT)
    np.testing.assert_allclose(np.asarray(px).reshape(-1), expected, atol=1 / 255)


def test_an_array_given_is_filled_and_returned():
    gl.create_context(4, 4)
    gl.glClearColor(1, 0, 0, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    target = np.zeros((4, 4, 4), np.uint8)
    assert gl.glReadPixels(0, 0, 4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, array=target) is target
    assert (target[..., 0] == 255).all() and (target[..., 1] == 0).all()


def test_unsigned_byte_images_as_arrays_when_the_flag_is_off(mesa):
    """``OpenGL.UNSIGNED_BYTE_IMAGES_AS_STRING = False``: GL_UNSIGNED_BYTE reads are arrays
    too (PyOpenGL reads the flag at each call)."""
    import OpenGL
    from OpenGL import _configflags
    calls = [c for c in CALLS if ("GL_UNSIGNED_BYTE" in c[0] or c[0].split()[0].endswith("ub")
                                  or c[0] in ("glGetTexImage 1D", "glGetTexImage into an array: its bytes"))
             and "DEPTH" not in c[0]]    # depth to bytes: Mesa truncates (see above)
    assert len(calls) > 10
    saved = OpenGL.UNSIGNED_BYTE_IMAGES_AS_STRING, _configflags.UNSIGNED_BYTE_IMAGES_AS_STRING
    OpenGL.UNSIGNED_BYTE_IMAGES_AS_STRING = _configflags.UNSIGNED_BYTE_IMAGES_AS_STRING = False
    got = {}
    try:
        def run(GL):
            set_up(GL)
            return [call(GL) for _, call in calls]
        mesa.render(lambda GL: got.setdefault("mesa", run(GL)), 4, 4)
        gl.create_context(4, 4)
        ours = run(CHECKED)
    finally:
        OpenGL.UNSIGNED_BYTE_IMAGES_AS_STRING, _configflags.UNSIGNED_BYTE_IMAGES_AS_STRING = saved
    for (name, _), want, have in zip(calls, got["mesa"], ours):
        assert isinstance(want, np.ndarray) and isinstance(have, np.ndarray), name
        assert (have.dtype, have.shape) == (want.dtype, want.shape), name
        assert (have == want).all(), name


def _read_sizes_and_pack_state(GL):
    """Bytes PyOpenGL's reads return for rows that GL_PACK_ALIGNMENT would pad, and the pack
    state after them: without an array of the caller's, PyOpenGL sets the alignment to 1
    first (OpenGL.images.SetupPixelRead), with one it leaves it."""
    out = []
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 8)
    for fmt in (GL.GL_RGB, GL.GL_LUMINANCE, GL.GL_DEPTH_COMPONENT, GL.GL_STENCIL_INDEX):
        out.append(len(GL.glReadPixels(0, 0, 3, 2, fmt, GL.GL_UNSIGNED_BYTE)))
    out.append(int(GL.glGetIntegerv(GL.GL_PACK_ALIGNMENT)))
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 3, 2, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, bytes(range(18)))
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4)
    out.append(list(GL.glGetTexImage(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE)))
    out.append(int(GL.glGetIntegerv(GL.GL_PACK_ALIGNMENT)))
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4)
    mine = np.zeros(64, np.uint8)
    GL.glReadPixels(0, 0, 3, 2, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, mine)
    out.append(int(GL.glGetIntegerv(GL.GL_PACK_ALIGNMENT)))
    return out


def test_reads_pack_tightly_as_pyopengls_do(mesa):
    theirs, ours = answers_on_both(mesa, _read_sizes_and_pack_state)
    assert ours == theirs
