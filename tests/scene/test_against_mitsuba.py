"""Physically based models against Mitsuba 3 (scalar_rgb, direct integrator): a unit sphere
under one directional light seen by an orthographic camera. Mitsuba's directional emitter
of irradiance pi gives the radiance softgl gives a light of colour 1 (softgl's models return
pi f_r (n . l), so Lambert is GL's diffuse term). Mean absolute error over the sphere, two
pixels in from its silhouette, must be at most 1/255."""
import math

import numpy as np
import pytest

import softgl
from softgl.scene import DirectionalLight, Material, Mesh, OrthographicCamera, Scene

W = H = 64
LIGHT = np.array([-0.5, -0.4, -1.0]) / np.linalg.norm([-0.5, -0.4, -1.0])


def mitsuba_image(bsdf):
    try:
        import mitsuba as mi
    except ImportError as e:      # pragma: no cover - a failure, never a skip
        raise RuntimeError("these tests need Mitsuba 3: ./run-tests installs it (pip install mitsuba)") from e
    mi.set_variant("scalar_rgb")
    T = mi.ScalarTransform4f
    scene = mi.load_dict({
        "type": "scene", "integrator": {"type": "direct"},
        "sensor": {"type": "orthographic",
                   "to_world": T().look_at(origin=[0, 0, 5], target=[0, 0, 0], up=[0, 1, 0]) @ T().scale([1.2, 1.2, 1]),
                   "film": {"type": "hdrfilm", "width": W, "height": H, "rfilter": {"type": "box"},
                            "pixel_format": "rgb"},
                   "sampler": {"type": "independent", "sample_count": 64}},
        "light": {"type": "directional", "direction": LIGHT.tolist(), "irradiance": {"type": "rgb", "value": math.pi}},
        "ball": {"type": "sphere", "bsdf": bsdf}})
    return np.clip(np.array(mi.render(scene, seed=1)), 0.0, 1.0)


def softgl_image(material):
    scene = Scene(ambient=(0, 0, 0, 1), background=(0, 0, 0, 1))
    scene.srgb = False          # linear radiance, as Mitsuba's film holds it
    scene.add(Mesh.sphere(1.0, 256, 128, material=material))
    scene.add(DirectionalLight(LIGHT, diffuse=(1, 1, 1), specular=(1, 1, 1)))
    scene.add(OrthographicCamera(height=2.4, width=2.4).look_at((0, 0, 5)))
    r = softgl.render(scene, W, H)
    return r.color[..., :3] / 255.0, r.mask


def erode(mask, n):
    m = mask.copy()
    for _ in range(n):
        m[1:] &= m[:-1].copy(); m[:-1] &= m[1:].copy(); m[:, 1:] &= m[:, :-1].copy(); m[:, :-1] &= m[:, 1:].copy()
    return m


CASES = {
    "lambert": ({"type": "diffuse", "reflectance": {"type": "rgb", "value": [0.7, 0.5, 0.3]}},
                dict(model="lambert", diffuse=(0.7, 0.5, 0.3))),
    **{f"{d}-{a}": ({"type": "roughconductor", "distribution": d, "alpha": a, "material": "none"},
                    dict(model="cook_torrance", distribution=d, roughness=a, specular=(1, 1, 1), diffuse=(0, 0, 0)))
       for d in ("ggx", "beckmann") for a in (0.2, 0.4, 0.7)},
    # glTF's model and Mitsuba's principled share a definition for metals (GGX, Schlick on the
    # base colour); for dielectrics principled's diffuse is Disney's, not Lambert's
    **{f"gltf-metal-{r}": ({"type": "principled", "base_color": {"type": "rgb", "value": [0.8, 0.6, 0.3]},
                            "metallic": 1.0, "roughness": r, "specular": 0.5},
                           dict(model="gltf_pbr", diffuse=(0.8, 0.6, 0.3), metallic=1.0, roughness=r))
       for r in (0.5, 0.8)},
}


@pytest.mark.parametrize("name", list(CASES))
def test_sphere_matches_mitsuba(name):
    bsdf, params = CASES[name]
    ref = mitsuba_image(bsdf)
    got, mask = softgl_image(Material(ambient=(0, 0, 0), **params))
    inner = erode(mask, 2)
    assert inner.sum() > 0.5 * np.pi * (W / 2.4) ** 2
    mae = np.abs(ref - got)[inner].mean() * 255
    assert ref[inner].max() > 0.3, "the reference is dark"
    assert mae <= 1.0, f"{name}: mean absolute error {mae:.2f}/255"
