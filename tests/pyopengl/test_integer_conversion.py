"""The integer-typed attribute calls convert their arguments as PyOpenGL's ctypes does:
an out-of-range integer wraps to the type (glColor3ub(300) is glColor3ub(44)), a float is
refused; each call's current state compared with Mesa's after the same call through real
PyOpenGL."""
import numpy as np
import pytest

from softgl import gl
from softgl.pyopengl import gl_namespace


class Namespace:
    def __init__(self, names):
        self.__dict__.update(names)


CHECKED = Namespace(gl_namespace(True))

CALLS = [
    ("glColor3ub", (300, -1, 128)), ("glColor3ub", (256, 511, 2**32 + 7)), ("glColor3b", (200, -129, 127)),
    ("glColor3us", (70000, -1, 5)), ("glColor3s", (40000, -40000, 5)), ("glColor3ui", (-1, 2**32 + 1, 5)),
    ("glColor3i", (2**31, -2**31 - 1, 5)), ("glColor3i", (2**40 + 3, 1, 2)), ("glColor4ub", (300, 1, 2, 400)),
    ("glColor4b", (128, 1, 2, -200)), ("glColor4us", (65636, 0, 0, 70000)), ("glColor4s", (32768, 0, 0, -32769)),
    ("glColor4ui", (2**32, 0, 0, -5)), ("glColor4i", (2**31, 0, 0, -5)), ("glNormal3b", (200, -200, 1)),
    ("glNormal3s", (40000, -40000, 1)), ("glNormal3i", (2**31 + 5, 1, 1)), ("glIndexub", (300,)),
    ("glIndexs", (40000,)), ("glIndexi", (2**31 + 3,)), ("glSecondaryColor3ub", (300, 1, 2)),
    ("glSecondaryColor3b", (200, 1, 2)), ("glColor3ub", (True, 1, 2)), ("glColor3ub", (np.int64(300), 1, 2)),
    ("glTexCoord2s", (40000, 1)), ("glTexCoord4i", (2**31, -1, 0, 1)), ("glMultiTexCoord2s", (0x84C0, 40000, 7)),
    ("glColor3ubv", ((300, 1, 2),)), ("glColor3ubv", ((-1, 1, 2),)), ("glColor3bv", ((200, 1, 2),)),
    ("glColor4ubv", ((300, 1, 2, 3),)), ("glNormal3bv", ((200, 1, 2),)), ("glIndexubv", ((300,),)),
    ("glColor3sv", ((40000, 1, 2),)), ("glColor3uiv", ((2**64 + 3, 1, 2),)), ("glTexCoord2sv", ((40000, -40000),)),
    ("glColor3ubv", (np.array([300, 1, 2]),)), ("glColor3ubv", (np.array([2.5, 1, 2]),)),
    ("glColor3ubv", (np.array([-1, 1, 2]),)),
    # refused: a float or None where ctypes wants an integer (the state stays)
    ("glColor3ub", (2.7, 1, 1)), ("glNormal3i", (1.5, 1, 1)), ("glIndexi", (1.5,)), ("glColor3ub", (None, 1, 2)),
    ("glColor3ub", ("a", 1, 2)), ("glColor3ubv", ((2.5, 1, 2),)), ("glColor3bv", ((-1, 1, 2.7),)),
    # GLboolean is an unsigned byte: 256 is 0 (GL_FALSE); a float is refused
    ("glEdgeFlag", (256,)), ("glEdgeFlag", (0,)), ("glEdgeFlag", (True,)), ("glEdgeFlag", (1.0,)),
    ("glEdgeFlagv", ((256,),)), ("glEdgeFlagv", ((1,),)),
]


def state_after(GL, name, args):
    GL.glColor4f(0.1, 0.2, 0.3, 0.4)
    GL.glNormal3f(0, 0, 1)
    GL.glIndexf(0)
    GL.glSecondaryColor3f(0.5, 0.5, 0.5)
    GL.glTexCoord4f(0.5, 0.5, 0.5, 0.5)
    GL.glActiveTexture(GL.GL_TEXTURE0)
    GL.glEdgeFlag(True)
    try:
        getattr(GL, name)(*args)
        raised = None
    except Exception as e:   # noqa: BLE001 - the class raised is what is compared
        raised = type(e).__name__
    queries = (GL.GL_CURRENT_COLOR, GL.GL_CURRENT_NORMAL, GL.GL_CURRENT_INDEX, GL.GL_CURRENT_TEXTURE_COORDS,
               GL.GL_CURRENT_SECONDARY_COLOR)
    state = [np.asarray(GL.glGetFloatv(q), np.float64).reshape(-1) for q in queries]
    state[-1] = state[-1][:1]            # PyOpenGL's glGetFloatv gives one value for the secondary colour
    state.append(np.array([float(bool(GL.glGetBooleanv(GL.GL_EDGE_FLAG)))]))
    return raised, np.concatenate(state), int(GL.glGetError())


@pytest.mark.parametrize("name, args", CALLS, ids=[f"{n}{a}" for n, a in CALLS])
def test_integer_arguments_convert_as_pyopengl_does(mesa, name, args):
    got = {}
    mesa.render(lambda GL: got.setdefault("mesa", state_after(GL, name, args)), 4, 4)
    gl.create_context(4, 4)
    ours = state_after(CHECKED, name, args)
    assert ours[0] == got["mesa"][0]
    np.testing.assert_allclose(ours[1], got["mesa"][1], rtol=0, atol=1e-6)
    assert ours[2] == got["mesa"][2] == 0


def test_wrapping_is_the_c_conversion():
    """Analytic: 300 as GLubyte is 300 - 256 = 44; 40000 as GLshort is 40000 - 65536."""
    gl.create_context(4, 4)
    gl.glColor3ub(300, 0, 0)
    assert gl.glGetFloatv(gl.GL_CURRENT_COLOR)[0] == pytest.approx(44 / 255)
    gl.glIndexs(40000)
    assert float(gl.glGetFloatv(gl.GL_CURRENT_INDEX)) == -25536
