"""The scene API compiles to the same core as ``softgl.gl``: a scene and the GL program that
sets up the same state give the same pixels, and that program agrees with Mesa llvmpipe."""
import numpy as np

import softgl
from softgl.scene import (AmbientLight, DirectionalLight, Fog, Material, Mesh, PerspectiveCamera, PointLight,
                          Scene, SpotLight, Texture, transform as T)

from ..conftest import assert_images_match, render_softgl

W, H = 160, 120


def checker(n=16, cells=4):
    """An RGB checkerboard, top row first, with a red corner to show orientation."""
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    on = ((i * cells // n) + (j * cells // n)) % 2 == 0
    img = np.where(on[..., None], [230, 220, 40], [30, 60, 200]).astype(np.uint8)
    img[:n // 4, :n // 4] = [220, 30, 30]
    return img


def build_scene():
    scene = Scene(background=(0.05, 0.07, 0.1, 1.0), ambient=(0.1, 0.1, 0.1, 1.0),
                  fog=Fog("linear", color=(0.05, 0.07, 0.1, 1.0), start=3.0, end=9.0))
    scene.add(PerspectiveCamera(fov=45, near=0.5, far=20).look_at((0.5, 1.5, 5.0), (0, 0, 0)))
    scene.add(DirectionalLight((-1.0, -1.0, -0.5), diffuse=(0.6, 0.6, 0.6), specular=(0.8, 0.8, 0.8)))
    scene.add(PointLight((2.0, 2.0, 2.0), color=(0.5, 0.4, 0.3), attenuation=(1.0, 0.1, 0.02)))
    scene.add(SpotLight((0.0, 3.0, 1.0), (0.0, -1.0, -0.3), spot_cutoff=30, spot_exponent=8,
                        diffuse=(0.4, 0.5, 0.9), specular=(0, 0, 0)))
    scene.add(AmbientLight((0.05, 0.05, 0.05)))
    tex = Texture(checker(), wrap="repeat", min_filter="linear_mipmap_linear")
    globe = Mesh.sphere(0.9, 24, 12, material=Material(specular=(1, 1, 1), shininess=30, diffuse_texture=tex))
    scene.add(globe, T.translate(-1.0, 0.0, 0.0) @ T.rotate(20, (0, 1, 0)))
    cube = Mesh.cube(1.0)
    cube.colors = np.repeat(np.array([[1, .2, .2, 1], [.2, 1, .2, 1], [.2, .2, 1, 1],
                                      [1, 1, .2, 1], [.2, 1, 1, 1], [1, .2, 1, 1]]), 4, axis=0)
    scene.add(cube, T.translate(1.2, 0.0, -0.5) @ T.rotate(35, (1, 1, 0)))
    torus = Mesh.torus(0.2, 0.6, 12, 24, material=Material(diffuse=(0.9, 0.6, 0.2), specular=(0.5, 0.5, 0.5),
                                                           shininess=10, shading="flat"))
    scene.add(torus, T.translate(0.2, -0.9, 0.8))
    glass = Mesh.plane(1.6, material=Material(diffuse=(0.3, 0.8, 1.0), alpha=0.5, alpha_mode="blend",
                                              double_sided=True))
    scene.add(glass, T.translate(0.3, 0.2, 1.5) @ T.rotate(80, (1, 0, 0)))
    return scene


def gl_program(scene):
    """The GL program for ``scene``, written from the scene's data the way a course would."""
    cam = scene.camera
    proj = cam.clip_from_eye(W / H)
    view = cam.eye_from_world

    def draw(gl):
        gl.glClearColor(*scene.background)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glEnable(gl.GL_DEPTH_TEST)
        gl.glEnable(gl.GL_NORMALIZE)
        gl.glMatrixMode(gl.GL_PROJECTION)
        gl.glLoadMatrixf(proj.T.astype(np.float32))
        gl.glMatrixMode(gl.GL_MODELVIEW)
        gl.glLoadMatrixf(view.T.astype(np.float32))
        ambient = scene.ambient + sum(l.color for l in scene.lights if isinstance(l, AmbientLight))
        ambient[3] = 1.0
        gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, ambient)
        gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, 1)
        lights = [l for l in scene.lights if not isinstance(l, AmbientLight)]
        for i, l in enumerate(lights):
            L = gl.GL_LIGHT0 + i
            gl.glEnable(L)
            gl.glLightfv(L, gl.GL_AMBIENT, l.ambient)
            gl.glLightfv(L, gl.GL_DIFFUSE, l.diffuse)
            gl.glLightfv(L, gl.GL_SPECULAR, l.specular)
            if isinstance(l, DirectionalLight):
                gl.glLightfv(L, gl.GL_POSITION, [*(-l.direction), 0.0])
            else:
                gl.glLightfv(L, gl.GL_POSITION, [*l.position, 1.0])
                gl.glLightf(L, gl.GL_CONSTANT_ATTENUATION, l.attenuation[0])
                gl.glLightf(L, gl.GL_LINEAR_ATTENUATION, l.attenuation[1])
                gl.glLightf(L, gl.GL_QUADRATIC_ATTENUATION, l.attenuation[2])
            if isinstance(l, SpotLight):
                gl.glLightfv(L, gl.GL_SPOT_DIRECTION, l.direction)
                gl.glLightf(L, gl.GL_SPOT_CUTOFF, l.spot_cutoff)
                gl.glLightf(L, gl.GL_SPOT_EXPONENT, l.spot_exponent)
        f = scene.fog
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
        gl.glFogfv(gl.GL_FOG_COLOR, f.color)
        gl.glFogf(gl.GL_FOG_START, f.start)
        gl.glFogf(gl.GL_FOG_END, f.end)
        instances = [(n.mesh, w) for n, w, _ in scene.instances()]
        order = [i for i in instances if not i[0].material.blended] + [i for i in instances if i[0].material.blended]
        for mesh, world in order:
            m = mesh.material
            gl.glPushMatrix()
            gl.glMultMatrixf(world.T.astype(np.float32))
            gl.glEnable(gl.GL_LIGHTING)
            if m.shading == "phong":
                gl.glShadeModel(gl.GL_PHONG_WIN)          # softgl.gl's (Mesa has no Phong shading)
            else:
                gl.glShadeModel(gl.GL_FLAT if m.shading == "flat" else gl.GL_SMOOTH)
            face = gl.GL_FRONT_AND_BACK
            gl.glMaterialfv(face, gl.GL_AMBIENT, m.ambient)
            gl.glMaterialfv(face, gl.GL_DIFFUSE, [*m.diffuse[:3], m.diffuse[3] * m.alpha])
            gl.glMaterialfv(face, gl.GL_SPECULAR, m.specular)
            gl.glMaterialfv(face, gl.GL_EMISSION, m.emission)
            gl.glMaterialf(face, gl.GL_SHININESS, m.shininess)
            if m.double_sided:
                gl.glDisable(gl.GL_CULL_FACE)
                gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
            else:
                gl.glEnable(gl.GL_CULL_FACE)
                gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 0)
            if m.blended:
                gl.glEnable(gl.GL_BLEND)
                gl.glBlendFuncSeparate(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ONE, gl.GL_ONE_MINUS_SRC_ALPHA)
                gl.glDepthMask(gl.GL_FALSE)
            gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
            gl.glVertexPointer(3, gl.GL_DOUBLE, 0, mesh.positions)
            gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
            gl.glNormalPointer(gl.GL_DOUBLE, 0, mesh.normals)
            if mesh.colors is not None:
                gl.glEnable(gl.GL_COLOR_MATERIAL)
                gl.glColorMaterial(face, gl.GL_AMBIENT_AND_DIFFUSE)
                gl.glEnableClientState(gl.GL_COLOR_ARRAY)
                gl.glColorPointer(4, gl.GL_DOUBLE, 0, mesh.colors)
            if m.diffuse_texture is not None:
                img = m.diffuse_texture.image[::-1].copy()
                gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
                tex = gl.glGenTextures(1)
                gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
                gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
                gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
                gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
                gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, img.shape[1], img.shape[0], 0, gl.GL_RGB,
                                gl.GL_UNSIGNED_BYTE, img)
                gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
                gl.glEnable(gl.GL_TEXTURE_2D)
                gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
                gl.glTexCoordPointer(2, gl.GL_DOUBLE, 0, mesh.texcoords)
            gl.glDrawElements(gl.GL_TRIANGLES, mesh.indices.size, gl.GL_UNSIGNED_INT, mesh.indices.astype(np.uint32))
            for state in (gl.GL_TEXTURE_COORD_ARRAY, gl.GL_COLOR_ARRAY, gl.GL_NORMAL_ARRAY, gl.GL_VERTEX_ARRAY):
                gl.glDisableClientState(state)
            gl.glDisable(gl.GL_TEXTURE_2D)
            gl.glDisable(gl.GL_COLOR_MATERIAL)
            gl.glDisable(gl.GL_BLEND)
            gl.glDepthMask(gl.GL_TRUE)
            gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SINGLE_COLOR)
            gl.glPopMatrix()
    return draw


def test_scene_matches_the_gl_program_pixel_for_pixel():
    scene = build_scene()
    got = softgl.render(scene, W, H).color
    ref = render_softgl(gl_program(scene), W, H)
    assert len(np.unique(ref[..., :3].reshape(-1, 3), axis=0)) > 100, "the GL image is nearly blank"
    d = np.abs(got.astype(int) - ref.astype(int)).max()
    assert d == 0, f"scene API and softgl.gl differ by up to {d}/255"


def test_phong_shading_is_gl_phong_win_pixel_for_pixel():
    """``Material(shading="phong")`` runs the function GL_PHONG_WIN runs in the rasterizer: GL's
    equation per fragment, so the scene and the facade give the same pixels (and differ from
    Gouraud shading)."""
    scene = build_scene()
    gouraud = softgl.render(scene, W, H).color
    for node, _, _ in scene.instances():
        if node.mesh.material.shading == "smooth":
            node.mesh.material.shading = "phong"
    got = softgl.render(scene, W, H).color
    ref = render_softgl(gl_program(scene), W, H)
    d = np.abs(got.astype(int) - ref.astype(int)).max()
    assert d == 0, f"scene API and softgl.gl's GL_PHONG_WIN differ by up to {d}/255"
    assert (np.abs(got.astype(int) - gouraud.astype(int)).max(axis=2) > 4).sum() > 100


def test_the_gl_program_matches_mesa(mesa):
    scene = build_scene()
    ref = mesa.render(gl_program(scene), W, H)
    got = softgl.render(scene, W, H).color
    assert_images_match("scene_vs_mesa", ref, got)


def test_changing_the_scene_changes_the_image():
    """The comparison above is not vacuous: moving one light changes pixels."""
    scene = build_scene()
    before = softgl.render(scene, W, H).color
    scene.lights[1].position = np.array([-2.0, 2.0, 2.0])
    after = softgl.render(scene, W, H).color
    assert (np.abs(before.astype(int) - after.astype(int)).max(axis=2) > 8).sum() > 200
