"""Depth, normals and ids against analytic answers; cameras against their projections."""
import math

import numpy as np
import pytest

import softgl
from softgl.scene import (IntrinsicsCamera, Material, Mesh, Node, OrthographicCamera, PerspectiveCamera, Scene,
                          transform as T)

W, H = 80, 60


def test_depth_and_normals_of_a_tilted_plane_are_exact():
    """Each pixel's depth is where its ray meets the plane; the normal is the plane's."""
    scene = Scene()
    tilt = T.translate(0, 0, -4) @ T.rotate(35, (1, 0, 0)) @ T.rotate(-20, (0, 1, 0))
    scene.add(Mesh.plane(4.0, material=Material(double_sided=True)), tilt @ T.rotate(90, (1, 0, 0)))
    scene.add(PerspectiveCamera(fov=50, near=0.5, far=20))            # at the origin, looking down -z
    r = softgl.render(scene, W, H)
    n_world = tilt[:3, :3] @ [0, 0, 1.0]
    p0 = tilt[:3, 3]
    ys, xs = np.nonzero(r.mask)
    assert len(ys) > 0.5 * W * H
    tan = math.tan(math.radians(25))

    def ray_depth(ox, oy):
        """Where the ray through the pixel centre moved by (ox, oy) pixels meets the plane."""
        dx = ((xs + 0.5 + ox) / W * 2 - 1) * tan * W / H
        dy = (1 - (ys + 0.5 + oy) / H * 2) * tan
        rays = np.stack([dx, dy, -np.ones_like(dx)], 1)            # points on the ray have -z = t
        return (p0 @ n_world) / (rays @ n_world)
    # the rasterizer puts vertices on a 1/256-pixel grid: the depth is the ray's at the centre
    # within half a grid step either way (and float32's rounding)
    near = [ray_depth(ox, oy) for ox in (-1 / 512, 1 / 512) for oy in (-1 / 512, 1 / 512)]
    lo, hi = np.min(near, axis=0) * (1 - 1e-6), np.max(near, axis=0) * (1 + 1e-6)
    assert np.all((r.depth[ys, xs] >= lo) & (r.depth[ys, xs] <= hi))
    assert np.allclose(r.depth[ys, xs], ray_depth(0, 0), rtol=1e-4)
    sign = np.sign(r.normals[ys[0], xs[0]] @ n_world)
    assert np.allclose(r.normals[ys, xs], sign * n_world, atol=1e-5)
    assert np.all(np.isinf(r.depth[~r.mask])) and not r.normals[~r.mask].any()


def test_orthographic_depth_is_the_distance_along_the_view_axis():
    scene = Scene()
    scene.add(Mesh.cube(1.0), T.translate(0, 0, -3))
    scene.add(OrthographicCamera(height=2.0, near=0.1, far=10))
    r = softgl.render(scene, W, H)
    front = r.depth[H // 2 - 5:H // 2 + 5, W // 2 - 5:W // 2 + 5]
    assert np.allclose(front, 2.5, atol=1e-6)                  # the cube's front face, 3 - 0.5 away
    assert r.mask.sum() == (H // 2) ** 2                        # a 1x1 square, 30 px a side in a 2-unit, 60 px view


def test_ids_follow_nodes_and_coverage_matches_the_colour_image():
    scene = Scene(background=(0, 0, 0, 1))
    scene.add(Mesh.sphere(0.6), T.translate(-0.8, 0, 0), id=7)
    group = scene.add(Node(transform=T.translate(0.8, 0, 0)))
    group.add(Mesh.cube(0.8, material=Material(diffuse=(1, 1, 1))))
    scene.add(PerspectiveCamera(fov=40).look_at((0, 0, 4)))
    r = softgl.render(scene, W, H)
    assert set(np.unique(r.ids)) == {0, 7, 1}
    assert r.ids[H // 2, W // 4] == 7 and r.ids[H // 2, 3 * W // 4] == 1
    drawn = np.any(r.color[..., :3] != 0, axis=2)
    assert (drawn & ~r.mask).sum() == 0                           # nothing drawn outside the id mask
    assert (r.mask & ~drawn).sum() < 0.02 * r.mask.sum()           # only unlit (black) pixels inside it
    assert r.primitive_ids[H // 2, W // 4] >= 0 and r.primitive_ids[0, 0] == -1


def test_intrinsics_put_points_on_their_pixels():
    """A fronto-parallel rectangle projects to u = fx X / Z + cx, v = fy Y / Z + cy (OpenCV's
    convention, pixel (0, 0)'s centre at (0, 0)): exactly the pixels whose centres fall inside
    are covered."""
    fx, fy, cx, cy = 70.0, 65.0, 37.3, 25.8
    cam = IntrinsicsCamera(fx, fy, cx, cy, W, H, near=0.1, far=10)
    X0, X1, Y0, Y1, Z = -0.31, 0.42, -0.27, 0.13, 2.0            # OpenCV camera space: y down, z forward
    scene = Scene()
    quad = Mesh([[X0, -Y0, -Z], [X1, -Y0, -Z], [X1, -Y1, -Z], [X0, -Y1, -Z]], [[0, 1, 2], [0, 2, 3]],
                material=Material(lit=False, diffuse=(1, 1, 1), double_sided=True))
    scene.add(quad)
    scene.add(cam)
    r = softgl.render(scene, W, H)
    u0, u1 = fx * X0 / Z + cx, fx * X1 / Z + cx
    v0, v1 = fy * Y0 / Z + cy, fy * Y1 / Z + cy
    v, u = np.mgrid[0:H, 0:W]
    expected = (u > u0) & (u < u1) & (v > v0) & (v < v1)
    assert expected.sum() > 300 and np.array_equal(r.mask, expected)


def test_centred_intrinsics_equal_a_perspective_camera():
    f = (H / 2) / math.tan(math.radians(20))
    a = IntrinsicsCamera(f, f, (W - 1) / 2, (H - 1) / 2, W, H, near=0.5, far=20)
    b = PerspectiveCamera(fov=40, near=0.5, far=20)
    assert np.allclose(a.clip_from_eye(W / H), b.clip_from_eye(W / H))


def test_save_and_notebook_display(tmp_path):
    from PIL import Image
    scene = Scene()
    scene.add(Mesh.teapot(0.8, material=Material(diffuse=(0.8, 0.5, 0.2), specular=(1, 1, 1), shininess=30)))
    r = softgl.render(scene, W, H)
    assert np.array_equal(np.asarray(Image.open(r.save(tmp_path / "c.png"))), r.color)
    for name in ("depth", "normals", "ids"):
        r.save(tmp_path / f"{name}.png", name)
        assert np.array_equal(np.load(r.save(tmp_path / f"{name}.npy", name)), r.output(name))
    assert r._repr_png_().startswith(b"\x89PNG") and scene._repr_png_().startswith(b"\x89PNG")
    with pytest.raises(ValueError, match="should end in"):
        r.save(tmp_path / "x.txt")
    with pytest.raises(ValueError, match="unknown output"):
        r.output("albedo")


def test_a_scene_without_camera_or_lights_is_framed_and_lit():
    scene = Scene()
    scene.add(Mesh.torus(), T.translate(10, 5, -3) @ T.scale(3))
    r = softgl.render(scene, W, H)
    ys, xs = np.nonzero(r.mask)
    assert xs.min() > 0 and xs.max() < W - 1 and ys.min() > 0 and ys.max() < H - 1   # all in view
    assert xs.max() - xs.min() > 0.6 * W                            # and filling it
    assert abs((xs.min() + xs.max()) / 2 - W / 2) < 0.05 * W
    assert r.color[r.mask][:, :3].mean() > 40                       # lit by the default lights


@pytest.mark.parametrize("make, message", [
    (lambda: Mesh([[0, 0, 0], [1, 0, 0]], [[0, 1, 2]]), "outside 0..1"),
    (lambda: Mesh([[0, 0, 0], [1, 0, 0], [0, np.nan, 0]]), "row 2 is not finite"),
    (lambda: Mesh(np.zeros((3, 2))), r"shape \(N, 3\)"),
    (lambda: Mesh(np.zeros((3, 3)), normals=np.zeros((2, 3))), "2 rows but there are 3"),
    (lambda: Material(shininess=-1), "shininess must be in"),
    (lambda: Material(shinyness=3), "unknown material key 'shinyness'"),
    (lambda: Material(alpha_mode="glass"), "alpha_mode"),
    (lambda: PerspectiveCamera(near=2, far=1), "far"),
    (lambda: PerspectiveCamera(fov=190), "fov"),
    (lambda: softgl.SpotLight(spot_cutoff=120), "spot_cutoff"),
    (lambda: softgl.PointLight(attenuation=(0, 0, 0)), "attenuation"),
    (lambda: softgl.DirectionalLight((0, 0, 0)), "zero vector"),
    (lambda: softgl.Texture(np.zeros((4, 4, 5), np.uint8)), "array"),
    (lambda: softgl.Texture(np.zeros((4, 4, 3), np.uint8), wrap="wrap"), "wrap must be one of"),
    (lambda: softgl.render(Scene(), 0, 10), "width"),
    (lambda: softgl.render("scene.obj"), "needs a softgl Scene"),
    (lambda: Scene().add(42), "Nodes and Meshes"),
    (lambda: Node(id=0), "node id"),
])
def test_bad_input_is_rejected_with_a_message_naming_it(make, message):
    with pytest.raises(ValueError, match=message):
        make()


def test_more_lights_than_gl_has():
    """Twelve lights (GL has 8) each add their term: twelve dim lights equal one bright one."""
    from softgl.scene import DirectionalLight
    def scene(lights):
        s = Scene(ambient=(0, 0, 0, 1))
        s.add(Mesh.sphere(1.0, 32, 16, material=Material(diffuse=(1, 1, 1))))
        s.add(PerspectiveCamera(fov=40).look_at((0, 0, 4)))
        for light in lights:
            s.add(light)
        return s
    many = softgl.render(scene([DirectionalLight((-1, -1, -1), diffuse=(0.06, 0.05, 0.04), specular=(0, 0, 0))
                                for _ in range(12)]), W, H).color.astype(int)
    one = softgl.render(scene([DirectionalLight((-1, -1, -1), diffuse=(0.72, 0.6, 0.48), specular=(0, 0, 0))]),
                        W, H).color.astype(int)
    assert one[..., :3].max() > 150 and np.abs(many - one).max() <= 1


def test_texture_from_an_image_file(tmp_path):
    from PIL import Image
    img = np.zeros((4, 8, 3), np.uint8)
    img[0, 0] = [255, 0, 0]                      # the file's top-left texel
    Image.fromarray(img).save(tmp_path / "t.png")
    tex = softgl.Texture(tmp_path / "t.png", min_filter="nearest", mag_filter="nearest")
    assert tex.size == (8, 4) and tex.source.endswith("t.png")
    scene = Scene()
    quad = Mesh([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], [[0, 1, 2], [0, 2, 3]],
                texcoords=[[0, 0], [1, 0], [1, 1], [0, 1]], material=Material(lit=False, diffuse=(1, 1, 1),
                                                                           diffuse_texture=tex))
    scene.add(quad)
    scene.add(OrthographicCamera(height=2.0, width=2.0).look_at((0, 0, 1)))
    r = softgl.render(scene, 16, 8)
    assert tuple(r.color[0, 0, :3]) == (255, 0, 0) and not r.color[-1, -1, :3].any()    # (0, 1) is the top left


def test_background_and_ambient_are_checked_when_set():
    """As the constructor checks them: RGB gets alpha 1, anything else names the problem."""
    s = Scene()
    s.background = (0.2, 0.3, 0.4)
    assert np.array_equal(s.background, (0.2, 0.3, 0.4, 1.0))
    assert tuple(softgl.render(s, 4, 4).color[0, 0]) == (51, 76, 102, 255)
    s.ambient = [0.1, 0.1, 0.1, 1.0]
    for name, bad in (("background", (0.2, 0.3)), ("background", "red"), ("ambient", (0.1, float("nan"), 0.1))):
        with pytest.raises(ValueError, match=f"{name} must be 3 or 4 finite numbers"):
            setattr(s, name, bad)
