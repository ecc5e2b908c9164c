"""Shading models for per-pixel lighting, each one compiled function with one signature::

    shade(nx, ny, nz, lx, ly, lz, vx, vy, vz, p, br, bg, bb, roughness, metallic) -> (dr, dg, db, sr, sg, sb)

``n``, ``l`` and ``v`` are unit vectors (normal, towards the light, towards the viewer),
``p`` the material's parameter row (slots ``P_*`` below) and ``b`` the surface's base
colour, ``roughness`` and ``metallic`` the point's (textures may vary them over a surface).
The result is the light reflected towards ``v`` per unit of the light's colour,
``pi f_r(l, v) (n . l)``, split into a diffuse lobe ``d`` (scaled by the light's GL_DIFFUSE)
and a specular lobe ``s`` (scaled by its GL_SPECULAR). The factor pi makes a Lambertian
surface of albedo ``b`` reflect ``b (n . l) E``, exactly GL's diffuse term, so every model
reads the scene's GL lights the same way.

=================  ==================================================================  =========================
model              f_r                                                                 source
=================  ==================================================================  =========================
Lambert            ``b / pi``                                                          Lambert 1760
Phong              GL's: ``b / pi + s (r . v)^shininess / (pi n . l)``                 Phong 1975
Blinn-Phong        GL's equation: ``b / pi + s (n . h)^shininess / (pi n . l)``        Blinn 1977; GL 2.1 2.14.1
Oren-Nayar         ``b / pi (A + B max(0, cos(phi_i - phi_o)) sin(alpha) tan(beta))``  Oren & Nayar 1994 (qualitative)
                   ``A = 1 - 0.5 s^2 / (s^2 + 0.33)``, ``B = 0.45 s^2 / (s^2 + 0.09)``
Minnaert           ``b / pi (n . l)^(k - 1) (n . v)^(k - 1)``                          Minnaert 1941
Cook-Torrance      ``D G F / (4 (n . l)(n . v))`` + ``(1 - F0) b / pi``;               Cook & Torrance 1982;
                   D GGX or Beckmann, separable Smith G, Schlick F                     Walter et al. 2007
glTF PBR           ``(1 - F) c_diff / pi + F D V``, glTF 2.0 Appendix B                Khronos glTF 2.0
Wrap (SSS)         ``b / pi max(0, (n . l + w) / (1 + w)) / (n . l)`` plus a scatter    Green 2004 (GPU Gems 16)
                   colour where the wrap reaches past the terminator
Toon               ``b`` quantised into ``bands`` steps of ``n . l``, a hard highlight  Lake et al. 2000
Gooch              ``k_cool (1 - t) + k_warm t``, ``t = (1 + n . l) / 2`` (ignores the   Gooch et al. 1998
                   light's colour, keeps its direction)
=================  ==================================================================  =========================
"""
import math

from numba import njit

(MODEL_LAMBERT, MODEL_PHONG, MODEL_BLINN_PHONG, MODEL_OREN_NAYAR, MODEL_MINNAERT, MODEL_COOK_TORRANCE,
 MODEL_GLTF, MODEL_WRAP, MODEL_TOON, MODEL_GOOCH) = range(10)
MODEL_NAMES = ("lambert", "phong", "blinn_phong", "oren_nayar", "minnaert", "cook_torrance", "gltf_pbr",
               "wrap", "toon", "gooch")
DIST_GGX, DIST_BECKMANN = 0, 1

# Parameter row slots
(P_MODEL, P_SPEC_R, P_SPEC_G, P_SPEC_B, P_SHININESS, P_ROUGHNESS, P_METALLIC, P_SIGMA, P_MINNAERT_K,
 P_WRAP, P_SCATTER_R, P_SCATTER_G, P_SCATTER_B, P_BANDS, P_DISTRIBUTION,
 P_WARM_R, P_WARM_G, P_WARM_B, P_COOL_R, P_COOL_G, P_COOL_B, P_GOOCH_ALPHA, P_GOOCH_BETA,
 P_COUNT) = range(24)

INV_PI = 1.0 / math.pi


@njit(cache=True, inline="always")
def _dot(ax, ay, az, bx, by, bz):
    return ax * bx + ay * by + az * bz


@njit(cache=True, inline="always")
def _half(lx, ly, lz, vx, vy, vz):
    hx, hy, hz = lx + vx, ly + vy, lz + vz
    n = math.sqrt(hx * hx + hy * hy + hz * hz)
    if n == 0.0:
        return 0.0, 0.0, 1.0
    return hx / n, hy / n, hz / n


@njit(cache=True)
def ggx_d(n_dot_h, alpha):
    """GGX / Trowbridge-Reitz normal distribution, ``alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2)``."""
    if n_dot_h <= 0.0:
        return 0.0
    a2 = alpha * alpha
    d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0
    return a2 / (math.pi * d * d)


@njit(cache=True)
def beckmann_d(n_dot_h, alpha):
    """Beckmann distribution, ``exp(-tan^2 / alpha^2) / (pi alpha^2 cos^4)``."""
    if n_dot_h <= 0.0:
        return 0.0
    c2 = n_dot_h * n_dot_h
    tan2 = (1.0 - c2) / c2
    return math.exp(-tan2 / (alpha * alpha)) / (math.pi * alpha * alpha * c2 * c2)


@njit(cache=True)
def smith_g1(n_dot_x, alpha, distribution):
    """Smith's masking for one direction: GGX exact, Beckmann by Walter et al.'s rational fit."""
    if n_dot_x <= 0.0:
        return 0.0
    c2 = n_dot_x * n_dot_x
    tan2 = max(1.0 - c2, 0.0) / c2
    if distribution == DIST_GGX:
        return 2.0 / (1.0 + math.sqrt(1.0 + alpha * alpha * tan2))
    if tan2 == 0.0:
        return 1.0
    a = 1.0 / (alpha * math.sqrt(tan2))
    if a >= 1.6:
        return 1.0
    return (3.535 * a + 2.181 * a * a) / (1.0 + 2.276 * a + 2.577 * a * a)


@njit(cache=True)
def schlick(f0, v_dot_h):
    return f0 + (1.0 - f0) * (1.0 - v_dot_h) ** 5


@njit(cache=True)
def shade(nx, ny, nz, lx, ly, lz, vx, vy, vz, p, br, bg, bb, roughness, metallic):
    """``pi f_r (n . l)`` of the material's model: diffuse RGB, specular RGB (see the module's table)."""
    model = int(p[P_MODEL])
    nl = _dot(nx, ny, nz, lx, ly, lz)
    nv = _dot(nx, ny, nz, vx, vy, vz)
    if model == MODEL_GOOCH:
        t = 0.5 * (1.0 + nl)
        a, b = p[P_GOOCH_ALPHA], p[P_GOOCH_BETA]
        cool = (p[P_COOL_R] + a * br, p[P_COOL_G] + a * bg, p[P_COOL_B] + a * bb)
        warm = (p[P_WARM_R] + b * br, p[P_WARM_G] + b * bg, p[P_WARM_B] + b * bb)
        return (cool[0] * (1.0 - t) + warm[0] * t, cool[1] * (1.0 - t) + warm[1] * t,
                cool[2] * (1.0 - t) + warm[2] * t, 0.0, 0.0, 0.0)
    if model == MODEL_WRAP:
        w = p[P_WRAP]
        d = max(0.0, (nl + w) / (1.0 + w))
        # the scatter colour shows where the wrap lights past the terminator
        s = max(0.0, min(1.0, (nl + w) / w)) - max(0.0, nl) if w > 0.0 else 0.0
        s = max(s, 0.0)
        return (br * d + p[P_SCATTER_R] * s, bg * d + p[P_SCATTER_G] * s, bb * d + p[P_SCATTER_B] * s,
                0.0, 0.0, 0.0)
    if nl <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    if model == MODEL_TOON:
        bands = max(p[P_BANDS], 1.0)
        d = math.ceil(nl * bands) / bands
        hx, hy, hz = _half(lx, ly, lz, vx, vy, vz)
        spec = 1.0 if _dot(nx, ny, nz, hx, hy, hz) ** max(p[P_SHININESS], 1.0) > 0.5 else 0.0
        return br * d, bg * d, bb * d, p[P_SPEC_R] * spec, p[P_SPEC_G] * spec, p[P_SPEC_B] * spec
    if model == MODEL_LAMBERT:
        return br * nl, bg * nl, bb * nl, 0.0, 0.0, 0.0
    if model == MODEL_MINNAERT:
        k = p[P_MINNAERT_K]
        f = nl ** k * (max(nv, 1e-6) ** (k - 1.0))
        return br * f, bg * f, bb * f, 0.0, 0.0, 0.0
    if model == MODEL_OREN_NAYAR:
        s2 = p[P_SIGMA] * p[P_SIGMA]
        A = 1.0 - 0.5 * s2 / (s2 + 0.33)
        B = 0.45 * s2 / (s2 + 0.09)
        nvc = max(nv, 0.0)
        # cos(phi_i - phi_o) from l and v projected onto the tangent plane
        plx, ply, plz = lx - nx * nl, ly - ny * nl, lz - nz * nl
        pvx, pvy, pvz = vx - nx * nvc, vy - ny * nvc, vz - nz * nvc
        den = math.sqrt(_dot(plx, ply, plz, plx, ply, plz) * _dot(pvx, pvy, pvz, pvx, pvy, pvz))
        cos_phi = _dot(plx, ply, plz, pvx, pvy, pvz) / den if den > 1e-12 else 0.0
        theta_i, theta_o = math.acos(min(nl, 1.0)), math.acos(min(nvc, 1.0))
        alpha, beta = max(theta_i, theta_o), min(theta_i, theta_o)
        f = nl * (A + B * max(0.0, cos_phi) * math.sin(alpha) * math.tan(beta))
        return br * f, bg * f, bb * f, 0.0, 0.0, 0.0
    hx, hy, hz = _half(lx, ly, lz, vx, vy, vz)
    nh = _dot(nx, ny, nz, hx, hy, hz)
    if model == MODEL_PHONG or model == MODEL_BLINN_PHONG:
        if model == MODEL_PHONG:
            rv = 2.0 * nl * nv - _dot(lx, ly, lz, vx, vy, vz)      # r . v with r = 2 (n.l) n - l
            c = max(rv, 0.0)
        else:
            c = max(nh, 0.0)
        sh = p[P_SHININESS]
        spec = (1.0 if sh == 0.0 else c ** sh) if c > 0.0 or sh == 0.0 else 0.0
        return br * nl, bg * nl, bb * nl, p[P_SPEC_R] * spec, p[P_SPEC_G] * spec, p[P_SPEC_B] * spec
    if nv <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    vh = max(_dot(vx, vy, vz, hx, hy, hz), 0.0)
    if model == MODEL_COOK_TORRANCE:
        alpha = max(roughness, 1e-3)
        dist = int(p[P_DISTRIBUTION])
        D = ggx_d(nh, alpha) if dist == DIST_GGX else beckmann_d(nh, alpha)
        G = smith_g1(nl, alpha, dist) * smith_g1(nv, alpha, dist)
        k = D * G / (4.0 * nv) * math.pi                  # pi f_spec (n . l) without F
        fr, fg, fb = schlick(p[P_SPEC_R], vh), schlick(p[P_SPEC_G], vh), schlick(p[P_SPEC_B], vh)
        return ((1.0 - p[P_SPEC_R]) * br * nl, (1.0 - p[P_SPEC_G]) * bg * nl, (1.0 - p[P_SPEC_B]) * bb * nl,
                k * fr, k * fg, k * fb)
    # glTF 2.0 metallic-roughness, Appendix B (separable Smith-GGX visibility)
    alpha = max(roughness, 1e-3) ** 2
    a2 = alpha * alpha
    V = 1.0 / ((nl + math.sqrt(a2 + (1.0 - a2) * nl * nl)) * (nv + math.sqrt(a2 + (1.0 - a2) * nv * nv)))
    D = ggx_d(nh, alpha)
    dr, sr = _gltf_channel(br, metallic, vh, D, V, nl)
    dg, sg = _gltf_channel(bg, metallic, vh, D, V, nl)
    db, sb = _gltf_channel(bb, metallic, vh, D, V, nl)
    return dr, dg, db, sr, sg, sb


@njit(cache=True, inline="always")
def _gltf_channel(base, metallic, v_dot_h, D, V, n_dot_l):
    """One channel of Appendix B: ``c_diff = lerp(base, 0, metallic)``, ``F0 = lerp(0.04, base, metallic)``,
    ``f = (1 - F) c_diff / pi + F D V``; returned as ``pi f (n . l)``, diffuse and specular apart."""
    F = schlick(0.04 * (1.0 - metallic) + base * metallic, v_dot_h)
    return (1.0 - F) * base * (1.0 - metallic) * n_dot_l, math.pi * F * D * V * n_dot_l


@njit(cache=True, inline="always")
def model_lobes(nx, ny, nz, lx, ly, lz, vx, vy, vz, p, br, bg, bb, sr, sg, sb, shininess, roughness, metallic):
    """:func:`shade` as the lobes of :func:`softgl.core.lighting.light_sum` (the model's row
    ``p`` holds its specular colour and shininess; those arguments go unread)."""
    return shade(nx, ny, nz, lx, ly, lz, vx, vy, vz, p, br, bg, bb, roughness, metallic)
