"""The per-pixel shading models: energy (white furnace), reciprocity and their limits."""
import math

import numpy as np
import pytest

from softgl.core import brdf
from softgl.core.brdf import shade


def params(model, **kw):
    p = np.zeros(brdf.P_COUNT)
    p[brdf.P_MODEL] = brdf.MODEL_NAMES.index(model)
    for name, value in kw.items():
        if name == "spec":
            p[brdf.P_SPEC_R:brdf.P_SPEC_B + 1] = value
        else:
            p[getattr(brdf, "P_" + name.upper())] = value
    return p


def direction(theta, phi=0.0):
    return np.array([math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta)])


def total(p, l, v, base=(1.0, 1.0, 1.0)):
    r = shade(0.0, 0.0, 1.0, *l, *v, p, *base, p[brdf.P_ROUGHNESS], p[brdf.P_METALLIC])
    return np.array(r[:3]) + np.array(r[3:])


def albedo(p, v, n_theta=90, n_phi=180, base=(1.0, 1.0, 1.0)):
    """(1/pi) integral over the hemisphere of pi f_r (n . l): the share of light reflected."""
    th = (np.arange(n_theta) + 0.5) * (math.pi / 2) / n_theta
    ph = (np.arange(n_phi) + 0.5) * 2 * math.pi / n_phi
    acc = np.zeros(3)
    for t in th:
        for q in ph:
            acc += total(p, direction(t, q), v, base) * math.sin(t)
    return acc * (math.pi / 2 / n_theta) * (2 * math.pi / n_phi) / math.pi


FURNACE = {"lambert": params("lambert"), "on-0.5": params("oren_nayar", sigma=0.5),
           "on-1.2": params("oren_nayar", sigma=1.2), "ct-ggx-0.3": params("cook_torrance", spec=1.0, roughness=0.3),
           "ct-ggx-0.8": params("cook_torrance", spec=1.0, roughness=0.8),
           "ct-beckmann-0.5": params("cook_torrance", spec=1.0, roughness=0.5, distribution=brdf.DIST_BECKMANN),
           "gltf-dielectric": params("gltf_pbr", roughness=0.4, metallic=0.0),
           "gltf-metal": params("gltf_pbr", roughness=0.7, metallic=1.0)}
# the glTF dielectric seen at 75 degrees is the one case that gains energy, by the
# specification's own formula: test_gltf_dielectric_gains_energy_at_grazing_view
FURNACE_CASES = [(name, view) for name in FURNACE for view in (0, 45, 75) if (name, view) != ("gltf-dielectric", 75)]


@pytest.mark.parametrize("name, view_deg", FURNACE_CASES, ids=[f"{n}-{v}" for n, v in FURNACE_CASES])
def test_white_furnace_creates_no_energy(name, view_deg):
    a = albedo(FURNACE[name], direction(math.radians(view_deg), 0.3))
    assert np.all(a <= 1.0 + 2e-3), a
    assert np.all(a > 0.3), a                     # and the model does reflect


def test_gltf_dielectric_gains_energy_at_grazing_view():
    """Appendix B's dielectric mix, (1 - F(v.h)) c_diff / pi + F D V, is not energy conserving:
    seen at 75 degrees it reflects about 9.6% more than arrives (diffuse 0.948, specular 0.148).
    softgl keeps the specification's model; this pins the measured excess so a change to the
    model shows up here."""
    a = albedo(params("gltf_pbr", roughness=0.4, metallic=0.0), direction(math.radians(75), 0.3))
    assert np.allclose(a, 1.096, atol=0.005)


def test_lambert_albedo_is_one():
    assert np.allclose(albedo(params("lambert"), direction(0.4)), 1.0, atol=2e-4)


@pytest.mark.parametrize("case", [
    params("lambert"), params("oren_nayar", sigma=0.7), params("minnaert", minnaert_k=1.6),
    params("cook_torrance", spec=0.5, roughness=0.4), params("cook_torrance", spec=0.5, roughness=0.4,
                                                             distribution=brdf.DIST_BECKMANN),
    params("gltf_pbr", roughness=0.5, metallic=0.3)], ids=["lambert", "oren-nayar", "minnaert", "ct-ggx",
                                                           "ct-beckmann", "gltf"])
def test_reciprocity(case):
    rng = np.random.default_rng(3)
    for _ in range(50):
        l = direction(rng.uniform(0.05, 1.45), rng.uniform(0, 2 * math.pi))
        v = direction(rng.uniform(0.05, 1.45), rng.uniform(0, 2 * math.pi))
        f_lv = total(case, l, v, (0.7, 0.5, 0.3)) / l[2]
        f_vl = total(case, v, l, (0.7, 0.5, 0.3)) / v[2]
        assert np.allclose(f_lv, f_vl, rtol=1e-9, atol=1e-12)


def test_limits_equal_lambert():
    rng = np.random.default_rng(5)
    for _ in range(50):
        l = direction(rng.uniform(0, 1.5), rng.uniform(0, 2 * math.pi))
        v = direction(rng.uniform(0, 1.5), rng.uniform(0, 2 * math.pi))
        lam = total(params("lambert"), l, v, (0.6, 0.4, 0.2))
        assert np.allclose(total(params("oren_nayar", sigma=0.0), l, v, (0.6, 0.4, 0.2)), lam, atol=1e-12)
        assert np.allclose(total(params("minnaert", minnaert_k=1.0), l, v, (0.6, 0.4, 0.2)), lam, atol=1e-12)
        assert np.allclose(lam, np.array([0.6, 0.4, 0.2]) * l[2])                    # b (n . l)


def test_blinn_phong_is_gls_per_vertex_terms():
    """Blinn-Phong returns GL's diffuse and specular terms: (n.l) d and (n.h)^s s."""
    l, v = direction(0.6, 0.2), direction(0.3, 2.0)
    h = (l + v) / np.linalg.norm(l + v)
    r = shade(0.0, 0.0, 1.0, *l, *v, params("blinn_phong", spec=(0.5, 0.6, 0.7), shininess=20), 0.8, 0.4, 0.2, 0.5, 0.0)
    assert np.allclose(r[:3], np.array([0.8, 0.4, 0.2]) * l[2])
    assert np.allclose(r[3:], np.array([0.5, 0.6, 0.7]) * h[2] ** 20)


def test_distributions_are_normalised():
    """integral of D(h) (n . h) over the hemisphere is 1 for GGX and Beckmann."""
    th = (np.arange(4000) + 0.5) * (math.pi / 2) / 4000
    for alpha in (0.1, 0.4, 0.9):
        for d in (brdf.ggx_d, brdf.beckmann_d):
            integral = sum(d(math.cos(t), alpha) * math.cos(t) * math.sin(t) for t in th) * (math.pi / 2 / 4000) * 2 * math.pi
            assert integral == pytest.approx(1.0, abs=2e-3), (d, alpha)
