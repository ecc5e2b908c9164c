"""GLUT's fonts as freeglut draws them: seven bitmap fonts (glBitmap at the raster
position) and two stroke fonts (line strips in object space, 152.38 units high).

The glyphs and metrics are freeglut's own tables (:mod:`softgl._glut_font_data`, read
out of the freeglut library by ``tools/make_glut_fonts.py``, MIT/X11 licensed), and the
calls follow freeglut 3.4's fg_font.c: a bitmap glyph is ``glBitmap(width, height,
xorig, yorig, width, 0, bits)`` with the unpack state glBitmap needs (the program's is
left as it was); a newline in glutBitmapString moves the raster position back to the
line's start and down one font height; a stroke glyph is one GL_LINE_STRIP per strip
followed by ``glTranslatef(advance, 0, 0)``; characters a font lacks draw nothing.
"""
import numpy as np

from . import _glut_font_data as data


class BitmapFont:
    """A GLUT bitmap font handle (``GLUT_BITMAP_8_BY_13``, ...).

    Attributes
    ----------
    name : str, the GLUT name; x_name : str, the X font it was made from
    height : int, the line height in pixels (glutBitmapHeight)
    xorig, yorig : float, the glyphs' origin (glBitmap's xorig, yorig)
    widths : (256,) int, each character's width and advance (glutBitmapWidth)
    """

    def __init__(self, key):
        self.name = "GLUT_BITMAP_" + key
        self.x_name, self.height, self.xorig, self.yorig, glyphs = data.BITMAP[key]
        faces = [bytes.fromhex(g) for g in glyphs]
        self.widths = np.array([f[0] if f else 0 for f in faces], np.int32)
        self._faces = faces
        self._bits = {}

    def bits(self, c):
        """Character ``c``'s glyph as ``(height, width) bool``, rows bottom first (or None)."""
        if c not in self._bits:
            face = self._faces[c]
            w = face[0] if face else 0
            if not w:
                self._bits[c] = None
            else:
                rows = np.frombuffer(face[1:], np.uint8).reshape(self.height, (w + 7) // 8)
                self._bits[c] = np.unpackbits(rows, axis=1)[:, :w].astype(bool)
        return self._bits[c]

    def __repr__(self):
        return self.name


class StrokeFont:
    """A GLUT stroke font handle (``GLUT_STROKE_ROMAN``, ``GLUT_STROKE_MONO_ROMAN``).

    Attributes
    ----------
    name : str; height : float, the font's height in object units (glutStrokeHeight)
    glyphs : list of 128, None or ``(advance, strips)``, each strip ``(K, 2) float32``
    """

    def __init__(self, key):
        self.name = "GLUT_STROKE_" + key
        self.font_name, height, glyphs = data.STROKE[key]
        self.height = float(np.float32(height))
        self.glyphs = [None if g is None else
                       (float(np.float32(g[0])), [np.array(s, np.float32).reshape(-1, 2) for s in g[1]])
                       for g in glyphs]

    def __repr__(self):
        return self.name


BITMAP_FONTS = {key: BitmapFont(key) for key in data.BITMAP}
STROKE_FONTS = {key: StrokeFont(key) for key in data.STROKE}
# GLUT for Windows names the fonts by small numbers (glut.h's GLUT_STROKE_ROMAN = (void *)0 ...)
FONT_NUMBERS = {0: STROKE_FONTS["ROMAN"], 1: STROKE_FONTS["MONO_ROMAN"], 2: BITMAP_FONTS["9_BY_15"],
                3: BITMAP_FONTS["8_BY_13"], 4: BITMAP_FONTS["TIMES_ROMAN_10"], 5: BITMAP_FONTS["TIMES_ROMAN_24"],
                6: BITMAP_FONTS["HELVETICA_10"], 7: BITMAP_FONTS["HELVETICA_12"], 8: BITMAP_FONTS["HELVETICA_18"]}


def font(handle, kind, call):
    """The font of ``kind`` (BitmapFont or StrokeFont) that ``handle`` names, else ValueError."""
    f = FONT_NUMBERS.get(handle) if isinstance(handle, int) and not isinstance(handle, bool) else handle
    if not isinstance(f, kind):
        want = "bitmap font (GLUT_BITMAP_...)" if kind is BitmapFont else "stroke font (GLUT_STROKE_...)"
        raise ValueError(f"{call}: needs a {want}, got {handle!r}")
    return f


def character(c, call):
    """A character as an int code: an int, or a one-character str / bytes."""
    if isinstance(c, (str, bytes, bytearray)) and len(c) == 1:
        return ord(c)
    if isinstance(c, (int, np.integer)) and not isinstance(c, bool):
        return int(c)
    raise ValueError(f"{call}: a character is an int code or one character, got {c!r}")


def text(s, call):
    """A string as bytes (str is encoded as Latin-1, the fonts' encoding); stops at a NUL as C does."""
    if isinstance(s, str):
        try:
            s = s.encode("latin-1")
        except UnicodeEncodeError:
            raise ValueError(f"{call}: the fonts have Latin-1 characters only, got {s!r}") from None
    elif isinstance(s, (bytes, bytearray, memoryview)):
        s = bytes(s)
    elif s is None:
        return b""
    else:
        raise ValueError(f"{call}: needs a str or bytes string, got {type(s).__name__}")
    return s.split(b"\0", 1)[0]


def bitmap_runs(f, s):
    """glBitmap arguments ``(xorig, yorig, xmove, ymove, bits)`` for the string ``s`` in
    bitmap font ``f``, as freeglut's glutBitmapString issues them."""
    out, x = [], 0.0
    for c in s:
        if c == 0x0A:
            out.append((0.0, 0.0, -x, -float(f.height), None))
            x = 0.0
        else:
            w = float(f.widths[c])
            out.append((f.xorig, f.yorig, w, 0.0, f.bits(c)))
            x += w
    return out


def bitmap_length(f, s):
    """glutBitmapLength: the widest line of ``s``, in pixels."""
    length = line = 0
    for c in s:
        if c == 0x0A:
            length, line = max(length, line), 0
        else:
            line += int(f.widths[c])
    return max(length, line)


def stroke_length(f, s):
    """glutStrokeLengthf: the widest line of ``s``, in the font's units (float32 sums)."""
    length = line = np.float32(0.0)
    for c in s:
        if c >= len(f.glyphs):
            continue
        if c == 0x0A:
            length, line = max(length, line), np.float32(0.0)
        elif f.glyphs[c] is not None:
            line = np.float32(line + np.float32(f.glyphs[c][0]))
    return float(max(length, line))
