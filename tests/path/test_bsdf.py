"""The path tracer's BSDFs (softgl.path.bsdf): for every model of core/brdf.py, the sampling
pdf integrates to 1 over the sphere, the samples follow it (their weights f cos / pdf average
to the directional albedo a quadrature of f cos gives), the pdf a sample reports is the one
evaluation gives, and evaluation is brdf.shade's; then a direct-only render of each model
against the rasterizer's per-pixel frame."""
import math
import warnings

import numpy as np
import pytest

from softgl.core import brdf
from softgl.path import render_path
from softgl.path.bsdf import Lobes
from softgl.scene import Material, Mesh, PerspectiveCamera, PointLight, Scene, render
from softgl.scene.shading import material_params

from ..conftest import save_failure

BASE = (0.7, 0.5, 0.3)
MODELS = {
    "lambert": dict(model="lambert"),
    "oren_nayar": dict(model="oren_nayar", sigma=0.6),
    "minnaert": dict(model="minnaert", minnaert_k=1.6),
    "minnaert_soft": dict(model="minnaert", minnaert_k=0.7),
    "phong": dict(model="phong", specular=(0.5, 0.5, 0.5), shininess=20.0),
    "blinn_phong": dict(model="blinn_phong", specular=(0.4, 0.4, 0.4), shininess=60.0),
    "cook_torrance_ggx": dict(model="cook_torrance", specular=(0.9, 0.8, 0.6), roughness=0.3),
    "cook_torrance_beckmann": dict(model="cook_torrance", distribution="beckmann", specular=(0.9, 0.8, 0.6),
                                   roughness=0.3),
    "gltf_pbr": dict(model="gltf_pbr", roughness=0.5, metallic=0.0),
    "gltf_pbr_metal": dict(model="gltf_pbr", roughness=0.5, metallic=1.0),
}


def _lobes(model, cos_o, n):
    params = material_params(Material(diffuse=BASE, **MODELS[model]))[None]
    normal = np.tile([0.0, 0.0, 1.0], (n, 1))
    wo = np.tile([math.sqrt(1 - cos_o ** 2), 0.0, cos_o], (n, 1))
    return Lobes(normal, wo, np.tile(BASE, (n, 1)), np.zeros(n, np.int64), params), params[0]


def _sphere_grid(k):
    """Midpoints of a k x 2k equal-area grid over the sphere (uniform in z and phi)."""
    z = (np.arange(k) + 0.5) / k * 2 - 1
    phi = (np.arange(2 * k) + 0.5) / (2 * k) * 2 * math.pi
    z, phi = np.meshgrid(z, phi, indexing="ij")
    r = np.sqrt(1 - z * z)
    return np.stack([r * np.cos(phi), r * np.sin(phi), z], -1).reshape(-1, 3)


@pytest.mark.parametrize("cos_o", [0.3, 0.9])
@pytest.mark.parametrize("model", sorted(MODELS))
def test_the_sampling_pdf_integrates_to_one_and_matches_the_samples(model, cos_o):
    grid = _sphere_grid(700)
    lobes, p = _lobes(model, cos_o, len(grid))
    fcos, pdf = lobes.eval(np.arange(len(grid)), grid)
    sphere = 4 * math.pi
    albedo = fcos.mean(0) * sphere                     # the directional albedo, by quadrature
    # evaluation is brdf.shade's pi f cos, over pi
    for k in range(0, len(grid), 99_991):
        d = brdf.shade(0.0, 0.0, 1.0, *grid[k], *lobes.wo[k], p, *BASE, p[brdf.P_ROUGHNESS], p[brdf.P_METALLIC])
        want = (np.array(d[:3]) + np.array(d[3:])) / math.pi if grid[k, 2] > 0 else np.zeros(3)
        assert np.allclose(fcos[k], want, rtol=1e-9, atol=1e-12)
    n = 200_000
    lobes, _ = _lobes(model, cos_o, n)
    wi, weight, spdf = lobes.sample(np.random.default_rng(3).random((n, 3)))
    assert np.all(np.isfinite(weight)) and np.all(weight >= 0)
    estimate, se = weight.mean(0), weight.std(0) / math.sqrt(n)
    assert np.all(np.abs(estimate - albedo) < 4 * se + 0.005 * albedo), (estimate, albedo, se)
    # the pdf over the sphere integrates to 1 less the samples lost (Beckmann's half vectors
    # facing away from wo; the visible normals of GGX lose none)
    lost = np.mean(spdf == 0)
    assert abs(pdf.mean() * sphere - (1.0 - lost)) < 0.01, (pdf.mean() * sphere, lost)
    assert lost < (0.1 if model in ("blinn_phong", "cook_torrance_beckmann") else 1e-4)
    fs, ps = lobes.eval(np.arange(n), wi)
    ok = spdf > 0
    above = ok & (wi[:, 2] > 0)
    assert np.allclose(ps[ok], spdf[ok]) and np.allclose(weight[above], fs[above] / ps[above][:, None])
    assert np.all(weight[~above] == 0)


@pytest.mark.parametrize("model", ["oren_nayar", "minnaert", "phong", "blinn_phong", "cook_torrance_beckmann",
                                   "gltf_pbr_metal"])
def test_direct_light_equals_the_rasterizers_frame_for_each_model(model):
    """One bounce lit by a point light is the model's ``shade`` times the light, as the
    rasterizer draws it per pixel (specular included: the light's specular colour is its colour)."""
    s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.sphere(1.0, 64, 32, material=Material(diffuse=BASE, **MODELS[model])))
    s.add(PointLight((2.0, 2.5, 3.0), color=(0.9, 0.9, 0.9), ambient=(0, 0, 0, 1)))
    s.add(PerspectiveCamera(fov=40.0).look_at((0.0, 0.0, 4.0)))
    raster = render(s, 64, 48).color[..., :3].astype(np.float64)
    # both as the frame shows them (the physically based models' scenes encode sRGB)
    shown = render(s, 64, 48, integrator="path", spp=16, max_depth=1, seed=3).color[..., :3].astype(np.float64)
    inside = raster.max(-1) > 0
    core = inside & np.roll(inside, 1, 0) & np.roll(inside, -1, 0) & np.roll(inside, 1, 1) & np.roll(inside, -1, 1)
    diff = np.abs(shown - raster)[core]
    # a pixel's samples spread over a highlight the rasterizer samples at its centre only: the
    # sharpest highlights (Beckmann's, alpha 0.3) differ by up to 10 levels in a few pixels
    p99 = np.percentile(diff, 99)
    if diff.max() > 12 or p99 > 7 or diff.mean() > 1.0:
        save_failure(f"path_direct_vs_raster_{model}", raster.astype(np.uint8), shown.astype(np.uint8))
    assert core.sum() > 500 and diff.max() <= 12 and p99 <= 7 and diff.mean() < 1.0, (diff.max(), p99, diff.mean())


def test_expressive_models_are_traced_as_lambert_and_say_so():
    s = Scene(background=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.sphere(1.0, 16, 8, material=Material(diffuse=BASE, model="toon")))
    s.add(PointLight((2.0, 2.5, 3.0)))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        toon = render_path(s, 16, 12, spp=2, max_depth=1, seed=0)
    assert any("traces toon as Lambert" in str(w.message) for w in caught)
    s.instances()[0][0].mesh.material.model = "lambert"
    assert np.array_equal(toon, render_path(s, 16, 12, spp=2, max_depth=1, seed=0))


def test_a_read_only_direction_compiles_no_second_kernel():
    """A directional light's one shadowed-in hit reaches eval as a (1, 3) broadcast of its
    direction: read-only and C-contiguous. It must not make Numba compile a second version."""
    from softgl.path import bsdf
    lobes, _ = _lobes("lambert", 0.8, 4)
    lobes.eval(np.arange(2), np.tile([0.0, 0.0, 1.0], (2, 1)))
    before = len(bsdf.evaluate.signatures)
    towards = np.broadcast_to(np.array([0.0, 0.6, 0.8]), (1, 3))
    fcos, pdf = lobes.eval(np.arange(1), towards)
    assert len(bsdf.evaluate.signatures) == before
    assert fcos[0] == pytest.approx(np.array(BASE) / math.pi * 0.8)
