"""The path tracer (softgl.path) against Mitsuba 3 on the same Cornell box, and checked where a
formula gives the answer: the white furnace, N against 4N samples, a direct-only render
against the rasterizer's per-pixel frame, and bad input."""
import math

import numpy as np
import pytest

from softgl.path import render_path
from softgl.scene import (DirectionalLight, Material, Mesh, PerspectiveCamera, PointLight, Scene, SpotLight,
                          render)

from ..conftest import save_failure
from . import cornell


def _display(a):
    return (np.clip(a, 0.0, 1.0) * 255).round().astype(np.uint8)


def test_cornell_box_matches_mitsuba():
    w, h, spp, depth = 32, 32, 1024, 6
    ours = render_path(cornell.scene(), w, h, spp=spp, max_depth=depth, seed=1)
    cornell.assert_matches("path_cornell_vs_mitsuba", ours, cornell.mitsuba_render(cornell.mitsuba_scene, w, h, spp,
                                                                                   depth))
    assert ours[h // 2, :w // 4, 0] .mean() > 2 * ours[h // 2, :w // 4, 1].mean()     # the red wall bleeds red


def test_glass_and_mirror_spheres_match_mitsuba():
    """The box with a dielectric sphere (ior 1.5: Fresnel reflection, refraction, total internal
    reflection; its caustic) and a perfect mirror, against Mitsuba's dielectric and conductor."""
    w, h, spp, depth = 12, 12, 12288, 8
    ours = render_path(cornell.sphere_scene(), w, h, spp=spp, max_depth=depth, seed=1)
    cornell.assert_matches("path_spheres_vs_mitsuba", ours,
                           cornell.mitsuba_render(cornell.mitsuba_sphere_scene, w, h, spp, depth))


def _inside_out_sphere(albedo, emission):
    m = Mesh.sphere(1.0, 24, 12, material=Material(diffuse=(albedo,) * 3, emission=(emission,) * 3))
    return Mesh(m.positions, m.indices[:, ::-1].copy(), normals=-m.normals, material=m.material)


@pytest.mark.parametrize("albedo", [0.0, 0.5, 0.8])
def test_white_furnace(albedo):
    """Inside a closed sphere that emits 1 and reflects ``albedo``, every direction sees
    1 / (1 - albedo)."""
    s = Scene(background=(0.0, 0.0, 0.0, 1.0))
    s.add(_inside_out_sphere(albedo, 1.0))
    s.add(PerspectiveCamera(fov=60.0, near=0.01, far=10.0).look_at((0.0, 0.0, 0.3), (0.0, 0.0, -1.0)))
    img = render_path(s, 16, 12, spp=64, max_depth=64, seed=2)
    expected = 1.0 / (1.0 - albedo)
    assert abs(img.mean() - expected) < 0.01 * expected, img.mean()
    assert np.all(img > 0) and img.std() < 0.2 * expected


def test_n_and_4n_samples_agree_within_their_standard_errors():
    """Independent renders of the box at N samples give a mean and its standard error; one
    at 4N samples (another seed) lies within 4 of them."""
    w, h, n = 16, 16, 16
    means = np.array([render_path(cornell.scene(), w, h, spp=n, max_depth=4, seed=10 + k).mean((0, 1))
                      for k in range(8)])
    four = render_path(cornell.scene(), w, h, spp=4 * n, max_depth=4, seed=99).mean((0, 1))
    se = np.sqrt(means.var(0, ddof=1) / len(means) + means.var(0, ddof=1) / 4)
    assert np.all(np.abs(four - means.mean(0)) < 4 * se), (four, means.mean(0), se)


LIGHTS = {
    "point": lambda: PointLight((2.0, 2.5, 3.0), color=(0.9, 0.9, 0.9), ambient=(0, 0, 0, 1)),
    "point_attenuated": lambda: PointLight((1.5, 1.0, 2.5), color=(1.0, 0.9, 0.8), ambient=(0, 0, 0, 1),
                                           attenuation=(0.3, 0.2, 0.1)),
    "spot": lambda: SpotLight((0.5, 3.0, 2.0), direction=(-0.2, -1.0, -0.7), spot_cutoff=25.0, spot_exponent=8.0,
                              color=(1.0, 1.0, 1.0), ambient=(0, 0, 0, 1)),
    "directional": lambda: DirectionalLight((-0.5, -0.4, -1.0), color=(0.8, 0.9, 1.0), ambient=(0, 0, 0, 1)),
}


@pytest.mark.parametrize("light", sorted(LIGHTS))
def test_direct_light_equals_the_rasterizers_per_pixel_frame(light):
    """One bounce of a Lambertian sphere is GL's diffuse term, b C (n . l) times the
    attenuation and spot cone, as the rasterizer draws it per pixel (no ambient, no specular)."""
    s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.sphere(1.0, 64, 32, material=Material(diffuse=(0.8, 0.5, 0.3), specular=(0, 0, 0), model="lambert")))
    s.add(LIGHTS[light]())
    s.add(PerspectiveCamera(fov=40.0).look_at((0.0, 0.0, 4.0)))
    raster = render(s, 64, 48).color[..., :3].astype(np.float64)
    traced = render_path(s, 64, 48, spp=16, max_depth=1, seed=3)
    inside = raster.max(-1) > 0
    # pixels away from the silhouette (a pixel's samples there cover the background too)
    core = inside & np.roll(inside, 1, 0) & np.roll(inside, -1, 0) & np.roll(inside, 1, 1) & np.roll(inside, -1, 1)
    # the rasterizer shades each pixel's centre, the tracer averages over the pixel: where the
    # light falls off steeply (near a point light) the two differ by a few levels
    diff = np.abs(_display(traced).astype(np.float64) - raster)[core]
    if diff.max() > 4:
        save_failure(f"path_direct_vs_raster_{light}", raster.astype(np.uint8), _display(traced))
    assert core.sum() > 500 and diff.max() <= 4 and diff.mean() < 1.0, (diff.max(), diff.mean())


@pytest.mark.parametrize("mode", ["linear", "exp", "exp2"])
def test_fog_blends_as_the_rasterizer_blends(mode):
    """GL's fog over a direct-only render: the rasterizer's per-pixel frame with the same fog."""
    from softgl.scene import Fog
    s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.sphere(1.0, 64, 32, material=Material(diffuse=(0.8, 0.5, 0.3), specular=(0, 0, 0), model="lambert")))
    s.add(LIGHTS["directional"]())
    s.add(PerspectiveCamera(fov=40.0).look_at((0.0, 0.0, 4.0)))
    s.fog = Fog(mode, start=3.0, end=4.5, density=0.3, color=(0.2, 0.4, 0.6))
    raster = render(s, 64, 48).color[..., :3].astype(np.float64)
    traced = render_path(s, 64, 48, spp=16, max_depth=1, seed=3)
    inside = raster.max(-1) > 0
    core = inside & np.roll(inside, 1, 0) & np.roll(inside, -1, 0) & np.roll(inside, 1, 1) & np.roll(inside, -1, 1)
    core &= np.abs(raster - (np.array([0.2, 0.4, 0.6]) * 255).round()).max(-1) > 0     # not the background
    diff = np.abs(_display(traced).astype(np.float64) - raster)[core]
    if diff.max() > 4:
        save_failure(f"path_fog_{mode}", raster.astype(np.uint8), _display(traced))
    assert core.sum() > 500 and diff.max() <= 4 and diff.mean() < 1.0, (diff.max(), diff.mean())
    assert np.allclose(traced[0, 0], 0.0)           # the background is not fogged


def _relief_maps(n=32):
    """A tangent-space normal map of a grid of round bumps and its height image."""
    y, x = (np.mgrid[0:n, 0:n] + 0.5) / n * 4 % 1.0 - 0.5
    height = np.clip(0.2 - x * x - y * y, 0.0, None) / 0.2
    gx, gy = np.gradient(height * 0.25)
    normal = np.stack([-gy * n / 4, gx * n / 4, np.ones_like(height)], -1)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    return ((normal * 0.5 + 0.5) * 255).round().astype(np.uint8), np.repeat((height * 255).astype(np.uint8)[..., None],
                                                                              3, 2)


@pytest.mark.parametrize("shape", ["plane", "sphere"])
@pytest.mark.parametrize("relief", ["normal", "bump"])
def test_normal_and_bump_maps_bend_as_the_rasterizers(relief, shape):
    """A direct-only render of a normal- or bump-mapped surface against the rasterizer's
    per-pixel frame (the same tangents, texels and scale)."""
    from softgl.scene import Texture
    normal_map, height = _relief_maps()
    linear = dict(min_filter="linear", mag_filter="linear")         # level 0 only: the tracer has no mipmaps
    maps = (dict(normal_texture=Texture(normal_map, **linear), normal_scale=1.5) if relief == "normal"
            else dict(bump_texture=Texture(height, **linear), bump_scale=2.0))
    m = Material(diffuse=(0.8, 0.8, 0.8), specular=(0, 0, 0), model="lambert", **maps)
    s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.plane(2.0, material=m) if shape == "plane" else Mesh.sphere(1.0, 64, 32, material=m))
    # from near the camera: where the surface turns away from the light the rasterizer lights
    # bent normals the tracer finds in the surface's own shadow
    s.add(DirectionalLight((-0.6, -0.8, -0.4) if shape == "plane" else (-0.3, -0.4, -1.0), color=(1.0, 1.0, 1.0),
                           ambient=(0, 0, 0, 1)))
    s.add(PerspectiveCamera(fov=40.0).look_at((0.0, 2.5, 2.0) if shape == "plane" else (0.0, 0.0, 3.5)))
    W, H = 200, 150       # small pixels: each one's samples see about one slope of the bumps
    raster = render(s, W, H).color[..., :3].astype(np.float64)
    m.normal_texture = m.bump_texture = None
    flat = render(s, W, H).color[..., :3].astype(np.float64)
    m.__dict__.update({k: v for k, v in maps.items() if k.endswith("texture")})
    traced = render_path(s, W, H, spp=16, max_depth=1, seed=3)
    inside = raster.max(-1) > 0
    core = inside & np.roll(inside, 1, 0) & np.roll(inside, -1, 0) & np.roll(inside, 1, 1) & np.roll(inside, -1, 1)
    diff = np.abs(_display(traced).astype(np.float64) - raster)[core]
    if diff.mean() > 1.0:
        save_failure(f"path_{relief}_map_{shape}", raster.astype(np.uint8), _display(traced))
    assert np.abs(flat - raster)[core].mean() > 5
    # the rasterizer samples each pixel's centre, the tracer averages over it: along the bumps'
    # edges the two differ by more than elsewhere
    assert core.sum() > 3000 and diff.mean() < 1.0 and np.percentile(diff, 95) <= 3, (diff.mean(), diff.max())


def test_a_scene_without_lights_is_lit_as_the_rasterizer_lights_it():
    s = Scene(background=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.sphere(1.0, 16, 8))
    img = render_path(s, 16, 12, spp=4, max_depth=2, seed=0)
    assert img.max() > 0.3                      # the three default lights


@pytest.mark.parametrize("kwargs, message", [
    (dict(spp=0), "spp must be an integer from 1"), (dict(spp=-4), "spp must be an integer from 1"),
    (dict(max_depth=65), "max_depth must be an integer from 0 to 64"), (dict(max_depth=1.5), "max_depth"),
    (dict(seed=-1), "seed must be a non-negative integer"), (dict(width=0), "width must be an integer"),
])
def test_bad_arguments_are_value_errors(kwargs, message):
    s = Scene()
    s.add(Mesh.sphere(1.0, 8, 4))
    args = dict(width=8, height=8)
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        render_path(s, **args)


def test_wrong_types_and_raster_with_path_arguments_are_value_errors():
    s = Scene()
    s.add(Mesh.sphere(1.0, 8, 4))
    for kwargs, message in ((dict(camera="x"), "camera must be a softgl Camera"),
                            (dict(stats=[]), "stats must be a dict"), (dict(denoise="yes"), "denoise must be True")):
        with pytest.raises(ValueError, match=message):
            render_path(s, 8, 8, spp=1, **kwargs)
    with pytest.raises(ValueError, match="spp is the path tracer's: it needs integrator='path'"):
        render(s, 8, 8, spp=4)
    with pytest.raises(ValueError, match="seed is the path tracer's"):
        render(s, 8, 8, seed=1)


def test_a_scene_without_triangles_is_a_value_error():
    with pytest.raises(ValueError, match="no triangles"):
        render_path(Scene(), 8, 8, spp=1)


def test_the_image_does_not_depend_on_the_thread_count(monkeypatch):
    """Chunks of rays are traced on a thread per core, each with its own random stream, and
    summed in order: one thread or three give the same bytes."""
    import softgl.path as path
    images = []
    for threads in (1, 3):
        monkeypatch.setattr(path, "_num_threads", lambda: threads)
        images.append(render_path(cornell.scene(), 160, 120, spp=4, max_depth=3, seed=5))   # 77 thousand rays
    assert np.array_equal(*images)


def test_chunks_draw_independent_numbers():
    """No chunk's random stream runs into another's: the next chunk's first numbers are
    nowhere in this one's first hundred thousand."""
    from softgl.path import _stream
    first = _stream(7, 0).random(100_000)
    for c in (1, 2, 1000):
        assert not np.isin(_stream(7, c).random(1000), first).any()
    assert not np.isin(_stream(8, 0).random(1000), first).any()


def test_the_same_seed_gives_the_same_image():
    a = render_path(cornell.scene(), 12, 12, spp=4, max_depth=3, seed=5)
    b = render_path(cornell.scene(), 12, 12, spp=4, max_depth=3, seed=5)
    c = render_path(cornell.scene(), 12, 12, spp=4, max_depth=3, seed=6)
    assert np.array_equal(a, b) and not np.array_equal(a, c)
    assert math.isfinite(a.sum())


def test_exr_holds_the_radiance_as_another_reader_reads_it(tmp_path):
    """An .exr of a path render is its float radiance, HDR values included, as Mitsuba's own
    EXR reader (mi.Bitmap) reads it; RGBA too."""
    import mitsuba as mi
    from softgl.exr import exr_bytes
    mi.set_variant("scalar_rgb")
    result = render(cornell.scene(), 20, 16, integrator="path", spp=4, max_depth=2)
    path = result.save(tmp_path / "box.exr")
    back = np.array(mi.Bitmap(str(path)))
    assert back.shape == (16, 20, 3) and np.array_equal(back, result.radiance) and back.max() > 1.0
    rgba = np.random.default_rng(0).random((3, 5, 4)).astype(np.float32)
    (tmp_path / "rgba.exr").write_bytes(exr_bytes(rgba))
    assert np.array_equal(np.array(mi.Bitmap(str(tmp_path / "rgba.exr"))), rgba)
    with pytest.raises(ValueError, match="holds the colour"):
        result.save(tmp_path / "depth.exr", "depth")


def test_the_command_line_path_tracer(tmp_path):
    import subprocess
    import sys
    from ..conftest import REPO
    out = tmp_path / "gear.png"
    cmd = [sys.executable, "-m", "softgl", "render", str(REPO / "softgl" / "data" / "gear.stl"), "-o", str(out),
           "--integrator", "path", "--spp", "4", "--max-depth", "2", "--size", "32x24"]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0 and out.exists(), r.stderr
    bad = subprocess.run(cmd[:-6] + ["--spp", "0", "--force"], capture_output=True, text=True, timeout=300)
    assert bad.returncode == 2 and "spp must be an integer from 1" in bad.stderr
    aa = subprocess.run(cmd + ["--force", "--supersample", "2"], capture_output=True, text=True, timeout=300)
    assert aa.returncode == 2 and "anti-aliases by its samples" in aa.stderr
    raster = [c for c in cmd if c not in ("--integrator", "path")]             # path options, no path
    no_path = subprocess.run(raster + ["--force"], capture_output=True, text=True, timeout=300)
    assert no_path.returncode == 2 and "--spp is the path tracer's: add --integrator path" in no_path.stderr


def test_an_orthographic_camera_sees_what_the_rasterizer_sees():
    """The same orthographic view, rasterized and path traced direct-only: the same silhouette."""
    from softgl.scene import OrthographicCamera
    s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.sphere(1.0, 48, 24, material=Material(diffuse=(0.8, 0.8, 0.8), specular=(0, 0, 0), model="lambert")))
    s.add(DirectionalLight((0.0, 0.0, -1.0), color=(1.0, 1.0, 1.0), ambient=(0, 0, 0, 1)))
    s.add(OrthographicCamera(height=3.0).look_at((0.0, 0.0, 5.0)))
    raster = render(s, 48, 32).color[..., 0] > 0
    traced = render_path(s, 48, 32, spp=4, max_depth=1, seed=0)[..., 0] > 0.5 / 255
    assert raster.sum() > 200 and np.mean(raster != traced) < 0.03


def test_a_rough_metal_sphere_matches_mitsuba():
    """GGX (alpha 0.3) on a sphere of F0 = 1 against Mitsuba's roughconductor (material none)."""
    w, h, spp, depth = 12, 12, 4096, 6
    ours = render_path(cornell.cornell_box(spheres="rough"), w, h, spp=spp, max_depth=depth, seed=1)

    def rough(folder, *args):
        return cornell.mitsuba_scene(folder, *args, spheres="rough")
    cornell.assert_matches("path_rough_vs_mitsuba", ours, cornell.mitsuba_render(rough, w, h, spp, depth))


@pytest.mark.parametrize("tone, exposure", [("clamp", 1.0), ("aces", 2.0), ("reinhard", 0.5)])
def test_the_background_shows_as_the_rasterizer_shows_it(tone, exposure):
    """The background is a colour for the display: the rasterizer clears to it, unencoded,
    whatever the scene's sRGB, exposure and tone curve. The tracer's pixels that see only
    the background show the same bytes."""
    s = Scene(background=(0.1, 0.35, 0.9, 1.0))
    s.tone_mapping, s.exposure = tone, exposure
    s.add(Mesh.sphere(0.5, 16, 8, material=Material(diffuse=(0.8, 0.8, 0.8), model="gltf_pbr")))
    assert s.encodes_srgb()
    raster = render(s, 24, 16).color
    traced = render(s, 24, 16, integrator="path", spp=4, max_depth=2).color
    corner = (slice(0, 3), slice(0, 3))
    assert (raster[corner][..., :3] == (26, 89, 230)).all()
    assert np.array_equal(traced[corner], raster[corner])


def test_denoise_must_be_a_boolean_on_either_integrator():
    s = cornell.scene()
    for integrator in ("path", "raster"):
        with pytest.raises(ValueError, match="denoise must be True or False, got 'False'"):
            render(s, 8, 8, integrator=integrator, denoise="False")


def test_the_command_line_lights_a_model_without_lights_as_the_rasterizer_does(tmp_path):
    """A model file with an emissive part and no lights: ``--lights default`` (the default)
    gives it the three default lights on both integrators, as its help says; ``--lights
    file`` leaves the path tracer its emitter alone."""
    import subprocess
    import sys
    from PIL import Image
    (tmp_path / "m.mtl").write_text("newmtl floor\nKd 0.8 0.8 0.8\nnewmtl glow\nKd 0 0 0\nKe 1 1 1\n")
    (tmp_path / "m.obj").write_text(
        "mtllib m.mtl\nv -1 0 -1\nv 1 0 -1\nv 1 0 1\nv -1 0 1\nv -0.1 0.5 -0.1\nv 0.1 0.5 -0.1\nv 0.1 0.5 0.1\n"
        "v -0.1 0.5 0.1\nusemtl floor\nf 1 4 3 2\nusemtl glow\nf 5 6 7 8\n")

    def floor(*extra):
        out = tmp_path / f"out{len(extra)}{extra[-1] if extra else ''}.png"
        cmd = [sys.executable, "-m", "softgl", "render", str(tmp_path / "m.obj"), "-o", str(out), "--size", "48x36",
               "--view", "30,40", *extra]
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr
        img = np.asarray(Image.open(out))[..., :3].astype(np.float64)
        return img[24:30, 18:30].mean()
    path = ("--integrator", "path", "--spp", "8", "--max-depth", "2")
    raster, traced, emitter_only = floor(), floor(*path), floor(*path, "--lights", "file")
    assert raster > 60 and traced > 0.6 * raster and emitter_only < 0.5 * traced, (raster, traced, emitter_only)
