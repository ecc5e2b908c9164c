"""GL programs drawing GLU NURBS, for tests/gl/test_glu_nurbs.py.

Each is ``draw(gl, glu)`` with glXxx / gluXxx calls only, so it runs on softgl and on
Mesa with libGLU (PyOpenGL + OSMesa). The surface is the Red Book's ``surface.c`` hill
(a 4 x 4 bicubic B-spline) and its trimmed form (``trim.c``).
"""
import numpy as np

WIDTH, HEIGHT = 128, 128


def hill_points():
    """The Red Book's 4 x 4 control grid: a hill of height 3 in the middle, -3 at the corners."""
    ctl = np.zeros((4, 4, 3), np.float32)
    for u in range(4):
        for v in range(4):
            ctl[u, v] = (2.0 * (u - 1.5), 2.0 * (v - 1.5),
                         3.0 if (u in (1, 2) and v in (1, 2)) else -3.0)
    return ctl


KNOTS = [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0]


def wavy_points(n=7):
    """A 7 x 7 cubic surface (4 x 4 Bezier patches) with a ripple, for multi-span sampling."""
    ctl = np.zeros((n, n, 3), np.float32)
    for u in range(n):
        for v in range(n):
            x, y = 4.0 * u / (n - 1) - 2.0, 4.0 * v / (n - 1) - 2.0
            ctl[u, v] = (x, y, 1.2 * np.sin(1.3 * x) * np.cos(1.1 * y))
    return ctl


WAVY_KNOTS = [0.0, 0.0, 0.0, 0.0, 1.0, 2.0, 3.0, 4.0, 4.0, 4.0, 4.0]


def _scene(gl, lit=True, turn=(-58.0, 0.0, 0.0)):
    gl.glClearColor(0.05, 0.05, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1.0, 1.0, -1.0, 1.0, 2.0, 30.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -9.5)
    gl.glRotatef(turn[0], 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    if lit:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.7, 0.7, 0.7, 1.0))
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 60.0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        gl.glEnable(gl.GL_AUTO_NORMAL)
        gl.glEnable(gl.GL_NORMALIZE)
    else:
        gl.glColor3f(0.9, 0.8, 0.3)


def rational_hill():
    """The hill as GL_MAP2_VERTEX_4, the middle control points weighted 2."""
    ctl = hill_points().astype(np.float64)
    w = np.ones((4, 4, 1))
    w[1:3, 1:3] = 2.0
    return np.ascontiguousarray(np.concatenate([ctl * w, w], -1), np.float32)


def surface(method="DOMAIN_DISTANCE", steps=(12, 12), tolerance=None, display="FILL", trim=None,
            wavy=False, lit=True, culling=False, rational=False):
    def draw(gl, glu):
        _scene(gl, lit)
        n = glu.gluNewNurbsRenderer()
        glu.gluNurbsProperty(n, glu.GLU_SAMPLING_METHOD, getattr(glu, f"GLU_{method}"))
        glu.gluNurbsProperty(n, glu.GLU_U_STEP, steps[0])
        glu.gluNurbsProperty(n, glu.GLU_V_STEP, steps[1])
        if tolerance is not None:
            name = "GLU_PARAMETRIC_TOLERANCE" if "PARAMETRIC" in method else "GLU_SAMPLING_TOLERANCE"
            glu.gluNurbsProperty(n, getattr(glu, name), tolerance)
        glu.gluNurbsProperty(n, glu.GLU_DISPLAY_MODE, getattr(glu, f"GLU_{display}"))
        if culling:
            glu.gluNurbsProperty(n, glu.GLU_CULLING, gl.GL_TRUE)
        glu.gluBeginSurface(n)
        if wavy:
            glu.gluNurbsSurface(n, WAVY_KNOTS, WAVY_KNOTS, wavy_points(), gl.GL_MAP2_VERTEX_3)
        elif rational:
            glu.gluNurbsSurface(n, KNOTS, KNOTS, rational_hill(), gl.GL_MAP2_VERTEX_4)
        else:
            glu.gluNurbsSurface(n, KNOTS, KNOTS, hill_points(), gl.GL_MAP2_VERTEX_3)
        if trim is not None:
            trim(glu, n)
        glu.gluEndSurface(n)
        glu.gluDeleteNurbsRenderer(n)
    return draw


def outer_edge(glu, n):
    """The Red Book's counter-clockwise outer trim loop round the whole domain."""
    glu.gluBeginTrim(n)
    glu.gluPwlCurve(n, [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]], glu.GLU_MAP1_TRIM_2)
    glu.gluEndTrim(n)


def red_book_trim(glu, n):
    """trim.c: the outer loop, then a clockwise hole of a piecewise-linear and a NURBS curve."""
    outer_edge(glu, n)
    glu.gluBeginTrim(n)
    glu.gluPwlCurve(n, [[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]], glu.GLU_MAP1_TRIM_2)
    glu.gluNurbsCurve(n, [0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0],
                      [[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]], glu.GLU_MAP1_TRIM_2)
    glu.gluEndTrim(n)


def disc_only(glu, n):
    """Keep only a round piece of the domain: one counter-clockwise circle."""
    a = np.linspace(0.0, 2 * np.pi, 41)
    glu.gluBeginTrim(n)
    glu.gluPwlCurve(n, np.stack([0.5 + 0.38 * np.cos(a), 0.5 + 0.38 * np.sin(a)], 1), glu.GLU_MAP1_TRIM_2)
    glu.gluEndTrim(n)


def two_holes(glu, n):
    """proesch's nurbs.py trims: the outer loop, a clockwise square PWL hole and a
    clockwise circular NURBS hole (a closed quartic through 16 points), made larger."""
    outer_edge(glu, n)
    glu.gluBeginTrim(n)
    glu.gluPwlCurve(n, [[0.2, 0.2], [0.2, 0.4], [0.4, 0.4], [0.4, 0.2], [0.2, 0.2]], glu.GLU_MAP1_TRIM_2)
    glu.gluEndTrim(n)
    a = [-2 * np.pi * k / 16 for k in range(16)]
    ring = [[0.62 + 0.2 * np.cos(x), 0.62 + 0.2 * np.sin(x)] for x in a]
    ring += ring[:3]
    glu.gluBeginTrim(n)
    glu.gluNurbsCurve(n, [k / (len(ring) + 3) for k in range(len(ring) + 4)], np.array(ring, np.float32),
                      glu.GLU_MAP1_TRIM_2)
    glu.gluEndTrim(n)


def curve(method="DOMAIN_DISTANCE", steps=40, rational=False):
    def draw(gl, glu):
        _scene(gl, lit=False, turn=(0.0, 0.0, 0.0))
        n = glu.gluNewNurbsRenderer()
        glu.gluNurbsProperty(n, glu.GLU_SAMPLING_METHOD, getattr(glu, f"GLU_{method}"))
        glu.gluNurbsProperty(n, glu.GLU_U_STEP, steps)
        glu.gluBeginCurve(n)
        if rational:
            # a quarter circle as a rational quadratic, four times round
            w = np.sqrt(0.5)
            pts = [[2, 0, 0, 1], [2 * w, 2 * w, 0, w], [0, 2, 0, 1], [-2 * w, 2 * w, 0, w], [-2, 0, 0, 1],
                   [-2 * w, -2 * w, 0, w], [0, -2, 0, 1], [2 * w, -2 * w, 0, w], [2, 0, 0, 1]]
            knots = [0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4]
            glu.gluNurbsCurve(n, knots, np.array(pts, np.float32), gl.GL_MAP1_VERTEX_4)
        else:
            pts = [[-2.5, -1.5, 0], [-1.5, 2.0, 0], [0.0, -2.0, 0], [1.5, 2.0, 0], [2.5, -1.5, 0]]
            glu.gluNurbsCurve(n, [0, 0, 0, 0, 0.5, 1, 1, 1, 1], np.array(pts, np.float32), gl.GL_MAP1_VERTEX_3)
        glu.gluEndCurve(n)
    return draw


def coloured_surface(textured=False, method="DOMAIN_DISTANCE"):
    """The hill with a bilinear colour map (GL_MAP2_COLOR_4), or a texture-coordinate
    map (GL_MAP2_TEXTURE_COORD_2) over a checker texture, unlit."""
    def draw(gl, glu):
        _scene(gl, lit=False)
        if textured:
            n_tex = 16
            y, x = np.mgrid[0:n_tex, 0:n_tex]
            img = np.zeros((n_tex, n_tex, 4), np.uint8)
            img[..., 0] = np.where((x // 4 + y // 4) % 2 == 0, 230, 40)
            img[..., 1] = 12 * y + 20
            img[..., 2] = 12 * x + 20
            img[..., 3] = 255
            tex = gl.glGenTextures(1)
            gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
            gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
            gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, n_tex, n_tex, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                            np.ascontiguousarray(img))
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
            gl.glEnable(gl.GL_TEXTURE_2D)
        n = glu.gluNewNurbsRenderer()
        glu.gluNurbsProperty(n, glu.GLU_SAMPLING_METHOD, getattr(glu, f"GLU_{method}"))
        glu.gluNurbsProperty(n, glu.GLU_U_STEP, 10)
        glu.gluNurbsProperty(n, glu.GLU_V_STEP, 10)
        glu.gluBeginSurface(n)
        glu.gluNurbsSurface(n, KNOTS, KNOTS, hill_points(), gl.GL_MAP2_VERTEX_3)
        if textured:
            st = np.array([[[0, 0], [0, 1]], [[1, 0], [1, 1]]], np.float32)
            glu.gluNurbsSurface(n, [0, 0, 1, 1], [0, 0, 1, 1], st, gl.GL_MAP2_TEXTURE_COORD_2)
        else:
            rgba = np.array([[[1, 0.2, 0.1, 1], [0.1, 1, 0.2, 1]], [[0.2, 0.1, 1, 1], [1, 1, 0.2, 1]]], np.float32)
            glu.gluNurbsSurface(n, [0, 0, 1, 1], [0, 0, 1, 1], rgba, gl.GL_MAP2_COLOR_4)
        glu.gluEndSurface(n)
    return draw
