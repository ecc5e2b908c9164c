"""Textures and textured geometry for the texturing tests; only gl.glXxx calls and gl.GL_XXX."""
import numpy as np

MIP_COLOURS = [(255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0), (255, 0, 255), (0, 255, 255),
               (255, 255, 255), (128, 128, 128), (64, 0, 128)]


def pattern(w, h, seed=0, alpha=True):
    """A (h, w, 4) uint8 texture of distinct smooth-ish colours with varying alpha."""
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:h, 0:w]
    img = np.stack([255 * x // max(w - 1, 1), 255 * y // max(h - 1, 1),
                    rng.integers(0, 256, (h, w)), (64 + 191 * ((x + y) % 2)) if alpha else np.full((h, w), 255)], -1)
    return np.ascontiguousarray(img.astype(np.uint8))


def checker(n=8, cells=4, a=(240, 240, 240, 255), b=(30, 60, 200, 255)):
    y, x = np.mgrid[0:n, 0:n]
    on = ((x * cells // n) + (y * cells // n)) % 2 == 0
    return np.ascontiguousarray(np.where(on[..., None], np.array(a, np.uint8), np.array(b, np.uint8)))


def make_texture(gl, img, min_filter=None, mag_filter=None, wrap=None, target=None, internal=None, fmt=None):
    target = gl.GL_TEXTURE_2D if target is None else target
    t = gl.glGenTextures(1)
    gl.glBindTexture(target, t)
    fmt = gl.GL_RGBA if fmt is None else fmt
    internal = gl.GL_RGBA if internal is None else internal
    if target == gl.GL_TEXTURE_1D:
        gl.glTexImage1D(target, 0, internal, img.shape[1], 0, fmt, gl.GL_UNSIGNED_BYTE, img)
    else:
        gl.glTexImage2D(target, 0, internal, img.shape[1], img.shape[0], 0, fmt, gl.GL_UNSIGNED_BYTE, img)
    gl.glTexParameteri(target, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST if min_filter is None else min_filter)
    gl.glTexParameteri(target, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST if mag_filter is None else mag_filter)
    if wrap is not None:
        gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_S, wrap)
        gl.glTexParameteri(target, gl.GL_TEXTURE_WRAP_T, wrap)
    return t


def mip_levels(gl, size=64, colours=MIP_COLOURS):
    """Upload a hand-made chain, one flat colour per level."""
    level = 0
    while size >= 1:
        c = colours[level % len(colours)]
        gl.glTexImage2D(gl.GL_TEXTURE_2D, level, gl.GL_RGBA, size, size, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                        bytes(c + (255,)) * (size * size))
        size //= 2
        level += 1


def ortho(gl, x0=0.0, x1=1.0, y0=0.0, y1=1.0, clear=(0.05, 0.05, 0.05)):
    gl.glClearColor(*clear, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(x0, x1, y0, y1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def quad(gl, x0, y0, x1, y1, uv=(0.0, 0.0, 1.0, 1.0), z=0.0):
    u0, v0, u1, v1 = uv
    gl.glBegin(gl.GL_QUADS)
    gl.glTexCoord2f(u0, v0); gl.glVertex3f(x0, y0, z)
    gl.glTexCoord2f(u1, v0); gl.glVertex3f(x1, y0, z)
    gl.glTexCoord2f(u1, v1); gl.glVertex3f(x1, y1, z)
    gl.glTexCoord2f(u0, v1); gl.glVertex3f(x0, y1, z)
    gl.glEnd()


def floor(gl, uv_scale=(6.0, 40.0), far=-60.0):
    """A floor receding from z = -1.2 to ``far`` under a perspective camera."""
    gl.glClearColor(0.05, 0.05, 0.05, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.375, 0.375, 1, 100)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    su, sv = uv_scale
    gl.glBegin(gl.GL_QUADS)
    gl.glTexCoord2f(0.03, 0.02); gl.glVertex3f(-3, -1, -1.2)
    gl.glTexCoord2f(su, 0.02); gl.glVertex3f(3, -1, -1.2)
    gl.glTexCoord2f(su, sv); gl.glVertex3f(3, -1, far)
    gl.glTexCoord2f(0.03, sv); gl.glVertex3f(-3, -1, far)
    gl.glEnd()


def textured_sphere(gl, radius=1.1, stacks=20, slices=28):
    """A lit sphere with normals (and texture coordinates) under a perspective camera."""
    import math
    gl.glClearColor(0.05, 0.05, 0.05, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.6, 0.6, -0.45, 0.45, 1.5, 20)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -4)
    gl.glRotatef(25, 1, 0.3, 0)
    for i in range(stacks):
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for j in range(slices + 1):
            for k in (i, i + 1):
                th, ph = math.pi * k / stacks, 2 * math.pi * j / slices
                x, y, z = math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph)
                gl.glTexCoord2f(j / slices, 1 - k / stacks)
                gl.glNormal3f(x, y, z)
                gl.glVertex3f(radius * x, radius * y, radius * z)
        gl.glEnd()


def cube_faces(n=8):
    """Six distinct (n, n, 4) face images, +x, -x, +y, -y, +z, -z."""
    base = [(220, 60, 60), (60, 220, 60), (60, 60, 220), (220, 220, 60), (220, 60, 220), (60, 220, 220)]
    faces = []
    for k, c in enumerate(base):
        y, x = np.mgrid[0:n, 0:n]
        shade = (0.6 + 0.4 * ((x + y) % 2))[..., None]
        img = np.concatenate([np.array(c) * shade, np.full((n, n, 1), 255)], -1)
        faces.append(np.ascontiguousarray(img.astype(np.uint8)))
    return faces
