"""GL programs drawing GLUT's bitmap and stroke text, for tests/gl/test_glut_fonts.py.

Each program is ``draw(gl, glu, glut)`` with only glXxx / glutXxx calls and GL_XXX /
GLUT_XXX names, so it runs unchanged on softgl and on freeglut
(tests/gl/freeglut_reference.py --programs text_programs). ``GLUT`` maps a name to
``(draw, width, height)``; :func:`metrics` gives every font metric GLUT answers.
"""
import numpy as np

BITMAP_FONTS = ["GLUT_BITMAP_8_BY_13", "GLUT_BITMAP_9_BY_15", "GLUT_BITMAP_TIMES_ROMAN_10",
                "GLUT_BITMAP_TIMES_ROMAN_24", "GLUT_BITMAP_HELVETICA_10", "GLUT_BITMAP_HELVETICA_12",
                "GLUT_BITMAP_HELVETICA_18"]
STROKE_FONTS = ["GLUT_STROKE_ROMAN", "GLUT_STROKE_MONO_ROMAN"]
ASCII = bytes(range(32, 127))
LATIN1 = bytes(range(160, 256))


def _lines(chars, per_line):
    return b"\n".join(chars[i:i + per_line] for i in range(0, len(chars), per_line))


def _ortho(gl, width, height, clear=(0.05, 0.05, 0.1, 1.0)):
    gl.glClearColor(*clear)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, width, 0, height, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _bitmap_page(font_name, per_line, width, height):
    def draw(gl, glu, glut):
        font = getattr(glut, font_name)
        _ortho(gl, width, height)
        top = height - glut.glutBitmapHeight(font)
        gl.glColor3f(1.0, 0.95, 0.6)
        gl.glRasterPos2i(4, top)
        glut.glutBitmapString(font, _lines(ASCII, per_line))
        gl.glColor3f(0.5, 0.9, 1.0)
        gl.glRasterPos2f(4.4, top - 4 * glut.glutBitmapHeight(font) - 0.7)
        glut.glutBitmapString(font, _lines(LATIN1, per_line))
    return draw


def _characters(gl, glu, glut):
    """glutBitmapCharacter one by one, the raster position set in a perspective view."""
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -0.5, 0.5, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    for k, name in enumerate(BITMAP_FONTS):
        gl.glColor3f(0.3 + 0.1 * k, 1.0 - 0.1 * k, 0.5)
        gl.glRasterPos3f(-1.8, 0.8 - 0.25 * k, -2.0)
        for c in b"Hello, GLUT! 0123 {}[]|@#":
            glut.glutBitmapCharacter(getattr(glut, name), c)


def _stroke_page(font_name, chars, scale):
    def draw(gl, glu, glut):
        font = getattr(glut, font_name)
        _ortho(gl, 320, 160)
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glTranslatef(3.0, 160 - scale * 120.0, 0.0)
        gl.glScalef(scale, scale, scale)
        glut.glutStrokeString(font, chars)
    return draw


def _stroke_characters(gl, glu, glut):
    """glutStrokeCharacter under a rotation, in two colours and line widths."""
    _ortho(gl, 240, 120)
    gl.glTranslatef(10.0, 30.0, 0.0)
    gl.glRotatef(12.0, 0, 0, 1)
    gl.glScalef(0.18, 0.18, 1.0)
    gl.glColor3f(1.0, 0.6, 0.2)
    for c in b"Stroke Roman":
        glut.glutStrokeCharacter(glut.GLUT_STROKE_ROMAN, c)
    gl.glLoadIdentity()
    gl.glTranslatef(8.0, 8.0, 0.0)
    gl.glScalef(0.12, 0.12, 1.0)
    gl.glColor3f(0.4, 0.8, 1.0)
    gl.glLineWidth(2.0)
    for c in b"Mono 42 xyz":
        glut.glutStrokeCharacter(glut.GLUT_STROKE_MONO_ROMAN, c)


GLUT = {}
for _name in BITMAP_FONTS:
    _big = "24" in _name or "18" in _name or "15" in _name
    GLUT["bitmap_" + _name[12:].lower()] = (_bitmap_page(_name, 24 if _big else 32, 320 if _big else 240,
                                                         240 if _big else 160), 320 if _big else 240,
                                            240 if _big else 160)
GLUT["bitmap_characters"] = (_characters, 320, 180)
GLUT["stroke_roman_ascii"] = (_stroke_page("GLUT_STROKE_ROMAN", _lines(ASCII, 24), 0.12), 320, 160)
GLUT["stroke_mono_roman_ascii"] = (_stroke_page("GLUT_STROKE_MONO_ROMAN", _lines(ASCII, 24), 0.12), 320, 160)
GLUT["stroke_characters"] = (_stroke_characters, 240, 120)


def metrics(glut):
    """Every metric GLUT gives for the fonts, as ``{name: array}``."""
    out = {}
    strings = [b"", b"a", b"Hello, world", b"two\nlines here", b"\n\nx", ASCII, LATIN1, _lines(ASCII, 7)]
    for name in BITMAP_FONTS:
        font = getattr(glut, name)
        out[name + "_width"] = np.array([glut.glutBitmapWidth(font, c) for c in range(256)])
        out[name + "_length"] = np.array([glut.glutBitmapLength(font, s) for s in strings])
        out[name + "_height"] = np.array([glut.glutBitmapHeight(font)])
    for name in STROKE_FONTS:
        font = getattr(glut, name)
        out[name + "_width"] = np.array([glut.glutStrokeWidth(font, c) for c in range(256)])
        out[name + "_length"] = np.array([glut.glutStrokeLength(font, s) for s in strings[:6]])
        out[name + "_height"] = np.array([glut.glutStrokeHeight(font)], np.float32)
    return out
