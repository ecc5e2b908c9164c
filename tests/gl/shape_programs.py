"""GL programs drawing GLU's and GLUT's shapes, for tests/gl/test_shapes.py.

Each program is ``draw(gl, glu, glut)`` using only their glXxx / gluXxx / glutXxx calls
and GL_XXX names, so it runs unchanged on softgl, on Mesa (PyOpenGL + OSMesa, libGLU)
and on freeglut (tests/gl/freeglut_reference.py). ``GLUT`` and ``GLU`` map a program's
name to ``(draw, width, height)``.
"""
import numpy as np

try:
    from .programs import setup_3d
except ImportError:         # imported as a top-level module by freeglut_reference.py
    from programs import setup_3d

WIDTH, HEIGHT = 128, 96


def _view(gl, turn=(25.0, -35.0), distance=4.5, clear=(0.1, 0.1, 0.15)):
    setup_3d(gl, clear, distance=distance)
    gl.glRotatef(turn[0], 1, 0, 0)
    gl.glRotatef(turn[1], 0, 1, 0)


def _lights(gl, flat=False, cull=False):
    """One white light from the upper left front, a warm material with a highlight."""
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-2.0, 3.0, 4.0, 0.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_AMBIENT, (0.2, 0.15, 0.1, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.8, 0.55, 0.25, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (0.6, 0.6, 0.6, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 24.0)
    gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)
    if cull:
        gl.glEnable(gl.GL_CULL_FACE)


def _checker_texture(gl, n=64, cells=8):
    """A checker whose light squares ramp in red with s and in green with t, so that a
    texture turned or mirrored about the axis shows (a plain checker repeats itself)."""
    y, x = np.mgrid[0:n, 0:n]
    on = ((x * cells // n) + (y * cells // n)) % 2 == 0
    img = np.zeros((n, n, 4), np.uint8)
    img[..., 0] = np.where(on, 60 + 190 * x // (n - 1), 20)
    img[..., 1] = np.where(on, 60 + 190 * y // (n - 1), 40)
    img[..., 2] = np.where(on, 120, 200)
    img[..., 3] = 255
    img = np.ascontiguousarray(img)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, n, n, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glEnable(gl.GL_TEXTURE_2D)


# --- GLUT (freeglut is the reference) -----------------------------------------------

def _glut(call, flat=False, cull=False, textured=False, turn=(25.0, -35.0), distance=4.5, listed=False):
    def draw(gl, glu, glut):
        _view(gl, turn, distance)
        _lights(gl, flat, cull)
        if textured:
            _checker_texture(gl)
        if listed:
            # compiled once, drawn twice: the second a smaller copy to the side
            gl.glNewList(1, gl.GL_COMPILE)
            call(glut)
            gl.glEndList()
            gl.glCallList(1)
            gl.glTranslatef(1.2, 0.8, 0.0)
            gl.glScalef(0.4, 0.4, 0.4)
            gl.glCallList(1)
        else:
            call(glut)
    return draw


GLUT_SHAPES = {
    "teapot": (lambda g: g.glutSolidTeapot(1.0), lambda g: g.glutWireTeapot(1.0)),
    "teacup": (lambda g: g.glutSolidTeacup(1.5), lambda g: g.glutWireTeacup(1.5)),
    "teaspoon": (lambda g: g.glutSolidTeaspoon(3.0), lambda g: g.glutWireTeaspoon(3.0)),
    "sphere": (lambda g: g.glutSolidSphere(1.2, 16, 10), lambda g: g.glutWireSphere(1.2, 16, 10)),
    "cube": (lambda g: g.glutSolidCube(1.6), lambda g: g.glutWireCube(1.6)),
    "cone": (lambda g: g.glutSolidCone(1.0, 1.8, 14, 4), lambda g: g.glutWireCone(1.0, 1.8, 14, 4)),
    "torus": (lambda g: g.glutSolidTorus(0.35, 1.0, 10, 18), lambda g: g.glutWireTorus(0.35, 1.0, 10, 18)),
    "cylinder": (lambda g: g.glutSolidCylinder(0.8, 1.5, 12, 3), lambda g: g.glutWireCylinder(0.8, 1.5, 12, 3)),
    "tetrahedron": (lambda g: g.glutSolidTetrahedron(), lambda g: g.glutWireTetrahedron()),
    "octahedron": (lambda g: g.glutSolidOctahedron(), lambda g: g.glutWireOctahedron()),
    "dodecahedron": (lambda g: g.glutSolidDodecahedron(), lambda g: g.glutWireDodecahedron()),
    "icosahedron": (lambda g: g.glutSolidIcosahedron(), lambda g: g.glutWireIcosahedron()),
    "rhombic_dodecahedron": (lambda g: g.glutSolidRhombicDodecahedron(), lambda g: g.glutWireRhombicDodecahedron()),
    "sierpinski_sponge": (lambda g: g.glutSolidSierpinskiSponge(3, (0.0, 0.0, 0.0), 1.5),
                          lambda g: g.glutWireSierpinskiSponge(2, (0.0, 0.0, 0.0), 1.5)),
}
_FAR = {"dodecahedron": 7.0, "sierpinski_sponge": 4.0}

GLUT = {}
for _name, (_solid, _wire) in GLUT_SHAPES.items():
    _d = _FAR.get(_name, 4.5)
    GLUT[f"{_name}_lit"] = (_glut(_solid, distance=_d), WIDTH, HEIGHT)
    GLUT[f"{_name}_flat"] = (_glut(_solid, flat=True, distance=_d), WIDTH, HEIGHT)
    # wire frames at 1.5 times the size: the lines cover a smaller share of the picture,
    # so the few pixels where two line rasterizers differ do not swamp the count
    GLUT[f"{_name}_wire"] = (_glut(_wire, distance=_d), WIDTH * 3 // 2, HEIGHT * 3 // 2)
GLUT["teapot_culled"] = (_glut(GLUT_SHAPES["teapot"][0], cull=True), WIDTH, HEIGHT)
GLUT["teapot_textured"] = (_glut(GLUT_SHAPES["teapot"][0], textured=True), WIDTH, HEIGHT)
GLUT["teapot_from_below"] = (_glut(GLUT_SHAPES["teapot"][0], turn=(-40.0, 120.0)), WIDTH, HEIGHT)
GLUT["teapot_display_list"] = (_glut(GLUT_SHAPES["teapot"][0], listed=True), WIDTH, HEIGHT)
GLUT["torus_display_list"] = (_glut(GLUT_SHAPES["torus"][0], flat=True, listed=True), WIDTH, HEIGHT)


# --- GLU (Mesa's libGLU is the reference) -------------------------------------------

def _glu(shape, style="FILL", normals="SMOOTH", inside=False, textured=False, flat=False,
         turn=(-60.0, 20.0), then=None):
    def draw(gl, glu, glut):
        _view(gl, turn)
        _lights(gl, flat)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
        if textured:
            _checker_texture(gl)
        q = glu.gluNewQuadric()
        glu.gluQuadricDrawStyle(q, getattr(glu, f"GLU_{style}"))
        glu.gluQuadricNormals(q, getattr(glu, f"GLU_{normals}"))
        glu.gluQuadricOrientation(q, glu.GLU_INSIDE if inside else glu.GLU_OUTSIDE)
        glu.gluQuadricTexture(q, bool(textured))
        if style == "POINT":
            gl.glPointSize(2.0)
        shape(gl, glu, q)
        glu.gluDeleteQuadric(q)
        if then is not None:
            then(gl)
    return draw


def _quad_with_current_attributes(gl):
    """A quad sending no normal or texture coordinate: it shows the ones GLU left current."""
    gl.glBegin(gl.GL_QUADS)
    for x, z in ((0.6, 0.0), (1.9, 0.0), (1.9, 1.3), (0.6, 1.3)):
        gl.glVertex3f(x, -1.4, z)
    gl.glEnd()


def _sphere_in_a_list(gl, glu, q):
    """gluSphere compiled into a display list and called twice."""
    gl.glNewList(2, gl.GL_COMPILE)
    glu.gluSphere(q, 0.9, 14, 9)
    gl.glEndList()
    gl.glCallList(2)
    gl.glTranslatef(-1.3, 0.6, 0.0)
    gl.glCallList(2)


GLU_SHAPES = {
    "sphere": lambda gl, glu, q: glu.gluSphere(q, 1.3, 18, 12),
    "cylinder": lambda gl, glu, q: glu.gluCylinder(q, 1.0, 0.5, 1.6, 16, 3),
    "disk": lambda gl, glu, q: glu.gluDisk(q, 0.4, 1.4, 16, 3),
    "full_disk": lambda gl, glu, q: glu.gluDisk(q, 0.0, 1.4, 16, 3),
    "partial_disk": lambda gl, glu, q: glu.gluPartialDisk(q, 0.3, 1.4, 12, 2, 30.0, 220.0),
}

GLU = {}
for _name, _shape in GLU_SHAPES.items():
    GLU[f"{_name}_smooth"] = (_glu(_shape), WIDTH, HEIGHT)
    GLU[f"{_name}_flat_normals"] = (_glu(_shape, normals="FLAT", flat=True), WIDTH, HEIGHT)
    GLU[f"{_name}_textured"] = (_glu(_shape, textured=True), WIDTH, HEIGHT)
    GLU[f"{_name}_inside"] = (_glu(_shape, inside=True, textured=True), WIDTH, HEIGHT)
    GLU[f"{_name}_line"] = (_glu(_shape, style="LINE"), WIDTH, HEIGHT)
    GLU[f"{_name}_silhouette"] = (_glu(_shape, style="SILHOUETTE"), WIDTH, HEIGHT)
    GLU[f"{_name}_point"] = (_glu(_shape, style="POINT"), WIDTH, HEIGHT)
    GLU[f"{_name}_no_normals"] = (_glu(_shape, normals="NONE"), WIDTH, HEIGHT)
GLU["sphere_display_list"] = (_glu(_sphere_in_a_list, flat=True), WIDTH, HEIGHT)
GLU["sphere_leaves_normal_and_texcoord"] = (_glu(GLU_SHAPES["sphere"], textured=True,
                                                 then=_quad_with_current_attributes), WIDTH, HEIGHT)
GLU["cylinder_leaves_normal"] = (_glu(GLU_SHAPES["cylinder"], normals="FLAT", then=_quad_with_current_attributes),
                                 WIDTH, HEIGHT)
# GL_FLAT shading of smooth GLU normals shows each primitive's provoking vertex
GLU["sphere_smooth_normals_flat_shading"] = (_glu(GLU_SHAPES["sphere"], flat=True), WIDTH, HEIGHT)
GLU["sphere_inside_flat_normals"] = (_glu(GLU_SHAPES["sphere"], normals="FLAT", inside=True, flat=True), WIDTH, HEIGHT)
GLU["cylinder_inside_flat_normals"] = (_glu(GLU_SHAPES["cylinder"], normals="FLAT", inside=True, flat=True),
                                       WIDTH, HEIGHT)
GLU["partial_disk_negative_sweep"] = (_glu(lambda gl, glu, q: glu.gluPartialDisk(q, 0.0, 1.4, 10, 3, 200.0, -135.0),
                                           textured=True, flat=True), WIDTH, HEIGHT)
