"""The course's Phong material with GL's parameters (glMaterial) and texture slots.

The lit colour is GL's per-vertex equation (:mod:`softgl.core.lighting`)::

    colour = emission + ambient * a_scene + sum_i att_i spot_i (ambient a_i + (n.l) diffuse d_i
             + (n.h)^shininess specular s_i)

``diffuse_texture`` then modulates it (glTexEnv, MODULATE by default), with the specular
term added after the texture (GL_SEPARATE_SPECULAR_COLOR) so highlights keep the light's
colour, and ``alpha_texture`` multiplies the alpha.

=========================  ====================  =============================================
parameter                  default               meaning
=========================  ====================  =============================================
``ambient``                (0.2, 0.2, 0.2, 1)    GL_AMBIENT
``diffuse``                (0.8, 0.8, 0.8, 1)    GL_DIFFUSE (``color`` sets ambient and diffuse)
``specular``               (0, 0, 0, 1)          GL_SPECULAR
``emission``               (0, 0, 0, 1)          GL_EMISSION
``shininess``              0                     GL_SHININESS, in [0, 128]
``alpha``                  1                     opacity (the diffuse alpha; OBJ's ``d``)
``alpha_mode``             "opaque"              "opaque", "mask" (alpha test at
                                                 ``alpha_cutoff``) or "blend" (drawn after
                                                 opaque objects, back to front, blended)
``double_sided``           False                 both faces lit (two-sided lighting), none culled
``shading``                "smooth"              "smooth" (Gouraud), "flat", or "phong": GL's
                                                 equation per pixel (normals interpolated)
``model``                  None                  None: GL's fixed-function lighting; or a
                                                 per-pixel model of :mod:`softgl.core.brdf`:
                                                 "lambert", "phong", "blinn_phong",
                                                 "oren_nayar", "minnaert", "cook_torrance",
                                                 "gltf_pbr", "wrap", "toon", "gooch"
``sigma``                  0.3                   Oren-Nayar roughness (radians, [0, pi/2])
``minnaert_k``             1                     Minnaert darkening k, [0, 4] (1 is Lambert)
``distribution``           "ggx"                 Cook-Torrance D: "ggx" or "beckmann"; F0 is
                                                 ``specular``, alpha is ``roughness``
``wrap``                   0.5                   wrap lighting's reach past the terminator [0, 1]
``scatter_color``          (0.8, 0.2, 0.1)       colour of light scattered past it
``toon_bands``             3                     toon: steps of n . l (integer >= 1)
``outline``                1                     toon: silhouette outline width in pixels (0 off)
``outline_color``          (0, 0, 0)
``gooch_warm``,            (0.4, 0.4, 0), (0, 0, 0.4), Gooch's k_yellow, k_blue, alpha, beta
``gooch_cool``, ``gooch_alpha``, ``gooch_beta``  0.2, 0.6
``normal_scale``           1                     tangent-space normal map xy scale (glTF's)
``reflection``             0                     mirror reflection of ``Scene.environment``:
                                                 Schlick's Fresnel with F0 = reflection
``ior``                    None                  index of refraction (>= 1): the surface is
                                                 glass, ``F env(r) + (1 - F) diffuse env(t)``
``lit``                    True                  False: the diffuse colour, unlit
``diffuse_texture``        None                  :class:`Texture` modulating the colour
``alpha_texture``          None                  :class:`Texture` whose luminance (or alpha)
                                                 multiplies the alpha
``specular_texture``,      None                  kept for per-pixel shading (issue 6); the
``emission_texture``,                            per-vertex pipeline does not read them
``normal_texture``,
``bump_texture``
``bump_scale``             1                     height scale of ``bump_texture``
``metallic``,              None                  glTF metallic-roughness factors, kept from
``roughness``                                    the file (the Phong colours are derived)
``fragment_shader``        None                  GLSL 1.10/1.20 fragment shader source in place
                                                 of the lighting: it reads the varyings
                                                 ``position``, ``normal`` (eye space, vec3),
                                                 ``uv`` (vec2) and ``color`` (vec4) it declares,
                                                 GL's built-in state (``gl_LightSource[]`` are
                                                 the scene's lights, ``gl_FrontMaterial`` this
                                                 material) and writes ``gl_FragColor``; checked
                                                 when set (a bad source is a ValueError with
                                                 the compiler's log)
``uniforms``               {}                    the shader's uniforms: name -> number or
                                                 sequence (``"base": (0.9, 0.5, 0.2)``)
``fragment_function``      None                  a Python function in place of the shader,
                                                 compiled by Numba: ``f(position, normal, uv,
                                                 color, lights) -> (r, g, b, a)``, tuples of
                                                 floats (eye space) and the scene's lights as
                                                 :func:`softgl.core.lighting.pack_light` rows
=========================  ====================  =============================================
"""
import math

import numpy as np

from ._checks import rgba as _rgba
from .texture import Texture

ALPHA_MODES = ("opaque", "mask", "blend")
SHADINGS = ("smooth", "flat", "phong")
MODELS = ("lambert", "phong", "blinn_phong", "oren_nayar", "minnaert", "cook_torrance", "gltf_pbr", "wrap", "toon",
          "gooch")
DISTRIBUTIONS = ("ggx", "beckmann")
TEX_COUNT = ("diffuse_texture", "alpha_texture", "specular_texture", "emission_texture",
                 "normal_texture", "bump_texture", "metallic_roughness_texture", "occlusion_texture")
MAX_SHININESS = 128.0



def _number(value, name):
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"material {name} must be a number, got {value!r}") from None
    if not math.isfinite(v):
        raise ValueError(f"material {name} must be finite, got {value!r}")
    return v


def _unit_interval(value, name):
    v = _number(value, name)
    if not 0.0 <= v <= 1.0:
        raise ValueError(f"material {name} must be in [0, 1], got {value!r}")
    return v


class Material:
    """A Phong material; see the module's table for the parameters and defaults."""

    FIELDS = ("name", "ambient", "diffuse", "specular", "emission", "shininess", "alpha", "alpha_mode",
              "alpha_cutoff", "double_sided", "shading", "lit", "bump_scale", "metallic", "roughness",
              "model", "sigma", "minnaert_k", "distribution", "wrap", "scatter_color", "toon_bands", "outline",
              "outline_color", "gooch_warm", "gooch_cool", "gooch_alpha", "gooch_beta", "normal_scale", "reflection",
              "ior", "fragment_shader", "uniforms", "fragment_function", *TEX_COUNT)

    def __init__(self, color=None, **params):
        self.name = None
        self.ambient = np.array([0.2, 0.2, 0.2, 1.0])
        self.diffuse = np.array([0.8, 0.8, 0.8, 1.0])
        self.specular = np.array([0.0, 0.0, 0.0, 1.0])
        self.emission = np.array([0.0, 0.0, 0.0, 1.0])
        self.shininess = 0.0
        self.alpha = 1.0
        self.alpha_mode = "opaque"
        self.alpha_cutoff = 0.5
        self.double_sided = False
        self.shading = "smooth"
        self.lit = True
        self.bump_scale = 1.0
        self.metallic = self.roughness = None
        self.model = None
        self.sigma, self.minnaert_k, self.distribution = 0.3, 1.0, "ggx"
        self.wrap, self.scatter_color = 0.5, np.array([0.8, 0.2, 0.1, 1.0])
        self.toon_bands, self.outline, self.outline_color = 3, 1.0, np.array([0.0, 0.0, 0.0, 1.0])
        self.gooch_warm, self.gooch_cool = np.array([0.4, 0.4, 0.0, 1.0]), np.array([0.0, 0.0, 0.4, 1.0])
        self.gooch_alpha, self.gooch_beta = 0.2, 0.6
        self.normal_scale = 1.0
        self.reflection, self.ior = 0.0, None
        self.fragment_shader, self.uniforms, self.fragment_function = None, {}, None
        for slot in TEX_COUNT:
            setattr(self, slot, None)
        if color is not None:
            params.setdefault("ambient", color)
            params.setdefault("diffuse", color)
        self.update(**params)

    def update(self, **params):
        """Set parameters by name, checking each; an unknown name is an error. Returns self."""
        for key, value in params.items():
            if key not in self.FIELDS:
                raise ValueError(f"unknown material key {key!r}; known keys: {', '.join(self.FIELDS)}")
        checked = {key: self._checked(key, value) for key, value in params.items()}
        if {"fragment_shader", "fragment_function", "uniforms"} & set(checked):
            shader = checked.get("fragment_shader", self.fragment_shader)
            function = checked.get("fragment_function", self.fragment_function)
            if shader is not None and function is not None:
                raise ValueError("a material takes a fragment_shader or a fragment_function, not both")
            if shader is not None:
                from .programs import check_uniforms
                check_uniforms(shader, checked.get("uniforms", self.uniforms))
        for key, value in checked.items():
            setattr(self, key, value)
        return self

    def copy(self, **params):
        """A copy with ``params`` changed (textures are shared, not copied)."""
        m = Material.__new__(Material)
        m.__dict__ = {k: (v.copy() if isinstance(v, np.ndarray) else v) for k, v in self.__dict__.items()}
        return m.update(**params)

    @staticmethod
    def _checked(key, value):
        if key == "fragment_shader":
            if value is None:
                return None
            if not isinstance(value, str):
                raise ValueError(f"material fragment_shader must be GLSL source (a str), got {type(value).__name__}")
            from .programs import check_fragment_shader
            check_fragment_shader(value)
            return value
        if key == "fragment_function":
            import inspect
            if value is not None and not inspect.isfunction(value):
                raise ValueError("material fragment_function must be a Python function (def or lambda) that Numba "
                                 f"can compile, got {type(value).__name__}")
            return value
        if key == "uniforms":
            if not isinstance(value, dict) or not all(isinstance(k, str) for k in value):
                raise ValueError(f"material uniforms must be a dict of names to numbers or sequences, got {value!r}")
            out = {}
            for k, v in value.items():
                arr = np.asarray(v, np.float64).ravel() if not isinstance(v, (str, bytes)) else None
                if arr is None or not np.isfinite(arr).all() or arr.size == 0:
                    raise ValueError(f"material uniform {k!r} must be a finite number or sequence, got {v!r}")
                out[k] = arr
            return out
        if key in ("ambient", "diffuse", "specular", "emission", "scatter_color", "outline_color", "gooch_warm",
                   "gooch_cool"):
            return _rgba(value, f"material {key}")
        if key == "model":
            if value is not None and value not in MODELS:
                raise ValueError(f"material model must be None (GL's lighting) or one of {', '.join(MODELS)}; "
                                 f"got {value!r}")
            return value
        if key == "distribution":
            if value not in DISTRIBUTIONS:
                raise ValueError(f"material distribution must be one of {DISTRIBUTIONS}, got {value!r}")
            return value
        if key == "sigma":
            v = _number(value, key)
            if not 0.0 <= v <= math.pi / 2:
                raise ValueError(f"material sigma (Oren-Nayar roughness, radians) must be in [0, pi/2], got {value!r}")
            return v
        if key == "minnaert_k":
            v = _number(value, key)
            if not 0.0 <= v <= 4.0:
                raise ValueError(f"material minnaert_k must be in [0, 4], got {value!r}")
            return v
        if key == "ior":
            if value is None:
                return None
            v = _number(value, key)
            if not 1.0 <= v <= 5.0:
                raise ValueError(f"material ior (index of refraction) must be in [1, 5], got {value!r}")
            return v
        if key in ("wrap", "gooch_alpha", "gooch_beta", "reflection"):
            return _unit_interval(value, key)
        if key == "toon_bands":
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
                raise ValueError(f"material toon_bands must be an integer >= 1, got {value!r}")
            return int(value)
        if key in ("outline", "normal_scale"):
            v = _number(value, key)
            if key == "outline" and not 0.0 <= v <= 16.0:
                raise ValueError(f"material outline must be 0 to 16 pixels, got {value!r}")
            return v
        if key == "shininess":
            v = _number(value, key)
            if not 0.0 <= v <= MAX_SHININESS:
                raise ValueError(f"material shininess must be in [0, {MAX_SHININESS:g}] (GL's range), got {value!r}")
            return v
        if key in ("metallic", "roughness") and value is None:
            return None
        if key in ("alpha", "alpha_cutoff", "metallic", "roughness"):
            return _unit_interval(value, key)
        if key == "alpha_mode":
            if value not in ALPHA_MODES:
                raise ValueError(f"material alpha_mode must be one of {ALPHA_MODES}, got {value!r}")
            return value
        if key == "shading":
            if value not in SHADINGS:
                raise ValueError(f"material shading must be one of {SHADINGS}, got {value!r}")
            return value
        if key in ("double_sided", "lit"):
            if not isinstance(value, (bool, np.bool_)):
                raise ValueError(f"material {key} must be true or false, got {value!r}")
            return bool(value)
        if key == "bump_scale":
            return _number(value, key)
        if key in TEX_COUNT:
            if value is None or isinstance(value, Texture):
                return value
            return Texture(value)
        return value if value is None else str(value)

    @property
    def blended(self):
        return self.alpha_mode == "blend"

    @property
    def programmed(self):
        """Whether a fragment shader or a Python shading function colours the material."""
        return self.fragment_shader is not None or self.fragment_function is not None

    @property
    def per_pixel(self):
        """Whether the material is lit per pixel (a shading model, or Phong shading)."""
        return self.lit and (self.model is not None or self.shading == "phong" or self.reflection > 0
                             or self.ior is not None)

    @property
    def pixel_model(self):
        """The :mod:`softgl.core.brdf` model the per-pixel path uses (GL's is Blinn-Phong)."""
        return self.model or "blinn_phong"

    def gl_rows(self):
        """``(2, M_COUNT)``: the front and back material rows of the core's table."""
        from ..core.lighting import M_COUNT, M_AMBIENT, M_DIFFUSE, M_SPECULAR, M_EMISSION, M_SHININESS
        row = np.zeros(M_COUNT)
        row[M_AMBIENT:M_AMBIENT + 4] = self.ambient
        row[M_DIFFUSE:M_DIFFUSE + 4] = self.diffuse
        row[M_DIFFUSE + 3] = self.diffuse[3] * self.alpha
        row[M_SPECULAR:M_SPECULAR + 4] = self.specular
        row[M_EMISSION:M_EMISSION + 4] = self.emission
        row[M_SHININESS] = self.shininess
        return np.stack([row, row])

    @classmethod
    def from_metallic_roughness(cls, base_color=(1.0, 1.0, 1.0, 1.0), metallic=1.0, roughness=1.0,
                                emissive=(0.0, 0.0, 0.0), base_color_texture=None, metallic_roughness_texture=None,
                                pbr=False, **params):
        """A material from glTF's metallic-roughness factors (glTF 2.0 section 3.9.2).

        The defaults are glTF's (metallic and roughness 1). With ``pbr`` the material uses the
        ``gltf_pbr`` model per pixel, the base colour as its diffuse colour. Otherwise the factors
        map onto GL's Phong material for the per-vertex pipeline, with ``a = roughness^2`` (the
        GGX width) splitting a metal's reflection between a broad lobe that looks diffuse and a
        highlight::

            diffuse = base (1 - metallic) + base metallic a
            specular = 0.04 (1 - metallic) + base metallic (1 - a)
            shininess = 2 / a^2 - 2, clamped to [0, 128]       (Blinn-Phong's match to GGX)

        so a rough metal (trimesh writes textured GLBs without a metallicFactor: metallic 1,
        roughness 0.9) shows its base colour and texture, and a polished one its highlight.
        Where a metallic-roughness texture is given, the Phong colours use the factors times
        the texture's mean metallic (B) and roughness (G); ``metallic`` and ``roughness`` keep
        the factors for the per-pixel path, which reads the texture per texel.

        Parameters
        ----------
        base_color : RGBA
            baseColorFactor, linear, in [0, 1].
        metallic, roughness : float
            metallicFactor, roughnessFactor in [0, 1].
        emissive : RGB
            emissiveFactor.
        base_color_texture, metallic_roughness_texture : Texture or None
        pbr : bool
        params
            Further :class:`Material` parameters (alpha_mode, double_sided, name ...).
        """
        base = _rgba(base_color, "base_color")
        metallic, roughness = _unit_interval(metallic, "metallic"), _unit_interval(roughness, "roughness")
        m_eff, r_eff = metallic, roughness
        if metallic_roughness_texture is not None:
            mr = Texture(metallic_roughness_texture) if not isinstance(metallic_roughness_texture, Texture) \
                else metallic_roughness_texture
            texels = mr.image.reshape(-1, mr.image.shape[2]).astype(np.float64) / 255.0
            if texels.shape[1] >= 3:
                r_eff, m_eff = roughness * texels[:, 1].mean(), metallic * texels[:, 2].mean()
        a = r_eff ** 2
        diffuse = base[:3] * (1.0 - m_eff) + base[:3] * m_eff * a
        specular = 0.04 * (1.0 - m_eff) + base[:3] * m_eff * (1.0 - a)
        emission = np.append(_rgba(emissive, "emissive")[:3], 1.0)
        out = cls(ambient=(*diffuse, 1.0), diffuse=(*diffuse, base[3]), specular=(*specular, 1.0), emission=emission,
                  shininess=float(np.clip(2.0 / max(a, 1e-6) ** 2 - 2.0, 0.0, MAX_SHININESS)),
                  metallic=metallic, roughness=roughness, diffuse_texture=base_color_texture,
                  metallic_roughness_texture=metallic_roughness_texture)
        if pbr:
            out.update(model="gltf_pbr", diffuse=base, ambient=(*base[:3], 1.0))
        return out.update(**params)

    def __repr__(self):
        return (f"Material({self.name!r}, diffuse={tuple(np.round(self.diffuse, 3))}, "
                f"specular={tuple(np.round(self.specular, 3))}, shininess={self.shininess:g}, alpha={self.alpha:g})")
