"""Draws with NaN, infinite and huge coordinates through each path to the rasterizer, run
by tests/core/test_non_finite.py in a subprocess: ``python non_finite_cases.py PATH``
prints one ``ok CASE`` line per case and ``all done``; a hang never reaches it."""
import math
import sys

import numpy as np

VALUES = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf, "1e300": 1e300, "3e9": 3e9}
W, H = 32, 24


def gl_cases(v):
    """The GL facade: immediate mode, arrays, polygon modes, matrices, sizes, viewport."""
    from softgl import gl
    gl.create_context(W, H)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(range(16)))
    tri = ((0, 0, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0))
    shapes = (((v, 0, 0), (0.5, 0.5, 0), (-0.5, 0.5, 0)), ((0, 0, 0), (v, v, 0), (-v, 0.5, 0)),
              ((0, 0, v), (0.5, 0, 0), (0, 0.5, 0)), ((v, -v, 0), (-v, v, 0), (v, v, 0)))

    def draw(verts, mode, w=1.0):
        gl.glBegin(mode)
        for k, p in enumerate(verts):
            gl.glTexCoord2f(v if k == 1 else 0.2, 0.3)
            gl.glVertex4f(*p, w if k == 0 else 1.0)
        gl.glEnd()
    for mode in (gl.GL_TRIANGLES, gl.GL_LINES, gl.GL_LINE_LOOP, gl.GL_POINTS, gl.GL_POLYGON):
        for poly in (gl.GL_FILL, gl.GL_LINE, gl.GL_POINT):
            gl.glPolygonMode(gl.GL_FRONT_AND_BACK, poly)
            for verts in shapes:
                draw(verts, mode)
            draw(tri, mode, v)              # w_clip
            draw(tri, mode, 1e-300)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    yield "immediate mode"
    a = np.array([[0, 0, 0], [v, 0.5, 0], [0, 0.5, v], [0.5, 0.5, 0]], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, a)
    for mode in (gl.GL_TRIANGLE_STRIP, gl.GL_LINE_LOOP, gl.GL_POINTS):
        gl.glDrawArrays(mode, 0, 4)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    yield "vertex arrays"
    for load in (lambda: gl.glLoadMatrixf([v, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]),
                 lambda: gl.glScalef(v, v, 1), lambda: gl.glTranslatef(0, v, 0), lambda: gl.glRotatef(v, 0, 0, 1)):
        for matrix in (gl.GL_PROJECTION, gl.GL_MODELVIEW):
            gl.glMatrixMode(matrix)
            gl.glLoadIdentity()
            load()
            for mode in (gl.GL_TRIANGLES, gl.GL_LINES, gl.GL_POINTS):
                draw(tri, mode)
            gl.glLoadIdentity()
    yield "matrices"
    gl.glLineWidth(v)
    gl.glPointSize(v)
    for mode in (gl.GL_LINES, gl.GL_POINTS):
        draw(tri[:2], mode)
    gl.glLineWidth(1.0)
    gl.glPointSize(1.0)
    yield "line width and point size"
    for args in ((0, 0, v, v), (v, v, 10, 10), (-v, -v, 10, 10)):
        gl.glViewport(*args)
        gl.glScissor(*args)
        gl.glEnable(gl.GL_SCISSOR_TEST)
        for mode in (gl.GL_TRIANGLES, gl.GL_LINES, gl.GL_POINTS):
            draw(tri, mode)
    gl.glDisable(gl.GL_SCISSOR_TEST)
    gl.glViewport(0, 0, W, H)
    yield "viewport and scissor"
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glEnable(gl.GL_FOG)
    gl.glPolygonOffset(v, v)
    gl.glDepthRange(v, -v)
    gl.glFogf(gl.GL_FOG_DENSITY, v)
    draw(((0, 0, 0.2), (0.5, 0, v), (0, 0.5, 0)), gl.GL_TRIANGLES)
    yield "depth, offset and fog"
    gl.read_image()
    while gl.glGetError():
        pass


def core_cases(v):
    """softgl.core.pipeline.draw with such positions and matrices, and window coordinates
    handed straight to the rasterizer's functions."""
    from softgl.core import framebuffer, lines, pipeline, points, state, triangles, varyings, vertex
    fb = framebuffer.Framebuffer(W, H)
    pos = np.array([[0, 0, 0, 1], [v, 0.5, 0, 1], [0.5, v, 0, 1], [-0.5, 0.2, v, 1], [0.1, 0.1, 0, v],
                    [0.3, -0.3, 0, 1]], np.float64)
    for mode in range(10):
        call = pipeline.DrawCall(mode=mode, positions=pos, normals=np.array([[0, 0, 1.0]]),
                                 colors=np.array([[1, 0.5, 0.2, 1.0]]), material_index=np.zeros(len(pos), np.int32))
        for geo in (pipeline.Geometry(viewport=(0, 0, W, H)),
                    pipeline.Geometry(viewport=(0, 0, W, H), clip_from_eye=np.full((4, 4), v))):
            raster = state.RasterState(clip_rect=(0, 0, W, H), line_width=v, point_size=v)
            pipeline.draw(fb, call, geo, vertex.Lighting(), raster)
    yield "pipeline.draw"
    ist, fst = state.RasterState(clip_rect=(0, 0, W, H)).pack()
    fst[state.F_POINT_SIZE] = fst[state.F_LINE_WIDTH] = v      # sizes the packer never gives
    win = np.array([[v, 1, 0.5, 1], [10, v, 0.5, 1], [-v, -v, v, v], [5, 5, 0.5, 1], [v, v, 0.5, 1]], np.float64)
    var = np.zeros((len(win), varyings.varying_width(False, 0)[0]))
    tex = pipeline.pack_units([])[:4]
    tris = np.array([[0, 1, 2], [0, 1, 3], [2, 3, 0], [3, 4, 1]], np.int32)
    segs = np.array([[0, 1], [2, 3], [1, 3], [3, 4]], np.int32)
    triangles.rasterize_triangles(fb, win, var, tris, np.zeros(len(tris), np.int32), ist, fst, tex)
    lines.rasterize_lines(fb, win, var, segs, np.zeros(len(segs), np.int32), np.ones(len(segs), np.uint8),
                          ist, fst, tex)
    points.rasterize_points(fb, win, var, np.arange(len(win), dtype=np.int32), ist, fst, tex)
    yield "rasterizer"


def scene_cases(v):
    """The scene API: such a vertex or pose is refused with a clear error; a camera that
    sees everything at such a distance still renders."""
    import softgl
    from softgl import Mesh, OrthographicCamera, PerspectiveCamera, PointLight, Scene
    p = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [v, 1, 0]], np.float64)
    finite = math.isfinite(v)
    try:
        Mesh(p, np.array([[0, 1, 2], [1, 3, 2]]))
        assert finite, "a mesh with a non-finite vertex was accepted"
    except ValueError as e:
        assert not finite and "finite" in str(e), e
    pose = np.eye(4)
    pose[0, 3] = v
    scene = Scene()
    scene.add(Mesh(p[:3] if not finite else p, np.array([[0, 1, 2]])))
    try:
        scene.add(Mesh.cube(1.0), pose)
        assert finite, "a non-finite pose was accepted"
    except ValueError as e:
        assert not finite, e
    scene.add(PointLight((3, 4, 5)))
    for camera in (PerspectiveCamera(fov=40).look_at((0, 1.5, 5), (0, 0, 0)), OrthographicCamera(height=2.0)):
        scene.add(camera)
        softgl.render(scene, W, H)
    yield "scene"


if __name__ == "__main__":
    path = sys.argv[1]
    cases = {"gl": gl_cases, "core": core_cases, "scene": scene_cases}[path]
    for name, v in VALUES.items():
        for case in cases(v):
            print(f"ok {case} {name}", flush=True)
    print("all done", flush=True)
