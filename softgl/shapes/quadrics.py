"""GLU's quadrics as the SGI / Mesa libGLU (``src/libutil/quad.c``) tessellates them.

Each function returns the :class:`~softgl.shapes.primitive.Primitive` list that libGLU
sends to GL for a quadric's options, vertex by vertex: the same primitive kinds (quad
strips, triangle fans, line strips, points) in the same order, the same normals
(``smooth``, ``flat`` or ``none``), winding (``inside``) and texture coordinates.

libGLU's conventions, kept here: angles run from +y towards +x (a point at angle a is
``(r sin a, r cos a)``), texture s falls from 1 to 0 with the angle, a sphere's stacks
run from the +z pole (t = 1) down. Caches are single precision, as libGLU's GLfloat ones.
"""
import math

import numpy as np

from .primitive import Recorder, POINTS, LINE_STRIP, TRIANGLE_FAN, QUAD_STRIP

CACHE_SIZE = 240        # libGLU clamps slices (and a sphere's stacks) below this


def _f(x):
    """A value rounded to single precision, as libGLU's GLfloat variables hold it."""
    return float(np.float32(x))


def _sin_cos(angle):
    a = _f(angle)
    return _f(math.sin(a)), _f(math.cos(a))


class Options:
    """A quadric's drawing options (gluQuadricDrawStyle/Normals/Orientation/Texture).

    ``style`` is "fill", "line", "silhouette" or "point"; ``normals`` "smooth", "flat"
    or "none"; ``inside`` True for GLU_INSIDE; ``texture`` True to generate coordinates.
    """

    def __init__(self, style="fill", normals="smooth", inside=False, texture=False):
        self.style, self.normals, self.inside, self.texture = style, normals, bool(inside), bool(texture)


def cylinder(opts, base, top, height, slices, stacks):
    """gluCylinder: a tube along +z from 0 to ``height``, radius ``base`` at z = 0."""
    slices = min(int(slices), CACHE_SIZE - 1)
    stacks = int(stacks)
    if slices < 2 or stacks < 1 or base < 0 or top < 0 or height < 0:
        return []
    delta = _f(base - top)
    length = _f(math.sqrt(delta * delta + height * height))
    if length == 0:
        return []
    z_normal, xy_ratio = _f(delta / length), _f(height / length)
    sign = -1.0 if opts.inside else 1.0
    ring = [_sin_cos(2 * math.pi * i / slices) for i in range(slices)]
    ring.append(ring[0])
    smooth = [(_f(sign * xy_ratio * s), _f(sign * xy_ratio * c)) for s, c in ring]
    face = [_sin_cos(2 * math.pi * (i - 0.5) / slices) for i in range(slices)]
    face.append(face[0])
    face = [(_f(sign * xy_ratio * s), _f(sign * xy_ratio * c)) for s, c in face]
    side = {"smooth": smooth, "flat": face}.get(opts.normals)

    def radius_at(j):
        return _f(base - delta * _f(j / stacks))

    def z_at(j):
        return _f(j * height / stacks)

    def s_at(i):
        return _f(1 - _f(i / slices))

    rec = Recorder()

    def emit(i, j):
        if opts.texture:
            rec.texcoord = (s_at(i), _f(j / stacks))
        r = radius_at(j)
        rec.vertex(_f(r * ring[i][0]), _f(r * ring[i][1]), z_at(j))

    def side_normal(i):
        if side is not None:
            rec.normal = (side[i][0], side[i][1], z_normal)

    if opts.style == "fill":
        for j in range(stacks):
            rec.begin(QUAD_STRIP)
            for i in range(slices + 1):
                side_normal(i)
                pair = (j, j + 1) if not opts.inside else (j + 1, j)
                for jj in pair:
                    emit(i, jj)
            rec.end()
    elif opts.style == "point":
        rec.begin(POINTS)
        for i in range(slices):
            if opts.normals != "none":
                rec.normal = (smooth[i][0], smooth[i][1], z_normal)
            for j in range(stacks + 1):
                emit(i, j)
        rec.end()
    else:
        rings = list(range(1, stacks)) if opts.style == "line" else []
        rings += [0, stacks]
        for j in rings:
            rec.begin(LINE_STRIP)
            for i in range(slices + 1):
                side_normal(i)
                emit(i, j)
            rec.end()
        for i in range(slices):
            if opts.normals != "none":
                rec.normal = (smooth[i][0], smooth[i][1], 0.0)
            rec.begin(LINE_STRIP)
            for j in range(stacks + 1):
                emit(i, j)
            rec.end()
    return rec.primitives


def partial_disk(opts, inner, outer, slices, loops, start=0.0, sweep=360.0):
    """gluPartialDisk: a ring sector in the z = 0 plane, ``start`` and ``sweep`` in
    degrees from +y towards +x; gluDisk is the whole ring."""
    slices = min(int(slices), CACHE_SIZE - 1)
    loops = int(loops)
    if slices < 2 or loops < 1 or outer <= 0 or inner < 0 or inner > outer:
        return []
    sweep = 360.0 if sweep < -360.0 or sweep > 360.0 else float(sweep)
    if sweep < 0:
        start, sweep = start + sweep, -sweep
    full = sweep == 360.0
    slices2 = slices if full else slices + 1
    delta = _f(outer - inner)
    offset = _f(start / 180.0 * math.pi)
    ring = [_sin_cos(offset + ((math.pi * sweep) / 180.0) * i / slices) for i in range(slices + 1)]
    if full:
        ring[slices] = ring[0]
    rec = Recorder()
    if opts.normals != "none":
        rec.normal = (0.0, 0.0, -1.0 if opts.inside else 1.0)

    def radius_at(j):
        return _f(outer - delta * _f(j / loops))

    def emit(i, r, tex_scale=None):
        if opts.texture:
            k = _f(r / outer / 2) if tex_scale is None else tex_scale
            rec.texcoord = (_f(k * ring[i][0] + 0.5), _f(k * ring[i][1] + 0.5))
        rec.vertex(_f(r * ring[i][0]), _f(r * ring[i][1]), 0.0)

    if opts.style == "fill":
        finish = loops
        if inner == 0.0:
            finish = loops - 1
            rec.begin(TRIANGLE_FAN)
            if opts.texture:
                rec.texcoord = (0.5, 0.5)
            rec.vertex(0.0, 0.0, 0.0)
            r = _f(outer - delta * _f((loops - 1) / loops))
            for i in (range(slices, -1, -1) if not opts.inside else range(slices + 1)):
                emit(i, r)
            rec.end()
        for j in range(finish):
            low, high = radius_at(j), radius_at(j + 1)
            rec.begin(QUAD_STRIP)
            for i in range(slices + 1):
                for r in ((low, high) if not opts.inside else (high, low)):
                    emit(i, r)
            rec.end()
    elif opts.style == "point":
        rec.begin(POINTS)
        for i in range(slices2):
            for j in range(loops + 1):
                emit(i, radius_at(j))
        rec.end()
    elif opts.style == "line" and inner == outer:
        rec.begin(LINE_STRIP)
        for i in range(slices + 1):
            emit(i, _f(inner), tex_scale=0.5)
        rec.end()
    elif opts.style == "line":
        for j in range(loops + 1):
            rec.begin(LINE_STRIP)
            for i in range(slices + 1):
                emit(i, radius_at(j))
            rec.end()
        for i in range(slices2):
            rec.begin(LINE_STRIP)
            for j in range(loops + 1):
                emit(i, radius_at(j))
            rec.end()
    else:  # silhouette: the sector's two straight edges, then the outer and inner arcs
        if not full:
            for i in (0, slices):
                rec.begin(LINE_STRIP)
                for j in range(loops + 1):
                    emit(i, radius_at(j))
                rec.end()
        for j in (0, loops):
            rec.begin(LINE_STRIP)
            for i in range(slices + 1):
                emit(i, radius_at(j))
            rec.end()
            if inner == outer:
                break
    return rec.primitives


def disk(opts, inner, outer, slices, loops):
    """gluDisk: :func:`partial_disk` all the way round."""
    return partial_disk(opts, inner, outer, slices, loops, 0.0, 360.0)


def sphere(opts, radius, slices, stacks):
    """gluSphere: a sphere about the origin, stacks from the +z pole down."""
    slices = min(int(slices), CACHE_SIZE - 1)
    stacks = min(int(stacks), CACHE_SIZE - 1)
    if slices < 2 or stacks < 1 or radius < 0:
        return []
    sign = -1.0 if opts.inside else 1.0
    around = [_sin_cos(2 * math.pi * i / slices) for i in range(slices)]
    around.append(around[0])
    down = [_sin_cos(math.pi * j / stacks) for j in range(stacks + 1)]
    ring_r = [_f(radius * s) for s, _ in down]       # ring radius and height of stack j
    ring_z = [_f(radius * c) for _, c in down]
    ring_r[0] = ring_r[stacks] = 0.0
    normal_down = [(sign * s, sign * c) for s, c in down]
    face_around = [_sin_cos(2 * math.pi * (i - 0.5) / slices) for i in range(slices)]
    face_around.append(face_around[0])
    face_down = [_sin_cos(math.pi * (j - 0.5) / stacks) for j in range(stacks + 1)]
    face_down = [(sign * s, sign * c) for s, c in face_down]
    rec = Recorder()
    smooth, flat = opts.normals == "smooth", opts.normals == "flat"

    def normal(a, d):
        rec.normal = (_f(a[0] * d[0]), _f(a[1] * d[0]), d[1])

    def emit(i, j):
        if opts.texture:
            rec.texcoord = (_f(1 - _f(i / slices)), _f(1 - _f(j / stacks)))
        rec.vertex(_f(ring_r[j] * around[i][0]), _f(ring_r[j] * around[i][1]), ring_z[j])

    if opts.style == "fill":
        start, finish = 0, stacks
        if not opts.texture:
            # the caps as triangle fans about the poles (a fan cannot give the apex a
            # texture coordinate per triangle, so a textured sphere uses strips throughout)
            start, finish = 1, stacks - 1
            for apex, j, d_face, d_smooth, reverse in ((radius, 1, face_down[1], normal_down[1], False),
                                                        (-radius, stacks - 1, face_down[stacks], normal_down[stacks - 1], True)):
                if smooth:
                    pole = normal_down[0] if apex > 0 else normal_down[stacks]
                    rec.normal = (0.0, 0.0, pole[1])
                rec.begin(TRIANGLE_FAN)
                rec.vertex(0.0, 0.0, _f(apex))
                backwards = reverse == opts.inside
                for i in (range(slices, -1, -1) if backwards else range(slices + 1)):
                    if smooth:
                        normal(around[i], d_smooth)
                    elif flat and backwards and i != slices:
                        normal(face_around[i + 1], d_face)
                    elif flat and not backwards:
                        normal(face_around[i], d_face)
                    rec.vertex(_f(ring_r[j] * around[i][0]), _f(ring_r[j] * around[i][1]), ring_z[j])
                rec.end()
        for j in range(start, finish):
            first, second = (j + 1, j) if not opts.inside else (j, j + 1)
            rec.begin(QUAD_STRIP)
            for i in range(slices + 1):
                if smooth:
                    normal(around[i], normal_down[first])
                emit(i, first)
                if smooth:
                    normal(around[i], normal_down[second])
                elif flat:
                    normal(face_around[i], face_down[j + 1])
                emit(i, second)
            rec.end()
    elif opts.style == "point":
        rec.begin(POINTS)
        for j in range(stacks + 1):
            for i in range(slices):
                if opts.normals != "none":
                    normal(around[i], normal_down[j])
                emit(i, j)
        rec.end()
    else:  # line and silhouette: the stacks' rings, then the slices' meridians
        for j in range(1, stacks):
            rec.begin(LINE_STRIP)
            for i in range(slices + 1):
                if opts.normals != "none":
                    normal(face_around[i] if flat else around[i], normal_down[j])
                emit(i, j)
            rec.end()
        for i in range(slices):
            rec.begin(LINE_STRIP)
            for j in range(stacks + 1):
                if opts.normals != "none":
                    normal(around[i], face_down[j] if flat else normal_down[j])
                emit(i, j)
            rec.end()
    return rec.primitives
