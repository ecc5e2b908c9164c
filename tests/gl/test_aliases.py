"""PyOpenGL's convenience names (softgl.gl.aliases) drawn on softgl and, through PyOpenGL's
own names, on Mesa llvmpipe: the short aliases, the typed pointer and image calls, the
ARB/EXT names and the argument forms PyOpenGL accepts; read-backs compared value by value."""
import numpy as np
import pytest

from softgl import gl

from .programs import answers_on_both


def _lit_scene(GL):
    GL.glClearColor(0.1, 0.1, 0.2, 1.0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 10.0)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()


def test_short_aliases(compare):
    def draw(GL):
        _lit_scene(GL)
        GL.glTranslate(0.0, 0.0, -4.0)
        GL.glRotate(30.0, 1.0, 1.0, 0.0)
        GL.glScale(1.2, 0.8, 1.0)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLight(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
        GL.glMaterial(GL.GL_FRONT, GL.GL_DIFFUSE, [0.2, 0.8, 0.3, 1.0])
        GL.glMaterial(GL.GL_FRONT, GL.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        GL.glMaterial(GL.GL_FRONT, GL.GL_SHININESS, 20.0)
        GL.glBegin(GL.GL_QUADS)
        GL.glNormal(0.0, 0.0, 1.0)
        for v in ((-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)):
            GL.glVertex(*v)
        GL.glNormal(1.0, 0.0, 0.0)
        for v in ((1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)):
            GL.glVertex(v)
        GL.glEnd()
        GL.glDisable(GL.GL_LIGHTING)
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glColor(1.0, 0.5, 0.0)
        GL.glVertex(-1.5, -1.5)
        GL.glColor((0.0, 0.5, 1.0, 1.0))
        GL.glVertex(-0.5, -1.5, 0.0)
        GL.glColor(0.5, 0.5, 0.5, 1.0)
        GL.glVertex(-1.0, -0.5, 0.0, 1.0)
        GL.glEnd()
    compare(draw, 96, 72)


def test_glget_aliases_and_gltexparameter_read_back_as_mesa(mesa):
    def state(GL):
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glRotate(30, 0, 0, 1)
        tex = GL.glGenTextures(1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
        GL.glTexParameter(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
        GL.glTexParameter(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_PRIORITY, 0.25)
        GL.glTexParameter(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR, [0.5, 0.25, 1.0, 1.0])
        return (np.asarray(GL.glGetFloat(GL.GL_MODELVIEW_MATRIX)).tolist(),
                np.asarray(GL.glGetDouble(GL.GL_MODELVIEW_MATRIX)).tolist(),
                int(GL.glGetInteger(GL.GL_MATRIX_MODE)), bool(GL.glGetBoolean(GL.GL_DEPTH_TEST)),
                int(GL.glGetTexParameteriv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER)),
                float(GL.glGetTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_PRIORITY)),
                np.asarray(GL.glGetTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR)).tolist())
    got = {}
    mesa.render(lambda GL: got.setdefault("mesa", state(GL)), 4, 4)
    gl.create_context(4, 4)
    ours = state(gl)
    assert np.allclose(ours[0], got["mesa"][0], atol=1e-6) and np.allclose(ours[1], got["mesa"][1], atol=1e-6)
    assert ours[2:] == got["mesa"][2:]


# (call, data, and for the sized calls the array's rows)
VERTICES = np.array([[-0.9, -0.9, 0.0], [0.9, -0.8, 0.0], [0.1, 0.9, 0.0], [-0.7, 0.6, 0.0]])
COLOURS = np.array([[1.0, 0.2, 0.1], [0.1, 1.0, 0.3], [0.2, 0.3, 1.0], [0.9, 0.9, 0.1]])


@pytest.mark.parametrize("vsuffix, scale", [("d", 1.0), ("f", 1.0), ("i", 20.0), ("s", 20.0), ("b", 20.0)])
@pytest.mark.parametrize("csuffix, cscale", [("f", 1.0), ("d", 1.0), ("ub", 255.0), ("us", 65535.0),
                                             ("ui", 4294967295.0), ("b", 127.0), ("s", 32767.0), ("i", 2147483647.0)])
def test_typed_pointer_calls(compare, vsuffix, scale, csuffix, cscale):
    def draw(GL):
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glMatrixMode(GL.GL_MODELVIEW)
        GL.glLoadIdentity()
        GL.glScalef(1.0 / scale, 1.0 / scale, 1.0)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_COLOR_ARRAY)
        as_int = vsuffix in ("i", "s", "b")            # PyOpenGL refuses floats for integer arrays
        vertices = np.round(VERTICES * scale).astype(int) if as_int else VERTICES * scale
        kept = getattr(GL, "glVertexPointer" + vsuffix)(vertices.tolist())
        colours = np.round(COLOURS * cscale)
        getattr(GL, "glColorPointer" + csuffix)(colours if csuffix in ("f", "d") else colours.astype(np.int64))
        GL.glDrawElementsub(GL.GL_TRIANGLES, [0, 1, 2, 0, 2, 3])
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
        GL.glDisableClientState(GL.GL_COLOR_ARRAY)
        assert np.asarray(kept).shape == (4, 3)
    compare(draw, 48, 40)


@pytest.mark.parametrize("suffix, dtype", [("ub", np.uint8), ("us", np.uint16), ("ui", np.uint32)])
def test_typed_draw_elements_and_normal_and_texcoord_pointers(compare, suffix, dtype):
    def draw(GL):
        _lit_scene(GL)
        GL.glTranslatef(0, 0, -3)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        GL.glVertexPointerf(VERTICES)
        GL.glNormalPointers(np.array([[0, 0, 32767], [16000, 0, 28000], [0, 16000, 28000], [-16000, 0, 28000]]))
        GL.glEnableClientState(GL.GL_TEXTURE_COORD_ARRAY)
        GL.glTexCoordPointerd(VERTICES[:, :2])
        getattr(GL, "glDrawElements" + suffix)(GL.GL_TRIANGLES, np.array([0, 1, 2, 0, 2, 3], dtype))
        for array in (GL.GL_VERTEX_ARRAY, GL.GL_NORMAL_ARRAY, GL.GL_TEXTURE_COORD_ARRAY):
            GL.glDisableClientState(array)
    compare(draw, 48, 40)


def _read_all(GL):
    GL.glClearColor(0.2, 0.6, 1.0, 0.5)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glBegin(GL.GL_TRIANGLES)
    GL.glColor3f(1.0, 0.25, 0.0)
    GL.glVertex2f(-1, -1)
    GL.glVertex2f(1, -1)
    GL.glVertex2f(-1, 1)
    GL.glEnd()
    GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
    out = {}
    for suffix in ("b", "s", "i", "ub", "us", "ui", "f"):
        for fmt in (GL.GL_RGBA, GL.GL_RGB, GL.GL_RED):
            r = getattr(GL, "glReadPixels" + suffix)(0, 0, 5, 3, fmt)
            out[suffix, int(fmt)] = (type(r).__name__, getattr(r, "dtype", None), np.shape(r),
                                     bytes(r) if isinstance(r, bytes) else np.asarray(r).tolist())
    return out


def test_typed_read_pixels_match_mesa_value_by_value(mesa):
    got = {}
    mesa.render(lambda GL: got.setdefault("mesa", _read_all(GL)), 5, 3)
    gl.create_context(5, 3)
    gl.glViewport(0, 0, 5, 3)
    ours = _read_all(gl)
    for key, expected in got["mesa"].items():
        assert ours[key][:3] == expected[:3], key
        if key[0] == "f":
            assert np.allclose(ours[key][3], expected[3], atol=1e-6), key
        else:
            assert ours[key][3] == expected[3], key


def _textures(GL):
    """Typed uploads (glTexImage2Dub/f/us ...) and typed read-backs (glGetTexImage*)."""
    out = {}
    ramp = np.linspace(0.0, 1.0, 6 * 4 * 3).reshape(6, 4, 3)     # PyOpenGL: width 6, height 4
    tex = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
    GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
    # (GL_BYTE uploads are left out: Mesa maps a byte c to c / 127, softgl to (2c + 1) / 255)
    for suffix, scale in (("f", 1.0), ("ub", 255.0), ("us", 65535.0)):
        getattr(GL, "glTexImage2D" + suffix)(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 0, GL.GL_RGB, np.round(ramp * scale))
        size = (int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, GL.GL_TEXTURE_WIDTH)),
                int(GL.glGetTexLevelParameteriv(GL.GL_TEXTURE_2D, 0, GL.GL_TEXTURE_HEIGHT)))
        back = GL.glGetTexImageub(GL.GL_TEXTURE_2D, 0, GL.GL_RGB)
        out["upload", suffix] = (size, bytes(back))
    GL.glTexSubImage2Dub(GL.GL_TEXTURE_2D, 0, 1, 1, GL.GL_RGB, np.full((2, 2, 3), 7, np.uint8))
    for suffix in ("b", "s", "i", "ub", "us", "ui", "f"):
        for fmt in (GL.GL_RGBA, GL.GL_RGB, GL.GL_RED):
            r = getattr(GL, "glGetTexImage" + suffix)(GL.GL_TEXTURE_2D, 0, fmt)
            out[suffix, int(fmt)] = (type(r).__name__, getattr(r, "dtype", None), np.shape(r),
                                     bytes(r) if isinstance(r, bytes) else np.asarray(r).tolist())
    return out


def test_typed_texture_calls_match_mesa_value_by_value(mesa):
    theirs, ours = answers_on_both(mesa, _textures)
    for key, expected in theirs.items():
        if key[0] == "upload":
            assert ours[key] == expected, key
            continue
        assert ours[key][:3] == expected[:3], key
        if key[0] == "f":
            assert np.allclose(ours[key][3], expected[3], atol=1e-6), key
        else:
            assert ours[key][3] == expected[3], key


def test_arb_and_ext_names_draw_as_the_core_ones(compare):
    def draw(GL):
        if GL is gl:
            names = vars(gl)                       # softgl.gl has them all itself
        else:
            from OpenGL.GL.ARB import multitexture
            from OpenGL.GL.EXT import blend_color, blend_minmax
            names = {**vars(multitexture), **vars(blend_minmax), **vars(blend_color)}
        GL.glClearColor(0.3, 0.3, 0.3, 1)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        tex = GL.glGenTextures(2)
        for unit, t, colour in ((names["GL_TEXTURE0_ARB"], tex[0], (255, 0, 0)),
                                (names["GL_TEXTURE1_ARB"], tex[1], (0, 0, 255))):
            names["glActiveTextureARB"](unit)
            GL.glBindTexture(GL.GL_TEXTURE_2D, t)
            GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
            GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
            image = np.zeros((2, 2, 3), np.uint8)
            image[0, 0] = colour
            image[1, 1] = colour
            GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 2, 2, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, image)
            GL.glTexEnvi(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_MODE, GL.GL_ADD)
            GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glEnable(GL.GL_BLEND)
        names["glBlendEquationEXT"](names["GL_FUNC_ADD_EXT"])
        names["glBlendColorEXT"](0.5, 0.5, 0.5, 0.5)
        GL.glBlendFunc(GL.GL_CONSTANT_ALPHA, GL.GL_ONE_MINUS_CONSTANT_ALPHA)
        GL.glBegin(GL.GL_QUADS)
        for s, t, x, y in ((0, 0, -0.9, -0.9), (1, 0, 0.9, -0.9), (1, 1, 0.9, 0.9), (0, 1, -0.9, 0.9)):
            names["glMultiTexCoord2fARB"](names["GL_TEXTURE0_ARB"], s, t)
            names["glMultiTexCoord2fvARB"](names["GL_TEXTURE1_ARB"], (s * 2, t))
            GL.glVertex2f(x, y)
        GL.glEnd()
    compare(draw, 48, 48)


def test_short_colour_vectors_and_ctypes_arrays(compare, mesa):
    """A 3-component glLightfv / glMaterialfv colour draws as on Mesa; ctypes arrays are
    read like lists."""
    def draw(GL):
        _lit_scene(GL)
        GL.glTranslatef(0, 0, -3)
        GL.glEnable(GL.GL_LIGHTING)
        GL.glEnable(GL.GL_LIGHT0)
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, [0.9, 0.6, 0.3])
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_AMBIENT, (GL.GLfloat * 3)(0.2, 0.1, 0.1))
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, GL.GLfloat_4(0.5, 1.0, 2.0, 0.0))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_AMBIENT_AND_DIFFUSE, GL.GLfloat_3(0.8, 0.8, 0.6))
        GL.glBegin(GL.GL_TRIANGLES)
        GL.glNormal3fv(GL.GLfloat_3(0.0, 0.0, 1.0))
        GL.glVertex3fv(GL.GLfloat_3(-1, -1, 0))
        GL.glNormal3f(0.5, 0.0, 0.8)
        GL.glVertex3f(1, -1, 0)
        GL.glNormal3f(0.0, 0.5, 0.8)
        GL.glVertex3f(0, 1, 0)
        GL.glEnd()
    compare(draw, 64, 48)

    def state(GL):
        GL.glLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE, [0.9, 0.6, 0.3])
        return np.asarray(GL.glGetLightfv(GL.GL_LIGHT0, GL.GL_DIFFUSE)).tolist()
    got = {}
    mesa.render(lambda GL: got.setdefault("mesa", state(GL)), 4, 4)
    gl.create_context(4, 4)
    assert np.allclose(state(gl), got["mesa"]) and got["mesa"][3] == 0.0


@pytest.mark.parametrize("form", ["bytes", "str", "nested lists", "float64 array", "int64 array", "ctypes array"])
def test_pixel_data_forms(compare, form):
    values = [[(x * 60 + y * 20) % 256 for x in range(4) for _ in range(3)] for y in range(4)]

    def draw(GL):
        flat = [v for row in values for v in row]
        data = {
            "bytes": bytes(flat),
            "str": "".join(chr(v % 128) for v in flat),
            "nested lists": [[row[i:i + 3] for i in range(0, 12, 3)] for row in values],
            "float64 array": np.array(values, np.float64),
            "int64 array": np.array(values, np.int64),
            "ctypes array": (GL.GLubyte * len(flat))(*flat),
        }[form]
        GL.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 1)
        GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST)
        GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST)
        GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 4, 4, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, data)
        GL.glEnable(GL.GL_TEXTURE_2D)
        GL.glBegin(GL.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            GL.glTexCoord2f(s, t)
            GL.glVertex2f(2 * s - 1, 2 * t - 1)
        GL.glEnd()
    compare(draw, 32, 32)


@pytest.mark.parametrize("form", ["list", "bytes", "C form with bytes"])
def test_call_lists_forms(compare, form):
    def draw(GL):
        base = GL.glGenLists(3)
        for i, colour in enumerate(((1, 0, 0), (0, 1, 0), (0, 0, 1))):
            GL.glNewList(base + i, GL.GL_COMPILE)
            GL.glColor3f(*colour)
            GL.glRectf(-0.9 + 0.6 * i, -0.5, -0.4 + 0.6 * i, 0.5)
            GL.glEndList()
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        names = [base + 2, base]
        if form == "list":
            GL.glCallLists(names)
        elif form == "bytes":
            GL.glCallLists(bytes(names))
        else:
            GL.glCallLists(2, GL.GL_UNSIGNED_BYTE, bytes(names))
    compare(draw, 48, 32)


def test_three_component_colours_read_back_as_mesa(mesa):
    def state(GL):
        GL.glFogfv(GL.GL_FOG_COLOR, (0.5, 0.25, 0.75))
        GL.glTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR, [0.1, 0.2, 0.3])
        GL.glBindTexture(GL.GL_TEXTURE_2D, GL.glGenTextures(1))
        GL.glTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR, [0.4, 0.5, 0.6])
        GL.glLightModelfv(GL.GL_LIGHT_MODEL_AMBIENT, (0.3, 0.3, 0.3))
        GL.glMaterialfv(GL.GL_FRONT, GL.GL_EMISSION, (0.2, 0.1, 0.0))
        return [np.asarray(v).round(6).tolist() for v in (
            GL.glGetFloatv(GL.GL_FOG_COLOR), GL.glGetTexEnvfv(GL.GL_TEXTURE_ENV, GL.GL_TEXTURE_ENV_COLOR),
            GL.glGetTexParameterfv(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_BORDER_COLOR),
            GL.glGetFloatv(GL.GL_LIGHT_MODEL_AMBIENT), GL.glGetMaterialfv(GL.GL_FRONT, GL.GL_EMISSION))] + [
            int(GL.glGetError())]
    got = {}
    mesa.render(lambda GL: got.setdefault("mesa", state(GL)), 4, 4)
    gl.create_context(4, 4)
    assert state(gl) == got["mesa"]


def test_extension_aliases_are_pyopengls(mesa):
    """Every ARB/EXT alias softgl.gl defines has the value PyOpenGL's extension module gives
    it (enums), or is the core call itself (functions); the table lists the multitexture,
    blend and vertex-array names the issue's programs used."""
    import importlib

    from softgl.gl._extension_names import EXTENSIONS
    checked = 0
    for ext, (_, _, aliases) in EXTENSIONS.items():
        vendor, name = ext.split("_", 2)[1:]
        raw = importlib.import_module(f"OpenGL.raw.GL.{vendor}.{name}")
        for alias in aliases:
            if not hasattr(gl, alias):
                continue
            core = alias[:-len(vendor) - 1] if alias.startswith("GL_") else alias[:-len(vendor)]
            if alias.startswith("GL_"):
                assert getattr(gl, alias) == int(getattr(raw, alias)), alias
            else:
                assert getattr(gl, alias) is getattr(gl, core), alias
            checked += 1
    assert checked > 300
    for name in ("GL_TEXTURE0_ARB", "GL_TEXTURE31_ARB", "glActiveTextureARB", "glClientActiveTextureARB",
                 "glMultiTexCoord2fARB", "glMultiTexCoord3dvARB", "GL_FUNC_ADD_EXT", "glBlendEquationEXT",
                 "glBlendColorEXT", "GL_COMBINE_ARB", "GL_TEXTURE_CUBE_MAP_ARB"):
        assert hasattr(gl, name), name


def test_bad_alias_arguments_say_what_is_wrong():
    gl.create_context(4, 4)
    with pytest.raises(ValueError, match="glVertex takes 2 or 3 or 4 coordinates, got 1"):
        gl.glVertex(1.0)
    with pytest.raises(ValueError, match="glColor takes 3 or 4 components"):
        gl.glColor(1.0, 0.5)
    with pytest.raises(ValueError, match="glColor takes a sequence of 3 or 4"):
        gl.glColor([1.0])
    with pytest.raises(ValueError, match="size from the pixel array's shape"):
        gl.glTexImage2Dub(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 0, gl.GL_RGB, b"\x00" * 12)
    assert gl.glGetError() == gl.GL_NO_ERROR              # refused before any GL state changed


def test_index_pointer_calls_set_their_state_and_errors_as_mesa(mesa, compare):
    """glIndexPointer and PyOpenGL's typed forms: GL_BYTE is no index type (glIndexPointerb
    is GL_INVALID_ENUM), a negative stride GL_INVALID_VALUE; drawing in RGBA ignores the array."""
    def code(GL, call):
        try:
            call()
        except Exception as e:                   # PyOpenGL raises what it checks
            return int(e.err)
        return int(GL.glGetError())

    def calls(GL):
        out = [code(GL, lambda: getattr(GL, "glIndexPointer" + suffix)([1, 2, 3]))
               for suffix in ("b", "d", "f", "i", "s", "ub")]
        return out + [code(GL, lambda: GL.glIndexPointer(GL.GL_FLOAT, -4, [1.0]))]
    got = {}
    mesa.render(lambda GL: got.setdefault("mesa", calls(GL)), 4, 4)
    gl.create_context(4, 4)
    assert calls(gl) == got["mesa"] == [gl.GL_INVALID_ENUM, 0, 0, 0, 0, 0, gl.GL_INVALID_VALUE]

    def draw(GL):
        GL.glClear(GL.GL_COLOR_BUFFER_BIT)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_INDEX_ARRAY)
        GL.glVertexPointerf(VERTICES[:3])
        GL.glIndexPointerub([5, 6, 7])
        GL.glColor3f(0.2, 0.9, 0.4)
        GL.glDrawArrays(GL.GL_TRIANGLES, 0, 3)
        GL.glDisableClientState(GL.GL_INDEX_ARRAY)
        GL.glDisableClientState(GL.GL_VERTEX_ARRAY)
    compare(draw, 32, 32)
