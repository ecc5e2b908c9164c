"""Scenes for pre-computed rendering: the Cornell box, with two blocks or with a glass and a
mirror sphere, as softgl Scenes (the tests draw the same triangles in Mitsuba 3)."""
import numpy as np

WHITE, RED, GREEN = (0.73, 0.73, 0.73), (0.65, 0.05, 0.05), (0.12, 0.45, 0.15)
LIGHT = (17.0, 12.0, 4.0)           # the ceiling light's radiance
LIGHT_CENTRE = (0.0, 1.98, 0.0)
ROUGHNESS = 0.3            # the rough metal's GGX alpha
CAMERA = dict(position=(0.0, 1.0, 3.4), target=(0.0, 1.0, 0.0), fov=40.0)


def _quad(a, b, c, d):
    """Two triangles a b c, a c d (counter-clockwise seen from the side the normal points to)."""
    return np.array([a, b, c, d], np.float64), np.array([[0, 1, 2], [0, 2, 3]])


def _box(centre, size, turn):
    """A block on the floor turned ``turn`` degrees about y, its faces wound outwards."""
    cx, cy, cz = centre
    sx, sy, sz = size
    c, s = np.cos(np.radians(turn)), np.sin(np.radians(turn))
    v = np.array([(cx + c * x + s * z, cy + y, cz - s * x + c * z)
                  for x in (-sx / 2, sx / 2) for y in (0.0, sy) for z in (-sz / 2, sz / 2)])
    tris = []
    for a, b, cc, d in ((0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)):
        tris += [(a, b, cc), (a, cc, d)]
    t = np.array(tris)
    centre_v = v.mean(0)
    for k, (a, b, cc) in enumerate(t):
        if np.dot(np.cross(v[b] - v[a], v[cc] - v[a]), v[[a, b, cc]].mean(0) - centre_v) < 0:
            t[k] = (a, cc, b)
    return v, t


def cornell_parts(spheres=False):
    """``[(name, positions, triangles, albedo, emission, kind)]``; kind "diffuse", "glass",
    "mirror" or "rough" (a rough metal). ``spheres``: a glass and a mirror sphere in place of
    the two blocks; "rough": a rough metal sphere and a diffuse one."""
    out = [("floor", *_quad((-1, 0, 1), (1, 0, 1), (1, 0, -1), (-1, 0, -1)), WHITE, None, "diffuse"),
           ("ceiling", *_quad((-1, 2, 1), (-1, 2, -1), (1, 2, -1), (1, 2, 1)), WHITE, None, "diffuse"),
           ("back", *_quad((-1, 0, -1), (1, 0, -1), (1, 2, -1), (-1, 2, -1)), WHITE, None, "diffuse"),
           ("left", *_quad((-1, 0, 1), (-1, 0, -1), (-1, 2, -1), (-1, 2, 1)), RED, None, "diffuse"),
           ("right", *_quad((1, 0, -1), (1, 0, 1), (1, 2, 1), (1, 2, -1)), GREEN, None, "diffuse"),
           ("light", *_quad((-0.25, 1.98, 0.25), (-0.25, 1.98, -0.25), (0.25, 1.98, -0.25), (0.25, 1.98, 0.25)),
            (0.0, 0.0, 0.0), LIGHT, "diffuse")]
    if spheres:
        from ..scene import Mesh
        kinds = (("rough", "diffuse") if spheres == "rough" else ("glass", "mirror"))
        for name, centre, radius in ((kinds[0], (-0.4, 0.4, -0.2), 0.4), (kinds[1], (0.45, 0.35, 0.3), 0.35)):
            m = Mesh.sphere(radius, 32, 16)
            albedo = WHITE if name == "diffuse" else (1.0, 1.0, 1.0)
            out.append((name + "_sphere", m.positions + np.array(centre), m.indices.copy(), albedo, None, name))
    else:
        out += [("tall", *_box((-0.35, 0.0, -0.3), (0.6, 1.2, 0.6), 17.0), WHITE, None, "diffuse"),
                ("short", *_box((0.4, 0.0, 0.35), (0.6, 0.6, 0.6), -18.0), WHITE, None, "diffuse")]
    return out


def cornell_box(spheres=False, flat=True, smooth_spheres=False):
    """The Cornell box as a Scene: each part a mesh (``flat``: no vertex shared between
    triangles, so every face is flat as Mitsuba's face normals; ``smooth_spheres`` keeps the
    spheres' vertex normals), its light an emissive quad, and the camera looking in."""
    from ..scene import Material, Mesh, PerspectiveCamera, Scene
    s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    for name, v, t, albedo, emission, kind in cornell_parts(spheres):
        extra = {"glass": {"ior": 1.5}, "mirror": {"reflection": 1.0},
                 "rough": {"model": "cook_torrance", "specular": (1.0, 1.0, 1.0), "roughness": ROUGHNESS}}.get(kind, {})
        params = dict(diffuse=albedo, specular=(0, 0, 0), emission=emission or (0.0, 0.0, 0.0))
        params.update(extra)
        m = Material(**params)
        if flat and not (smooth_spheres and kind != "diffuse"):
            mesh = Mesh(v[t].reshape(-1, 3), np.arange(3 * len(t)).reshape(-1, 3), material=m)
        else:
            mesh = Mesh(v, t, material=m)
        mesh.name = name
        s.add(mesh)
    cam = PerspectiveCamera(fov=CAMERA["fov"], near=0.1, far=20.0)
    s.add(cam.look_at(CAMERA["position"], CAMERA["target"]))
    return s


SKY_SUN = (0.5, 0.7, -0.5)          # towards the sky image's sun
SKY_CAMERA = dict(position=(0.0, 1.3, 4.2), target=(0.0, 0.45, 0.0), fov=35.0)


SUN_RADIANCE, SUN_WIDTH = np.array([40.0, 36.0, 28.0]), 0.01     # exp((cos - 1) / width) about SKY_SUN


def sky(height=64, sun=True):
    """An equirectangular HDR sky ``(height, 2 height, 3)``: a blue gradient brighter towards
    +x, a brown ground below the horizon and (``sun``) a sun of radiance about 40 some 10
    degrees wide."""
    from ..scene.environment import uv_to_directions
    w = 2 * height
    v, u = (np.arange(height)[:, None] + 0.5) / height, (np.arange(w)[None, :] + 0.5) / w
    d = uv_to_directions(u * np.ones((height, 1)), v * np.ones((1, w)))
    up = d[..., 1:2]
    img = np.where(up > 0, np.array([0.3, 0.5, 0.9]) * (0.4 + 0.6 * up), np.array([0.35, 0.25, 0.15]))
    img = img * (1.0 + 0.5 * d[..., 0:1])
    if not sun:
        return img
    towards = np.array(SKY_SUN) / np.linalg.norm(SKY_SUN)
    return img + SUN_RADIANCE * np.exp((d @ towards - 1.0)[..., None] / SUN_WIDTH)


def sun_light(shadows=True):
    """The sky's sun as a directional light of the same irradiance (``2 pi width`` steradians
    of its radiance, over pi in the rasterizer's units), for the rasterizer's version."""
    from ..scene import DirectionalLight
    irradiance = SUN_RADIANCE * 2 * np.pi * SUN_WIDTH
    return DirectionalLight(-np.array(SKY_SUN), color=tuple(irradiance / np.pi), ambient=(0, 0, 0, 1),
                            shadows=shadows)


def sky_parts():
    """``[(name, positions, triangles, albedo, kind)]`` of three spheres on a ground square:
    a diffuse one, a rough metal one (GGX alpha ``ROUGHNESS``) and a glass one (ior 1.5)."""
    from ..scene import Mesh
    out = [("ground", *_quad((-3, 0, 3), (3, 0, 3), (3, 0, -3), (-3, 0, -3)), (0.5, 0.5, 0.5), "diffuse")]
    for name, centre, albedo, kind in (("diffuse", (-1.1, 0.45, 0.0), (0.8, 0.3, 0.2), "diffuse"),
                                       ("rough", (0.0, 0.45, -0.3), (1.0, 1.0, 1.0), "rough"),
                                       ("glass", (1.1, 0.45, 0.0), (1.0, 1.0, 1.0), "glass")):
        m = Mesh.sphere(0.45, 32, 16)
        out.append((name + "_sphere", m.positions + np.array(centre), m.indices.copy(), albedo, kind))
    return out


def sky_scene(height=64, flat=True):
    """:func:`sky_parts` lit by :func:`sky` alone (``flat``: flat faces, as Mitsuba's face
    normals; else the spheres keep their vertex normals)."""
    from ..scene import Environment, Material, Mesh, PerspectiveCamera, Scene
    s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    for name, v, t, albedo, kind in sky_parts():
        extra = {"glass": {"ior": 1.5},
                 "rough": {"model": "cook_torrance", "specular": (1.0, 1.0, 1.0), "roughness": ROUGHNESS}}.get(kind, {})
        params = dict(diffuse=albedo, specular=(0, 0, 0))
        params.update(extra)
        if flat:
            mesh = Mesh(v[t].reshape(-1, 3), np.arange(3 * len(t)).reshape(-1, 3), material=Material(**params))
        else:
            mesh = Mesh(v, t, material=Material(**params))
        mesh.name = name
        s.add(mesh)
    s.environment = Environment(sky(height))
    cam = PerspectiveCamera(fov=SKY_CAMERA["fov"], near=0.1, far=50.0)
    s.add(cam.look_at(SKY_CAMERA["position"], SKY_CAMERA["target"]))
    return s
