"""Physically based models against Mitsuba 3 (scalar_rgb, direct integrator): a unit sphere
under one directional light seen by an orthographic camera. Mitsuba's directional emitter
of irradiance pi gives the radiance softgl gives a light of colour 1 (softgl's models return
pi f_r (n . l), so Lambert is GL's diffuse term). Over the sphere, two pixels in from its
silhouette, the mean absolute error must be at most 1/255 and the 99th percentile of the
per-pixel error (the largest of its three channels) at most P99_LIMIT, so that an error
confined to a few pixels (a highlight in the wrong place) fails too. A failure writes
Mitsuba's image, softgl's and their difference to test-failures/."""
import math
import re
import sys

import numpy as np
import pytest

import softgl
from softgl.scene import DirectionalLight, Material, Mesh, OrthographicCamera, Scene

from ..conftest import save_failure

W = H = 64
# 1/255 steps. Measured: 0.8 (GGX 0.7, glTF metal 0.8) to 4.0 (Beckmann 0.2), the sharpest
# highlights, where Mitsuba's 64 samples a pixel average what softgl shades at its centre
P99_LIMIT = 5.0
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
    assert ref[inner].max() > 0.3, "the reference is dark"
    error = np.abs(ref - got) * 255
    mae = error[inner].mean()
    p99 = float(np.percentile(error.max(axis=2)[inner], 99))
    if mae > 1.0 or p99 > P99_LIMIT:
        where = save_failure(f"mitsuba_{name}", _bytes(ref), _bytes(got)).parent
        pytest.fail(f"{name}: mean absolute error {mae:.2f}/255 (at most 1), 99th percentile {p99:.2f}/255 "
                    f"(at most {P99_LIMIT}) over the {inner.sum()} inner pixels; Mitsuba's image, softgl's and "
                    f"their difference (x8) are mitsuba_{name}.*.png in {where}")


def _bytes(image):
    """A [0, 1] float RGB image as 8-bit RGB, for the failure images."""
    return np.rint(np.clip(image, 0.0, 1.0) * 255).astype(np.uint8)


def test_a_failed_comparison_writes_the_three_images(monkeypatch, tmp_path):
    """The failure path itself: with the percentile bound below what Lambert's sphere gets,
    the test fails, names the folder, and the folder holds the three images."""
    from .. import conftest
    monkeypatch.setattr(conftest, "FAILURES", tmp_path)
    monkeypatch.setattr(sys.modules[__name__], "P99_LIMIT", 0.1)
    with pytest.raises(pytest.fail.Exception, match=f"99th percentile .* in {re.escape(str(tmp_path))}"):
        test_sphere_matches_mitsuba("lambert")
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "mitsuba_lambert.actual.png", "mitsuba_lambert.diff.png", "mitsuba_lambert.expected.png"]
