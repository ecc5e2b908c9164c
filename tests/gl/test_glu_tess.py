"""GLU's tessellator against Mesa's libGLU (PyOpenGL on OSMesa): the region each winding
rule keeps, drawn by both (>= 99.5% of pixels within 2/255), the combine calls made at
crossings (same points, same vertices and weights), libGLU's fast-path fan for a simple
contour call for call, and the error callbacks for misuse.
"""
import math

import numpy as np
import pytest

from softgl import glu as sglu

from ..conftest import assert_images_match, render_softgl
from ..pixel_agreement import agreement


def _star(n, step, r=0.9, cx=0.0, cy=0.0):
    return [(cx + r * math.cos(math.pi / 2 + k * step * 2 * math.pi / n),
             cy + r * math.sin(math.pi / 2 + k * step * 2 * math.pi / n), 0.0) for k in range(n)]


def _square(x0, y0, x1, y1, cw=False):
    sq = [(x0, y0, 0.0), (x1, y0, 0.0), (x1, y1, 0.0), (x0, y1, 0.0)]
    return sq[::-1] if cw else sq


POLYGONS = {
    "pentagram": [_star(5, 2)],
    "heptagram": [_star(7, 3)],
    "square_with_hole": [_square(-0.8, -0.8, 0.8, 0.8), _square(-0.4, -0.4, 0.4, 0.4, cw=True)],
    "square_in_square_same_way": [_square(-0.8, -0.8, 0.8, 0.8), _square(-0.4, -0.4, 0.4, 0.4)],
    "overlapping_squares": [_square(-0.8, -0.8, 0.3, 0.3), _square(-0.3, -0.3, 0.8, 0.8)],
    "three_nested": [_square(-0.9, -0.9, 0.9, 0.9), _square(-0.6, -0.6, 0.6, 0.6), _square(-0.3, -0.3, 0.3, 0.3)],
    "concave_arrow": [[(-0.8, -0.6, 0), (0.0, 0.0, 0), (0.8, -0.6, 0), (0.0, 0.8, 0)]],
    "star_clockwise": [_star(5, 2)[::-1]],
    "bowtie": [[(-0.8, -0.6, 0), (0.8, 0.6, 0), (0.8, -0.6, 0), (-0.8, 0.6, 0)]],
}
RULES = ["ODD", "NONZERO", "POSITIVE", "NEGATIVE", "ABS_GEQ_TWO"]


def _tessellate(gl, glu, contours, rule, boundary=False, flags=False, log=None, normal=None):
    """Tessellate with the GL calls as callbacks, as PyOpenGL programs do."""
    t = glu.gluNewTess()
    glu.gluTessCallback(t, glu.GLU_TESS_BEGIN, gl.glBegin)
    glu.gluTessCallback(t, glu.GLU_TESS_VERTEX, gl.glVertex3dv)
    glu.gluTessCallback(t, glu.GLU_TESS_END, gl.glEnd)
    if flags:
        glu.gluTessCallback(t, glu.GLU_TESS_EDGE_FLAG, gl.glEdgeFlag)

    def combine(coords, data, weights):
        if log is not None:
            pairs = sorted((tuple(np.round(d, 6)), round(float(w), 5)) for d, w in zip(data, weights) if d is not None)
            log.append((tuple(np.round(np.asarray(coords[:3], float), 6)), tuple(pairs)))
        return tuple(float(c) for c in coords[:3])
    glu.gluTessCallback(t, glu.GLU_TESS_COMBINE, combine)
    glu.gluTessProperty(t, glu.GLU_TESS_WINDING_RULE, getattr(glu, f"GLU_TESS_WINDING_{rule}"))
    glu.gluTessProperty(t, glu.GLU_TESS_BOUNDARY_ONLY, boundary)
    if normal is not None:
        glu.gluTessNormal(t, *normal)
    glu.gluTessBeginPolygon(t, None)
    for contour in contours:
        glu.gluTessBeginContour(t)
        for p in contour:
            glu.gluTessVertex(t, p, tuple(float(c) for c in p))
        glu.gluTessEndContour(t)
    glu.gluTessEndPolygon(t)
    glu.gluDeleteTess(t)


def _program(contours, rule, boundary=False, flags=False, log=None, cull=False, normal=None):
    def draw(gl, glu):
        gl.glClearColor(0.1, 0.1, 0.2, 1.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadIdentity()
        gl.glColor3f(0.9, 0.7, 0.2)
        if cull:
            gl.glEnable(gl.GL_CULL_FACE)
        if flags:
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
        _tessellate(gl, glu, contours, rule, boundary, flags, log, normal)
    return draw


def _both(mesa, draw, size=(96, 96)):
    from OpenGL import GLU
    ref_log, got_log = [], []
    ref = mesa.render(lambda gl: draw(gl, GLU, ref_log), *size)
    got = render_softgl(lambda gl: draw(gl, sglu, got_log), *size)
    return ref, got, ref_log, got_log


# rules that keep no region of a polygon: its winding numbers (taken against the normal
# libGLU picks, which makes the largest region wind positive) are never negative, or never
# of magnitude 2 or more; both sides must draw nothing at all
KEEPS_NOTHING = {(name, "NEGATIVE") for name in POLYGONS if name != "bowtie"} | {
    ("square_with_hole", "ABS_GEQ_TWO"), ("concave_arrow", "ABS_GEQ_TWO"), ("bowtie", "ABS_GEQ_TWO")}
# contours given clockwise: the triangles come out clockwise on screen and GL_CULL_FACE
# drops them all (on both sides, as the orientation must be libGLU's), so the region kept is
# compared again without culling
CLOCKWISE = {"star_clockwise"}


@pytest.mark.parametrize("rule", RULES)
@pytest.mark.parametrize("name", list(POLYGONS))
def test_tessellated_region_matches_libglu(mesa, name, rule):
    def draw(gl, glu, log):
        _program(POLYGONS[name], rule, log=log, cull=True)(gl, glu)
    ref, got, ref_log, got_log = _both(mesa, draw)
    blank = (name, rule) in KEEPS_NOTHING or name in CLOCKWISE
    if blank:
        assert agreement(ref, ref).drawn == 0, f"libGLU keeps a region of {name} under {rule}"
    assert_images_match(f"tess_{name}_{rule}", ref, got, allow_blank=blank)
    if name in CLOCKWISE and (name, rule) not in KEEPS_NOTHING:
        ref_kept, got_kept, _, _ = _both(mesa, lambda gl, glu, log: _program(POLYGONS[name], rule)(gl, glu))
        assert_images_match(f"tess_{name}_{rule}_unculled", ref_kept, got_kept)
    # the crossings are libGLU's; which piece of an edge cut several times a crossing
    # combines depends on the order libGLU's sweep finds them, matched where no edge is
    # cut more than twice
    assert sorted(c for c, _ in got_log) == sorted(c for c, _ in ref_log), "the crossing points differ"
    if name not in ("heptagram",):
        assert sorted(got_log) == sorted(ref_log), "the combine calls' vertices or weights differ"
    for coords, pairs in got_log:
        assert abs(sum(w for _, w in pairs) - 1) < 1e-4
        assert np.allclose(sum(np.array(d) * w for d, w in pairs), coords, atol=1e-4)


@pytest.mark.parametrize("name, rule", [
    ("pentagram", "ODD"), ("pentagram", "NONZERO"), ("pentagram", "ABS_GEQ_TWO"), ("square_with_hole", "ODD"),
    ("overlapping_squares", "ODD"), ("overlapping_squares", "NONZERO"), ("overlapping_squares", "ABS_GEQ_TWO"),
    ("three_nested", "ODD"), ("three_nested", "ABS_GEQ_TWO"), ("heptagram", "POSITIVE")])
def test_boundary_only_outlines_match_libglu(mesa, name, rule):
    """GL_LINE_LOOPs round the kept region; the loops start at other vertices than
    libGLU's, so the line rasterizer's end-point pixels may differ: 95% of the pixels
    either side draws agree."""
    draw = lambda gl, glu, log: _program(POLYGONS[name], rule, boundary=True)(gl, glu)
    ref, got, _, _ = _both(mesa, draw)
    a = agreement(ref, got)
    assert a.drawn > 50
    assert a.share >= 0.95, f"{a.share:.3%} of the {a.drawn} outline pixels agree"


def _flagged(glu, contours, rule):
    """Triangles from GL_TRIANGLES with edge flags: (total area, total flagged edge length)."""
    modes, verts, flags, state = [], [], [], [True]
    t = glu.gluNewTess()
    glu.gluTessCallback(t, glu.GLU_TESS_BEGIN, lambda m: modes.append(int(m)))
    glu.gluTessCallback(t, glu.GLU_TESS_VERTEX, lambda v: (verts.append(v), flags.append(state[0])))
    glu.gluTessCallback(t, glu.GLU_TESS_EDGE_FLAG, lambda f: state.__setitem__(0, bool(f)))
    glu.gluTessCallback(t, glu.GLU_TESS_COMBINE, lambda c, d, w: tuple(float(x) for x in c[:3]))
    glu.gluTessProperty(t, glu.GLU_TESS_WINDING_RULE, getattr(glu, f"GLU_TESS_WINDING_{rule}"))
    glu.gluTessBeginPolygon(t, None)
    for c in contours:
        glu.gluTessBeginContour(t)
        for p in c:
            glu.gluTessVertex(t, p, tuple(float(x) for x in p))
        glu.gluTessEndContour(t)
    glu.gluTessEndPolygon(t)
    assert set(modes) <= {4}, "with an edge-flag callback only GL_TRIANGLES come back"
    v = np.array(verts, float).reshape(-1, 3, 3)
    area = 0.5 * np.abs(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0])[:, 2]).sum()
    f = np.array(flags).reshape(-1, 3)
    edges = np.linalg.norm(np.roll(v, -1, axis=1) - v, axis=2)
    return round(float(area), 6), round(float(edges[f].sum()), 6)


@pytest.mark.parametrize("name", ["square_with_hole", "pentagram", "overlapping_squares", "heptagram", "bowtie"])
@pytest.mark.parametrize("rule", ["ODD", "NONZERO"])
def test_edge_flags_mark_the_boundary_as_libglu_does(name, rule):
    """The triangles cover the same area and the edges flagged as boundary add up to the
    same length as libGLU's."""
    from OpenGL import GLU
    assert _flagged(sglu, POLYGONS[name], rule) == _flagged(GLU, POLYGONS[name], rule)


def _calls(glu, contours, rule="ODD", normal=None):
    log = []
    t = glu.gluNewTess()
    glu.gluTessCallback(t, glu.GLU_TESS_BEGIN_DATA, lambda m, d: log.append(("begin", int(m), d)))
    glu.gluTessCallback(t, glu.GLU_TESS_VERTEX_DATA, lambda v, d: log.append(("vertex", v, d)))
    glu.gluTessCallback(t, glu.GLU_TESS_END_DATA, lambda d: log.append(("end", d)))
    glu.gluTessProperty(t, glu.GLU_TESS_WINDING_RULE, getattr(glu, f"GLU_TESS_WINDING_{rule}"))
    if normal:
        glu.gluTessNormal(t, *normal)
    glu.gluTessBeginPolygon(t, "poly")
    for c in contours:
        glu.gluTessBeginContour(t)
        for k, p in enumerate(c):
            glu.gluTessVertex(t, p, k)
        glu.gluTessEndContour(t)
    glu.gluTessEndPolygon(t)
    return log


@pytest.mark.parametrize("case", [
    ([_square(-1, -1, 1, 1)], "ODD", None),
    ([_square(-1, -1, 1, 1, cw=True)], "ODD", None),
    ([_square(-1, -1, 1, 1, cw=True)], "POSITIVE", (0, 0, 1)),
    ([_square(-1, -1, 1, 1)], "NEGATIVE", (0, 0, 1)),
    ([_square(-1, -1, 1, 1)], "POSITIVE", (0, 0, -1)),
    ([[(0, 0, 0), (1, 0, 0), (0, 1, 0)]], "NONZERO", None),
    ([[(0, 0, 0), (1, 0, 0), (2, 0, 0)]], "ODD", None),
    ([[(0, 0, 0), (0, 0, 1), (0, 1, 1), (0, 1, 0)]], "ODD", None),
])
def test_simple_contour_calls_match_libglu_exactly(case):
    from OpenGL import GLU
    contours, rule, normal = case
    assert _calls(sglu, contours, rule, normal) == _calls(GLU, contours, rule, normal)


def _errors(glu, script):
    errs = []
    t = glu.gluNewTess()
    glu.gluTessCallback(t, glu.GLU_TESS_ERROR, lambda e: errs.append(int(e)))
    glu.gluTessCallback(t, glu.GLU_TESS_VERTEX, lambda v: None)
    script(glu, t)
    got = [glu.gluGetTessProperty(t, w) for w in (glu.GLU_TESS_WINDING_RULE, glu.GLU_TESS_BOUNDARY_ONLY,
                                                    glu.GLU_TESS_TOLERANCE)]
    return errs, got


SCRIPTS = {
    "vertex_outside_contour": lambda g, t: (g.gluTessBeginPolygon(t, None), g.gluTessVertex(t, (0, 0, 0), 1),
                                            g.gluTessEndPolygon(t)),
    "end_without_begin": lambda g, t: (g.gluTessEndContour(t), g.gluTessEndPolygon(t)),
    "begin_twice": lambda g, t: (g.gluTessBeginPolygon(t, None), g.gluTessBeginContour(t),
                                 g.gluTessBeginPolygon(t, None), g.gluTessEndPolygon(t)),
    "bad_property_values": lambda g, t: (g.gluTessProperty(t, g.GLU_TESS_TOLERANCE, 2.0),
                                         g.gluTessProperty(t, g.GLU_TESS_WINDING_RULE, 100130.5),
                                         g.gluTessProperty(t, 12345, 1.0)),
    "unknown_winding_rule_sets_boundary_only": lambda g, t: g.gluTessProperty(t, g.GLU_TESS_WINDING_RULE, 7),
    "properties": lambda g, t: (g.gluTessProperty(t, g.GLU_TESS_WINDING_RULE, g.GLU_TESS_WINDING_NEGATIVE),
                                g.gluTessProperty(t, g.GLU_TESS_TOLERANCE, 0.25)),
    "crossing_without_combine": lambda g, t: (g.gluTessBeginPolygon(t, None), g.gluTessBeginContour(t),
                                              [g.gluTessVertex(t, p, p) for p in POLYGONS["bowtie"][0]],
                                              g.gluTessBeginContour(t),
                                              [g.gluTessVertex(t, p, p) for p in _square(-0.1, -0.1, 0.1, 0.1)],
                                              g.gluTessEndContour(t), g.gluTessEndPolygon(t)),
    "old_api": lambda g, t: (g.gluBeginPolygon(t), g.gluTessVertex(t, (0, 0, 0), 1), g.gluNextContour(t, g.GLU_CW),
                             g.gluTessVertex(t, (1, 0, 0), 2), g.gluEndPolygon(t)),
    "unknown_property_query": lambda g, t: g.gluGetTessProperty(t, 4321),
}


def test_unknown_callback_is_refused_as_pyopengl_does():
    from OpenGL import GLU
    for glu in (GLU, sglu):
        with pytest.raises(ValueError, match="registered callback"):
            glu.gluTessCallback(glu.gluNewTess(), 4321, None)


@pytest.mark.parametrize("name", list(SCRIPTS))
def test_tessellator_errors_and_properties_match_libglu(name):
    from OpenGL import GLU
    assert _errors(sglu, SCRIPTS[name]) == _errors(GLU, SCRIPTS[name])


def test_gluTessVertex_rejects_a_location_without_three_numbers():
    t = sglu.gluNewTess()
    sglu.gluTessBeginPolygon(t, None)
    sglu.gluTessBeginContour(t)
    with pytest.raises(ValueError, match="3 doubles"):
        sglu.gluTessVertex(t, (1.0, 2.0), None)
