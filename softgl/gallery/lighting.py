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
    """A floor at y = -1 of n x n quads (GL lights per vertex, so a fine floor shows a light's
    shape), drawn from a vertex array."""
    import numpy as np
    step = size / n
    x, z = np.meshgrid(np.arange(n) * step - size / 2, np.arange(n) * step - size / 2, indexing="ij")
    corners = [(x, z), (x, z + step), (x + step, z + step), (x + step, z)]
    p_object = np.stack([np.stack([cx, np.full_like(cx, -1.0), cz], -1) for cx, cz in corners], 2)
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, np.ascontiguousarray(p_object.reshape(-1, 3), np.float32))
    gl.glDrawArrays(gl.GL_QUADS, 0, 4 * n * n)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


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
        _floor(gl, 96)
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
            gl.glTranslatef(-0.7 + 0.45 * k, -0.3 + 0.1 * k, 1.0 - 2.5 * k)
            _sphere(gl, 0.45, 24, 16)
            gl.glPopMatrix()
    gl.glDisable(gl.GL_FOG)


def emission(gl):
    """GL_EMISSION adds a constant colour after lighting: none, a warm glow on a lit sphere,
    and emission alone (LIGHT0 off, no ambient), which is a flat disc."""
    _begin(gl)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    for i in _panels(gl, 3):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 2.0, 3.0, 0.0))
        _material(gl, (0.3, 0.3, 0.35), (0.3, 0.35, 0.8), (0.8, 0.8, 0.8), 40.0)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, ((0.0, 0.0, 0.0), (0.55, 0.25, 0.0), (1.0, 0.75, 0.3))[i] + (1.0,))
        if i == 2:
            gl.glDisable(gl.GL_LIGHT0)
            gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
        _sphere(gl)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.0, 0.0, 0.0, 1.0))


def two_sided(gl):
    """A sphere opened by a clip plane, so its inside (back faces) shows: one-sided lighting
    lights the inside with the outside's normals; GL_LIGHT_MODEL_TWO_SIDE flips them and
    uses the GL_BACK material."""
    _begin(gl)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.1, 0.1, 0.1, 1.0))
    for i in _panels(gl, 2):
        gl.glLoadIdentity()
        glu.gluLookAt(0, 3.6, 4.8, 0, -0.2, 0, 0, 1, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-1.0, 2.0, 2.0, 0.0))
        gl.glClipPlane(gl.GL_CLIP_PLANE0, (0.0, -1.0, 0.0, 0.25))      # keep y <= 0.25
        gl.glEnable(gl.GL_CLIP_PLANE0)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, i)
        _material(gl, (0.2, 0.2, 0.3), (0.3, 0.4, 0.85), (0.6, 0.6, 0.6), 30.0)
        gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT, (0.3, 0.25, 0.05, 1.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.95, 0.75, 0.15, 1.0))
        gl.glMaterialfv(gl.GL_BACK, gl.GL_SPECULAR, (0.0, 0.0, 0.0, 1.0))
        _sphere(gl, 1.2)
        gl.glDisable(gl.GL_CLIP_PLANE0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 0)


def _bulb(gl, position):
    """A small emissive sphere where a point or spot light is."""
    gl.glPushMatrix()
    gl.glTranslatef(*position)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (1.0, 0.95, 0.7, 1.0))
    _sphere(gl, 0.07, 12, 8)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.0, 0.0, 0.0, 1.0))
    gl.glPopMatrix()


ATTENUATIONS = ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))


def attenuation(gl):
    """A point light 1 above a floor with attenuation factors (constant, linear, quadratic),
    all three 1 right under the light."""
    _begin(gl)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
    for i in _panels(gl, len(ATTENUATIONS)):
        gl.glLoadIdentity()
        glu.gluLookAt(0, 4, 7, 0, -1, 0, 0, 1, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 0.0, 0.0, 1.0))
        for pname, k in zip((gl.GL_CONSTANT_ATTENUATION, gl.GL_LINEAR_ATTENUATION, gl.GL_QUADRATIC_ATTENUATION),
                            ATTENUATIONS[i]):
            gl.glLightf(gl.GL_LIGHT0, pname, k)
        _material(gl, (0.2, 0.2, 0.2), (0.9, 0.85, 0.7), (0.0, 0.0, 0.0), 0.0)
        _floor(gl, 128)
        _bulb(gl, (0.0, 0.0, 0.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, 1.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, 0.0)


SPOT_EXPONENTS = (0.0, 8.0, 32.0, 128.0)


def spot_exponents(gl):
    """A spot light straight down onto a floor, cutoff 30°, spot exponent 0, 8, 32, 128."""
    _begin(gl)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
    for i in _panels(gl, len(SPOT_EXPONENTS)):
        gl.glLoadIdentity()
        glu.gluLookAt(0, 4, 5, 0, -1, 0, 0, 1, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.0, 1.5, 0.0, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.0, -1.0, 0.0))
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 30.0)
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, SPOT_EXPONENTS[i])
        _material(gl, (0.2, 0.2, 0.2), (0.9, 0.85, 0.7), (0.0, 0.0, 0.0), 0.0)
        _floor(gl, 160)
        _bulb(gl, (0.0, 1.5, 0.0))
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 180.0)
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 0.0)


FIGURES = [
    Figure("lighting_terms", SECTION_LIGHT, "Phong's model term by term on one sphere: ambient alone (Ka), diffuse "
           "alone (Kd max(0, n·l)), specular alone (Ks (n·h)^30), and their sum.", terms, 600, 150,
           labels=("ambient", "diffuse", "specular", "sum")),
    Figure("lighting_kd", SECTION_LIGHT, "Increasing diffuse coefficient Kd = 0.2 … 1.0 with Ka = 0: Lambert's "
           "max(0, n·l) scaled, the unlit side stays black.", increasing_kd, 600, 120,
           labels=tuple(f"Kd {0.2 * (i + 1):.1f}" for i in range(5))),
    Figure("lighting_shininess", SECTION_LIGHT, "Increasing shininess n = 2, 8, 32, 128 in (n·h)^n: the highlight "
           "shrinks and sharpens.", increasing_shininess, 600, 150,
           labels=("shininess 2", "shininess 8", "shininess 32", "shininess 128")),
    Figure("lighting_emission", SECTION_LIGHT, "GL_EMISSION is added after lighting and lights nothing else: no "
           "emission, a warm emission (0.55, 0.25, 0) on the lit sphere (its dark side glows), and emission "
           "(1, 0.75, 0.3) alone with the light off: a flat disc with no shading.", emission, 480, 160,
           labels=("no emission", "emission + light", "emission only")),
    Figure("shading_flat_gouraud", SECTION_SHADING, "A coarse sphere with flat shading (GL_FLAT: one colour per "
           "face, the provoking vertex's) and Gouraud shading (GL_SMOOTH: colours interpolated).",
           flat_vs_gouraud, 480, 240, labels=("GL_FLAT", "GL_SMOOTH")),
    Figure("lighting_two_sided", SECTION_SHADING, "A sphere opened by a clip plane shows its inside, the back faces. "
           "One-sided lighting lights them with the outside's normals, so the inside is shaded as if it faced away; "
           "GL_LIGHT_MODEL_TWO_SIDE flips their normals and uses the GL_BACK material (yellow).", two_sided,
           480, 240, labels=("TWO_SIDE off", "TWO_SIDE on")),
    Figure("light_types", SECTION_LIGHTS, "Directional light (w = 0: parallel rays, even on the floor), point light "
           "with quadratic attenuation (falls off with distance), spot light (cutoff 25°, exponent 10).",
           light_types, 720, 240, labels=("directional, w = 0", "point, quadratic 0.6", "spot, cutoff 25°")),
    Figure("light_attenuation", SECTION_LIGHTS, "A point light (the small bulb, 1 above the floor) attenuated by "
           "1 / (kc + kl·d + kq·d²), each factor 1 right under the light: constant only lights the floor to its "
           "edge (only n·l darkens it), linear fades it gradually (half as bright at d = 2), quadratic leaves a "
           "pool that falls off fast (a quarter at d = 2).",
           attenuation, 720, 240,
           labels=tuple(f"kc {c:g}, kl {l:g}, kq {q:g}" for c, l, q in ATTENUATIONS)),
    Figure("light_spot_exponent", SECTION_LIGHTS, "A spot light pointing down (cutoff 30°) with GL_SPOT_EXPONENT "
           "0, 8, 32, 128: the factor (cos angle)^exponent concentrates the light towards the axis and softens "
           "the cone's hard edge. The edge is ragged because GL lights per vertex: the floor is a 160 x 160 grid.", spot_exponents, 800, 200,
           labels=tuple(f"exponent {e:g}" for e in SPOT_EXPONENTS)),
    Figure("coloured_lights", SECTION_LIGHTS, "Three coloured point lights (red upper left, green upper right, blue "
           "below) on a white sphere: where two reach the same spot their contributions add per RGB channel, "
           "red + green to yellow-olive at the top, green + blue to cyan, red + blue to purple.",
           coloured_lights, 480, 240),
    Figure("fog_modes", SECTION_FOG, "Fog on spheres receding from the eye: GL_LINEAR (start 4, end 14) reaches "
           "the fog colour at the end, GL_EXP and GL_EXP2 (density 0.12) approach it exponentially, EXP2 staying "
           "clear longer near the eye.", fog_modes, 720, 240,
           labels=("GL_LINEAR 4 to 14", "GL_EXP density 0.12", "GL_EXP2 density 0.12")),
]
