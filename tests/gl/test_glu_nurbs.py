"""GLU NURBS against Mesa's libGLU (PyOpenGL on OSMesa) drawing the same programs
(tests/gl/nurbs_programs.py): lit surfaces under each sampling method, trimmed
surfaces, outlines and curves; libGLU's own tessellation (GLU_NURBS_TESSELLATOR mode)
vertex for vertex; and the error callback for misuse.
"""
import numpy as np
import pytest

from softgl import glu as sglu

from ..conftest import assert_images_match, render_softgl, save_failure
from ..pixel_agreement import agreement
from . import nurbs_programs as P

SURFACES = {
    # libGLU's evaluator grid: pixel for pixel
    "domain_distance_12": (P.surface(), 0.995),
    "domain_distance_5": (P.surface(steps=(5, 5)), 0.995),
    "domain_distance_30_by_8": (P.surface(steps=(30, 8)), 0.995),
    "wavy_16_patches_domain_distance": (P.surface(wavy=True, steps=(3, 3)), 0.995),
    "unlit_silhouette": (P.surface(lit=False), 0.995),
    # libGLU's slicer (path length, parametric error; halved past GLU_U_STEP)
    "path_length_default_tolerance": (P.surface(method="PATH_LENGTH"), 0.995),
    "path_length_25_split": (P.surface(method="PATH_LENGTH", tolerance=25.0), 0.995),
    "parametric_tolerance_5": (P.surface(method="PARAMETRIC_ERROR", tolerance=5.0), 0.995),
    "parametric_tolerance_0_5_split": (P.surface(method="PARAMETRIC_ERROR", tolerance=0.5), 0.995),
    "wavy_parametric_tolerance": (P.surface(method="PARAMETRIC_ERROR", tolerance=0.5, wavy=True), 0.995),
    "outer_trim_loop": (P.surface(trim=P.outer_edge), 0.995),
    "rational_vertex_4": (P.surface(rational=True), 0.995),
    "rational_vertex_4_path_length": (P.surface(rational=True, method="PATH_LENGTH", tolerance=20.0,
                                                steps=(100, 100)), 0.995),
    # halved four ways and more (libGLU's cuts: t and s by turns while the s step is short)
    "rational_vertex_4_path_length_split": (P.surface(rational=True, method="PATH_LENGTH", tolerance=20.0), 0.995),
    "wavy_path_length_split": (P.surface(wavy=True, method="PATH_LENGTH", tolerance=8.0, steps=(5, 30)), 0.995),
    "path_length_split_deep": (P.surface(method="PATH_LENGTH", tolerance=3.0, steps=(20, 3)), 0.995),
    # object space: libGLU's identity sampling matrix (tolerances in object units)
    "object_path_length": (P.surface(method="OBJECT_PATH_LENGTH", tolerance=0.5), 0.995),
    "object_path_length_split": (P.surface(method="OBJECT_PATH_LENGTH", tolerance=0.1), 0.995),
    "object_path_length_rational": (P.surface(method="OBJECT_PATH_LENGTH", tolerance=0.3, rational=True), 0.995),
    "object_parametric_error": (P.surface(method="OBJECT_PARAMETRIC_ERROR", tolerance=0.05), 0.995),
    "wavy_object_parametric_error": (P.surface(method="OBJECT_PARAMETRIC_ERROR", tolerance=0.005, wavy=True),
                                     0.995),
    "colour_map": (P.coloured_surface(), 0.995),
    "texture_coordinate_map": (P.coloured_surface(True), 0.995),
    "texture_coordinate_map_path_length": (P.coloured_surface(True, "PATH_LENGTH"), 0.995),
}


@pytest.mark.parametrize("name", list(SURFACES))
def test_nurbs_surface_matches_libglu(mesa, name):
    from OpenGL import GLU
    draw, share = SURFACES[name]
    ref = mesa.render(lambda gl: draw(gl, GLU), P.WIDTH, P.HEIGHT)
    assert len(np.unique(ref[..., :3].reshape(-1, 3), axis=0)) > (1 if "unlit" in name else 10), \
        "the reference image is blank"
    assert_images_match(f"nurbs_{name}", ref, render_softgl(lambda gl: draw(gl, sglu), P.WIDTH, P.HEIGHT),
                        min_share=share)


def _drawn(img):
    return np.abs(img[..., :3].astype(int) - img[0, 0, :3].astype(int)).max(-1) > 0


TRIMMED = {
    "red_book_hole": (P.surface(trim=P.red_book_trim), 0.995),
    "red_book_hole_path_length": (P.surface(method="PATH_LENGTH", tolerance=25.0, trim=P.red_book_trim), 0.995),
    "round_piece": (P.surface(trim=P.disc_only), 0.995),
    "two_holes": (P.surface(trim=P.two_holes), 0.995),
    "two_holes_path_length": (P.surface(method="PATH_LENGTH", tolerance=10.0, trim=P.two_holes), 0.995),
    "red_book_hole_object_path_length": (P.surface(method="OBJECT_PATH_LENGTH", tolerance=0.5,
                                                   trim=P.red_book_trim), 0.995),
    "two_holes_object_parametric_error": (P.surface(method="OBJECT_PARAMETRIC_ERROR", tolerance=0.05,
                                                    trim=P.two_holes), 0.995),
    # a coarse grid: the left and right regions' two blocks of cells joined by one clear
    # grid column (one component to sampleMonoPoly), the strips cut at every grid row
    "red_book_hole_step_4": (P.surface(steps=(4, 4), trim=P.red_book_trim), 0.995),
    "two_holes_step_20": (P.surface(steps=(20, 20), trim=P.two_holes), 0.995),
    # halved under path length: the cut lines keep the samples their cut put on them
    "round_piece_path_length_split": (P.surface(method="PATH_LENGTH", tolerance=10.0, trim=P.disc_only), 0.995),
}


# Known defect, counted over the pixels either image draws: these trim bands are triangulated
# unlike libGLU's sampleCompBot / sampleCompTop (the shading along some inner edges differs by
# 11-44 pixels). strict: the mark fails the suite when one of them starts to pass.
TRIM_BANDS_UNLIKE_LIBGLU = ("red_book_hole_path_length", "two_holes_path_length", "two_holes_step_20",
                            "round_piece_path_length_split")


@pytest.mark.parametrize("name", [pytest.param(n, marks=pytest.mark.xfail(
    strict=True, reason="trim band triangulated unlike libGLU's sampleCompBot/Top")) if n in TRIM_BANDS_UNLIKE_LIBGLU
    else n for n in TRIMMED])
def test_trim_curves_cut_the_surface_where_libglu_does(mesa, name):
    """The trimmed region covers the same pixels (>= 99.5% agree on covered or not) and
    is shaded as libGLU's (the second share): its vertices
    (test_trimmed_patches_are_sampled_at_libglus_parameters) and the band between the grid
    and the trim loops cut as sampleMonoPoly cuts it (test_trim_bands_are_libglus_triangles)."""
    from OpenGL import GLU
    draw, share = TRIMMED[name]
    ref = mesa.render(lambda gl: draw(gl, GLU), P.WIDTH, P.HEIGHT)
    got = render_softgl(lambda gl: draw(gl, sglu), P.WIDTH, P.HEIGHT)
    full = render_softgl(lambda gl: P.surface()(gl, sglu), P.WIDTH, P.HEIGHT)
    assert _drawn(full).sum() - _drawn(ref).sum() > 80, "the trim removes nothing"
    # over the pixels either side covers
    covered = _drawn(ref) | _drawn(got)
    coverage = float((_drawn(ref) == _drawn(got))[covered].mean())
    if coverage < 0.995:
        save_failure(f"nurbs_trim_{name}", ref, got)
    assert coverage >= 0.995, f"{coverage:.3%} of the {covered.sum()} covered pixels agree on being covered"
    assert_images_match(f"nurbs_trim_{name}", ref, got, min_share=share)


LINES = {
    "outline_polygon": P.surface(display="OUTLINE_POLYGON", lit=False, steps=(6, 6)),
    "outline_patch": P.surface(display="OUTLINE_PATCH", lit=False),
    "curve_domain_distance": P.curve(),
    "curve_path_length": P.curve(method="PATH_LENGTH"),
    "curve_object_path_length": P.curve(method="OBJECT_PATH_LENGTH"),
    "curve_object_parametric_error": P.curve(method="OBJECT_PARAMETRIC_ERROR", steps=6),
    "rational_circle_object_path_length": P.curve(method="OBJECT_PATH_LENGTH", steps=5, rational=True),
    "rational_circle": P.curve(rational=True),
}


@pytest.mark.parametrize("name", list(LINES))
def test_nurbs_lines_match_libglu(mesa, name):
    """Sparse drawings: compared over the pixels either side draws (>= 97% agree)."""
    from OpenGL import GLU
    draw = LINES[name]
    ref = mesa.render(lambda gl: draw(gl, GLU), P.WIDTH, P.HEIGHT)
    got = render_softgl(lambda gl: draw(gl, sglu), P.WIDTH, P.HEIGHT)
    a = agreement(ref, got)
    assert a.drawn > 60
    if a.share < 0.97:
        save_failure(f"nurbs_{name}", ref, got)
    assert a.share >= 0.97, f"{a.share:.3%} of the {a.drawn} drawn pixels agree"


def _tessellated(gl, glu, method, **props):
    """The (position, normal) pairs a GLU_NURBS_TESSELLATOR renderer sends back."""
    P._scene(gl)
    n = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(n, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
    glu.gluNurbsProperty(n, glu.GLU_SAMPLING_METHOD, getattr(glu, f"GLU_{method}"))
    for k, v in props.items():
        glu.gluNurbsProperty(n, getattr(glu, f"GLU_{k}"), v)
    out, normal, modes = set(), [None], set()
    glu.gluNurbsCallback(n, glu.GLU_NURBS_BEGIN, lambda m: modes.add(int(m)))
    glu.gluNurbsCallback(n, glu.GLU_NURBS_NORMAL, lambda v: normal.__setitem__(0, tuple(np.round(np.asarray(v[:3], float), 4))))
    glu.gluNurbsCallback(n, glu.GLU_NURBS_VERTEX, lambda v: out.add((tuple(np.round(np.asarray(v[:3], float), 4)), normal[0])))
    glu.gluBeginSurface(n)
    glu.gluNurbsSurface(n, P.KNOTS, P.KNOTS, P.hill_points(), gl.GL_MAP2_VERTEX_3)
    glu.gluEndSurface(n)
    return out, modes


@pytest.mark.parametrize("method, props", [
    ("DOMAIN_DISTANCE", {"U_STEP": 7, "V_STEP": 4}),
    ("PATH_LENGTH", {"SAMPLING_TOLERANCE": 25.0}),
    ("PATH_LENGTH", {"SAMPLING_TOLERANCE": 10.0}),
    ("PARAMETRIC_ERROR", {"PARAMETRIC_TOLERANCE": 2.0}),
    ("PATH_LENGTH", {"SAMPLING_TOLERANCE": 25.0, "U_STEP": 12, "V_STEP": 12}),
])
def test_tessellator_mode_sends_libglus_vertices_and_normals(mesa, method, props):
    from OpenGL import GLU
    ref = []
    mesa.render(lambda gl: ref.append(_tessellated(gl, GLU, method, **props)), P.WIDTH, P.HEIGHT)
    got = []
    render_softgl(lambda gl: got.append(_tessellated(gl, sglu, method, **props)), P.WIDTH, P.HEIGHT)
    from scipy.spatial import cKDTree
    a = np.array([p + n for p, n in ref[0][0]])
    b = np.array([p + n for p, n in got[0][0]])
    assert len(a) > 20
    # libGLU evaluates in float32 (a few of its points differ in the 4th decimal, so the
    # rounded sets differ in size): every point of each within 1e-3 of one of the other
    assert cKDTree(b).query(a)[0].max() < 1e-3 and cKDTree(a).query(b)[0].max() < 1e-3


def _primitive_stream(gl, glu, surface, method, props):
    """The GLU_NURBS_BEGIN modes and the vertices between each begin and end a
    GLU_NURBS_TESSELLATOR renderer sends for an untrimmed surface: [(mode, (n, 3))]."""
    P._scene(gl)
    n = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(n, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
    glu.gluNurbsProperty(n, glu.GLU_SAMPLING_METHOD, getattr(glu, f"GLU_{method}"))
    for k, v in props.items():
        glu.gluNurbsProperty(n, getattr(glu, f"GLU_{k}"), v)
    out = []
    glu.gluNurbsCallback(n, glu.GLU_NURBS_BEGIN, lambda m: out.append((int(m), [])))
    glu.gluNurbsCallback(n, glu.GLU_NURBS_VERTEX, lambda v: out[-1][1].append([float(x) for x in v[:3]]))
    glu.gluBeginSurface(n)
    if surface == "wavy":
        glu.gluNurbsSurface(n, P.WAVY_KNOTS, P.WAVY_KNOTS, P.wavy_points(), gl.GL_MAP2_VERTEX_3)
    else:
        glu.gluNurbsSurface(n, P.KNOTS, P.KNOTS, P.hill_points(), gl.GL_MAP2_VERTEX_3)
    glu.gluEndSurface(n)
    return [(m, np.array(v)) for m, v in out]


@pytest.mark.parametrize("surface, method, props", [
    ("hill", "DOMAIN_DISTANCE", {"U_STEP": 4, "V_STEP": 3}),    # more s steps: strips along t
    ("hill", "DOMAIN_DISTANCE", {"U_STEP": 3, "V_STEP": 5}),    # more t steps: rows, top down
    ("hill", "DOMAIN_DISTANCE", {"U_STEP": 4, "V_STEP": 4}),
    ("wavy", "DOMAIN_DISTANCE", {"U_STEP": 3, "V_STEP": 2}),    # 16 patches, from the high end
    ("wavy", "DOMAIN_DISTANCE", {"U_STEP": 1, "V_STEP": 3}),
    # the slicer, unsplit: the bands' fans (float32 grid lines order their ties) and the
    # grid's quad strips, columns or rows
    ("hill", "PATH_LENGTH", {"SAMPLING_TOLERANCE": 60.0, "U_STEP": 12, "V_STEP": 12}),
    ("hill", "PATH_LENGTH", {"SAMPLING_TOLERANCE": 25.0}),
    ("hill", "PARAMETRIC_ERROR", {"PARAMETRIC_TOLERANCE": 2.0}),
    # halved once and twice: the pieces in libGLU's order, and its zero-area fans where
    # a cut meets the patch's high side between two samples
    ("hill", "PATH_LENGTH", {"SAMPLING_TOLERANCE": 10.0}),
    ("hill", "PATH_LENGTH", {"SAMPLING_TOLERANCE": 25.0, "U_STEP": 12, "V_STEP": 12}),
])
def test_untrimmed_mesh_is_libglus_callback_stream(mesa, surface, method, props):
    """GLU_NURBS_TESSELLATOR, an untrimmed surface: libGLU's quad strips and fans, the
    same begin/end grouping and the same vertices in order (deeper splits are not
    matched yet: libGLU adds zero-area fans on every side and cut line there)."""
    from OpenGL import GLU
    ref, got = [], []
    mesa.render(lambda gl: ref.append(_primitive_stream(gl, GLU, surface, method, props)), 128, 128)
    render_softgl(lambda gl: got.append(_primitive_stream(gl, sglu, surface, method, props)), 128, 128)
    assert len(ref[0]) >= 3
    assert [(m, len(v)) for m, v in got[0]] == [(m, len(v)) for m, v in ref[0]]
    assert max(float(np.abs(a - b).max()) for (_, a), (_, b) in zip(ref[0], got[0])) < 1e-5


def _sampled_parameters(gl, glu, surface, method, props, trim=None):
    """The (s, t) of every vertex a GLU_NURBS_TESSELLATOR renderer sends back, read
    through an identity GL_MAP2_TEXTURE_COORD_2 map over the surface's domain."""
    P._scene(gl)
    n = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(n, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
    glu.gluNurbsProperty(n, glu.GLU_SAMPLING_METHOD, getattr(glu, f"GLU_{method}"))
    for k, v in props.items():      # a str value names a GLU enum (a second sampling method)
        glu.gluNurbsProperty(n, getattr(glu, f"GLU_{k}"), getattr(glu, f"GLU_{v}") if isinstance(v, str) else v)
    st = []
    glu.gluNurbsCallback(n, glu.GLU_NURBS_TEXTURE_COORD, lambda v: st.append([float(v[0]), float(v[1])]))
    glu.gluBeginSurface(n)
    if surface == "wavy":
        knots, points, kind, top = P.WAVY_KNOTS, P.wavy_points(), gl.GL_MAP2_VERTEX_3, 4.0
    elif surface == "rational":
        knots, points, kind, top = P.KNOTS, P.rational_hill(), gl.GL_MAP2_VERTEX_4, 1.0
    else:
        knots, points, kind, top = P.KNOTS, P.hill_points(), gl.GL_MAP2_VERTEX_3, 1.0
    glu.gluNurbsSurface(n, knots, knots, points, kind)
    corners = np.array([[[0, 0], [0, top]], [[top, 0], [top, top]]], np.float32)
    glu.gluNurbsSurface(n, [0, 0, top, top], [0, 0, top, top], corners, gl.GL_MAP2_TEXTURE_COORD_2)
    if trim is not None:
        trim(glu, n)
    glu.gluEndSurface(n)
    return np.unique(np.round(np.array(st), 5), axis=0)


@pytest.mark.parametrize("surface, method, props", [
    ("rational", "PATH_LENGTH", {"SAMPLING_TOLERANCE": 20.0, "U_STEP": 12, "V_STEP": 12}),
    ("hill", "PATH_LENGTH", {"SAMPLING_TOLERANCE": 25.0, "U_STEP": 12, "V_STEP": 12}),
    ("hill", "PATH_LENGTH", {"SAMPLING_TOLERANCE": 3.0, "U_STEP": 20, "V_STEP": 3}),
    ("hill", "PARAMETRIC_ERROR", {"PARAMETRIC_TOLERANCE": 0.5, "U_STEP": 12, "V_STEP": 12}),
    ("wavy", "PARAMETRIC_ERROR", {"PARAMETRIC_TOLERANCE": 0.5, "U_STEP": 12, "V_STEP": 12}),
    ("wavy", "PATH_LENGTH", {"SAMPLING_TOLERANCE": 8.0, "U_STEP": 5, "V_STEP": 30}),
    ("hill", "OBJECT_PATH_LENGTH", {"SAMPLING_TOLERANCE": 0.5, "U_STEP": 12, "V_STEP": 12}),
    ("rational", "OBJECT_PATH_LENGTH", {"SAMPLING_TOLERANCE": 0.6, "U_STEP": 12, "V_STEP": 12}),
    ("hill", "OBJECT_PARAMETRIC_ERROR", {"PARAMETRIC_TOLERANCE": 0.05}),
    ("wavy", "OBJECT_PARAMETRIC_ERROR", {"PARAMETRIC_TOLERANCE": 0.02, "U_STEP": 12, "V_STEP": 12}),
    # an object-space method turns GLU_AUTO_LOAD_MATRIX off and loads an identity sampling
    # matrix, which stays for a later GLU_PATH_LENGTH; turned back on, the GL matrices sample
    ("hill", "OBJECT_PATH_LENGTH", {"SAMPLING_METHOD": "PATH_LENGTH", "SAMPLING_TOLERANCE": 0.5,
                                    "U_STEP": 12, "V_STEP": 12}),
    ("hill", "OBJECT_PATH_LENGTH", {"AUTO_LOAD_MATRIX": 1.0, "SAMPLING_TOLERANCE": 25.0,
                                    "U_STEP": 12, "V_STEP": 12}),
])
def test_split_patches_are_sampled_at_libglus_parameters(mesa, surface, method, props):
    """libGLU's sampling split (halving past GLU_U_STEP, each piece's sides and grid):
    the same (s, t) parameter values, every one, as libGLU evaluates."""
    from OpenGL import GLU
    from scipy.spatial import cKDTree
    ref, got = [], []
    mesa.render(lambda gl: ref.append(_sampled_parameters(gl, GLU, surface, method, props)), P.WIDTH, P.HEIGHT)
    render_softgl(lambda gl: got.append(_sampled_parameters(gl, sglu, surface, method, props)), P.WIDTH, P.HEIGHT)
    a, b = ref[0], got[0]
    assert len(a) > 100
    assert len(b) == len(a)
    assert cKDTree(b).query(a)[0].max() < 1e-4 and cKDTree(a).query(b)[0].max() < 1e-4


@pytest.mark.parametrize("trim, method, props", [
    ("red_book_trim", "DOMAIN_DISTANCE", {"U_STEP": 12, "V_STEP": 12}),
    ("red_book_trim", "DOMAIN_DISTANCE", {"U_STEP": 4, "V_STEP": 4}),
    ("disc_only", "DOMAIN_DISTANCE", {"U_STEP": 12, "V_STEP": 12}),
])
def test_trimmed_patches_are_sampled_at_libglus_parameters(mesa, trim, method, props):
    """A trimmed patch's vertices are libGLU's: the NURBS trim curve sampled at the
    surface's rate (Quilt::findRates, Subdivider::decompose), the region cut along s at
    its reflex t-extrema (monosplitInS) with the cut lines sampled at the t step, and
    each region's own slicer grid."""
    from OpenGL import GLU
    from scipy.spatial import cKDTree
    cut = getattr(P, trim)
    ref, got = [], []
    mesa.render(lambda gl: ref.append(_sampled_parameters(gl, GLU, "hill", method, props, cut)), P.WIDTH, P.HEIGHT)
    render_softgl(lambda gl: got.append(_sampled_parameters(gl, sglu, "hill", method, props, cut)), P.WIDTH, P.HEIGHT)
    a, b = ref[0], got[0]
    assert len(a) > 20
    assert len(b) == len(a)
    assert cKDTree(b).query(a)[0].max() < 1e-4 and cKDTree(a).query(b)[0].max() < 1e-4


def _triangles_st(gl, glu, props, trim):
    """The (s, t) triangles a GLU_NURBS_TESSELLATOR renderer sends back for the trimmed
    hill (fans, strips and triangles unpacked; zero-area ones dropped), each as a sorted
    tuple of its corners rounded to 1e-4."""
    P._scene(gl)
    n = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(n, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
    glu.gluNurbsProperty(n, glu.GLU_SAMPLING_METHOD, glu.GLU_DOMAIN_DISTANCE)
    for k, v in props.items():
        glu.gluNurbsProperty(n, getattr(glu, f"GLU_{k}"), v)
    prims = []
    glu.gluNurbsCallback(n, glu.GLU_NURBS_BEGIN, lambda mode: prims.append((int(mode), [])))
    glu.gluNurbsCallback(n, glu.GLU_NURBS_TEXTURE_COORD, lambda v: prims[-1][1].append((float(v[0]), float(v[1]))))
    glu.gluBeginSurface(n)
    glu.gluNurbsSurface(n, P.KNOTS, P.KNOTS, P.hill_points(), gl.GL_MAP2_VERTEX_3)
    corners = np.array([[[0, 0], [0, 1]], [[1, 0], [1, 1]]], np.float32)
    glu.gluNurbsSurface(n, [0, 0, 1, 1], [0, 0, 1, 1], corners, gl.GL_MAP2_TEXTURE_COORD_2)
    trim(glu, n)
    glu.gluEndSurface(n)
    tris = []
    for mode, v in prims:
        if mode == gl.GL_TRIANGLES:
            tris += [v[k:k + 3] for k in range(0, len(v) - 2, 3)]
        elif mode == gl.GL_TRIANGLE_FAN:
            tris += [[v[0], v[k], v[k + 1]] for k in range(1, len(v) - 1)]
        else:                                   # GL_TRIANGLE_STRIP, GL_QUAD_STRIP
            tris += [v[k:k + 3] for k in range(len(v) - 2)]
    out = set()
    for t in tris:
        (a, b), (c, d), (e, f) = t
        if abs((c - a) * (f - b) - (d - b) * (e - a)) > 1e-7:
            # a grid line's value differs in the last float32 bit between libGLU's strips
            # and fans: corners on a 1e-4 lattice, nudged off the rounding edge
            out.add(tuple(sorted((round(x + 1e-6, 4), round(y + 1e-6, 4)) for x, y in t)))
    return out


@pytest.mark.parametrize("steps", [4, 12])
def test_trim_bands_are_libglus_triangles(mesa, steps):
    """trim.c's hole under GLU_DOMAIN_DISTANCE: the band between the grid and the trim
    loops cut as sampleMonoPoly cuts it (caps, strips cut at every grid row, blocks
    joined through a clear grid column), triangle for triangle."""
    from OpenGL import GLU
    props = {"U_STEP": steps, "V_STEP": steps}
    ref, got = [], []
    mesa.render(lambda gl: ref.append(_triangles_st(gl, GLU, props, P.red_book_trim)), P.WIDTH, P.HEIGHT)
    render_softgl(lambda gl: got.append(_triangles_st(gl, sglu, props, P.red_book_trim)), P.WIDTH, P.HEIGHT)
    assert len(ref[0]) > 50
    assert got[0] == ref[0]


def _curve_strips(gl, glu, method, props):
    """The line strips a GLU_NURBS_TESSELLATOR renderer sends back for proesch's
    nurbsCurve.py curve (a closed cubic through five points on the unit circle), as
    (n, 3) arrays, one per strip."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.0577, 0.0577, -0.0577, 0.0577, 0.1, 50.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -2.0)
    gl.glRotatef(0.3, 0.0, 0.0, 1.0)
    angles = [2 * np.pi * i / 5 for i in range(5)]
    ctl = [[np.cos(a), np.sin(a), 0.0] for a in angles + angles[:2]]
    knots = [i / 9.0 for i in range(10)]
    n = glu.gluNewNurbsRenderer()
    glu.gluNurbsProperty(n, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
    glu.gluNurbsProperty(n, glu.GLU_SAMPLING_METHOD, getattr(glu, f"GLU_{method}"))
    for k, v in props.items():
        glu.gluNurbsProperty(n, getattr(glu, f"GLU_{k}"), v)
    strips = []
    glu.gluNurbsCallback(n, glu.GLU_NURBS_BEGIN, lambda mode: strips.append([]))
    glu.gluNurbsCallback(n, glu.GLU_NURBS_VERTEX, lambda v: strips[-1].append([float(x) for x in v[:3]]))
    glu.gluBeginCurve(n)
    glu.gluNurbsCurve(n, knots, np.array(ctl, np.float32), gl.GL_MAP1_VERTEX_3)
    glu.gluEndCurve(n)
    return [np.array(s) for s in strips]


@pytest.mark.parametrize("method, props", [
    ("PATH_LENGTH", {"SAMPLING_TOLERANCE": 1.0}),          # nurbsCurve.py: each span halved once
    ("PATH_LENGTH", {"SAMPLING_TOLERANCE": 5.0}),
    ("PATH_LENGTH", {"SAMPLING_TOLERANCE": 3.0, "U_STEP": 30}),
    ("PATH_LENGTH", {}),
    ("PARAMETRIC_ERROR", {"SAMPLING_TOLERANCE": 1.0}),
    ("PARAMETRIC_ERROR", {}),
    ("DOMAIN_DISTANCE", {"U_STEP": 18}),
    ("DOMAIN_DISTANCE", {"U_STEP": 45}),
    # libGLU's Curve::getstepsize has no object-space branch: GLU_U_STEP steps a span
    ("OBJECT_PATH_LENGTH", {}),
    ("OBJECT_PATH_LENGTH", {"SAMPLING_TOLERANCE": 0.1}),
    ("OBJECT_PATH_LENGTH", {"U_STEP": 7}),
    ("OBJECT_PARAMETRIC_ERROR", {"PARAMETRIC_TOLERANCE": 0.01}),
    ("OBJECT_PARAMETRIC_ERROR", {"U_STEP": 12}),
])
def test_curve_samples_are_libglus_value_by_value(mesa, method, props):
    """libGLU's curve sampling (Subdivider::samplingSplit): the same line strips, of the
    same lengths, through the same points (float32 evaluation aside)."""
    from OpenGL import GLU
    ref, got = [], []
    mesa.render(lambda gl: ref.extend(_curve_strips(gl, GLU, method, props)), 250, 250)
    render_softgl(lambda gl: got.extend(_curve_strips(gl, sglu, method, props)), 250, 250)
    assert len(ref) >= 5
    assert [len(s) for s in got] == [len(s) for s in ref]
    assert max(float(np.abs(a - b).max()) for a, b in zip(ref, got)) < 1e-5


ERRORS = {
    "end_curve_without_begin": lambda g, n: g.gluEndCurve(n),
    "end_surface_without_begin": lambda g, n: g.gluEndSurface(n),
    "trim_outside_surface": lambda g, n: (g.gluBeginTrim(n), g.gluEndTrim(n)),
    "end_trim_without_begin": lambda g, n: (g.gluBeginSurface(n), g.gluEndTrim(n), g.gluEndSurface(n)),
    "pwl_outside_trim": lambda g, n: g.gluPwlCurve(n, [[0, 0], [1, 0]], g.GLU_MAP1_TRIM_2),
    "unknown_property": lambda g, n: g.gluNurbsProperty(n, 12345, 1.0),
    "bad_display_mode": lambda g, n: g.gluNurbsProperty(n, g.GLU_DISPLAY_MODE, 7.0),
    "surface_inside_surface": lambda g, n: (g.gluBeginSurface(n), g.gluBeginSurface(n), g.gluEndSurface(n)),
    "end_surface_inside_trim": lambda g, n: (g.gluBeginSurface(n),
                                             g.gluNurbsSurface(n, P.KNOTS, P.KNOTS, P.hill_points(), 0xdb7),
                                             g.gluBeginTrim(n), g.gluEndSurface(n)),
    "knot_multiplicity_above_order": lambda g, n: (g.gluBeginCurve(n), g.gluNurbsCurve(
        n, [0, 0, 0, 0, 0, 1, 1, 1, 1], np.zeros((5, 3), np.float32), 0xd97), g.gluEndCurve(n)),
    "empty_knot_range": lambda g, n: (g.gluBeginCurve(n), g.gluNurbsCurve(
        n, [0.0] * 8, np.zeros((4, 3), np.float32), 0xd97), g.gluEndCurve(n)),
    "unknown_map_type": lambda g, n: (g.gluBeginCurve(n), g.gluNurbsCurve(
        n, [0, 0, 1, 1], np.zeros((2, 3), np.float32), 0x1234), g.gluEndCurve(n)),
}


def _nurbs_errors(glu, script):
    errs = []
    n = glu.gluNewNurbsRenderer()
    glu.gluNurbsCallback(n, glu.GLU_NURBS_ERROR, lambda e: errs.append(int(e)))
    script(glu, n)
    return errs


@pytest.mark.parametrize("name", list(ERRORS))
def test_nurbs_misuse_reaches_the_error_callback_as_in_libglu(mesa, name):
    from OpenGL import GLU
    ref = []
    mesa.render(lambda gl: ref.append(_nurbs_errors(GLU, ERRORS[name])), 8, 8)
    got = []
    render_softgl(lambda gl: got.append(_nurbs_errors(sglu, ERRORS[name])), 8, 8)
    assert ref[0], "libGLU reports nothing for this script"
    assert got[0] == ref[0]
    assert all(sglu.gluErrorString(e) == GLU.gluErrorString(e) for e in got[0])


def test_object_space_method_turns_auto_load_off_as_libglu_does(mesa):
    """libGLU's gluNurbsProperty(GLU_SAMPLING_METHOD, GLU_OBJECT_*) calls
    setautoloadmode(0): GLU_AUTO_LOAD_MATRIX reads back false."""
    from OpenGL import GLU

    def auto_load(glu, method):
        n = glu.gluNewNurbsRenderer()
        glu.gluNurbsProperty(n, glu.GLU_SAMPLING_METHOD, getattr(glu, f"GLU_{method}"))
        if glu is sglu:
            return sglu.gluGetNurbsProperty(n, sglu.GLU_AUTO_LOAD_MATRIX)
        d = np.zeros(1, np.float32)
        glu.gluGetNurbsProperty(n, glu.GLU_AUTO_LOAD_MATRIX, d)
        return float(d[0])
    for method in ("OBJECT_PATH_LENGTH", "OBJECT_PARAMETRIC_ERROR", "PATH_LENGTH"):
        ref = []
        mesa.render(lambda gl: ref.append(auto_load(GLU, method)), 8, 8)
        assert auto_load(sglu, method) == ref[0] == (1.0 if method == "PATH_LENGTH" else 0.0)


def test_nurbs_properties_default_and_round_trip():
    n = sglu.gluNewNurbsRenderer()
    defaults = {"SAMPLING_TOLERANCE": 50.0, "PARAMETRIC_TOLERANCE": 0.5, "DISPLAY_MODE": sglu.GLU_FILL,
                "CULLING": 0.0, "AUTO_LOAD_MATRIX": 1.0, "SAMPLING_METHOD": sglu.GLU_PATH_LENGTH,
                "U_STEP": 100.0, "V_STEP": 100.0, "NURBS_MODE": sglu.GLU_NURBS_RENDERER}
    for name, value in defaults.items():
        assert sglu.gluGetNurbsProperty(n, getattr(sglu, f"GLU_{name}")) == value, name
    sglu.gluNurbsProperty(n, sglu.GLU_U_STEP, 7)
    assert sglu.gluGetNurbsProperty(n, sglu.GLU_U_STEP) == 7.0


def test_culling_drops_a_surface_outside_the_view(mesa):
    """GLU_CULLING with the surface moved off screen draws nothing; without it, nothing
    visible either, but the patches are still sent (the callbacks see them)."""
    from OpenGL import GLU
    seen = {}
    for glu in (GLU, sglu):
        for culling in (False, True):
            log = []

            def draw(gl):
                P._scene(gl, lit=False)
                gl.glTranslatef(40.0, 0.0, 0.0)
                n = glu.gluNewNurbsRenderer()
                glu.gluNurbsProperty(n, glu.GLU_NURBS_MODE, glu.GLU_NURBS_TESSELLATOR)
                glu.gluNurbsProperty(n, glu.GLU_CULLING, float(culling))
                glu.gluNurbsCallback(n, glu.GLU_NURBS_VERTEX, log.append)
                glu.gluBeginSurface(n)
                glu.gluNurbsSurface(n, P.KNOTS, P.KNOTS, P.hill_points(), gl.GL_MAP2_VERTEX_3)
                glu.gluEndSurface(n)
            (mesa.render if glu is GLU else render_softgl)(draw, 16, 16)
            seen[glu is GLU, culling] = len(log)
    assert seen[True, True] == 0 and seen[False, True] == 0
    assert seen[True, False] > 0 and seen[False, False] > 0


def test_sampling_matrices_replace_the_gl_ones_when_auto_load_is_off():
    """gluLoadSamplingMatrices with a viewport ten times smaller samples a path-length
    surface more coarsely than the GL matrices would."""
    from softgl import gl

    def count(load):
        gl.create_context(P.WIDTH, P.HEIGHT)
        P._scene(gl)
        n = sglu.gluNewNurbsRenderer()
        sglu.gluNurbsProperty(n, sglu.GLU_NURBS_MODE, sglu.GLU_NURBS_TESSELLATOR)
        seen = []
        sglu.gluNurbsCallback(n, sglu.GLU_NURBS_VERTEX, seen.append)
        if load:
            sglu.gluNurbsProperty(n, sglu.GLU_AUTO_LOAD_MATRIX, 0.0)
            sglu.gluLoadSamplingMatrices(n, gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX),
                                         gl.glGetDoublev(gl.GL_PROJECTION_MATRIX), (0, 0, 12, 12))
        sglu.gluBeginSurface(n)
        sglu.gluNurbsSurface(n, P.KNOTS, P.KNOTS, P.hill_points(), gl.GL_MAP2_VERTEX_3)
        sglu.gluEndSurface(n)
        return len(seen)
    assert count(True) < count(False) / 4


def _area(poly):
    p = np.asarray(poly, float)
    return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


@pytest.mark.parametrize("loops", [
    [[(0, 0), (4, 0), (4, 4), (0, 4)]],
    [[(0, 0), (4, 0), (4, 4), (0, 4)], [(1, 1), (1, 3), (3, 3), (3, 1)]],
    [[(0, 0), (5, 0), (5, 5), (3, 2), (2, 5), (0, 5)]],
    [[(np.cos(a), np.sin(a)) for a in np.linspace(0, 2 * np.pi, 23)[:-1]]],
    [[(0, 0), (6, 0), (6, 6), (0, 6)], [(1, 1), (1, 2), (2, 2), (2, 1)], [(3, 3), (3, 5), (5, 5), (5, 3)]],
])
def test_monotone_band_triangulation_covers_the_region(loops):
    """The band triangulator: counter-clockwise triangles whose areas add up to the
    region's (outer loop less its holes), built from the loops' own vertices."""
    from softgl.glu_nurbs import _ccw, _monotone_triangles
    tris = _ccw(_monotone_triangles(loops))
    assert all(_area(t) > 0 for t in tris)
    assert sum(_area(t) for t in tris) == pytest.approx(sum(_area(lp) for lp in loops), rel=1e-12)
    corners = {tuple(map(float, p)) for lp in loops for p in lp}
    assert {tuple(map(float, p)) for t in tris for p in t} <= corners
