"""Gallery figures for local illumination, shading, lights and fog (the course's lighting chapter)."""
from .. import glu
from . import Figure

SECTION_LIGHT = "Local illumination"
SECTION_SHADING = "Shading"
SECTION_LIGHTS = "OpenGL lights"
SECTION_FOG = "Fog"


def _perspective_camera(gl, aspect):
    glu.gluPerspective(30.0, aspect, 1.0, 50.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0, 0, 6, 0, 0, 0, 0, 1, 0)


def _panels(gl, n, camera=_perspective_camera):
    """Split the framebuffer into n side-by-side viewports; yields i after ``camera(gl, aspect)``
    has set up panel i's matrices (the projection matrix starts as the identity)."""
    _, _, width, height = gl.glGetIntegerv(gl.GL_VIEWPORT)
    w = width // n
    for i in range(n):
        gl.glViewport(i * w, 0, w, height)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadIdentity()
        camera(gl, w / height)
        yield i


def _begin(gl, clear=(0.08, 0.08, 0.1)):
    gl.glClearColor(*clear, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 2.0, 3.0, 0.0))


def _sphere(gl, radius=1.0, slices=48, stacks=32):
    """A GLU sphere with its poles turned from the z axis to the y axis."""
    gl.glPushMatrix()
    gl.glRotatef(-90.0, 1.0, 0.0, 0.0)
    glu.gluSphere(glu.gluNewQuadric(), radius, slices, stacks)
    gl.glPopMatrix()


def _material(gl, ambient, diffuse, specular, shininess):
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (*ambient, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (*diffuse, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (*specular, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, shininess)


def terms(gl):
    """Ambient alone, diffuse alone, specular alone, and their sum."""
    _begin(gl)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (1.0, 1.0, 1.0, 1.0))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    ka, kd, ks = (0.25, 0.1, 0.1), (0.8, 0.25, 0.2), (0.9, 0.9, 0.9)
    zero = (0.0, 0.0, 0.0)
    for i in _panels(gl, 4):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 2.0, 3.0, 0.0))
        a, d, s = [(ka, zero, zero), (zero, kd, zero), (zero, zero, ks), (ka, kd, ks)][i]
        _material(gl, a, d, s, 30.0)
        _sphere(gl)


def increasing_kd(gl):
    """Diffuse reflection: Kd from 0.2 to 1.0 with Ka = 0."""
    _begin(gl)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    for i in _panels(gl, 5):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 2.0, 3.0, 0.0))
        kd = 0.2 * (i + 1)
        _material(gl, (0.0, 0.0, 0.0), (kd, kd * 0.8, kd * 0.5), (0.0, 0.0, 0.0), 0.0)
        _sphere(gl)


def increasing_shininess(gl):
    """Specular exponent n = 2, 8, 32, 128: a larger n gives a smaller, sharper highlight."""
    _begin(gl)
    for i in _panels(gl, 4):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 2.0, 3.0, 0.0))
        _material(gl, (0.1, 0.1, 0.15), (0.2, 0.3, 0.7), (1.0, 1.0, 1.0), (2.0, 8.0, 32.0, 128.0)[i])
        _sphere(gl)


def flat_vs_gouraud(gl):
    """The same coarse sphere with flat shading (one colour per face) and Gouraud shading."""
    _begin(gl)
    for i in _panels(gl, 2):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 2.0, 3.0, 0.0))
        gl.glShadeModel(gl.GL_FLAT if i == 0 else gl.GL_SMOOTH)
        _material(gl, (0.15, 0.1, 0.05), (0.85, 0.55, 0.2), (0.8, 0.8, 0.8), 20.0)
        _sphere(gl, 1.2, 12, 8)
    gl.glShadeModel(gl.GL_SMOOTH)


def _floor(gl, n=48, size=6.0):
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 1.0, 0.0)
    step = size / n
    for i in range(n):
        for j in range(n):
            x, z = -size / 2 + i * step, -size / 2 + j * step
            gl.glVertex3f(x, -1.0, z)
            gl.glVertex3f(x, -1.0, z + step)
            gl.glVertex3f(x + step, -1.0, z + step)
            gl.glVertex3f(x + step, -1.0, z)
    gl.glEnd()


def light_types(gl):
    """A directional light (w = 0), a point light with attenuation and a spot light (cutoff 25°, exponent 10)."""
    _begin(gl)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
    for i in _panels(gl, 3):
        gl.glLoadIdentity()
        glu.gluLookAt(0, 4, 7, 0, -1, 0, 0, 1, 0)
        if i == 0:
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 1.0, 0.0))
            gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 180.0)
            gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, 0.0)
        elif i == 1:
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.5, 0.0, 1.0))
            gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, 0.6)
        else:
            gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, 0.0)
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 2.0, 0.0, 1.0))
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.0, -1.0, 0.0))
            gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 25.0)
            gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 10.0)
        _material(gl, (0.2, 0.2, 0.2), (0.9, 0.85, 0.7), (0.0, 0.0, 0.0), 0.0)
        _floor(gl)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 180.0)


def coloured_lights(gl):
    """Three coloured point lights (red, green, blue) on a white sphere: RGB adds per channel."""
    _begin(gl)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    next(_panels(gl, 1))
    for k, (pos, col) in enumerate([((-2.5, 1.5, 2.0, 1.0), (1.0, 0.1, 0.1)), ((2.5, 1.5, 2.0, 1.0), (0.1, 1.0, 0.1)),
                                    ((0.0, -2.5, 2.0, 1.0), (0.1, 0.2, 1.0))]):
        light = gl.GL_LIGHT0 + k
        gl.glEnable(light)
        gl.glLightfv(light, gl.GL_POSITION, pos)
        gl.glLightfv(light, gl.GL_DIFFUSE, (*col, 1.0))
        gl.glLightfv(light, gl.GL_SPECULAR, (*col, 1.0))
    _material(gl, (0.0, 0.0, 0.0), (0.9, 0.9, 0.9), (0.6, 0.6, 0.6), 40.0)
    _sphere(gl, 1.2)


def fog_modes(gl):
    """A row of spheres receding into fog: GL_LINEAR (start 4, end 14), GL_EXP and GL_EXP2 (density 0.12)."""
    grey = (0.6, 0.62, 0.65)
    _begin(gl, grey)
    gl.glEnable(gl.GL_FOG)
    gl.glFogfv(gl.GL_FOG_COLOR, (*grey, 1.0))
    for i in _panels(gl, 3):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 2.0, 3.0, 0.0))
        gl.glFogi(gl.GL_FOG_MODE, (gl.GL_LINEAR, gl.GL_EXP, gl.GL_EXP2)[i])
        gl.glFogf(gl.GL_FOG_START, 4.0)
        gl.glFogf(gl.GL_FOG_END, 14.0)
        gl.glFogf(gl.GL_FOG_DENSITY, 0.12)
        _material(gl, (0.2, 0.1, 0.1), (0.8, 0.3, 0.2), (0.3, 0.3, 0.3), 20.0)
        for k in range(6):
            gl.glPushMatrix()
            gl.glTranslatef(-0.9 + 0.45 * k, -0.3 + 0.1 * k, 1.0 - 2.5 * k)
            _sphere(gl, 0.45, 24, 16)
            gl.glPopMatrix()
    gl.glDisable(gl.GL_FOG)


FIGURES = [
    Figure("lighting_terms", SECTION_LIGHT, "Ambient alone, diffuse alone, specular alone, and their sum (Phong's model).", terms, 640, 160),
    Figure("lighting_kd", SECTION_LIGHT, "Increasing diffuse coefficient Kd = 0.2 … 1.0 with Ka = 0: Lambert's max(0, n·l).", increasing_kd, 640, 128),
    Figure("lighting_shininess", SECTION_LIGHT, "Increasing shininess n = 2, 8, 32, 128 in (n·h)^n: the highlight shrinks and sharpens.", increasing_shininess, 640, 160),
    Figure("shading_flat_gouraud", SECTION_SHADING, "A coarse sphere with flat shading (GL_FLAT, provoking vertex) and Gouraud shading (GL_SMOOTH).", flat_vs_gouraud, 480, 240),
    Figure("light_types", SECTION_LIGHTS, "Directional light (w = 0), point light with quadratic attenuation, spot light (cutoff 25°, exponent 10).", light_types, 720, 240),
    Figure("coloured_lights", SECTION_LIGHTS, "Three coloured point lights on a white sphere: the contributions add per RGB channel.", coloured_lights, 480, 240),
    Figure("fog_modes", SECTION_FOG, "Fog modes GL_LINEAR, GL_EXP and GL_EXP2 on spheres receding from the eye.", fog_modes, 720, 240),
]
