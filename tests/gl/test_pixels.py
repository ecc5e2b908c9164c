"""glDrawPixels, glCopyPixels, glPixelZoom, glPixelTransfer and glPixelMap against Mesa
llvmpipe: the same programs drawn on both, the pixel-transfer state compared value by
value, and the error codes."""
import numpy as np
import pytest

from ..conftest import render_softgl, assert_images_match
from ..pixel_agreement import agreement
from . import pixel_programs as pp


@pytest.mark.parametrize("name", list(pp.PROGRAMS))
def test_pixels_match_mesa(mesa, name):
    draw = pp.PROGRAMS[name]
    ref = mesa.render(draw, pp.WIDTH, pp.HEIGHT)
    assert_images_match(f"pixels_{name}", ref, render_softgl(draw, pp.WIDTH, pp.HEIGHT))


def _map_state(gl):
    """Every map's size and values in the three types, and the transfer parameters."""
    out = {}
    for m in range(gl.GL_PIXEL_MAP_I_TO_I, gl.GL_PIXEL_MAP_A_TO_A + 1):
        out[m] = (int(gl.glGetIntegerv(m + 0x40)), np.asarray(gl.glGetPixelMapfv(m), np.float64).tolist(),
                  np.asarray(gl.glGetPixelMapuiv(m), np.int64).tolist(),
                  np.asarray(gl.glGetPixelMapusv(m), np.int64).tolist())
    for p in (gl.GL_MAP_COLOR, gl.GL_MAP_STENCIL, gl.GL_INDEX_SHIFT, gl.GL_INDEX_OFFSET, gl.GL_RED_SCALE,
              gl.GL_GREEN_BIAS, gl.GL_DEPTH_SCALE, gl.GL_DEPTH_BIAS, gl.GL_ZOOM_X, gl.GL_ZOOM_Y):
        out[p] = float(gl.glGetFloatv(p))
    out["max"] = int(gl.glGetIntegerv(gl.GL_MAX_PIXEL_MAP_TABLE))
    return out


def _set_maps(gl):
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_I, 4, np.array([3.0, 7.5, 1.0, 300.0], np.float32))
    gl.glPixelMapuiv(gl.GL_PIXEL_MAP_S_TO_S, 2, np.array([5, 9], np.uint32))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_R, 2, np.array([-0.5, 0.25], np.float32))
    gl.glPixelMapusv(gl.GL_PIXEL_MAP_I_TO_G, 4, np.array([0, 1000, 65535, 32768], np.uint16))
    gl.glPixelMapuiv(gl.GL_PIXEL_MAP_R_TO_R, 3, np.array([0, 2147483648, 4294967295], np.uint32))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_A_TO_A, 5, np.array([0.0, 0.3, 0.6, 1.5, 1.0], np.float32))
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
    gl.glPixelTransferf(gl.GL_INDEX_SHIFT, 2.6)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, -4)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 2.5)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, -0.25)
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.5)
    gl.glPixelZoom(-1.5, 0.25)


@pytest.mark.parametrize("step", ["initial", "set"])
def test_pixel_transfer_state_matches_mesa(mesa, step):
    got = {}
    prog = (lambda gl: got.setdefault("x", _map_state(gl))) if step == "initial" else \
        (lambda gl: (_set_maps(gl), got.setdefault("x", _map_state(gl))))
    mesa.render(prog, 8, 8)
    ref = got.pop("x")
    from softgl import gl as sgl
    render_softgl(prog, 8, 8)
    mine = got["x"]
    for k in ref:
        if isinstance(ref[k], tuple):
            assert mine[k][0] == ref[k][0], f"map {k:#x} size"
            np.testing.assert_allclose(mine[k][1], ref[k][1], atol=1e-6, err_msg=f"map {k:#x} floats")
            if k >= 0xc72:      # Mesa's uint and ushort forms of index maps overflow (C UB)
                np.testing.assert_allclose(mine[k][2], ref[k][2], atol=256, err_msg=f"map {k:#x} uints")
                np.testing.assert_array_equal(mine[k][3], ref[k][3], err_msg=f"map {k:#x} ushorts")
        else:
            assert mine[k] == pytest.approx(ref[k]), f"{k}"
    sgl.glPixelTransferf(sgl.GL_RED_SCALE, 1.0)


ERROR_CASES = {
    "draw_negative": lambda gl: gl.glDrawPixels(-1, 2, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\0" * 64),
    "draw_bad_format": lambda gl: gl.glDrawPixels(2, 2, gl.GL_TEXTURE_2D, gl.GL_UNSIGNED_BYTE, b"\0" * 64),
    "draw_in_begin": lambda gl: (gl.glBegin(gl.GL_POINTS), gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                                                                              b"\0" * 4), gl.glEnd()),
    "copy_bad_type": lambda gl: gl.glCopyPixels(0, 0, 2, 2, gl.GL_RGBA),
    "copy_negative": lambda gl: gl.glCopyPixels(0, 0, 2, -2, gl.GL_COLOR),
    "transfer_bad_pname": lambda gl: gl.glPixelTransferf(gl.GL_ZOOM_X, 1.0),
    "map_bad_map": lambda gl: gl.glPixelMapfv(gl.GL_TEXTURE_2D, 1, np.zeros(1, np.float32)),
    "map_size_zero": lambda gl: gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 0, np.zeros(1, np.float32)),
    "map_too_big": lambda gl: gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 257, np.zeros(257, np.float32)),
    "map_index_not_power_of_two": lambda gl: gl.glPixelMapfv(gl.GL_PIXEL_MAP_I_TO_R, 3, np.zeros(3, np.float32)),
    "map_stencil_not_power_of_two": lambda gl: gl.glPixelMapuiv(gl.GL_PIXEL_MAP_S_TO_S, 6, np.zeros(6, np.uint32)),
    "color_map_any_size": lambda gl: gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 3, np.zeros(3, np.float32)),
    "get_map_bad": lambda gl: gl.glGetPixelMapfv(gl.GL_TEXTURE_2D),
    "accum_bad_op": lambda gl: gl.glAccum(gl.GL_TEXTURE_2D, 1.0),
}


def _first_error(gl, case):
    import OpenGL
    while gl.glGetError():
        pass
    old = OpenGL.ERROR_CHECKING
    try:
        ERROR_CASES[case](gl)
    except Exception:
        pass
    return int(gl.glGetError())


@pytest.mark.parametrize("case", list(ERROR_CASES))
def test_pixel_errors_match_mesa(mesa, case):
    got = {}
    mesa.render(lambda gl: got.setdefault("mesa", _mesa_error(gl, case)), 8, 8)
    from softgl import gl as sgl
    sgl.create_context(8, 8)
    ERROR_CASES[case](sgl)
    assert sgl.glGetError() == got["mesa"], case


def _mesa_error(gl, case):
    from OpenGL import error
    while gl.glGetError():
        pass
    try:
        ERROR_CASES[case](gl)
    except error.GLError as e:
        return int(e.err)
    return int(gl.glGetError())


def map_color_draw(gl):
    pp._setup(gl)
    img = pp.image()
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 16, np.linspace(1.0, 0.0, 16).astype(np.float32))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_G_TO_G, 3, np.array([0.0, 0.5, 1.0], np.float32))
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.8)
    gl.glRasterPos2i(4, 4)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img.tobytes())
    gl.glPixelZoom(2.0, 2.0)
    gl.glRasterPos2i(30, 10)
    gl.glCopyPixels(4, 4, 20, 14, gl.GL_COLOR)
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 0)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)


def test_map_color_red_green_match_mesa(mesa):
    """GL_MAP_COLOR in glDrawPixels and glCopyPixels, red and green: Mesa 22's drawpixels
    shader looks blue and alpha up in the image instead of the B_TO_B and A_TO_A maps
    (nir_lower_drawpixels samples the wrong texture), so those two channels are GL's here
    and not compared."""
    ref = mesa.render(map_color_draw, pp.WIDTH, pp.HEIGHT)
    got = render_softgl(map_color_draw, pp.WIDTH, pp.HEIGHT)
    a = agreement(ref, got, channels=2)
    assert a.drawn > 500
    assert a.share >= 0.995, f"{a.share:.4%} of the {a.drawn} drawn pixels agree, max difference {a.max_difference}"


def _read_with_transfer(gl):
    """glReadPixels of a drawn image under scale, bias and the colour maps, and of depth
    and stencil under their transfer state."""
    pp._setup(gl)
    gl.glRasterPos2i(0, 0)
    gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, pp.image().tobytes())
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.2)
    plain = np.frombuffer(gl.glReadPixels(0, 0, 20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 5, np.array([0.0, 0.9, 0.2, 0.7, 1.0], np.float32))
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_B_TO_B, 2, np.array([0.3, 0.6], np.float32))
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
    mapped = np.frombuffer(gl.glReadPixels(0, 0, 20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 0)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.0)
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.25)
    depth = np.asarray(gl.glReadPixels(0, 0, 4, 4, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT), np.float64)
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.0)
    return plain.copy(), mapped.copy(), depth.reshape(-1)


def test_read_pixels_transfer_matches_mesa(mesa):
    got = {}
    mesa.render(lambda gl: got.setdefault("mesa", _read_with_transfer(gl)), pp.WIDTH, pp.HEIGHT)
    render_softgl(lambda gl: got.setdefault("softgl", _read_with_transfer(gl)), pp.WIDTH, pp.HEIGHT)
    for ref, mine, what in zip(got["mesa"], got["softgl"], ("scale and bias", "maps", "depth")):
        np.testing.assert_allclose(mine.astype(np.float64), ref.astype(np.float64), atol=1 if what != "depth" else 1e-6,
                                   err_msg=what)


def test_copy_tex_image_through_transfer():
    """glCopyTexImage2D reads the read buffer through scale, bias and the colour maps:
    a cleared colour c becomes c * scale + bias, then R_TO_R at round(r * (size - 1))."""
    from softgl import gl
    gl.create_context(8, 8)
    gl.glClearColor(0.4, 0.6, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glPixelTransferf(gl.GL_GREEN_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_BLUE_BIAS, 0.25)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 0, 0, 4, 4, 0)
    texel = np.frombuffer(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)[:4]
    r, g, b = (round(v * 255) for v in (0.4, 0.6, 0.2))
    assert texel.tolist() == [r, round(g / 255 * 0.5 * 255), round((b / 255 + 0.25) * 255), 255]
    gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 3, np.array([0.1, 0.9, 0.5], np.float32))
    for m in (gl.GL_PIXEL_MAP_G_TO_G, gl.GL_PIXEL_MAP_B_TO_B, gl.GL_PIXEL_MAP_A_TO_A):
        gl.glPixelMapfv(m, 1, np.array([1.0], np.float32))
    gl.glPixelTransferi(gl.GL_MAP_COLOR, 1)
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2)
    texel = np.frombuffer(gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE), np.uint8)[:4]
    assert texel.tolist() == [round(0.9 * 255), 255, 255, 255]      # r = 0.4 -> round(0.8) = entry 1
    assert gl.glGetError() == gl.GL_NO_ERROR


MORE_ERROR_CASES = {
    "accum_in_begin": lambda gl: (gl.glBegin(gl.GL_POINTS), gl.glAccum(gl.GL_ACCUM, 1.0), gl.glEnd()),
    "copy_in_begin": lambda gl: (gl.glBegin(gl.GL_POINTS), gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR), gl.glEnd()),
    "zoom_in_begin": lambda gl: (gl.glBegin(gl.GL_POINTS), gl.glPixelZoom(2.0, 2.0), gl.glEnd()),
    "map_in_begin": lambda gl: (gl.glBegin(gl.GL_POINTS),
                                gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 1, np.zeros(1, np.float32)), gl.glEnd()),
    "draw_buffer_in_begin": lambda gl: (gl.glBegin(gl.GL_POINTS), gl.glDrawBuffer(gl.GL_FRONT), gl.glEnd()),
    "draw_depth_packed": lambda gl: gl.glDrawPixels(1, 1, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_SHORT_5_6_5,
                                                    b"\0" * 8),
    "draw_rgba_bitmap": lambda gl: gl.glDrawPixels(8, 1, gl.GL_RGBA, gl.GL_BITMAP, b"\0" * 8),
    "draw_zero_size": lambda gl: gl.glDrawPixels(0, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b""),
}


@pytest.mark.parametrize("case", list(MORE_ERROR_CASES))
def test_more_pixel_errors_match_mesa(mesa, case):
    ERROR_CASES[case] = MORE_ERROR_CASES[case]
    try:
        got = {}
        mesa.render(lambda gl: got.setdefault("mesa", _mesa_error(gl, case)), 8, 8)
        from softgl import gl as sgl
        sgl.create_context(8, 8)
        MORE_ERROR_CASES[case](sgl)
        assert sgl.glGetError() == got["mesa"], case
    finally:
        del ERROR_CASES[case]


def test_short_client_data_raises():
    """Data shorter than the image and unpack state need is Python misuse GL has no code
    for: ValueError naming it, and nothing drawn."""
    from softgl import gl
    gl.create_context(8, 8)
    gl.glRasterPos2f(0.0, 0.0)
    with pytest.raises(ValueError, match="glDrawPixels"):
        gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, b"\xff" * 63)
    with pytest.raises(ValueError, match="glPixelMap"):
        gl.glPixelMapfv(gl.GL_PIXEL_MAP_R_TO_R, 4, [0.5, 0.5])
    assert not gl.read_image().any()
    assert gl.glGetError() == gl.GL_NO_ERROR
