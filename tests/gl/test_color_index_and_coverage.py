"""The colour-index calls and glSampleCoverage in an RGBA context (softgl.gl.color_index,
softgl.gl.multisample): Mesa's errors and answers call by call, and nothing drawn changes."""
import numpy as np

from softgl import gl

from .programs import error_code, setup_2d


def state_script(GL):
    rows = []

    def get(name, integer=False):
        value = (GL.glGetIntegerv if integer else GL.glGetFloatv)(getattr(GL, name))
        rows.append((name, np.round(np.asarray(value, np.float64), 4).reshape(-1).tolist()))

    for name in ("GL_CURRENT_INDEX", "GL_INDEX_CLEAR_VALUE", "GL_SAMPLE_COVERAGE_VALUE",
                 "GL_SAMPLE_COVERAGE_INVERT", "GL_INDEX_BITS", "GL_INDEX_ARRAY_TYPE", "GL_INDEX_ARRAY_STRIDE"):
        get(name)
    get("GL_INDEX_WRITEMASK", integer=True)
    steps = [
        ("index f", GL.glIndexf, 3.0), ("index i", GL.glIndexi, 5), ("index ub", GL.glIndexub, 7),
        ("index d", GL.glIndexd, 2.5), ("index mask", GL.glIndexMask, 0x0F), ("clear index", GL.glClearIndex, 2.5),
        ("index pointer float", GL.glIndexPointer, GL.GL_FLOAT, 0, np.zeros(4, np.float32)),
        ("index pointer short, stride 6", GL.glIndexPointer, GL.GL_SHORT, 6, np.zeros(8, np.int16)),
        ("index pointer byte", GL.glIndexPointer, GL.GL_BYTE, 0, np.zeros(4, np.int8)),
        ("index pointer negative stride", GL.glIndexPointer, GL.GL_SHORT, -1, np.zeros(4, np.int16)),
        ("index pointer ubyte", GL.glIndexPointer, GL.GL_UNSIGNED_BYTE, 0, np.zeros(4, np.uint8)),
        ("sample coverage", GL.glSampleCoverage, 0.5, GL.GL_TRUE),
    ]
    rows += [(label, error_code(GL, call, *args)) for label, call, *args in steps]
    for name in ("GL_CURRENT_INDEX", "GL_INDEX_CLEAR_VALUE", "GL_SAMPLE_COVERAGE_VALUE",
                 "GL_SAMPLE_COVERAGE_INVERT", "GL_INDEX_ARRAY_TYPE", "GL_INDEX_ARRAY_STRIDE"):
        get(name)
    get("GL_INDEX_WRITEMASK", integer=True)
    rows.append(("sample coverage above 1", error_code(GL, GL.glSampleCoverage, 1.5, GL.GL_FALSE)))
    get("GL_SAMPLE_COVERAGE_VALUE")
    for cap in ("GL_SAMPLE_COVERAGE", "GL_SAMPLE_ALPHA_TO_COVERAGE", "GL_SAMPLE_ALPHA_TO_ONE", "GL_INDEX_LOGIC_OP"):
        rows.append(("enable " + cap, error_code(GL, GL.glEnable, getattr(GL, cap)), bool(GL.glIsEnabled(getattr(GL, cap)))))
    return rows


def test_color_index_and_coverage_state_match_mesa(mesa):
    expected = []
    mesa.render(lambda GL: expected.extend(state_script(GL)), 8, 8)
    gl.create_context(8, 8)
    got = state_script(gl)
    for e, g in zip(expected, got):
        assert g == e, f"{e[0]}: Mesa gives {e[1:]}, softgl {g[1:]}"
    assert len(got) == len(expected)


def test_index_calls_change_nothing_drawn(compare):
    def draw(gl):
        setup_2d(gl)
        gl.glIndexMask(0)
        gl.glClearIndex(3)
        gl.glEnable(gl.GL_SAMPLE_COVERAGE)
        gl.glSampleCoverage(0.25, gl.GL_TRUE)
        gl.glEnable(gl.GL_INDEX_LOGIC_OP)
        gl.glLogicOp(gl.GL_CLEAR)                   # for index buffers only: RGBA draws as before
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glIndexi(9)
        gl.glColor3f(0.9, 0.5, 0.1)
        gl.glVertex2f(5, 5)
        gl.glVertex2f(90, 20)
        gl.glIndexf(2)
        gl.glColor3f(0.1, 0.5, 0.9)
        gl.glVertex2f(30, 66)
        gl.glEnd()
    compare(draw)
