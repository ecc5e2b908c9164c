"""Packed pixel types (GL 1.2) and GL_BGR / GL_BGRA wherever pixel data goes in or out,
against Mesa llvmpipe: textures uploaded with each type and drawn (99.5% of pixels within
2/255), glReadPixels and glGetTexImage bytes compared exactly, and the format / type errors."""
import numpy as np
import pytest

from .texture_programs import ortho

# type -> the formats it goes with
PACKED = {
    "GL_UNSIGNED_BYTE_3_3_2": ["GL_RGB"], "GL_UNSIGNED_BYTE_2_3_3_REV": ["GL_RGB"],
    "GL_UNSIGNED_SHORT_5_6_5": ["GL_RGB"], "GL_UNSIGNED_SHORT_5_6_5_REV": ["GL_RGB"],
    "GL_UNSIGNED_SHORT_4_4_4_4": ["GL_RGBA", "GL_BGRA"], "GL_UNSIGNED_SHORT_4_4_4_4_REV": ["GL_RGBA", "GL_BGRA"],
    "GL_UNSIGNED_SHORT_5_5_5_1": ["GL_RGBA", "GL_BGRA"], "GL_UNSIGNED_SHORT_1_5_5_5_REV": ["GL_RGBA", "GL_BGRA"],
    "GL_UNSIGNED_INT_8_8_8_8": ["GL_RGBA", "GL_BGRA"], "GL_UNSIGNED_INT_8_8_8_8_REV": ["GL_RGBA", "GL_BGRA"],
    "GL_UNSIGNED_INT_10_10_10_2": ["GL_RGBA", "GL_BGRA"], "GL_UNSIGNED_INT_2_10_10_10_REV": ["GL_RGBA", "GL_BGRA"],
}
DTYPES = {"BYTE": np.uint8, "SHORT": np.uint16, "INT": np.uint32}
CASES = [(t, f) for t, fs in PACKED.items() for f in fs] + [("GL_UNSIGNED_BYTE", "GL_BGR"), ("GL_UNSIGNED_BYTE", "GL_BGRA")]
# uploads also as floats (read back as floats, PyOpenGL's arrays are not in GL's order: not compared here)
UPLOADS = CASES + [("GL_FLOAT", "GL_BGRA"), ("GL_FLOAT", "GL_BGR")]
TW, TH = 5, 4


def _dtype(gltype):
    return np.float32 if gltype == "GL_FLOAT" else DTYPES[gltype.split("_")[2]]


def _client_image(gltype, fmt, seed=3):
    """TW x TH pixels of random elements (every bit pattern of a packed type is a colour)."""
    rng = np.random.default_rng(seed)
    n = TW * TH * (1 if gltype in PACKED else {"GL_BGR": 3, "GL_BGRA": 4}[fmt])
    if gltype == "GL_FLOAT":
        return rng.random(n).astype(np.float32)
    return rng.integers(0, np.iinfo(_dtype(gltype)).max, n, endpoint=True).astype(_dtype(gltype))


@pytest.mark.parametrize("gltype,fmt", UPLOADS)
def test_upload_with_each_type_draws_as_mesa(compare, gltype, fmt):
    data = _client_image(gltype, fmt)

    def draw(gl):
        ortho(gl)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
        # half of the image as glTexImage2D, the rest replaced by glTexSubImage2D
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, TW, TH, 0, getattr(gl, fmt), getattr(gl, gltype), data)
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 2, 2, getattr(gl, fmt), getattr(gl, gltype), data[::-1].copy())
        for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(s, t)
        gl.glEnd()
    compare(draw, 60, 48)


@pytest.mark.parametrize("gltype,fmt", UPLOADS)
def test_one_d_upload_with_each_type(compare, gltype, fmt):
    data = _client_image(gltype, fmt)[:TW * (1 if gltype in PACKED else len(fmt) - 3)]

    def draw(gl):
        ortho(gl)
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glEnable(gl.GL_TEXTURE_1D)
        gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, TW, 0, getattr(gl, fmt), getattr(gl, gltype), data)
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glTexCoord1f(s)
            gl.glVertex2f(s, t)
        gl.glEnd()
    compare(draw, 40, 8)


def _scene(gl):
    """A framebuffer of many colours and alphas to read back."""
    gl.glClearColor(0.2, 0.4, 0.6, 0.8)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 1, 0, 1, -1, 1)
    gl.glBegin(gl.GL_TRIANGLES)
    for (x, y), col in zip(((0, 0), (1, 0.2), (0.3, 1)), ((1, 0, 0.3, 0.1), (0.1, 1, 0.5, 0.6), (0.4, 0.2, 1, 1))):
        gl.glColor4f(*col)
        gl.glVertex2f(x, y)
    gl.glEnd()


def _bytes(v):
    return bytes(v) if isinstance(v, (bytes, bytearray)) else np.ascontiguousarray(v).tobytes()


@pytest.mark.parametrize("gltype,fmt", CASES)
def test_read_pixels_with_each_type_gives_mesas_bytes(mesa, gltype, fmt):
    from softgl import gl
    theirs = []

    def read(g):
        _scene(g)
        g.glPixelStorei(g.GL_PACK_ALIGNMENT, 1)
        theirs.append(_bytes(g.glReadPixels(0, 0, 12, 10, getattr(g, fmt), getattr(g, gltype))))
    mesa.render(read, 12, 10)
    gl.create_context(12, 10)
    gl.glViewport(0, 0, 12, 10)
    _scene(gl)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    ours = _bytes(gl.glReadPixels(0, 0, 12, 10, getattr(gl, fmt), getattr(gl, gltype)))
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert len(set(theirs[0])) > 4                # the picture is not one colour
    assert ours == theirs[0]


@pytest.mark.parametrize("gltype,fmt", CASES)
def test_get_tex_image_with_each_type_gives_mesas_bytes(mesa, gltype, fmt):
    from softgl import gl
    rng = np.random.default_rng(5)
    rgba = rng.integers(0, 256, (TH, TW, 4)).astype(np.uint8)
    theirs = []

    def get(g):
        g.glTexImage2D(g.GL_TEXTURE_2D, 0, g.GL_RGBA, TW, TH, 0, g.GL_RGBA, g.GL_UNSIGNED_BYTE, rgba)
        g.glPixelStorei(g.GL_PACK_ALIGNMENT, 1)
        theirs.append(_bytes(g.glGetTexImage(g.GL_TEXTURE_2D, 0, getattr(g, fmt), getattr(g, gltype))))
    mesa.render(get, 4, 4)
    gl.create_context(4, 4)
    get(gl)
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert theirs[1] == theirs[0]


MISMATCHES = [("GL_UNSIGNED_SHORT_5_6_5", "GL_RGBA"), ("GL_UNSIGNED_SHORT_5_6_5", "GL_BGR"),
              ("GL_UNSIGNED_BYTE_3_3_2", "GL_LUMINANCE"), ("GL_UNSIGNED_SHORT_4_4_4_4", "GL_RGB"),
              ("GL_UNSIGNED_INT_8_8_8_8", "GL_LUMINANCE_ALPHA"), ("GL_UNSIGNED_INT_2_10_10_10_REV", "GL_BGR"),
              ("GL_UNSIGNED_SHORT_1_5_5_5_REV", "GL_ALPHA")]


def _mismatch_calls(gl):
    data = np.zeros(64, np.uint32)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    gl.glGetError()
    for gltype, fmt in MISMATCHES:
        t, f = getattr(gl, gltype), getattr(gl, fmt)
        yield lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, f, t, data)
        yield lambda: gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 2, 2, f, t, data)
        yield lambda: gl.glTexImage1D(gl.GL_TEXTURE_1D, 0, gl.GL_RGBA, 2, 0, f, t, data)


def test_format_and_type_errors_are_mesas(mesa):
    from softgl import gl
    from .test_gl_totality import errors_after_each_call
    expected = []
    mesa.render(lambda g: expected.extend(errors_after_each_call(g, _mismatch_calls)), 4, 4)
    gl.create_context(4, 4)
    got = errors_after_each_call(gl, _mismatch_calls)
    assert got == expected
    assert set(expected) == {gl.GL_INVALID_OPERATION}


@pytest.mark.parametrize("gltype,fmt", MISMATCHES[:3])
def test_read_pixels_and_get_tex_image_refuse_a_mismatch(gltype, fmt):
    """PyOpenGL itself raises for these before Mesa sees them; softgl sets Mesa's error
    (GL_INVALID_OPERATION, as the uploads above), and returns nothing."""
    from softgl import gl
    gl.create_context(4, 4)
    assert gl.glReadPixels(0, 0, 2, 2, getattr(gl, fmt), getattr(gl, gltype)) is None
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 1, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))
    assert gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, getattr(gl, fmt), getattr(gl, gltype)) is None
    assert gl.glGetError() == gl.GL_INVALID_OPERATION


def test_a_packed_element_unpacks_to_its_fields():
    """Analytic: 5_6_5 puts red in the top five bits, 5_6_5_REV in the bottom five."""
    from softgl.gl import _enums as E
    from softgl.gl.pixels import pack_fields, unpack_fields
    e = np.array([[(31 << 11) | (32 << 5) | 0]], np.uint16)
    assert np.allclose(unpack_fields(e, E.GL_UNSIGNED_SHORT_5_6_5), [[[1.0, 32 / 63, 0.0]]])
    assert np.allclose(unpack_fields(e, E.GL_UNSIGNED_SHORT_5_6_5_REV), [[[0.0, 32 / 63, 1.0]]])
    v = np.array([[[0.2, 0.4, 0.6, 0.8]]])
    assert pack_fields(v, E.GL_UNSIGNED_INT_8_8_8_8)[0, 0] == (51 << 24) | (102 << 16) | (153 << 8) | 204
    assert pack_fields(v, E.GL_UNSIGNED_INT_8_8_8_8_REV)[0, 0] == (204 << 24) | (153 << 16) | (102 << 8) | 51
