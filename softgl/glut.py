"""GLUT's geometric shapes for softgl: ``glutSolidTeapot`` and friends.

The shapes are drawn with the current colour, material and state, like GLUT's.
"""
from . import gl, shapes
from ._glut_enums import *  # noqa: F401,F403


def _draw(shape, wire):
    gl.draw_shape(shape, "line" if wire else "fill")


def glutSolidSphere(radius, slices, stacks):
    _draw(shapes.sphere(radius, slices, stacks), False)


def glutWireSphere(radius, slices, stacks):
    _draw(shapes.sphere(radius, slices, stacks), True)


def glutSolidCube(size):
    _draw(shapes.cube(size), False)


def glutWireCube(size):
    _draw(shapes.cube(size), True)


def glutSolidCone(base, height, slices, stacks):
    _draw(shapes.cone(base, height, slices, stacks), False)


def glutWireCone(base, height, slices, stacks):
    _draw(shapes.cone(base, height, slices, stacks), True)


def glutSolidTorus(inner_radius, outer_radius, sides, rings):
    _draw(shapes.torus(inner_radius, outer_radius, sides, rings), False)


def glutWireTorus(inner_radius, outer_radius, sides, rings):
    _draw(shapes.torus(inner_radius, outer_radius, sides, rings), True)


def glutSolidTeapot(size):
    _draw(shapes.teapot(size, 10), False)


def glutWireTeapot(size):
    _draw(shapes.teapot(size, 7), True)


__all__ = [n for n in dir() if n.startswith(("glut", "GLUT"))]
