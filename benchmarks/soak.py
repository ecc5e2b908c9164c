"""A soak: thousands of renders in one process, through the GL facade and the scene API,
checking that memory stays flat and that every image equals the first.

    python benchmarks/soak.py [--renders 5000] [--size 64x48]

``--renders`` frames in all (5,000), half through each front end, interleaved: the facade
re-draws a lit, textured teapot in one context (a texture upload, a display list, matrices
and lights set every frame, as a program's display callback does); the scene API builds a
new scene (meshes, a textured material, lights, a camera) and renders it every frame.
Figures: the resident set size (RSS, from /proc) after the first frame of each (start),
half-way (middle) and at the end, and how many images differ from the first one of their
front end (asserted 0). It times nothing: the figures are memory and image equality.
"""
import argparse
import os
import sys

import numpy as np

TEXTURE = (np.arange(8 * 8 * 4, dtype=np.uint32).reshape(8, 8, 4) * 37 % 256).astype(np.uint8)


def rss_mib():
    """The process's resident set size in MiB (/proc/self/statm; ru_maxrss, the peak, elsewhere)."""
    try:
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20
    except OSError:
        import resource
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def facade_frame(gl, glut, width, height):
    """One display callback's worth of GL calls; returns the image."""
    gl.glViewport(0, 0, width, height)
    gl.glClearColor(0.1, 0.1, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0, 1.0, 2.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.8, 0.6, 0.4, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 30.0)
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glRotatef(25.0, 0.3, 1.0, 0.0)
    glut.glutSolidTeapot(0.6)
    # a textured quad from a display list, its texture uploaded again every frame
    gl.glDisable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBindTexture(gl.GL_TEXTURE_2D, 1)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 8, 8, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, TEXTURE.tobytes())
    quad = gl.glGenLists(1)
    gl.glNewList(quad, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        gl.glTexCoord2f(x, y)
        gl.glVertex3f(x * 0.8 - 1.2, y * 0.8 - 0.9, 0.5)
    gl.glEnd()
    gl.glEndList()
    gl.glCallList(quad)
    gl.glDeleteLists(quad, 1)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glFinish()
    return gl.read_image().copy()


def scene_frame(softgl, width, height):
    """A scene built from nothing and rendered; returns the image."""
    from softgl.scene import DirectionalLight, Material, Mesh, PerspectiveCamera, PointLight, Scene, Texture
    scene = Scene(ambient=(0.1, 0.1, 0.1, 1))
    scene.add(Mesh.sphere(0.7, 24, 16, material=Material(diffuse=(0.3, 0.7, 0.4), specular=(1, 1, 1),
                                                          shininess=40)))
    cube = Mesh.cube(0.6, material=Material(diffuse_texture=Texture(TEXTURE)))
    scene.add(cube, transform=np.array([[1, 0, 0, 1.1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]))
    scene.lights = [DirectionalLight((-1, -1, -1)), PointLight((2.0, 2.0, 2.0))]
    scene.add(PerspectiveCamera(fov=50).look_at((1.0, 1.5, 3.5), (0.5, 0, 0)))
    return softgl.render(scene, width, height).color.copy()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--renders", type=int, default=5000, help="frames in all, half through each front end "
                                                              "(default 5000)")
    ap.add_argument("--size", default="64x48", help="frame size WIDTHxHEIGHT (default 64x48)")
    args = ap.parse_args(argv)
    if args.renders < 4:
        ap.error("--renders must be at least 4")
    each = args.renders // 2
    width, height = (int(v) for v in args.size.lower().split("x"))
    import softgl
    from softgl import gl, glut

    gl.create_context(width, height)
    first = {"facade": facade_frame(gl, glut, width, height), "scene": scene_frame(softgl, width, height)}
    rss = {"start": rss_mib()}
    differ = {"facade": 0, "scene": 0}
    for k in range(1, each):
        differ["facade"] += not np.array_equal(facade_frame(gl, glut, width, height), first["facade"])
        differ["scene"] += not np.array_equal(scene_frame(softgl, width, height), first["scene"])
        if k == each // 2:
            rss["middle"] = rss_mib()
    rss["end"] = rss_mib()
    print(f"soak: {2 * each} renders ({each} facade + {each} scene API) at {width}x{height} "
          f"in one process")
    print(f"RSS: start {rss['start']:.1f} MiB, middle {rss['middle']:.1f} MiB, end {rss['end']:.1f} MiB "
          f"(middle to end {rss['end'] - rss['middle']:+.1f} MiB, start to end {rss['end'] - rss['start']:+.1f} MiB)")
    print(f"images differing from the first: facade {differ['facade']}, scene API {differ['scene']}")
    assert differ == {"facade": 0, "scene": 0}, f"images differ from the first: {differ}"
    return 0


if __name__ == "__main__":
    sys.exit(main())
