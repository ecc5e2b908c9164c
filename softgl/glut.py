"""GLUT for softgl: the window and callbacks a course program uses (run offscreen or in the
``softgl view`` page, :mod:`softgl.glut_window`), and GLUT's geometric shapes
(``glutSolidTeapot`` and friends), drawn with the current colour, material and state.

A program written for PyOpenGL's GLUT runs with ``from softgl import gl, glu, glut`` in
place of its imports (or ``from softgl.glut import *``).
"""
from . import gl, glut_window as _w
from .shapes import glut_solids
from ._glut_enums import *  # noqa: F401,F403


def glutInit(*args):
    """Start GLUT; returns the arguments (GLUT would remove the ones it reads)."""
    _w.reset()
    return list(args[0]) if len(args) == 1 and isinstance(args[0], (list, tuple)) else list(args)


def glutInitDisplayMode(mode):
    _w.window.display_mode = int(mode)


def glutInitWindowSize(width, height):
    if int(width) < 1 or int(height) < 1 or int(width) > 16384 or int(height) > 16384:
        raise ValueError(f"glutInitWindowSize: size must be 1 to 16384 each, got {width}x{height}")
    _w.window.width, _w.window.height = int(width), int(height)


def glutInitWindowPosition(x, y):
    """Accepted and ignored: the window has no place on a screen."""


def glutCreateWindow(title=b"softgl"):
    """Create the window: a softgl context of the window's size, made current. Returns 1."""
    w = _w.window
    w.title = title.decode() if isinstance(title, bytes) else str(title)
    gl.create_context(w.width, w.height, double_buffered=bool(w.display_mode & GLUT_DOUBLE))  # noqa: F405
    w.created = True
    return 1


def _callback(name):
    def register(func):
        if func is not None and not callable(func):
            raise TypeError(f"glut{name.capitalize()}Func needs a function or None, got {type(func).__name__}")
        _w.window.callbacks[name] = func
    return register


glutDisplayFunc = _callback("display")
glutReshapeFunc = _callback("reshape")
glutKeyboardFunc = _callback("keyboard")
glutSpecialFunc = _callback("special")
glutMouseFunc = _callback("mouse")
glutMotionFunc = _callback("motion")
glutPassiveMotionFunc = _callback("passive")
glutIdleFunc = _callback("idle")


def glutTimerFunc(ms, func, value):
    """Call ``func(value)`` once, ``ms`` milliseconds (of the loop's virtual time) from now."""
    if not callable(func):
        raise TypeError(f"glutTimerFunc needs a function, got {type(func).__name__}")
    _w.window.add_timer(ms, func, value)


def glutPostRedisplay():
    _w.window.redisplay = True


def glutSwapBuffers():
    _w.window.swap()


def glutGet(what):
    w = _w.window
    if what == GLUT_ELAPSED_TIME:  # noqa: F405
        return int(w.time_ms)
    if what == GLUT_WINDOW_WIDTH:  # noqa: F405
        return w.width
    if what == GLUT_WINDOW_HEIGHT:  # noqa: F405
        return w.height
    return 0


def glutMainLoop():
    """Run the program's frames; see :mod:`softgl.glut_window` (``SOFTGL_GLUT``)."""
    _w.main_loop()


def glutLeaveMainLoop():
    """Accepted: the offscreen loop ends after its frames anyway."""


def _draw(primitives, texcoords=False):
    """Draw a shape as freeglut does: from its client arrays, which it then disables."""
    gl.draw_primitives(primitives)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    if texcoords:
        gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)


def glutSolidSphere(radius, slices, stacks):
    _draw(glut_solids.sphere(radius, slices, stacks))


def glutWireSphere(radius, slices, stacks):
    _draw(glut_solids.sphere(radius, slices, stacks, wire=True))


def glutSolidCube(size):
    _draw(glut_solids.cube(size))


def glutWireCube(size):
    _draw(glut_solids.cube(size, wire=True))


def glutSolidCone(base, height, slices, stacks):
    _draw(glut_solids.cone(base, height, slices, stacks))


def glutWireCone(base, height, slices, stacks):
    _draw(glut_solids.cone(base, height, slices, stacks, wire=True))


def glutSolidCylinder(radius, height, slices, stacks):
    _draw(glut_solids.cylinder(radius, height, slices, stacks))


def glutWireCylinder(radius, height, slices, stacks):
    _draw(glut_solids.cylinder(radius, height, slices, stacks, wire=True))


def glutSolidTorus(inner_radius, outer_radius, sides, rings):
    _draw(glut_solids.torus(inner_radius, outer_radius, sides, rings))


def glutWireTorus(inner_radius, outer_radius, sides, rings):
    _draw(glut_solids.torus(inner_radius, outer_radius, sides, rings, wire=True))


def glutSolidTeapot(size):
    """The Utah teapot as freeglut 3 tessellates it, with its texture coordinates."""
    _draw(glut_solids.teapot(size), texcoords=True)


def glutWireTeapot(size):
    _draw(glut_solids.teapot(size, wire=True))


def glutSolidTeacup(size):
    _draw(glut_solids.teacup(size), texcoords=True)


def glutWireTeacup(size):
    _draw(glut_solids.teacup(size, wire=True))


def glutSolidTeaspoon(size):
    _draw(glut_solids.teaspoon(size), texcoords=True)


def glutWireTeaspoon(size):
    _draw(glut_solids.teaspoon(size, wire=True))


def _polyhedron(make):
    def solid():
        _draw(make())

    def wire():
        _draw(make(wire=True))
    return solid, wire


glutSolidTetrahedron, glutWireTetrahedron = _polyhedron(glut_solids.tetrahedron)
glutSolidOctahedron, glutWireOctahedron = _polyhedron(glut_solids.octahedron)
glutSolidDodecahedron, glutWireDodecahedron = _polyhedron(glut_solids.dodecahedron)
glutSolidIcosahedron, glutWireIcosahedron = _polyhedron(glut_solids.icosahedron)
glutSolidRhombicDodecahedron, glutWireRhombicDodecahedron = _polyhedron(glut_solids.rhombic_dodecahedron)


def glutSolidSierpinskiSponge(num_levels, offset, scale):
    _draw(glut_solids.sierpinski_sponge(num_levels, offset, scale))


def glutWireSierpinskiSponge(num_levels, offset, scale):
    _draw(glut_solids.sierpinski_sponge(num_levels, offset, scale, wire=True))


__all__ = [n for n in dir() if n.startswith(("glut", "GLUT"))]
