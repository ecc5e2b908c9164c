"""Gallery figures for per-pixel, physically based and expressive shading and shadows,
drawn through the scene API."""
import numpy as np

from . import Figure, side_by_side

SECTION = "Per-pixel and physically based shading"


def _row(materials, width, height, light=None, mesh=None):
    """Spheres side by side, one per material, under one light, orthographic: each sphere
    centred in its own 2-unit-wide panel (where its label goes), and the view's height
    following the image's aspect, so the spheres stay round."""
    from .. import render
    from ..scene import DirectionalLight, Mesh, OrthographicCamera, Scene, transform as T
    n = len(materials)
    scene = Scene(background=(0.08, 0.08, 0.1, 1), ambient=(0.05, 0.05, 0.05, 1))
    for k, m in enumerate(materials):
        shape = mesh(m) if mesh else Mesh.sphere(0.9, 64, 32, material=m)
        scene.add(shape, T.translate(2.0 * k - (n - 1), 0, 0))
    scene.add(light or DirectionalLight((-0.5, -0.5, -1.0), diffuse=(1, 1, 1), specular=(1, 1, 1)))
    scene.add(OrthographicCamera(height=2.0 * n * height / width).look_at((0, 0, 5)))
    return render(scene, width, height).color


def _sweep(model, param, values, **fixed):
    from ..scene import Material

    def draw(width, height):
        return _row([Material(model=model, **{param: v}, **fixed) for v in values], width, height)
    return draw


def _gouraud_phong(width, height):
    from ..scene import Material, Mesh
    coarse = dict(diffuse=(0.7, 0.2, 0.2), specular=(1, 1, 1), shininess=60)
    return _row([Material(shading="smooth", **coarse), Material(shading="phong", **coarse)], width, height,
                mesh=lambda m: Mesh.sphere(0.9, 12, 6, material=m))


def _pbr_grid(width, height):
    from .. import render
    from ..scene import DirectionalLight, Material, Mesh, OrthographicCamera, PointLight, Scene, transform as T
    scene = Scene(background=(0.08, 0.08, 0.1, 1), ambient=(0.1, 0.1, 0.1, 1))
    for i, metallic in enumerate((0.0, 0.5, 1.0)):
        for j, rough in enumerate((0.15, 0.35, 0.55, 0.75, 0.95)):
            m = Material(model="gltf_pbr", diffuse=(0.75, 0.35, 0.12), metallic=metallic, roughness=rough)
            scene.add(Mesh.sphere(0.9, 48, 24, material=m), T.translate(2.0 * j - 4, 2.0 - 2.0 * i, 0))
    scene.add(DirectionalLight((-0.4, -0.5, -1.0), diffuse=(1.3, 1.3, 1.3), specular=(1.6, 1.6, 1.6)))
    scene.add(PointLight((4, 3, 4), diffuse=(0.6, 0.6, 0.8), specular=(0.6, 0.6, 0.8)))
    scene.add(OrthographicCamera(height=6.2).look_at((0, 0, 8)))
    return render(scene, width, height).color


def _height_field(n=128):
    v, u = np.mgrid[0:n, 0:n] / n
    h = 0.5 + 0.5 * np.sin(2 * np.pi * 8 * u) * np.sin(2 * np.pi * 4 * v)
    return h


def _normal_vs_bump(width, height):
    from ..scene import Material, Texture
    h = _height_field()
    gy, gx = np.gradient(h * 3.0)
    n = np.stack([-gx, gy, np.ones_like(h)], -1)        # rows top first: +t is up, image y down
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    normal_map = Texture(np.rint((n * 0.5 + 0.5) * 255).astype(np.uint8))
    bump = Texture(np.rint(h * 255).astype(np.uint8))
    base = dict(model="blinn_phong", diffuse=(0.75, 0.7, 0.6), specular=(0.5, 0.5, 0.5), shininess=30)
    return _row([Material(**base), Material(normal_texture=normal_map, **base),
                 Material(bump_texture=bump, bump_scale=1.2, **base)], width, height)


def _toon_gooch(width, height):
    """A toon-shaded and a Gooch-shaded teapot, each centred in its half of the picture."""
    from .. import render
    from ..scene import DirectionalLight, Material, Mesh, OrthographicCamera, Scene, transform as T
    scene = Scene(background=(1, 1, 1, 1), ambient=(0, 0, 0, 1))
    toon = Material(model="toon", diffuse=(0.9, 0.35, 0.2), toon_bands=3, specular=(1, 1, 1), shininess=120, outline=2)
    for x, m in ((-1.3, toon), (1.3, toon.copy(model="gooch", diffuse=(0.6, 0.6, 0.6)))):
        scene.add(Mesh.teapot(0.75, 10, material=m), T.translate(x, 0, 0) @ T.rotate(-30, (0, 1, 0)))
    scene.add(DirectionalLight((-0.5, -0.6, -1.0)))
    scene.add(OrthographicCamera(height=2.6).look_at((0, 0.6, 5), (0, 0, 0)))
    return render(scene, width, height).color


def _shadows(width, height):
    from .. import render
    from ..scene import DirectionalLight, Material, Mesh, PerspectiveCamera, PointLight, Scene, SpotLight
    from ..scene import transform as T
    w = width // 3
    panels = []
    lights = [DirectionalLight((-0.5, -1.0, -0.3), shadows=True),
              SpotLight((1.5, 3.0, 1.5), (-0.5, -1.0, -0.5), spot_cutoff=40, spot_exponent=4, shadows=True),
              PointLight((0.8, 1.6, 0.6), attenuation=(0.3, 0.0, 0.15), shadows=True)]
    for light in lights:
        scene = Scene(background=(0.05, 0.05, 0.07, 1), ambient=(0.1, 0.1, 0.1, 1))
        scene.add(Mesh.plane(8.0, 16, material=Material(diffuse=(0.7, 0.7, 0.7), shading="phong")))
        scene.add(Mesh.torus(0.15, 0.5, 24, 48, material=Material(diffuse=(0.8, 0.4, 0.2), specular=(1, 1, 1),
                                                                 shininess=40, shading="phong")),
                  T.translate(0, 0.8, 0) @ T.rotate(60, (1, 0, 0)))
        scene.add(Mesh.cube(0.5, material=Material(diffuse=(0.2, 0.5, 0.8), shading="phong")),
                  T.translate(-0.9, 0.25, 0.6))
        scene.add(light)
        scene.add(PerspectiveCamera(fov=45, near=0.5, far=30).look_at((0, 3.5, 4.5), (0, 0.3, 0)))
        panels.append(render(scene, w, height).color)
    return side_by_side(panels, width)


def sky(h=128):
    """A procedural HDR environment: a blue sky brightening to the horizon, a small bright sun
    and a chequered ground (linear radiance)."""
    from ..scene.environment import Environment, _grid, uv_to_directions
    v, u = _grid(h, 2 * h)
    d = uv_to_directions(u, v)
    up = d[..., 1:2]
    t = np.maximum(-d[..., 1], 1e-3)
    cells = (np.floor(d[..., 0] / t * 1.5) + np.floor(d[..., 2] / t * 1.5)) % 2 == 0
    ground = np.where(cells[..., None], [0.45, 0.42, 0.38], [0.12, 0.12, 0.13])
    air = np.array([0.25, 0.45, 0.85]) * (1.0 - 0.6 * up) + 0.1
    img = np.where(up > 0, air, ground)
    sun = np.array([0.5, 0.6, -0.62]) / np.linalg.norm([0.5, 0.6, -0.62])
    img = img + 40.0 * np.exp(-np.sum((d - sun) ** 2, -1) / 0.0015)[..., None]
    return Environment(img)


def _environment_row(width, height):
    from .. import render
    from ..scene import DirectionalLight, Material, Mesh, PerspectiveCamera, Scene, transform as T
    scene = Scene(ambient=(0, 0, 0, 1))
    scene.environment, scene.tone_mapping, scene.srgb = sky(), "aces", True
    mats = [Material(model="lambert", diffuse=(0, 0, 0), reflection=1.0),
            Material(model="lambert", diffuse=(0.95, 0.97, 1.0), ior=1.5),
            Material(model="gltf_pbr", diffuse=(1.0, 0.78, 0.34), metallic=1.0, roughness=0.3),
            Material(model="gltf_pbr", diffuse=(0.8, 0.1, 0.1), metallic=0.0, roughness=0.5)]
    for k, m in enumerate(mats):
        scene.add(Mesh.sphere(0.9, 64, 32, material=m), T.translate(2.1 * k - 3.15, 0, 0))
    scene.add(DirectionalLight((-0.5, -0.6, 0.62), diffuse=(2.0, 1.9, 1.8), specular=(2.0, 1.9, 1.8)))
    # far away with a narrow field of view, so the wide row's outer spheres stay round
    scene.add(PerspectiveCamera(fov=7, near=10, far=40).look_at((0, 1.5, 20.0), (0, 0, 0)))
    return render(scene, width, height, supersample=2).color


def _ambient_occlusion(width, height):
    from .. import render
    from ..scene import DirectionalLight, Material, Mesh, PerspectiveCamera, Scene, transform as T
    from ..scene.settings import AmbientOcclusion
    w = width // 2
    panels = []
    for ao in (None, AmbientOcclusion(radius=0.5, samples=32)):
        scene = Scene(ambient=(0.7, 0.7, 0.7, 1), background=(0.05, 0.05, 0.07, 1))
        scene.ambient_occlusion = ao
        grey = Material(model="lambert", diffuse=(0.8, 0.8, 0.8), ambient=(0.8, 0.8, 0.8))
        scene.add(Mesh.plane(8.0, material=grey))
        scene.add(Mesh.cube(1.0, material=grey), T.translate(-0.8, 0.5, 0) @ T.rotate(20, (0, 1, 0)))
        scene.add(Mesh.teapot(0.7, 10, material=grey), T.translate(0.9, 0.55, 0.2))
        scene.add(Mesh.torus(0.15, 0.45, 16, 32, material=grey), T.translate(0.0, 0.15, 1.2))
        scene.add(DirectionalLight((-0.3, -1, -0.4), diffuse=(0.3, 0.3, 0.3), specular=(0, 0, 0)))
        scene.add(PerspectiveCamera(fov=40).look_at((0, 2.6, 4.2), (0, 0.3, 0)))
        panels.append(render(scene, w, height).color)
    return side_by_side(panels, width)


ROUGHNESS = (0.1, 0.25, 0.45, 0.7)
PBR_ROUGHNESS = (0.15, 0.35, 0.55, 0.75, 0.95)

FIGURES = [
    Figure("shading_gouraud_phong", SECTION, "The same coarse sphere (12 x 6) lit per vertex (Gouraud, left) and "
           "per pixel (Phong shading of GL's equation, right): per vertex the highlight is lost or smeared between "
           "the vertices, per pixel it is round.", render=_gouraud_phong, width=480, height=240,
           labels=("per vertex (Gouraud)", "per pixel (Phong)")),
    Figure("shading_blinn_phong", SECTION, "Blinn-Phong per pixel, (n·h)^shininess with shininess 5, 20, 60, 128: "
           "the highlight shrinks and sharpens.",
           render=_sweep("blinn_phong", "shininess", (5, 20, 60, 128), diffuse=(0.7, 0.2, 0.15),
                         specular=(1, 1, 1)), width=600, height=150,
           labels=("shininess 5", "shininess 20", "shininess 60", "shininess 128")),
    Figure("shading_oren_nayar", SECTION, "Oren-Nayar, roughness sigma 0 (Lambert), 0.3, 0.6, 1.0: rougher "
           "surfaces look flatter, more evenly lit across the disc and less bright where they face the light.",
           render=_sweep("oren_nayar", "sigma", (0.0, 0.3, 0.6, 1.0), diffuse=(0.8, 0.7, 0.5)), width=600, height=150,
           labels=("sigma 0 (Lambert)", "sigma 0.3", "sigma 0.6", "sigma 1.0")),
    Figure("shading_minnaert", SECTION, "Minnaert, (n·l)^k (n·v)^(k-1) with k 0.5, 1 (Lambert), 1.5, 2: k < 1 "
           "brightens the limb and flattens the disc, as the full Moon looks (k about 0.5 to 1); k > 1 darkens "
           "the limb, like velvet seen head-on.",
           render=_sweep("minnaert", "minnaert_k", (0.5, 1.0, 1.5, 2.0), diffuse=(0.8, 0.8, 0.7)), width=600,
           height=150, labels=("k 0.5", "k 1 (Lambert)", "k 1.5", "k 2")),
    Figure("shading_cook_torrance", SECTION, "Cook-Torrance with the GGX distribution, roughness 0.1, 0.25, 0.45, "
           "0.7 (Smith masking, Schlick Fresnel from F0 = specular): the highlight spreads and dims, its long "
           "GGX tail glowing around it.",
           render=_sweep("cook_torrance", "roughness", ROUGHNESS, diffuse=(0.5, 0.1, 0.1),
                         specular=(0.9, 0.8, 0.5)), width=600, height=150,
           labels=tuple(f"roughness {r:g}" for r in ROUGHNESS)),
    Figure("shading_beckmann", SECTION, "Cook-Torrance with the Beckmann distribution, roughness 0.1, 0.25, 0.45, "
           "0.7: compare with the GGX figure before it, Beckmann's highlight has a shorter tail.",
           render=_sweep("cook_torrance", "roughness", ROUGHNESS, diffuse=(0.1, 0.2, 0.5),
                         specular=(0.9, 0.9, 0.9), distribution="beckmann"), width=600, height=150,
           labels=tuple(f"roughness {r:g}" for r in ROUGHNESS)),
    Figure("shading_wrap", SECTION, "Wrap lighting as a subsurface-scattering approximation, wrap 0, 0.3, 0.6, 1: "
           "light reaches past the terminator, tinted by the scatter colour.",
           render=_sweep("wrap", "wrap", (0.0, 0.3, 0.6, 1.0), diffuse=(0.9, 0.75, 0.65), scatter_color=(0.6, 0.1, 0.05)),
           width=600, height=150, labels=("wrap 0", "wrap 0.3", "wrap 0.6", "wrap 1")),
    Figure("shading_pbr", SECTION, "The glTF metallic-roughness model (Appendix B): metallic 0, 0.5, 1 from top "
           "to bottom, roughness 0.15 to 0.95 from left to right. Metals take their colour into the highlight "
           "and lose the diffuse term.", render=_pbr_grid, width=600, height=360,
           labels=tuple(f"roughness {r:g}" for r in PBR_ROUGHNESS),
           row_labels=("metallic 0", "metallic 0.5", "metallic 1")),
    Figure("shading_normal_bump", SECTION, "A plain sphere, the same with a tangent-space normal map, and with a "
           "bump map of the same height field: both bend the normals per pixel, the outline stays round.",
           render=_normal_vs_bump, width=480, height=160, labels=("plain", "normal map", "bump map")),
    Figure("shading_expressive", SECTION, "Expressive rendering: toon shading with three bands and silhouette "
           "outlines, and Gooch's warm-to-cool technical illustration shading.", render=_toon_gooch,
           width=480, height=240, labels=("toon, 3 bands", "Gooch")),
    Figure("shading_environment", SECTION, "Environment mapping from an equirectangular HDR sky: a mirror, glass "
           "(index of refraction 1.5, Fresnel-weighted reflection and refraction), and image-based light on glTF "
           "gold and red plastic; ACES tone mapping, sRGB output, 2x2 supersampling.",
           render=_environment_row, width=720, height=200,
           labels=("mirror", "glass, ior 1.5", "gold (metallic)", "red plastic")),
    Figure("shading_ambient_occlusion", SECTION, "Strong ambient light and a dim directional light, without and "
           "with screen-space ambient occlusion, which darkens only the ambient term: creases and contact points "
           "darken.", render=_ambient_occlusion, width=720, height=240,
           labels=("no occlusion", "with SSAO (32 samples)")),
    Figure("shading_shadows", SECTION, "Shadow maps with 3x3 PCF from a directional light, a spot light and a "
           "point light (a cube shadow map).", render=_shadows, width=720, height=240,
           labels=("directional", "spot", "point (cube map)")),
]
