"""The path tracer reads a material as the rasterizer does: glTF's metallic-roughness and
emission textures, alpha (mask and blend, with the diffuse texture's and the alpha texture's
alpha), unlit materials; each checked by a direct-only render against the rasterizer's
per-pixel frame, or, for a textured emitter's light, against the same light made of
geometry."""
import numpy as np
import pytest

from softgl.path import render_path
from softgl.scene import DirectionalLight, Material, Mesh, PerspectiveCamera, Scene, Texture, render
from softgl.scene.transform import translate

from ..conftest import save_failure

LINEAR = dict(min_filter="linear", mag_filter="linear")      # level 0: the tracer has no mipmaps


def _display(a):
    return (np.clip(a, 0.0, 1.0) * 255).round().astype(np.uint8)


def _halves(left, right, n=16):
    """An RGB(A) image whose left half is ``left`` and right half ``right`` (0-255)."""
    img = np.empty((n, n, len(left)), np.uint8)
    img[:, :n // 2], img[:, n // 2:] = left, right
    return img


def _overhead(*meshes):
    """A scene of ``(mesh, transform)`` seen from above, lit by one directional light."""
    s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    for mesh, transform in meshes:
        s.add(mesh, transform=transform)
    s.add(DirectionalLight((0.3, -1.0, 0.4), color=(1.0, 1.0, 1.0), ambient=(0, 0, 0, 1)))
    s.add(PerspectiveCamera(fov=40.0).look_at((0.0, 3.0, 1.2), (0.0, 0.0, 0.0)))
    return s


def _interior(raster, levels=3):
    """Pixels whose 3 x 3 neighbourhood in ``raster`` varies by at most ``levels``."""
    lo, hi = raster.copy(), raster.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            shifted = np.roll(raster, (dy, dx), (0, 1))
            lo, hi = np.minimum(lo, shifted), np.maximum(hi, shifted)
    inner = (hi - lo).max(-1) <= levels
    inner[[0, -1]], inner[:, [0, -1]] = False, False
    return inner


def _sampled(texture, s):
    """The tracer's ``(1, 4)`` texel of ``texture`` at ``(s, 0.5)``."""
    from softgl.path import _Maps
    maps = _Maps()
    unit = maps.slot(texture)
    maps.pack()
    return maps.at(np.array([unit]), np.array([[s, 0.5]]))


def _core(raster):
    inside = raster.max(-1) > 0
    return inside & np.roll(inside, 1, 0) & np.roll(inside, -1, 0) & np.roll(inside, 1, 1) & np.roll(inside, -1, 1)


def test_metallic_roughness_and_emission_textures_are_read_as_the_rasterizer_reads_them():
    """A glTF PBR plane whose texture makes its left half rough dielectric and its right half
    smoother metal, with a glowing stripe from its emission texture."""
    mr = _halves((0, 255, 0), (0, 90, 255))                   # G roughness, B metallic
    glow = np.zeros((16, 16, 3), np.uint8)
    glow[6:10] = (255, 160, 40)
    m = Material.from_metallic_roughness(base_color=(0.8, 0.6, 0.4), metallic=1.0, roughness=1.0,
                          metallic_roughness_texture=Texture(mr, **LINEAR), emissive=(0.6, 0.6, 0.6), pbr=True)
    m.emission_texture = Texture(glow, **LINEAR)
    s = _overhead((Mesh.plane(2.0, material=m), None))
    W, H = 96, 72
    raster = render(s, W, H).color[..., :3].astype(np.float64)
    assert s.encodes_srgb()         # a PBR material: both show sRGB-encoded radiance

    def traced():
        return render(s, W, H, integrator="path", spp=16, max_depth=1, seed=3).color[..., :3].astype(np.float64)
    with_maps = traced()
    kept = m.metallic_roughness_texture, m.emission_texture
    m.metallic_roughness_texture = m.emission_texture = None
    without = traced()
    m.metallic_roughness_texture, m.emission_texture = kept
    core = _core(raster)
    diff = np.abs(with_maps - raster)[core]
    if diff.mean() > 1.0:
        save_failure("path_metallic_roughness_emission", raster.astype(np.uint8), with_maps.astype(np.uint8))
    assert np.abs(without - raster)[core].mean() > 10    # the maps matter
    # the rasterizer samples each pixel's centre, the tracer averages over it: where the
    # texture's halves meet, a pixel covers both
    assert core.sum() > 3000 and diff.mean() < 1.0 and np.percentile(diff, 95) <= 2, \
        (diff.mean(), np.percentile(diff, 95))


def test_a_blended_sphere_is_blended_once_as_the_rasterizer_culls_its_back():
    """A one-sided blended sphere: the rasterizer draws its front faces only (its back faces
    are culled), so what lies behind shows through one layer of alpha, not two."""
    ball = Material(diffuse=(0.9, 0.8, 0.3), specular=(0, 0, 0), model="lambert", alpha_mode="blend", alpha=0.5)
    lower = Material(diffuse=(0.1, 0.3, 0.8), lit=False)
    s = _overhead((Mesh.sphere(0.6, 48, 24, material=ball), translate(0.0, 0.7, 0.0)),
                  (Mesh.plane(4.0, material=lower), None))
    W, H = 32, 24
    raster = render(s, W, H).color[..., :3].astype(np.float64)
    traced = _display(render_path(s, W, H, spp=2048, max_depth=1, seed=3)).astype(np.float64)
    inner = _core((np.abs(raster - np.array([0.1, 0.3, 0.8]) * 255).max(-1) > 3)[..., None])      # on the ball
    diff = (traced - raster)[inner]
    if abs(diff.mean()) > 1.0:
        save_failure("path_alpha_blended_sphere", raster.astype(np.uint8), traced.astype(np.uint8))
    assert inner.sum() > 60 and abs(diff.mean()) < 1.0 and np.abs(diff).mean() < 3.0, \
        (diff.mean(), np.abs(diff).mean())


@pytest.mark.parametrize("how", ["mask_texture", "mask_alpha_texture", "blend_material", "blend_texture"])
def test_alpha_lets_through_what_the_rasterizer_lets_through(how):
    """A lit plane over an unlit one: the alpha test's holes (mask) show the plane below, and
    blending mixes the two by alpha, as the rasterizer draws them."""
    stripes = np.full((16, 16, 4), 255, np.uint8)
    stripes[:, ::4, 3] = stripes[:, 1::4, 3] = 40              # alpha 40/255 in every other pair of columns
    luminance = stripes[..., 3:].repeat(3, 2)                  # the same as an alpha texture of no alpha channel
    top = {"mask_texture": dict(alpha_mode="mask", diffuse_texture=Texture(stripes, wrap="clamp", **LINEAR)),
           "mask_alpha_texture": dict(alpha_mode="mask", alpha_texture=Texture(luminance, wrap="clamp", **LINEAR)),
           "blend_material": dict(alpha_mode="blend", alpha=0.6),
           "blend_texture": dict(alpha_mode="blend", diffuse_texture=Texture(_halves((255, 255, 255, 200),
                                                                                     (255, 255, 255, 60)), **LINEAR)),
           }[how]
    upper = Material(diffuse=(0.9, 0.8, 0.3), specular=(0, 0, 0), model="lambert", **top)
    lower = Material(diffuse=(0.1, 0.3, 0.8), lit=False)
    s = _overhead((Mesh.plane(1.6, material=upper), translate(0.0, 0.3, 0.0)), (Mesh.plane(4.0, material=lower), None))
    blend = how.startswith("blend")
    W, H, spp = (32, 24, 2048) if blend else (96, 72, 16)       # blending traces by chance: more samples
    raster = render(s, W, H).color[..., :3].astype(np.float64)
    traced = _display(render_path(s, W, H, spp=spp, max_depth=1, seed=3)).astype(np.float64)
    lower_colour = np.array([0.1, 0.3, 0.8]) * 255
    assert (np.abs(raster - lower_colour).max(-1) <= 1).mean() > 0.2     # the rasterizer shows the plane below
    # away from edges: the rasterizer tests or blends at each pixel's centre, the tracer over
    # the whole pixel, which along an edge covers both sides
    inner = _interior(raster)
    diff = (traced - raster)[inner]
    if np.abs(diff).mean() > 1.0:
        save_failure(f"path_alpha_{how}", raster.astype(np.uint8), traced.astype(np.uint8))
    if blend:       # each sample sees one plane or the other: noise of about 2 levels, no bias
        assert inner.sum() > 250 and abs(diff.mean()) < 0.3 and np.abs(diff).mean() < 2.0, \
            (diff.mean(), np.abs(diff).mean())
    else:
        assert inner.sum() > 3000 and np.abs(diff).mean() < 0.5 and np.abs(diff).max() <= 3, \
            (np.abs(diff).mean(), np.abs(diff).max())


def test_a_textured_emitter_lights_as_the_same_light_made_of_geometry():
    """Next-event estimation weighs a sample of an emissive triangle by its emission texture
    there: a panel whose texture glows on one half lights the floor as a panel half its size."""
    glow = _halves((255, 255, 255), (0, 0, 0))
    floor = Material(diffuse=(0.7, 0.7, 0.7), specular=(0, 0, 0), model="lambert")

    def scene(panel):
        s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
        s.add(Mesh.plane(4.0, material=floor))
        from softgl.scene.transform import rotate
        s.add(panel, transform=translate(0.0, 1.0, 0.0) @ rotate(180.0, (1.0, 0.0, 0.0)))
        s.add(PerspectiveCamera(fov=50.0).look_at((0.0, 2.5, 3.0), (0.0, 0.0, 0.0)))
        return s

    textured = Mesh.plane(1.0, material=Material(diffuse=(0, 0, 0), emission=(2.0, 2.0, 2.0),
                                                 emission_texture=Texture(glow, **LINEAR)))
    half = Mesh.plane(1.0, material=Material(diffuse=(0, 0, 0), emission=(2.0, 2.0, 2.0)))
    half.positions = half.positions.copy()
    lo = half.positions[:, 0].min()
    half.positions[:, 0] = lo + (half.positions[:, 0] - lo) / 2      # the glowing half of the textured panel
    a = render_path(scene(textured), 48, 36, spp=64, max_depth=1, seed=1)
    b = render_path(scene(half), 48, 36, spp=64, max_depth=1, seed=2)
    floor_px = (a.max(-1) < 1.0) & (b.max(-1) < 1.0)              # the floor, not the panels seen
    assert floor_px.mean() > 0.5
    ma, mb = a[floor_px].mean(), b[floor_px].mean()
    assert mb > 0.02 and abs(ma - mb) < 0.03 * mb, (ma, mb)
    # the light falls on the floor the same way: the same side of it is the brighter
    cols = np.arange(48)
    wa = (a.mean(-1) * floor_px).sum(0) @ cols / (a.mean(-1) * floor_px).sum()
    wb = (b.mean(-1) * floor_px).sum(0) @ cols / (b.mean(-1) * floor_px).sum()
    assert abs(wa - wb) < 0.5, (wa, wb)


def test_an_unlit_material_shows_its_colour_from_both_sides():
    m = Material(diffuse=(0.2, 0.6, 0.4), lit=False)
    s = Scene(background=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.plane(2.0, material=m))
    for eye in ((0.0, 3.0, 0.5), (0.0, -3.0, 0.5)):
        camera = PerspectiveCamera(fov=30.0).look_at(eye, (0.0, 0.0, 0.0))
        img = render_path(s, 16, 12, camera=camera, spp=4, max_depth=3, seed=0)
        assert np.allclose(img[6, 8], (0.2, 0.6, 0.4))


def test_a_shader_material_is_traced_by_its_parameters_and_says_so():
    shader = "varying vec3 normal; void main() { gl_FragColor = vec4(normalize(normal) * 0.5 + 0.5, 1.0); }"
    s = Scene(background=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.sphere(1.0, 16, 8, material=Material(diffuse=(0.8, 0.8, 0.8), fragment_shader=shader)))
    with pytest.warns(UserWarning, match="fragment shader by the material's own parameters"):
        img = render_path(s, 16, 12, spp=4, max_depth=2, seed=0)
    assert img.max() > 0.2


@pytest.mark.parametrize("wrap, s, expected", [
    ("clamp", 0.0, 0.5), ("clamp", -0.25, 0.5),              # GL_CLAMP: clamped, then half the border
    ("clamp_to_border", -0.25, 0.0), ("clamp_to_border", 0.0, 0.5),
    ("clamp_to_edge", -0.25, 1.0), ("repeat", 0.0, 1.0), ("mirrored_repeat", -0.25, 1.0)])
def test_texels_wrap_as_gl_filters_level_zero(wrap, s, expected):
    """A white 2 x 2 texture with a black, transparent border, filtered GL_LINEAR at its edge."""
    texel = _sampled(Texture(np.full((2, 2, 4), 255, np.uint8), wrap=wrap, **LINEAR), s)
    assert np.allclose(texel, expected)


def test_meshes_of_points_are_left_out_and_said_to_be():
    s = Scene(background=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.sphere(1.0, 16, 8))
    s.add(Mesh.from_points(np.random.default_rng(0).random((50, 3))))
    with pytest.warns(UserWarning, match="leaves out 1 mesh of points: it traces triangles only"):
        render_path(s, 8, 8, spp=1, max_depth=1)
    only = Scene()
    only.add(Mesh.from_points(np.zeros((4, 3))))
    with pytest.raises(ValueError, match=r"no triangles to trace \(only 1 mesh of points\)"):
        render_path(only, 8, 8, spp=1)


@pytest.mark.parametrize("wrap, s, expected", [
    ("clamp", -0.25, 1.0), ("clamp", 0.99, 0.0), ("clamp_to_border", -0.25, 0.5), ("repeat", -0.25, 0.0),
    ("clamp_to_edge", 1.5, 0.0), ("mirrored_repeat", 1.25, 0.0)])
def test_a_nearest_texture_gives_whole_texels(wrap, s, expected):
    """Columns white then black, a grey border: GL_NEAREST picks one texel, GL_CLAMP never the border."""
    img = np.zeros((2, 2, 4), np.uint8)
    img[:, 0], img[..., 3] = 255, 255
    texel = _sampled(Texture(img, wrap=wrap, min_filter="nearest", mag_filter="nearest",
                             border_color=(0.5, 0.5, 0.5, 0.5)), s)
    assert np.allclose(texel[0, 0], expected)


def test_a_masked_surface_casts_the_shadow_the_tracer_traces():
    """The rasterizer's shadow map alpha-tests a masked material as its draw does: light
    falls through the holes onto the floor, where the tracer's shadow rays pass too."""
    stripes = np.full((16, 16, 4), 255, np.uint8)
    stripes[:, ::4, 3] = stripes[:, 1::4, 3] = 0
    screen = Material(diffuse=(0.9, 0.8, 0.3), specular=(0, 0, 0), model="lambert", alpha_mode="mask",
                      double_sided=True, diffuse_texture=Texture(stripes, wrap="clamp_to_edge", **LINEAR))
    floor = Material(diffuse=(0.7, 0.7, 0.7), specular=(0, 0, 0), model="lambert")
    s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.plane(1.2, material=screen), transform=translate(0.0, 0.5, 0.0))
    s.add(Mesh.plane(4.0, material=floor))
    s.add(DirectionalLight((0.5, -1.0, 0.0), color=(1.0, 1.0, 1.0), ambient=(0, 0, 0, 1)))
    s.lights[0].shadows = True
    s.shadow_settings.size, s.shadow_settings.pcf = 1024, 0
    s.add(PerspectiveCamera(fov=40.0).look_at((1.6, 3.0, 2.4), (0.6, 0.0, 0.0)))
    W, H = 96, 72
    raster = render(s, W, H).color[..., :3].astype(np.float64)
    traced = _display(render_path(s, W, H, spp=16, max_depth=1, seed=3)).astype(np.float64)
    lit_floor = np.array([0.7, 0.7, 0.7]) * 255 / np.sqrt(1.25)        # n . l of the light's direction
    shadowed = (raster.max(-1) < 8) & (traced.max(-1) < 8)
    assert 0.05 < shadowed.mean() and ((np.abs(raster - lit_floor).max(-1) <= 2).mean() > 0.2)
    inner = _interior(raster, 2)
    diff = np.abs(traced - raster)[inner]
    if diff.mean() > 1.0:
        save_failure("path_masked_shadow", raster.astype(np.uint8), traced.astype(np.uint8))
    assert inner.sum() > 2000 and diff.mean() < 1.0 and np.percentile(diff, 99) <= 3, \
        (diff.mean(), np.percentile(diff, 99))


def test_flat_shading_shades_by_the_faces_normals():
    """A flat-shaded sphere traced direct-only: each face one colour, as GL's flat shading
    draws it (lit by the provoking vertex's normal, not the interpolated ones)."""
    m = Material(diffuse=(0.8, 0.6, 0.4), specular=(0, 0, 0), shading="flat")
    s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.sphere(1.0, 12, 6, material=m))
    s.add(DirectionalLight((-0.3, -0.5, -1.0), color=(1.0, 1.0, 1.0), ambient=(0, 0, 0, 1)))
    s.add(PerspectiveCamera(fov=40.0).look_at((0.0, 0.0, 3.5)))
    W, H = 96, 72
    raster = render(s, W, H).color[..., :3].astype(np.float64)
    traced = _display(render_path(s, W, H, spp=16, max_depth=1, seed=3)).astype(np.float64)
    inner = _interior(raster, 2) & (raster.max(-1) > 0)
    diff = np.abs(traced - raster)[inner]
    if diff.mean() > 1.0:
        save_failure("path_flat_shading", raster.astype(np.uint8), traced.astype(np.uint8))
    assert inner.sum() > 1500 and diff.mean() < 1.0 and np.percentile(diff, 99) <= 3, \
        (diff.mean(), np.percentile(diff, 99))
