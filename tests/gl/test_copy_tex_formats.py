"""The internal formats glCopyTexImage1D/2D take and refuse, against Mesa's answers for the
same calls: GL's format enums are taken, the component counts 1-4 that glTexImage takes
are GL_INVALID_ENUM for a copy (GL 2.1 section 3.8.2 lists only the enums), and an
unknown value is GL_INVALID_ENUM for a copy where glTexImage gives GL_INVALID_VALUE."""
import pytest

from softgl.gl import _enums as E

from .programs import answers_on_both

FORMATS = ["GL_ALPHA", "GL_ALPHA4", "GL_ALPHA8", "GL_ALPHA12", "GL_ALPHA16", "GL_LUMINANCE", "GL_LUMINANCE4",
           "GL_LUMINANCE8", "GL_LUMINANCE16", "GL_LUMINANCE_ALPHA", "GL_LUMINANCE4_ALPHA4", "GL_LUMINANCE8_ALPHA8",
           "GL_LUMINANCE6_ALPHA2", "GL_INTENSITY", "GL_INTENSITY4", "GL_INTENSITY8", "GL_INTENSITY16", "GL_RGB",
           "GL_R3_G3_B2", "GL_RGB4", "GL_RGB5", "GL_RGB8", "GL_RGB10", "GL_RGB12", "GL_RGB16", "GL_RGBA", "GL_RGBA2",
           "GL_RGBA4", "GL_RGB5_A1", "GL_RGBA8", "GL_RGB10_A2", "GL_RGBA12", "GL_RGBA16", "GL_COLOR_INDEX",
           "GL_GREEN", "GL_BLUE", "GL_BGR", "GL_BGRA"]
VALUES = [(name, getattr(E, name)) for name in FORMATS] + [(str(n), n) for n in (1, 2, 3, 4, 0, 5, 0x1234)]


def answers(GL, internalformat):
    """The error of each call with ``internalformat`` and, where it took, the level's format
    (PyOpenGL raises the error as GLError: its code is taken from there)."""
    out = []
    for call in ("glCopyTexImage2D", "glCopyTexImage1D", "glTexImage2D", "glTexImage1D"):
        target = GL.GL_TEXTURE_2D if "2D" in call else GL.GL_TEXTURE_1D
        tex = GL.glGenTextures(1)
        GL.glBindTexture(target, tex)
        try:
            if call == "glCopyTexImage2D":
                GL.glCopyTexImage2D(target, 0, internalformat, 0, 0, 4, 4, 0)
            elif call == "glCopyTexImage1D":
                GL.glCopyTexImage1D(target, 0, internalformat, 0, 0, 4, 0)
            elif call == "glTexImage2D":
                GL.glTexImage2D(target, 0, internalformat, 4, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None)
            else:
                GL.glTexImage1D(target, 0, internalformat, 4, 0, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE, None)
            err = int(GL.glGetError())
        except Exception as e:   # noqa: BLE001 - PyOpenGL's GLError
            err = int(e.err)
        # a level never specified reads 1 on softgl (GL 2.1 table 6.19), GL_RGBA on Mesa
        fmt = int(GL.glGetTexLevelParameteriv(target, 0, GL.GL_TEXTURE_INTERNAL_FORMAT)) if err == 0 else None
        out.append((call, err, fmt))
        GL.glDeleteTextures([tex])
    return out


@pytest.mark.parametrize("name, value", VALUES, ids=[v[0] for v in VALUES])
def test_copy_and_tex_image_formats_match_mesa(mesa, name, value):
    want, have = answers_on_both(mesa, lambda GL: answers(GL, value))
    assert have == want
    if value in (1, 2, 3, 4):
        assert [a[1] for a in want] == [E.GL_INVALID_ENUM, E.GL_INVALID_ENUM, 0, 0]
