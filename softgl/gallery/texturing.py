"""Gallery figures for the course's texturing chapter: wrap modes, filters and mipmaps, the
texture environment, blending, multitexturing, environment mapping and DOT3 bump mapping."""
import math

import numpy as np

from .. import glu
from . import Figure
from .lighting import _panels

SECTION_TEXTURES = "Texture mapping"
SECTION_ADVANCED = "Advanced texturing"


def _checker(n=64, cells=8, a=(235, 235, 225), b=(40, 70, 160)):
    y, x = np.mgrid[0:n, 0:n]
    on = ((x * cells // n) + (y * cells // n)) % 2 == 0
    img = np.where(on[..., None], np.array(a), np.array(b))
    return np.ascontiguousarray(np.concatenate([img, np.full((n, n, 1), 255)], -1).astype(np.uint8))


def _smiley(n=16):
    """A small picture whose orientation and edges show what wrapping does."""
    y, x = (np.mgrid[0:n, 0:n] + 0.5) / n * 2 - 1
    img = np.zeros((n, n, 4), np.uint8)
    img[...] = (250, 200, 40, 255)
    img[np.hypot(x + 0.35, y - 0.3) < 0.15] = (30, 30, 30, 255)
    img[np.hypot(x - 0.35, y - 0.3) < 0.15] = (30, 30, 30, 255)
    mouth = (np.abs(np.hypot(x, y + 0.1) - 0.5) < 0.1) & (y < -0.2)
    img[mouth] = (200, 40, 40, 255)
    img[0, :] = img[:, 0] = (40, 120, 220, 255)       # bottom and left edges in blue
    return img


def _texture(gl, img, min_filter, mag_filter, wrap=None, mipmaps=False):
    t = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, t)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    if mipmaps:
        glu.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGBA, img.shape[1], img.shape[0], gl.GL_RGBA,
                              gl.GL_UNSIGNED_BYTE, img)
    else:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, img.shape[1], img.shape[0], 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, img)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, mag_filter)
    if wrap is not None:
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, wrap)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, wrap)
    return t


def _ortho_camera(gl, aspect):
    gl.glOrtho(-aspect, aspect, -1, 1, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _flat_panels(gl, n, clear=(0.12, 0.12, 0.14)):
    """Clear, then n side-by-side viewports with a unit orthographic camera; yields i."""
    gl.glClearColor(*clear, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    yield from _panels(gl, n, _ortho_camera)


def _quad(gl, size=0.85, uv=(0.0, 0.0, 1.0, 1.0)):
    u0, v0, u1, v1 = uv
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0, 0, 1)
    gl.glTexCoord2f(u0, v0); gl.glVertex2f(-size, -size)
    gl.glTexCoord2f(u1, v0); gl.glVertex2f(size, -size)
    gl.glTexCoord2f(u1, v1); gl.glVertex2f(size, size)
    gl.glTexCoord2f(u0, v1); gl.glVertex2f(-size, size)
    gl.glEnd()


def wrap_modes(gl):
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    modes = [gl.GL_REPEAT, gl.GL_MIRRORED_REPEAT, gl.GL_CLAMP_TO_EDGE, gl.GL_CLAMP_TO_BORDER]
    for i in _flat_panels(gl, 4):
        _texture(gl, _smiley(), gl.GL_NEAREST, gl.GL_NEAREST, modes[i])
        gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.9, 0.2, 0.6, 1.0))
        _quad(gl, uv=(-1.0, -1.0, 2.0, 2.0))


def magnification(gl):
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    for i in _flat_panels(gl, 2):
        f = (gl.GL_NEAREST, gl.GL_LINEAR)[i]
        _texture(gl, _smiley(8), f, f, gl.GL_CLAMP_TO_EDGE)
        _quad(gl, 0.9)


def _floor(gl, aspect, look_y=0.7):
    """A 40 x 100 floor receding from an eye 1 above it, looking at height ``look_y`` 5 ahead
    (below 1 to see more floor than sky)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    glu.gluPerspective(40.0, aspect, 0.5, 200.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    glu.gluLookAt(0, 1.0, 0, 0, look_y, -5, 0, 1, 0)
    gl.glBegin(gl.GL_QUADS)
    gl.glTexCoord2f(0, 0); gl.glVertex3f(-20, 0, 0)
    gl.glTexCoord2f(40, 0); gl.glVertex3f(20, 0, 0)
    gl.glTexCoord2f(40, 100); gl.glVertex3f(20, 0, -100)
    gl.glTexCoord2f(0, 100); gl.glVertex3f(-20, 0, -100)
    gl.glEnd()


def mipmapping(gl):
    gl.glClearColor(0.55, 0.7, 0.9, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    _, _, width, height = gl.glGetIntegerv(gl.GL_VIEWPORT)
    w = width // 3
    filters = [(gl.GL_NEAREST, False), (gl.GL_NEAREST_MIPMAP_NEAREST, True), (gl.GL_LINEAR_MIPMAP_LINEAR, True)]
    for i, (f, mip) in enumerate(filters):
        gl.glViewport(i * w, 0, w, height)
        _texture(gl, _checker(64, 2), f, gl.GL_LINEAR, mipmaps=mip)
        _floor(gl, w / height)


def _lit_sphere_panels(gl, n):
    """n side-by-side lit panels with the lighting chapter's camera; yields (i, quadric)."""
    gl.glClearColor(0.1, 0.1, 0.12, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    quad = glu.gluNewQuadric()
    glu.gluQuadricTexture(quad, True)
    for i in _panels(gl, n):
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 2.0, 3.0, 0.0))
        yield i, quad


def _sphere(gl, quad, radius=1.25):
    gl.glPushMatrix()
    gl.glRotatef(-70.0, 1.0, 0.0, 0.0)
    glu.gluSphere(quad, radius, 48, 32)
    gl.glPopMatrix()


def _window_texture(n=64):
    """A stained-glass window: coloured panes with alpha, an opaque frame."""
    y, x = np.mgrid[0:n, 0:n]
    img = np.zeros((n, n, 4), np.uint8)
    img[...] = np.where(((x // 16) + (y // 16))[..., None] % 2 == 0, [220, 60, 60, 110], [60, 90, 220, 150])
    frame = (x % 16 < 2) | (y % 16 < 2) | (x > n - 3) | (y > n - 3)
    img[frame] = (30, 25, 20, 255)
    return np.ascontiguousarray(img)


def texture_environment(gl):
    gl.glEnable(gl.GL_TEXTURE_2D)
    modes = [gl.GL_DECAL, gl.GL_MODULATE, gl.GL_BLEND]
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.5, 0.2, 1.0))
    for i, quad in _lit_sphere_panels(gl, 3):
        _texture(gl, _window_texture(), gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR, mipmaps=True)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, modes[i])
        gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.1, 0.9, 0.3, 1.0))
        _sphere(gl, quad)


def alpha_blending(gl):
    gl.glClearColor(0.9, 0.9, 0.85, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, 2, 0, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    # text-like stripes behind, to see through the panes
    gl.glColor3f(0.2, 0.2, 0.2)
    for k in range(9):
        gl.glRectf(0.05, 0.08 + 0.1 * k, 1.95, 0.1 + 0.1 * k)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    for (x, y), c in zip(((0.15, 0.15), (0.4, 0.35), (0.65, 0.15)), ((1, 0, 0, 0.5), (0, 0.7, 0, 0.5), (0, 0, 1, 0.5))):
        gl.glColor4f(*c)
        gl.glRectf(x, y, x + 0.45, y + 0.5)
    gl.glEnable(gl.GL_TEXTURE_2D)
    _texture(gl, _window_texture(), gl.GL_LINEAR, gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glBegin(gl.GL_QUADS)
    for s, t, x, y in ((0, 0, 1.2, 0.1), (1, 0, 1.9, 0.1), (1, 1, 1.9, 0.9), (0, 1, 1.2, 0.9)):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()


def _light_map(n=32):
    """Soft spots of light, as a luminance image in RGBA."""
    y, x = (np.mgrid[0:n, 0:n] + 0.5) / n
    v = 0.25 + 0.9 * np.exp(-((x - 0.3) ** 2 + (y - 0.65) ** 2) / 0.03) + 0.7 * np.exp(-((x - 0.75) ** 2 + (y - 0.3) ** 2) / 0.02)
    v = np.clip(v, 0, 1) * 255
    return np.ascontiguousarray(np.stack([v, v * 0.95, v * 0.8, np.full_like(v, 255)], -1).astype(np.uint8))


def multitexture(gl):
    images = [_checker(64, 8, a=(200, 170, 130), b=(150, 90, 60)), _light_map()]
    for i in _flat_panels(gl, 3):
        units = [[0], [1], [0, 1]][i]
        for u in range(2):
            gl.glActiveTexture(gl.GL_TEXTURE0 + u)
            gl.glDisable(gl.GL_TEXTURE_2D)
        for k, u in enumerate(units):
            gl.glActiveTexture(gl.GL_TEXTURE0 + k)
            gl.glEnable(gl.GL_TEXTURE_2D)
            _texture(gl, images[u], gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR, mipmaps=True)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glColor3f(1, 1, 1)
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            for k in range(len(units)):
                gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + k, s, t)
            gl.glVertex2f(-0.9 + 1.8 * s, -0.9 + 1.8 * t)
        gl.glEnd()
    gl.glActiveTexture(gl.GL_TEXTURE0)


def _sky(n=64):
    """An environment: sky gradient above, warm ground below, a sun."""
    y, x = (np.mgrid[0:n, 0:n] + 0.5) / n * 2 - 1
    sky = np.stack([90 + 60 * (1 - y), 140 + 50 * (1 - y), np.full_like(y, 235)], -1)
    ground = np.stack([120 + 40 * np.abs(x), 90 + 20 * np.abs(x), 60 + 0 * x], -1)
    img = np.where((y > 0)[..., None], sky, ground)
    sun = np.hypot(x - 0.4, y - 0.45) < 0.12
    img[sun] = (255, 250, 210)
    return np.ascontiguousarray(np.concatenate([img, np.full((n, n, 1), 255)], -1).clip(0, 255).astype(np.uint8))


def _cube_face_images(n=32):
    """Six faces of a room: walls with windows, a floor and a ceiling."""
    faces = []
    y, x = (np.mgrid[0:n, 0:n] + 0.5) / n
    for k, base in enumerate([(200, 120, 100), (100, 160, 200), (240, 240, 230), (90, 70, 50), (150, 190, 120), (200, 180, 90)]):
        img = np.empty((n, n, 4))
        img[..., :3] = base
        img[..., 3] = 255
        if k not in (2, 3):
            window = (np.abs(x - 0.5) < 0.2) & (np.abs(y - 0.55) < 0.25)
            img[window, :3] = (250, 250, 255)
        else:
            img[((x * 8).astype(int) + (y * 8).astype(int)) % 2 == 0, :3] *= 0.8
        faces.append(np.ascontiguousarray(img.astype(np.uint8)))
    return faces


def environment_mapping(gl):
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
    for i, quad in _lit_sphere_panels(gl, 2):
        if i == 0:
            gl.glEnable(gl.GL_TEXTURE_2D)
            _texture(gl, _sky(), gl.GL_LINEAR, gl.GL_LINEAR)
            for coord in (gl.GL_S, gl.GL_T):
                gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
            gens = (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T)
        else:
            gl.glDisable(gl.GL_TEXTURE_2D)
            gl.glEnable(gl.GL_TEXTURE_CUBE_MAP)
            gl.glBindTexture(gl.GL_TEXTURE_CUBE_MAP, gl.glGenTextures(1))
            for k, img in enumerate(_cube_face_images()):
                gl.glTexImage2D(gl.GL_TEXTURE_CUBE_MAP_POSITIVE_X + k, 0, gl.GL_RGBA, img.shape[1], img.shape[0], 0,
                                gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
            gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
            for wrap in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T):
                gl.glTexParameteri(gl.GL_TEXTURE_CUBE_MAP, wrap, gl.GL_CLAMP_TO_EDGE)
            for coord in (gl.GL_S, gl.GL_T, gl.GL_R):
                gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_REFLECTION_MAP)
            gens = (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R)
        for g in gens:
            gl.glEnable(g)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        _sphere(gl, quad)
        for g in gens:
            gl.glDisable(g)


def _normal_map(n=64):
    """Normals of a field of rounded bumps, encoded as RGB = (n + 1) / 2."""
    y, x = (np.mgrid[0:n, 0:n] + 0.5) / n * 4
    fx, fy = x - np.floor(x) - 0.5, y - np.floor(y) - 0.5
    r = np.hypot(fx, fy)
    h = np.where(r < 0.4, np.sqrt(np.maximum(0.16 - r * r, 0)), 0)
    dhdx = np.where(r < 0.4, -fx / np.maximum(h, 0.05), 0)
    dhdy = np.where(r < 0.4, -fy / np.maximum(h, 0.05), 0)
    nrm = np.stack([-dhdx * 0.5, -dhdy * 0.5, np.ones_like(h)], -1)
    nrm /= np.linalg.norm(nrm, axis=-1, keepdims=True)
    rgb = (nrm + 1) * 0.5 * 255
    return np.ascontiguousarray(np.concatenate([rgb, np.full((n, n, 1), 255)], -1).astype(np.uint8))


def bump_mapping(gl):
    """DOT3: unit 0 takes N . L per texel from a normal map and the light direction sent as
    the primary colour; unit 1 modulates with the base texture."""
    base = _checker(64, 4, a=(230, 200, 160), b=(200, 150, 110))
    for i in _flat_panels(gl, 3):
        lx, ly = math.cos(2.2 + 1.1 * i), math.sin(2.2 + 1.1 * i)
        light = np.array([lx * 0.8, ly * 0.8, 0.6])
        light /= np.linalg.norm(light)
        gl.glActiveTexture(gl.GL_TEXTURE0)
        gl.glEnable(gl.GL_TEXTURE_2D)
        _texture(gl, _normal_map(), gl.GL_LINEAR, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, gl.GL_DOT3_RGB)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_RGB, gl.GL_TEXTURE)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE1_RGB, gl.GL_PRIMARY_COLOR)
        gl.glActiveTexture(gl.GL_TEXTURE1)
        gl.glEnable(gl.GL_TEXTURE_2D)
        _texture(gl, base, gl.GL_LINEAR, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glColor3f(*((light + 1) * 0.5))           # the light direction, encoded like the normals
        gl.glBegin(gl.GL_QUADS)
        for s, t in ((0, 0), (1, 0), (1, 1), (0, 1)):
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0, s, t)
            gl.glMultiTexCoord2f(gl.GL_TEXTURE1, s, t)
            gl.glVertex2f(-0.9 + 1.8 * s, -0.9 + 1.8 * t)
        gl.glEnd()
        gl.glDisable(gl.GL_TEXTURE_2D)
        gl.glActiveTexture(gl.GL_TEXTURE0)


def texture_environment_more(gl):
    """GL_REPLACE, GL_ADD and GL_COMBINE (GL_INTERPOLATE) on the lit orange sphere."""
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.5, 0.2, 1.0))
    for i, quad in _lit_sphere_panels(gl, 3):
        _texture(gl, _window_texture(), gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR, mipmaps=True)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, (gl.GL_REPLACE, gl.GL_ADD, gl.GL_COMBINE)[i])
        if i == 2:
            # C = Ct * Cf + C_env * (1 - Cf): the texture where the sphere is lit, the
            # environment colour where it is in shade
            gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.1, 0.9, 0.3, 1.0))
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, gl.GL_INTERPOLATE)
            for k, source in enumerate((gl.GL_TEXTURE, gl.GL_CONSTANT, gl.GL_PRIMARY_COLOR)):
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_RGB + k, source)
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND0_RGB + k, gl.GL_SRC_COLOR)
        _sphere(gl, quad)


def _turned_sphere(gl, x, tilt, radius=0.62):
    gl.glPushMatrix()
    gl.glTranslatef(x, 0.0, 0.0)
    gl.glRotatef(tilt, 0.0, 0.0, 1.0)
    glu.gluSphere(glu.gluNewQuadric(), radius, 48, 32)
    gl.glPopMatrix()


TEXGEN_MODES = ("GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP")


def texgen(gl):
    """glTexGen on two lit spheres, the right one turned 45° about the view axis: object-linear
    coordinates turn with it, eye-linear ones stay put on the screen, sphere-map ones come
    from the reflected view direction, so both look the same."""
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    gl.glEnable(gl.GL_TEXTURE_2D)
    planes = ((2.0, 0.0, 0.0, 0.5), (0.0, 2.0, 0.0, 0.5))
    for i, _ in _lit_sphere_panels(gl, 3):
        mode = getattr(gl, TEXGEN_MODES[i])
        if i < 2:
            _texture(gl, _checker(64, 2, b=(200, 60, 40)), gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR, mipmaps=True)
        else:
            _texture(gl, _sky(), gl.GL_LINEAR, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glPushMatrix()
        gl.glLoadIdentity()             # eye planes given in eye space: fixed to the screen
        for coord, gen, plane in zip((gl.GL_S, gl.GL_T), (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T), planes):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, mode)
            gl.glTexGenfv(coord, gl.GL_OBJECT_PLANE, plane)
            gl.glTexGenfv(coord, gl.GL_EYE_PLANE, plane)
            gl.glEnable(gen)
        gl.glPopMatrix()
        _turned_sphere(gl, -0.72, 0.0)
        _turned_sphere(gl, 0.72, 45.0)
        gl.glDisable(gl.GL_TEXTURE_GEN_S)
        gl.glDisable(gl.GL_TEXTURE_GEN_T)


def _box(gl, x0, y0, z0, x1, y1, z1):
    """An axis-aligned box from quads with outward normals, counter-clockwise from outside."""
    faces = (((1, 0, 0), [(x1, y0, z1), (x1, y0, z0), (x1, y1, z0), (x1, y1, z1)]),
             ((-1, 0, 0), [(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)]),
             ((0, 1, 0), [(x0, y1, z1), (x1, y1, z1), (x1, y1, z0), (x0, y1, z0)]),
             ((0, -1, 0), [(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)]),
             ((0, 0, 1), [(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)]),
             ((0, 0, -1), [(x1, y0, z0), (x0, y0, z0), (x0, y1, z0), (x1, y1, z0)]))
    gl.glBegin(gl.GL_QUADS)
    for n, corners in faces:
        gl.glNormal3f(*n)
        for c in corners:
            gl.glVertex3f(*c)
    gl.glEnd()


def _ground(gl, y=-1.0, size=4.0, n=32):
    gl.glBegin(gl.GL_QUADS)
    gl.glNormal3f(0.0, 1.0, 0.0)
    step = 2 * size / n
    for i in range(n):
        for j in range(n):
            x, z = -size + i * step, -size + j * step
            for dx, dz in ((0, 0), (0, step), (step, step), (step, 0)):
                gl.glVertex3f(x + dx, y, z + dz)
    gl.glEnd()


PROJECTOR = (-1.0, 4.5, 2.5)


def _floor_box_sphere(gl):
    """The projector's and the shadow map's scene: the ground, a box and a sphere on it."""
    _ground(gl)
    _box(gl, 0.2, -1.0, -1.2, 1.4, 0.4, 0.0)
    gl.glPushMatrix()
    gl.glTranslatef(-0.7, -0.3, 0.4)
    _sphere(gl, glu.gluNewQuadric(), 0.7)
    gl.glPopMatrix()


def projective_texture(gl):
    """A slide projector: GL_EYE_LINEAR texgen with the identity planes given under the
    camera's view, so (s, t, r, q) start as world coordinates, then a texture matrix
    bias . projector projection . projector view; GL divides s and t by q per fragment."""
    gl.glClearColor(0.1, 0.1, 0.12, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.3, 0.3, 0.3, 1.0))
    for _ in _panels(gl, 1):
        gl.glLoadIdentity()
        glu.gluLookAt(1.5, 2.5, 6.0, 0, -0.3, 0, 0, 1, 0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 2.0, 1.5, 0.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.6, 0.6, 0.6, 1.0))
        gl.glEnable(gl.GL_TEXTURE_2D)
        _texture(gl, _smiley(64), gl.GL_LINEAR, gl.GL_LINEAR, gl.GL_CLAMP_TO_BORDER)
        gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.45, 0.45, 0.5, 1.0))
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gens = (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R, gl.GL_TEXTURE_GEN_Q)
        for coord, gen, plane in zip((gl.GL_S, gl.GL_T, gl.GL_R, gl.GL_Q), gens, np.eye(4)):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
            gl.glTexGenfv(coord, gl.GL_EYE_PLANE, tuple(plane))
            gl.glEnable(gen)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadIdentity()
        gl.glTranslatef(0.5, 0.5, 0.0)
        gl.glScalef(0.5, 0.5, 1.0)
        glu.gluPerspective(34.0, 1.0, 1.0, 20.0)
        glu.gluLookAt(*PROJECTOR, 0.0, -1.0, 0.0, 0, 1, 0)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.9, 0.9, 0.9, 1.0))
        _floor_box_sphere(gl)
        for gen in gens:
            gl.glDisable(gen)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadIdentity()
        gl.glMatrixMode(gl.GL_MODELVIEW)


SHADOW_LIGHT = (-1.5, 4.5, 2.0)
SHADOW_MAP = 256


def _light_view(gl):
    glu.gluPerspective(50.0, 1.0, 3.0, 9.0)
    glu.gluLookAt(*SHADOW_LIGHT, 0.0, -1.0, 0.0, 0, 1, 0)


def _depth_map(gl):
    """The scene's depths from the light into a GL_DEPTH_COMPONENT texture through a
    framebuffer object (no colour: glDrawBuffer(GL_NONE)); returns the texture."""
    depth = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, depth)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT24, SHADOW_MAP, SHADOW_MAP, 0, gl.GL_DEPTH_COMPONENT,
                    gl.GL_FLOAT, None)
    for pname, value in ((gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR), (gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR),
                         (gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE), (gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_EDGE)):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, value)
    fbo = gl.glGenFramebuffers(1)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, fbo)
    gl.glFramebufferTexture2D(gl.GL_FRAMEBUFFER, gl.GL_DEPTH_ATTACHMENT, gl.GL_TEXTURE_2D, depth, 0)
    gl.glDrawBuffer(gl.GL_NONE)
    gl.glReadBuffer(gl.GL_NONE)
    viewport = gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.glViewport(0, 0, SHADOW_MAP, SHADOW_MAP)
    gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)          # against shadow acne: the map a little behind
    gl.glPolygonOffset(4.0, 8.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    _light_view(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    _floor_box_sphere(gl)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glBindFramebuffer(gl.GL_FRAMEBUFFER, 0)
    gl.glDeleteFramebuffers(1, [fbo])
    gl.glViewport(*viewport)
    return depth


def shadow_mapping(gl):
    """Fixed-function shadow mapping (ARB_depth_texture, ARB_shadow): the depth map, then the
    scene in two passes, ambient everywhere and the light where a fragment's depth from the
    light passes GL_COMPARE_R_TO_TEXTURE (the result in alpha, kept by the alpha test)."""
    gl.glClearColor(0.1, 0.1, 0.12, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    depth = _depth_map(gl)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE, (0.85, 0.8, 0.7, 1.0))
    for i in _panels(gl, 2):
        gl.glLoadIdentity()
        glu.gluLookAt(1.5, 2.5, 6.0, 0, -0.3, 0, 0, 1, 0)
        gl.glBindTexture(gl.GL_TEXTURE_2D, depth)
        if i == 0:                                  # the depths themselves, as luminance
            gl.glDisable(gl.GL_LIGHTING)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_MODE, gl.GL_NONE)
            gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_DEPTH_TEXTURE_MODE, gl.GL_LUMINANCE)
            gl.glMatrixMode(gl.GL_PROJECTION)
            gl.glLoadIdentity()
            gl.glOrtho(0, 1, 0, 1, -1, 1)
            gl.glMatrixMode(gl.GL_MODELVIEW)
            gl.glLoadIdentity()
            gl.glEnable(gl.GL_TEXTURE_2D)
            gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
            gl.glBegin(gl.GL_QUADS)
            for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
                gl.glTexCoord2f(x, y)
                gl.glVertex2f(0.1 + 0.8 * x, 0.05 + 0.9 * y)
            gl.glEnd()
            gl.glDisable(gl.GL_TEXTURE_2D)
            gl.glEnable(gl.GL_LIGHTING)
            continue
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (*SHADOW_LIGHT, 1.0))
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.25, 0.25, 0.3, 1.0))   # pass 1: ambient only
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.0, 0.0, 0.0, 1.0))
        _floor_box_sphere(gl)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (0.9, 0.9, 0.85, 1.0))   # pass 2: lit where not shadowed
        gens = (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R, gl.GL_TEXTURE_GEN_Q)
        for coord, gen, plane in zip((gl.GL_S, gl.GL_T, gl.GL_R, gl.GL_Q), gens, np.eye(4)):
            gl.glTexGeni(coord, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
            gl.glTexGenfv(coord, gl.GL_EYE_PLANE, tuple(plane))      # world coordinates, given under the camera
            gl.glEnable(gen)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadIdentity()
        gl.glTranslatef(0.5, 0.5, 0.5)
        gl.glScalef(0.5, 0.5, 0.5)
        _light_view(gl)
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_MODE, gl.GL_COMPARE_R_TO_TEXTURE)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_FUNC, gl.GL_LEQUAL)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_DEPTH_TEXTURE_MODE, gl.GL_ALPHA)
        gl.glEnable(gl.GL_TEXTURE_2D)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(gl.GL_GEQUAL, 0.99)
        gl.glDepthFunc(gl.GL_LEQUAL)
        _floor_box_sphere(gl)
        gl.glDepthFunc(gl.GL_LESS)
        gl.glDisable(gl.GL_ALPHA_TEST)
        gl.glDisable(gl.GL_TEXTURE_2D)
        for gen in gens:
            gl.glDisable(gen)
        gl.glMatrixMode(gl.GL_TEXTURE)
        gl.glLoadIdentity()
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    gl.glDeleteTextures([depth])


ANISOTROPY = (1.0, 4.0, 16.0)


def anisotropic_filtering(gl):
    """The receding checkerboard, trilinear, with GL_TEXTURE_MAX_ANISOTROPY_EXT 1, 4 and 16."""
    gl.glClearColor(0.55, 0.7, 0.9, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    _, _, width, height = gl.glGetIntegerv(gl.GL_VIEWPORT)
    w = width // len(ANISOTROPY)
    for i, anisotropy in enumerate(ANISOTROPY):
        gl.glViewport(i * w, 0, w, height)
        _texture(gl, _checker(64, 2), gl.GL_LINEAR_MIPMAP_LINEAR, gl.GL_LINEAR, mipmaps=True)
        gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_ANISOTROPY_EXT, anisotropy)
        _floor(gl, w / height, look_y=0.3)


FIGURES = [
    Figure("texture_wrap_modes", SECTION_TEXTURES,
           "Wrap modes on texture coordinates from -1 to 2 (the middle ninth of each quad is [0, 1]²): GL_REPEAT "
           "tiles the picture, GL_MIRRORED_REPEAT flips every other tile, GL_CLAMP_TO_EDGE smears the edge texels "
           "outwards, GL_CLAMP_TO_BORDER shows the border colour (magenta).", wrap_modes, 800, 200,
           labels=("GL_REPEAT", "GL_MIRRORED_REPEAT", "GL_CLAMP_TO_EDGE", "GL_CLAMP_TO_BORDER")),
    Figure("texture_magnification", SECTION_TEXTURES,
           "An 8x8 texture magnified: GL_NEAREST shows the texels as squares, GL_LINEAR blends the four nearest.",
           magnification, labels=("GL_NEAREST", "GL_LINEAR")),
    Figure("texture_mipmaps", SECTION_TEXTURES,
           "Minification on a receding checkerboard: without mipmaps GL_NEAREST aliases into moiré, "
           "GL_NEAREST_MIPMAP_NEAREST shows bands where the level changes, GL_LINEAR_MIPMAP_LINEAR (trilinear) "
           "blends levels smoothly but blurs to grey in the distance.", mipmapping, 720, 240,
           labels=("GL_NEAREST, no mipmaps", "GL_NEAREST_MIPMAP_NEAREST", "GL_LINEAR_MIPMAP_LINEAR")),
    Figure("texture_anisotropic", SECTION_TEXTURES,
           "Anisotropic filtering (GL_TEXTURE_MAX_ANISOTROPY_EXT) on the same trilinear floor: far away a pixel "
           "covers a long thin strip of texture; trilinear filtering picks the mip level for its long side and "
           "blurs, anisotropic filtering averages several samples along it, so the checks stay sharp further away.",
           anisotropic_filtering, 720, 240, labels=tuple(f"max anisotropy {a:g}" for a in ANISOTROPY)),
    Figure("texture_environment", SECTION_TEXTURES,
           "glTexEnv on a lit orange sphere with a translucent stained-glass texture: GL_DECAL lays the panes "
           "over the lit colour by their alpha, GL_MODULATE multiplies lit colour and texture, GL_BLEND mixes the "
           "lit colour with the green environment colour by the texture's colour.", texture_environment, 720, 240,
           labels=("GL_DECAL", "GL_MODULATE", "GL_BLEND")),
    Figure("texture_environment_combine", SECTION_TEXTURES,
           "More of glTexEnv on the same sphere: GL_REPLACE shows the texture alone (no lighting), GL_ADD adds it "
           "to the lit colour, GL_COMBINE with GL_INTERPOLATE computes texture · lit + green · (1 - lit): the "
           "texture on the lit side, the environment colour in the shade.", texture_environment_more, 720, 240,
           labels=("GL_REPLACE", "GL_ADD", "GL_COMBINE, GL_INTERPOLATE")),
    Figure("texture_coordinate_generation", SECTION_TEXTURES,
           "glTexGen on two spheres, the right one turned 45° about the view axis: GL_OBJECT_LINEAR coordinates "
           "(s = 2x + 0.5 in the object) turn with the sphere, GL_EYE_LINEAR ones (the same plane in eye space) "
           "stay level on the screen, GL_SPHERE_MAP ones come from the reflected view direction, so both spheres "
           "reflect the sky image alike.", texgen, 720, 240, labels=TEXGEN_MODES),
    Figure("texture_projective", SECTION_ADVANCED,
           "Projective texturing, a slide projector above the front left: GL_EYE_LINEAR texgen on s, t, r and q "
           "and a texture matrix (bias · projector perspective · projector view) cast the smiley on whatever is "
           "under it, divided by q per fragment; outside the slide GL_CLAMP_TO_BORDER gives grey. The projection "
           "has no occlusion: the mouth lands on the sphere and on the floor behind it (shadows need a depth test "
           "against the projector, a shadow map).",
           projective_texture, 480, 300),
    Figure("shadow_mapping", SECTION_ADVANCED,
           "Shadow mapping in the fixed-function pipeline: the scene's depths seen from the light, drawn into a "
           "GL_DEPTH_COMPONENT texture through a framebuffer object (left, shown as luminance: near is dark); then "
           "the scene from the camera twice, lit by ambient light alone and by the point light where each "
           "fragment's depth from the light (texgen and the texture matrix, as for the slide projector above) "
           "passes GL_COMPARE_R_TO_TEXTURE against the map: the comparison lands in alpha, the alpha test keeps "
           "the lit fragments, and the box and the sphere cast shadows (blurred at the edges by GL_LINEAR: the "
           "comparisons of four texels blended).",
           shadow_mapping, 720, 300, labels=("depth map from the light", "shadows")),
    Figure("alpha_blending", SECTION_ADVANCED,
           "Alpha blending, glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA): three quads of alpha 0.5 over dark "
           "stripes (where they overlap the later one dominates), and a texture whose alpha varies per texel "
           "(clear panes, an opaque frame).", alpha_blending, labels=("glColor4f, alpha 0.5", "RGBA texture")),
    Figure("multitexture_light_map", SECTION_ADVANCED,
           "Multitexturing: a base texture on unit 0, a light map on unit 1, and both at once, each unit "
           "GL_MODULATE, so the light map darkens the base between its two bright spots.",
           multitexture, 720, 240, labels=("unit 0: base", "unit 1: light map", "units 0 and 1")),
    Figure("environment_mapping", SECTION_ADVANCED,
           "Environment mapping: glTexGen GL_SPHERE_MAP with a sky image standing in for a photo of a "
           "mirror ball (one image, valid for one view direction), and a cube map of a room (six images, any view) "
           "through GL_REFLECTION_MAP.", environment_mapping,
           labels=("GL_SPHERE_MAP", "cube map, GL_REFLECTION_MAP")),
    Figure("bump_mapping_dot3", SECTION_ADVANCED,
           "Fixed-function bump mapping: GL_COMBINE GL_DOT3_RGB of a normal map with the light direction (sent as "
           "the primary colour), modulated by the base texture on unit 1, for three light directions; each bump "
           "is bright on the side facing the light.", bump_mapping, 720, 240,
           labels=("light from upper left", "light from the left", "light from below left")),
]
