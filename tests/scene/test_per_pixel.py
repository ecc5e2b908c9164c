"""The per-pixel path: Phong shading of GL's equation against the equation evaluated
analytically, shadows of known shape, normal and bump maps, expressive models."""
import math

import numpy as np
import pytest

import softgl
from softgl.scene import (DirectionalLight, Material, Mesh, OrthographicCamera, PerspectiveCamera, PointLight,
                          Scene, SpotLight, Texture, transform as T)

W, H = 96, 72


def gl_equation(p, n, v, material, light_pos, light, scene_ambient):
    """GL 2.1's lighting equation (section 2.14.1) for one positional light, per point."""
    l = light_pos - p
    d = np.linalg.norm(l, axis=1, keepdims=True)
    l = l / d
    att = 1.0 / (light.attenuation[0] + light.attenuation[1] * d + light.attenuation[2] * d * d)
    n_dot_l = np.einsum("ij,ij->i", n, l)[:, None]
    h = l + v
    h /= np.linalg.norm(h, axis=1, keepdims=True)
    n_dot_h = np.maximum(np.einsum("ij,ij->i", n, h), 0)[:, None]
    spec = np.where(n_dot_l > 0, n_dot_h ** material.shininess, 0.0)
    c = (material.emission[:3] + material.ambient[:3] * scene_ambient[:3]
         + att * (material.ambient[:3] * light.ambient[:3] + np.maximum(n_dot_l, 0) * material.diffuse[:3] * light.diffuse[:3]
                  + spec * material.specular[:3] * light.specular[:3]))
    return np.clip(c, 0, 1)


def test_phong_shading_is_gls_equation_per_pixel():
    """A two-triangle floor under a near point light: Gouraud misses the highlight between
    the vertices; Phong shading matches the equation at every pixel within 1/255."""
    material = Material(ambient=(0.2, 0.1, 0.1), diffuse=(0.6, 0.5, 0.4), specular=(0.9, 0.9, 0.9), shininess=40,
                        emission=(0.02, 0.02, 0.05), shading="phong")
    light = PointLight((0.2, 0.6, 0.3), diffuse=(1, 1, 1), specular=(1, 1, 1), ambient=(0.1, 0.1, 0.1),
                       attenuation=(1.0, 0.2, 0.1))
    scene = Scene(ambient=(0.2, 0.2, 0.2, 1))
    scene.add(Mesh.plane(4.0, material=material))
    scene.add(light)
    cam = scene.add(PerspectiveCamera(fov=50, near=0.5, far=20).look_at((0, 2.5, 2.5), (0, 0, 0)))
    r = softgl.render(scene, W, H)
    ys, xs = np.nonzero(r.mask)
    # each pixel's point on the floor y = 0, from the camera ray through its centre
    eye = cam.position
    tan = math.tan(math.radians(25))
    ndc_x, ndc_y = (xs + 0.5) / W * 2 - 1, 1 - (ys + 0.5) / H * 2
    rays = np.stack([ndc_x * tan * W / H, ndc_y * tan, -np.ones_like(ndc_x)], 1) @ cam.pose[:3, :3].T
    p = eye + rays * (-eye[1] / rays[:, 1])[:, None]
    v = eye - p
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    want = gl_equation(p, np.tile([0.0, 1.0, 0.0], (len(p), 1)), v, material, light.position, light,
                       scene.ambient)
    got = r.color[ys, xs, :3] / 255.0
    assert np.abs(got - want).max() * 255 <= 1.0 + 1e-9
    gouraud = softgl.render(scene_with(scene, shading="smooth"), W, H).color[ys, xs, :3] / 255.0
    assert np.abs(gouraud - want).max() * 255 > 40            # the comparison the course makes


def scene_with(scene, **material):
    for node, _, _ in scene.instances():
        node.mesh.material = node.mesh.material.copy(**material)
    return scene


def test_square_occluder_casts_a_square_shadow():
    """A 1x1 square 1 above a floor, light straight down: the shadow is the square's outline
    to within a pixel, and its area is the square's."""
    scene = Scene(ambient=(0, 0, 0, 1))
    floor = Material(diffuse=(0.8, 0.8, 0.8), ambient=(0, 0, 0))
    scene.add(Mesh.plane(4.0, material=floor))
    occluder = Mesh([[-0.5, 1, -0.5], [0.5, 1, -0.5], [0.5, 1, 0.5], [-0.5, 1, 0.5]], [[0, 2, 1], [0, 3, 2]],
                    material=Material(diffuse=(0.2, 0.2, 0.2), double_sided=True, lit=False))
    scene.add(occluder, T.translate(0.3, 0, -0.2))
    scene.add(DirectionalLight((0, -1, 0), diffuse=(1, 1, 1), specular=(0, 0, 0), shadows=True))
    scene.add(OrthographicCamera(height=4.0, width=4.0).look_at((0, 5, 0), (0, 0, 0), up=(0, 0, -1)))
    scene.shadow_settings.pcf = 0
    scene.camera.near = 4.5                      # past the occluder (4 away): only the floor is seen
    r = softgl.render(scene, 200, 200)           # 50 px per unit
    dark = (r.ids == 1) & (r.color[..., 0] < 100)
    ys, xs = np.nonzero(dark)
    # the square covers x in [-0.2, 0.8], z in [-0.7, 0.3]: pixels (x + 2) * 50, (z + 2) * 50
    assert abs(xs.min() - 90) <= 1 and abs(xs.max() + 1 - 140) <= 1
    assert abs(ys.min() - 65) <= 1 and abs(ys.max() + 1 - 115) <= 1
    assert abs(dark.sum() - 2500) <= 4 * 50                    # area within a pixel of its edge
    lit = (r.ids == 1) & ~dark
    assert np.allclose(r.color[lit][:, 0], 204, atol=1)         # 0.8 x 1 outside the shadow


@pytest.mark.parametrize("light", [SpotLight((0, 3, 0), (0, -1, 0), spot_cutoff=60, shadows=True),
                                   PointLight((0, 3, 0), shadows=True)], ids=["spot", "point"])
def test_spot_and_point_light_shadows(light):
    """A sphere between a light above and a floor: the floor under it is dark, around it lit."""
    scene = Scene(ambient=(0, 0, 0, 1))
    scene.add(Mesh.plane(6.0, 8, material=Material(diffuse=(0.8, 0.8, 0.8), ambient=(0, 0, 0))))
    scene.add(Mesh.sphere(0.5), T.translate(0, 1.5, 0))
    scene.add(light)
    scene.add(OrthographicCamera(height=4.0, width=4.0).look_at((0, 5, 0), (0, 0, 0), up=(0, 0, -1)))
    scene.camera.near = 4.2          # past the sphere: only the floor is seen
    r = softgl.render(scene, 80, 80)
    centre = r.color[38:42, 38:42, 0]
    ring = r.color[40, [8, 12, 68, 72], 0]
    assert centre.max() < 10 and ring.min() > 40
    # a sphere of radius 0.5 at height 1.5 under a light at 3: shadow radius ~ 0.5 * 3 / 1.5 = 1 unit = 20 px
    dark = (r.color[..., 0] < 10) & r.mask
    assert abs(math.sqrt(dark.sum() / math.pi) - 20) < 3


def _lit_quad(material, light_dir=(0.0, 0.0, -1.0), specular=(0, 0, 0)):
    scene = Scene(ambient=(0, 0, 0, 1))
    quad = Mesh([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], [[0, 1, 2], [0, 2, 3]],
                texcoords=[[0, 0], [1, 0], [1, 1], [0, 1]], material=material)
    scene.add(quad)
    scene.add(DirectionalLight(light_dir, diffuse=(1, 1, 1), specular=specular))
    scene.add(OrthographicCamera(height=2.0, width=2.0).look_at((0, 0, 3)))
    return softgl.render(scene, 32, 32).color[..., :3].astype(float)


def test_normal_map_tilts_the_normal():
    """A flat normal map (0.5, 0.5, 1) changes nothing; one tilted by 60 degrees about the
    tangent frame's x axis gives Lambert's cos 60 under a head-on light."""
    plain = _lit_quad(Material(model="lambert", diffuse=(1, 1, 1)))
    flat = np.full((4, 4, 3), [128, 128, 255], np.uint8)
    same = _lit_quad(Material(model="lambert", diffuse=(1, 1, 1), normal_texture=Texture(flat)))
    assert np.abs(plain - same).max() <= 1
    t = math.radians(60)
    tilted = np.full((4, 4, 3), np.rint((np.array([math.sin(t), 0, math.cos(t)]) * 0.5 + 0.5) * 255), np.uint8)
    img = _lit_quad(Material(model="lambert", diffuse=(1, 1, 1), normal_texture=Texture(tilted)))
    n = tilted[0, 0] / 255 * 2 - 1                                   # the direction the map stores
    assert abs(img[16, 16, 0] - 255 * n[2] / np.linalg.norm(n)) <= 1.5      # n . l with l = +z
    assert abs(255 * n[2] / np.linalg.norm(n) - 255 * math.cos(t)) < 2


def test_bump_map_ramp_tilts_the_normal():
    """A height ramp along s bends the normal against the slope; a constant height does not."""
    plain = _lit_quad(Material(model="lambert", diffuse=(1, 1, 1)), (0.6, 0.0, -0.8))
    const = np.full((16, 16), 128, np.uint8)
    assert np.abs(_lit_quad(Material(model="lambert", diffuse=(1, 1, 1), bump_texture=Texture(const)),
                            (0.6, 0.0, -0.8)) - plain).max() <= 1
    ramp = np.tile(np.linspace(0, 255, 16).astype(np.uint8), (16, 1))
    bumped = _lit_quad(Material(model="lambert", diffuse=(1, 1, 1), bump_texture=Texture(ramp), bump_scale=4.0),
                       (0.6, 0.0, -0.8))
    # the light comes from -x (it travels along +x); the surface rises towards +x, so its
    # normal tips towards -x, towards the light
    assert bumped[16, 16, 0] > plain[16, 16, 0] + 5


def test_toon_bands_and_outline():
    scene = Scene(ambient=(0, 0, 0, 1), background=(1, 1, 1, 1))
    scene.add(Mesh.sphere(1.0, 64, 32, material=Material(model="toon", diffuse=(0.9, 0.3, 0.2), toon_bands=3,
                                                         specular=(0, 0, 0), outline=2)))
    scene.add(DirectionalLight((-0.3, -0.3, -1)))
    scene.add(OrthographicCamera(height=2.4, width=2.4).look_at((0, 0, 5)))
    r = softgl.render(scene, 64, 64)
    inside = r.color[r.mask][:, :3]
    levels = {tuple(c) for c in inside}
    assert (0, 0, 0) in levels                                      # the outline
    assert len(levels) <= 5                                          # 3 bands, the outline, the dark side


@pytest.mark.parametrize("params, message", [
    (dict(model="glossy"), "material model"), (dict(roughness=-0.1), "roughness"), (dict(sigma=3), "sigma"),
    (dict(minnaert_k=-1), "minnaert_k"), (dict(toon_bands=0), "toon_bands"), (dict(distribution="phong"),
                                                                              "distribution"),
    (dict(shading="gouraud"), "shading"), (dict(wrap=2), "wrap")])
def test_bad_model_parameters(params, message):
    with pytest.raises(ValueError, match=message):
        Material(**params)


def test_shadow_settings_are_checked():
    from softgl.scene.shadows import ShadowSettings
    for bad in (dict(size=8), dict(pcf=-1), dict(bias=-1)):
        with pytest.raises(ValueError, match="shadow"):
            ShadowSettings(**bad)


def test_gltf_metallic_roughness_and_occlusion_textures():
    """A metallic-roughness texture of roughness 1 / metallic 0 on one half turns a shiny metal
    half matte; an occlusion texture of 0.5 halves the ambient light."""
    from softgl.scene import DirectionalLight
    mr = np.zeros((4, 8, 3), np.uint8)
    mr[:, :4] = [0, 255, 0]                 # left: roughness 1, metallic 0
    mr[:, 4:] = [0, 40, 255]                # right: roughness 0.16, metallic 1
    m = Material(model="gltf_pbr", diffuse=(0.8, 0.6, 0.3), metallic=1.0, roughness=1.0,
                 metallic_roughness_texture=Texture(mr, min_filter="nearest", mag_filter="nearest"))
    img = _lit_quad(m, (0.1, 0.0, -1.0), specular=(1, 1, 1))
    left, right = img[16, 6], img[16, 26]
    assert right.mean() > left.mean() + 60         # a head-on highlight on the smooth metal only
    occlusion = Texture(np.full((4, 4), 128, np.uint8))
    base = dict(model="lambert", diffuse=(0.8, 0.8, 0.8), ambient=(0.8, 0.8, 0.8))
    def ambient_only(**extra):
        scene = Scene(ambient=(1, 1, 1, 1))
        scene.add(Mesh([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], [[0, 1, 2], [0, 2, 3]],
                       texcoords=[[0, 0], [1, 0], [1, 1], [0, 1]], material=Material(**base, **extra)))
        scene.add(DirectionalLight((0, 0, -1), diffuse=(0, 0, 0), specular=(0, 0, 0)))
        scene.add(OrthographicCamera(height=2.0, width=2.0).look_at((0, 0, 3)))
        return softgl.render(scene, 8, 8).color[4, 4, 0]
    assert ambient_only() == 204 and abs(int(ambient_only(occlusion_texture=occlusion)) - 102) <= 1


def test_blended_per_pixel_material_is_shaded_by_its_model_and_blended():
    """A BLEND glTF material over a white floor: its pixels are the model's colour (as the same
    material opaque gives) blended at its alpha over the floor, GL's SRC_ALPHA."""
    def scene(alpha_mode):
        s = Scene(ambient=(0, 0, 0, 1), background=(0, 0, 0, 1))
        s.add(Mesh([[-2, -2, -1], [2, -2, -1], [2, 2, -1], [-2, 2, -1]], [[0, 1, 2], [0, 2, 3]],
                   material=Material(lit=False, diffuse=(1, 1, 1))))
        glass = Material(model="gltf_pbr", diffuse=(0.2, 0.5, 0.9, 1.0), metallic=0.0, roughness=0.4, alpha=0.4,
                         alpha_mode=alpha_mode)
        s.add(Mesh.sphere(0.8, 48, 24, material=glass))
        s.add(DirectionalLight((-0.3, -0.4, -1.0), specular=(1, 1, 1)))
        s.add(OrthographicCamera(height=2.0, width=2.0, near=0.1, far=10).look_at((0, 0, 3)))
        return softgl.render(s, 40, 40).color[..., :3].astype(float)
    opaque, blended = scene("opaque"), scene("blend")
    expected = 0.4 * opaque[20, 20] + 0.6 * 255
    assert np.abs(blended[20, 20] - expected).max() <= 1.5


@pytest.mark.parametrize("mode, start, end, density", [("linear", 2.0, 7.0, 1.0), ("exp", 0.0, 1.0, 0.25),
                                                       ("exp2", 0.0, 1.0, 0.2)])
def test_per_pixel_fog_is_gls_formula(mode, start, end, density):
    """The deferred stage fogs each pixel by GL's factor of its own eye distance (GL 2.1
    section 3.10): an emissive floor, shaded per pixel, against f c + (1 - f) c_fog with f from
    the pixel's depth."""
    from softgl.scene import Fog
    fog_rgb = np.array([0.2, 0.4, 0.9])
    scene = Scene(ambient=(0, 0, 0, 1), fog=Fog(mode, color=(*fog_rgb, 1.0), start=start, end=end, density=density))
    scene.add(Mesh.plane(20.0, material=Material(model="lambert", diffuse=(0, 0, 0), emission=(1.0, 0.8, 0.3))))
    scene.add(PointLight((0, 5, 0), diffuse=(0, 0, 0), specular=(0, 0, 0)))
    scene.add(PerspectiveCamera(fov=60, near=0.1, far=50).look_at((0, 1.5, 0), (0, 0, -6)))
    r = softgl.render(scene, W, H)
    ys, xs = np.nonzero(r.mask)
    assert len(ys) > 0.3 * W * H
    d = r.depth[ys, xs].astype(np.float64)          # |z_eye|, GL's fog distance
    f = {"linear": (end - d) / (end - start), "exp": np.exp(-density * d), "exp2": np.exp(-(density * d) ** 2)}[mode]
    f = np.clip(f, 0, 1)[:, None]
    want = f * np.array([1.0, 0.8, 0.3]) + (1 - f) * fog_rgb
    got = r.color[ys, xs, :3] / 255.0
    assert np.abs(got - want).max() * 255 <= 1.0 + 1e-6
    assert np.ptp(f) > 0.3, "the floor should run through the fog"


def test_flat_shading_facets_the_per_pixel_models_as_gl_facets_its_own():
    """shading="flat" with a per-pixel model lights each triangle by its provoking (last)
    vertex's normal, so a Lambertian sphere shows GL's flat facets: the same colours."""
    def draw(model):
        m = Material(diffuse=(0.8, 0.6, 0.4), specular=(0, 0, 0), model=model, shading="flat")
        s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
        s.add(Mesh.sphere(1.0, 12, 6, material=m))
        s.add(DirectionalLight((-0.3, -0.5, -1.0), color=(1.0, 1.0, 1.0), ambient=(0, 0, 0, 1)))
        s.add(PerspectiveCamera(fov=40.0).look_at((0.0, 0.0, 3.5)))
        return softgl.render(s, 96, 72).color[..., :3].astype(int)
    gl, lambert = draw(None), draw("lambert")
    smooth = np.abs(np.diff(lambert, axis=1)).max(-1)
    assert np.abs(gl - lambert).max() <= 1
    assert (smooth[lambert[:, 1:].max(-1) > 0] == 0).mean() > 0.8       # most neighbours share a facet's colour
