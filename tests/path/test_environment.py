"""The environment as a light of the path tracer: its sampling pdf against its image, a
convex diffuse object under a uniform sky (radiance = albedo), and three spheres lit by an HDR
sky with a sun against Mitsuba 3's envmap."""
import math

import numpy as np

from softgl.path import render_path
from softgl.path.environment import EnvironmentLight
from softgl.path.scenes import sky, sky_scene
from softgl.scene import Environment, Material, Mesh, PerspectiveCamera, Scene

from . import cornell


def test_the_sampling_pdf_integrates_to_one_and_follows_the_sky():
    light = EnvironmentLight(Environment(sky(32)))
    k = 600                                              # an equal-area grid: uniform in y and phi
    y = (np.arange(k) + 0.5) / k * 2 - 1
    phi = (np.arange(2 * k) + 0.5) / (2 * k) * 2 * math.pi
    y, phi = np.meshgrid(y, phi, indexing="ij")
    r = np.sqrt(1 - y * y)
    grid = np.stack([r * np.sin(phi), y, -r * np.cos(phi)], -1).reshape(-1, 3)
    pdf = light.pdf(grid)
    assert abs(pdf.mean() * 4 * math.pi - 1.0) < 0.01
    power = light.radiance(grid).mean(0) * 4 * math.pi        # the sky's integral, by quadrature
    n = 200_000
    d, spdf = light.sample(np.random.default_rng(1).random((n, 3)))
    assert np.allclose(np.linalg.norm(d, axis=1), 1.0) and np.all(spdf > 0)
    assert np.allclose(light.pdf(d), spdf, rtol=1e-6)
    weight = light.radiance(d) / spdf[:, None]
    se = weight.std(0) / math.sqrt(n)
    assert np.all(np.abs(weight.mean(0) - power) < 4 * se + 0.002 * power), (weight.mean(0), power, se)
    # the sun, about 1% of the sphere, draws a third of the samples and more
    sun = d @ (np.array([0.5, 0.7, -0.5]) / np.linalg.norm([0.5, 0.7, -0.5])) > 0.97
    assert sun.mean() > 0.3


def test_a_convex_diffuse_sphere_under_a_uniform_sky_has_its_albedo_as_radiance():
    s = Scene(background=(0.0, 0.0, 0.0, 1.0))
    s.add(Mesh.sphere(1.0, 32, 16, material=Material(diffuse=(0.8, 0.5, 0.2), specular=(0, 0, 0), model="lambert")))
    s.environment = Environment(np.ones((8, 16, 3)))
    s.add(PerspectiveCamera(fov=30.0).look_at((0.0, 0.0, 4.0)))
    img = render_path(s, 24, 24, spp=64, max_depth=4, seed=0)
    centre = img[8:16, 8:16].reshape(-1, 3)                          # every path escapes after one bounce
    assert np.allclose(centre.mean(0), (0.8, 0.5, 0.2), rtol=0.01), centre.mean(0)
    assert np.allclose(centre, (0.8, 0.5, 0.2), rtol=0.15)
    assert np.allclose(img[0, 0], 1.0)                               # the sky behind
    s.environment = Environment(np.ones((8, 16, 3)), background=False)
    s.background = (0.1, 0.2, 0.3, 1.0)
    img = render_path(s, 24, 24, spp=4, max_depth=4, seed=0)
    assert np.allclose(img[0, 0], (0.1, 0.2, 0.3)) and img[12, 12].min() > 0.15     # lit, not seen
    s.environment = Environment(np.zeros((8, 16, 3)))                   # no light, shown: black
    assert np.allclose(render_path(s, 8, 8, spp=1, max_depth=1, seed=0)[0, 0], 0.0)


def test_spheres_lit_by_a_sky_match_mitsuba():
    """A diffuse, a rough metal (GGX alpha 0.3) and a glass sphere on a diffuse ground, lit
    only by an HDR sky with a sun (its caustic through the glass on the ground), against
    Mitsuba's envmap of the same image."""
    w, h, spp, depth = 16, 12, 12288, 6
    ours = render_path(sky_scene(), w, h, spp=spp, max_depth=depth, seed=1)
    cornell.assert_matches("path_sky_vs_mitsuba", ours, cornell.mitsuba_render(cornell.mitsuba_sky_scene, w, h, spp,
                                                                               depth))
