"""Environment mapping, image-based light, ambient occlusion, tone mapping, sRGB and
supersampling, each against a case with a known answer."""
import numpy as np
import pytest

import softgl
from softgl.scene import DirectionalLight, Material, Mesh, OrthographicCamera, PerspectiveCamera, Scene
from softgl.scene import transform as T
from softgl.scene.ambient_occlusion import AmbientOcclusion
from softgl.scene.environment import Environment, linear_to_srgb

W = H = 48


def uniform(rgb, h=16):
    return Environment(np.ones((h, 2 * h, 3)) * np.asarray(rgb, float), background=False)


def sphere_scene(material, env):
    scene = Scene(ambient=(0, 0, 0, 1))
    scene.environment = env
    scene.add(Mesh.sphere(1.0, 64, 32, material=material))
    scene.add(OrthographicCamera(height=2.4, width=2.4).look_at((0, 0, 5)))
    scene.lights = [DirectionalLight((0, 0, -1), diffuse=(0, 0, 0), specular=(0, 0, 0))]
    return scene


def inner(mask):
    m = mask.copy()
    for _ in range(2):
        m[1:] &= m[:-1].copy(); m[:-1] &= m[1:].copy(); m[:, 1:] &= m[:, :-1].copy(); m[:, :-1] &= m[:, 1:].copy()
    return m


def test_ibl_furnace_lambert_reflects_its_albedo():
    """Under a uniform environment of radiance 1 a Lambertian sphere of albedo b shows b everywhere."""
    r = softgl.render(sphere_scene(Material(model="lambert", diffuse=(0.7, 0.5, 0.3)), uniform(1.0)), W, H)
    px = r.color[inner(r.mask)][:, :3].astype(float)
    assert np.abs(px - np.array([0.7, 0.5, 0.3]) * 255).max() <= 2


def test_ibl_furnace_metal_reflects_no_more_than_arrives():
    r = softgl.render(sphere_scene(Material(model="gltf_pbr", diffuse=(1, 1, 1), metallic=1.0, roughness=0.5),
                                   uniform(1.0)), W, H)
    px = r.color[inner(r.mask)][:, :3].astype(float) / 255
    assert px.max() <= 1.0 and px.mean() > 0.85            # Smith masking loses a little energy, never adds


def test_mirror_reflects_the_environment():
    env = uniform((0.2, 0.6, 0.9))
    r = softgl.render(sphere_scene(Material(model="lambert", diffuse=(0, 0, 0), reflection=1.0), env), W, H)
    assert np.abs(r.color[inner(r.mask)][:, :3].astype(float) - np.array([0.2, 0.6, 0.9]) * 255).max() <= 1


def test_mirror_shows_the_direction_it_reflects():
    """Seen head-on, the sphere's centre reflects the direction behind the camera (+z); its top
    edge reflects straight up (+y)."""
    h = 32
    from softgl.scene.environment import _grid, uv_to_directions
    v, u = _grid(h, 2 * h)
    d = uv_to_directions(u, v)
    img = np.stack([(d[..., 0] > 0.5), (d[..., 1] > 0.5), (d[..., 2] > 0.5)], -1).astype(float)
    r = softgl.render(sphere_scene(Material(model="lambert", diffuse=(0, 0, 0), reflection=1.0),
                                   Environment(img, background=False)), 64, 64)
    assert tuple(r.color[32, 32, :3] > 128) == (False, False, True)       # +z
    assert tuple(r.color[6, 32, :3] > 128) == (False, True, False)        # near the top: +y


def test_glass_mixes_reflection_and_refraction_by_fresnel():
    """In a uniform environment reflection and refraction both see it: colour = env (F + (1 - F) b)."""
    env = uniform(0.8)
    r = softgl.render(sphere_scene(Material(model="lambert", diffuse=(0.5, 0.5, 0.5), ior=1.5), env), W, H)
    centre = r.color[H // 2, W // 2, 0] / 255
    F = ((1.5 - 1) / (1.5 + 1)) ** 2
    assert abs(centre - 0.8 * (F + (1 - F) * 0.5)) <= 1.5 / 255


def test_ambient_occlusion_darkens_the_corner_and_can_be_switched_off():
    def scene(ao):
        s = Scene(ambient=(1, 1, 1, 1))
        s.ambient_occlusion = ao
        s.add(Mesh.plane(6.0, material=Material(model="lambert", diffuse=(0.8, 0.8, 0.8), ambient=(0.8, 0.8, 0.8))))
        s.add(Mesh.cube(1.0, material=Material(model="lambert", diffuse=(0.8, 0.8, 0.8))), T.translate(0, 0.5, 0))
        s.lights = [DirectionalLight((0, -1, 0), diffuse=(0, 0, 0), specular=(0, 0, 0))]
        s.add(PerspectiveCamera(fov=40).look_at((0, 3.0, 3.0), (0, 0, 0)))
        return softgl.render(s, 96, 72)
    off, on = scene(None), scene(AmbientOcclusion(radius=0.6, samples=32))
    floor_off = off.color[off.ids == 1][:, 0].astype(int)
    assert floor_off.max() - floor_off.min() <= 1                        # no AO: flat ambient
    # next to the cube's base the floor is darker than far from it
    cube = on.ids == 2
    around = cube.copy()
    for _ in range(3):
        around[1:] |= around[:-1].copy(); around[:-1] |= around[1:].copy()
        around[:, 1:] |= around[:, :-1].copy(); around[:, :-1] |= around[:, 1:].copy()
    near = on.color[..., 0][around & (on.ids == 1)]
    far = on.color[-3:, :, 0][on.ids[-3:] == 1]
    assert near.min() < far.mean() - 60 and near.mean() < far.mean() - 10 and far.min() >= 200


def test_tone_mapping_and_srgb():
    def emitted(e, **settings):
        s = Scene(ambient=(0, 0, 0, 1))
        for k, v in settings.items():
            setattr(s, k, v)
        s.add(Mesh.plane(4.0, material=Material(model="lambert", diffuse=(0, 0, 0), ambient=(0, 0, 0), emission=(e, e, e))),
              T.rotate(90, (1, 0, 0)))
        s.lights = [DirectionalLight((0, 0, -1), diffuse=(0, 0, 0), specular=(0, 0, 0))]
        s.add(OrthographicCamera(height=2.0, width=2.0).look_at((0, 0, 3)))
        return softgl.render(s, 8, 8).color[4, 4, 0]
    assert emitted(3.0, tone_mapping="reinhard") == round(255 * 3 / 4)
    assert emitted(0.5, srgb=True, tone_mapping="reinhard", exposure=3.0) == round(255 * float(linear_to_srgb(0.6)))
    assert emitted(0.5, srgb=True) == 188                                 # sRGB(0.5) = 0.735
    assert emitted(2.0) == 255                                            # clamp


def test_supersampling_softens_edges_only():
    s = Scene(ambient=(0, 0, 0, 1))
    s.add(Mesh([[-0.6, -1.2, 0], [0.55, -1.2, 0], [0.1, 1.3, 0]], [[0, 1, 2]],
               material=Material(lit=False, diffuse=(1, 1, 1))))
    s.add(OrthographicCamera(height=2.0, width=2.0).look_at((0, 0, 3)))
    one, four = softgl.render(s, 32, 32).color[..., 0], softgl.render(s, 32, 32, supersample=4).color[..., 0]
    assert set(np.unique(one)) <= {0, 255}
    partial = (four > 0) & (four < 255)
    assert partial.sum() > 20 and np.all(four[(one == 255) & ~partial] == 255)
    assert abs(four.astype(float).sum() / 255 - one.astype(float).sum() / 255) < 0.03 * one.sum() / 255


@pytest.mark.parametrize("make, message", [
    (lambda: Material(ior=0.9), "ior"), (lambda: Material(reflection=1.5), "reflection"),
    (lambda: Environment(np.ones((10, 30, 3))), "equirectangular"),
    (lambda: Environment(np.full((8, 16, 3), -1.0)), "non-negative"),
    (lambda: AmbientOcclusion(radius=0), "radius"), (lambda: AmbientOcclusion(samples=0), "samples"),
    (lambda: softgl.render(Scene(), 8, 8, supersample=5), "supersample"),
])
def test_bad_parameters(make, message):
    with pytest.raises(ValueError, match=message):
        make()


def test_blended_meshes_do_not_depend_on_scene_order():
    """One mesh of two translucent squares (near and far) around another mesh's square in the
    middle: sorting whole meshes cannot order them (their centres coincide); sorting their
    triangles gives GL's 'over', near on middle on far, in either scene order."""
    def square(z):
        return np.array([[-0.5, -0.5, z], [0.5, -0.5, z], [0.5, 0.5, z], [-0.5, 0.5, z]])

    def scene(order):
        s = Scene(background=(0.1, 0.1, 0.1, 1))
        pair = Mesh(np.concatenate([square(-0.5), square(-1.5)]), [[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]],
                    material=Material(lit=False, diffuse=(1, 0, 0), alpha=0.5, alpha_mode="blend"))
        middle = Mesh(square(-1.0), [[0, 1, 2], [0, 2, 3]],
                      material=Material(lit=False, diffuse=(0, 0, 1), alpha=0.5, alpha_mode="blend"))
        for mesh in ((pair, middle) if order == 0 else (middle, pair)):
            s.add(mesh)
        s.add(OrthographicCamera(height=2.0, width=2.0, near=0.1, far=10).look_at((0, 0, 1)))
        return softgl.render(s, 32, 32).color
    a, b = scene(0), scene(1)
    assert np.array_equal(a, b)
    over = lambda src, dst: 0.5 * np.asarray(src, float) + 0.5 * np.asarray(dst, float)      # noqa: E731
    want = over((1, 0, 0), over((0, 0, 1), over((1, 0, 0), (0.1, 0.1, 0.1))))
    assert np.abs(a[16, 16, :3] / 255 - want).max() <= 1.5 / 255


def test_multisampling_smooths_edges_like_supersampling():
    s = Scene(ambient=(0, 0, 0, 1), background=(0, 0, 0, 1))
    s.add(Mesh([[-0.6, -1.2, 0], [0.55, -1.2, 0], [0.1, 1.3, 0]], [[0, 1, 2]],
               material=Material(lit=False, diffuse=(1, 1, 1))))
    s.add(OrthographicCamera(height=2.0, width=2.0).look_at((0, 0, 3)))
    one = softgl.render(s, 32, 32).color[..., 0].astype(float)
    assert set(np.unique(one)) <= {0.0, 255.0}            # aliased without
    ms = softgl.render(s, 32, 32, multisample=4).color[..., 0].astype(float)
    ss = softgl.render(s, 32, 32, supersample=4).color[..., 0].astype(float)
    assert ((ms > 0) & (ms < 255)).sum() > 20
    assert np.abs(ms - ss).max() <= 1                    # a flat colour: coverage is all that differs
    with pytest.raises(ValueError, match="not both"):
        softgl.render(s, 8, 8, supersample=2, multisample=2)
