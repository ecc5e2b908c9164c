"""A Cornell box for the path tracer's tests: the same triangles, materials and camera as a
softgl Scene and as a Mitsuba 3 scene dict (meshes written as OBJ files)."""
import numpy as np

from softgl.scene import Material, Mesh, PerspectiveCamera, Scene

WHITE, RED, GREEN = (0.73, 0.73, 0.73), (0.65, 0.05, 0.05), (0.12, 0.45, 0.15)
LIGHT = (17.0, 12.0, 4.0)


def _quad(a, b, c, d):
    """Two triangles a b c, a c d (counter-clockwise seen from the side the normal points to)."""
    return np.array([a, b, c, d], np.float64), np.array([[0, 1, 2], [0, 2, 3]])


def _box(centre, size, turn):
    cx, cy, cz = centre
    sx, sy, sz = size
    c, s = np.cos(np.radians(turn)), np.sin(np.radians(turn))
    corners = []
    for x in (-sx / 2, sx / 2):
        for y in (0.0, sy):
            for z in (-sz / 2, sz / 2):
                corners.append((cx + c * x + s * z, cy + y, cz - s * x + c * z))
    v = np.array(corners)
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    tris = []
    for a, b, cc, d in faces:
        tris += [(a, b, cc), (a, cc, d)]
    return v, np.array(tris)


def parts():
    """``[(name, positions, triangles, albedo, emission)]``."""
    out = [("floor", *_quad((-1, 0, 1), (1, 0, 1), (1, 0, -1), (-1, 0, -1)), WHITE, None),
           ("ceiling", *_quad((-1, 2, 1), (-1, 2, -1), (1, 2, -1), (1, 2, 1)), WHITE, None),
           ("back", *_quad((-1, 0, -1), (1, 0, -1), (1, 2, -1), (-1, 2, -1)), WHITE, None),
           ("left", *_quad((-1, 0, 1), (-1, 0, -1), (-1, 2, -1), (-1, 2, 1)), RED, None),
           ("right", *_quad((1, 0, -1), (1, 0, 1), (1, 2, 1), (1, 2, -1)), GREEN, None),
           ("light", *_quad((-0.25, 1.98, 0.25), (-0.25, 1.98, -0.25), (0.25, 1.98, -0.25), (0.25, 1.98, 0.25)),
            (0.0, 0.0, 0.0), LIGHT),
           ("tall", *_box((-0.35, 0.0, -0.3), (0.6, 1.2, 0.6), 17.0), WHITE, None),
           ("short", *_box((0.4, 0.0, 0.35), (0.6, 0.6, 0.6), -18.0), WHITE, None)]
    return out


def _fix_winding(v, t):
    """Box faces as built may wind either way: make each triangle's normal point away from the
    box's centre (outwards)."""
    centre = v.mean(0)
    t = t.copy()
    for k, (a, b, c) in enumerate(t):
        n = np.cross(v[b] - v[a], v[c] - v[a])
        if np.dot(n, (v[a] + v[b] + v[c]) / 3 - centre) < 0:
            t[k] = (a, c, b)
    return t


CAMERA = dict(position=(0.0, 1.0, 3.4), target=(0.0, 1.0, 0.0), fov=40.0)


def scene():
    s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    for name, v, t, albedo, emission in parts():
        if name in ("tall", "short"):
            t = _fix_winding(v, t)
        m = Material(diffuse=albedo, specular=(0, 0, 0), emission=emission or (0.0, 0.0, 0.0))
        # flat faces, as Mitsuba's face_normals: no vertex shared between triangles
        mesh = Mesh(v[t].reshape(-1, 3), np.arange(3 * len(t)).reshape(-1, 3), material=m)
        mesh.name = name
        s.add(mesh)
    cam = PerspectiveCamera(fov=CAMERA["fov"], near=0.1, far=20.0)
    s.add(cam.look_at(CAMERA["position"], CAMERA["target"]))
    return s


def mitsuba_scene(folder, width, height, spp, max_depth):
    """The same box as a Mitsuba 3 scene dict (``max_depth`` in softgl's counting: bounces)."""
    import mitsuba as mi
    d = {"type": "scene",
         "integrator": {"type": "path", "max_depth": max_depth + 1},
         "sensor": {"type": "perspective", "fov": CAMERA["fov"], "fov_axis": "y",
                    "to_world": mi.ScalarTransform4f().look_at(origin=list(CAMERA["position"]),
                                                               target=list(CAMERA["target"]), up=[0, 1, 0]),
                    "sampler": {"type": "independent", "sample_count": spp},
                    "film": {"type": "hdrfilm", "width": width, "height": height, "rfilter": {"type": "box"},
                             "pixel_format": "rgb"}}}
    for name, v, t, albedo, emission in parts():
        if name in ("tall", "short"):
            t = _fix_winding(v, t)
        path = f"{folder}/{name}.obj"
        with open(path, "w") as f:
            f.writelines("v %r %r %r\n" % tuple(map(float, p)) for p in v)
            f.writelines("f %d %d %d\n" % tuple(int(i) + 1 for i in tri) for tri in t)
        shape = {"type": "obj", "filename": path, "face_normals": True,
                 "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": list(albedo)}}}
        if emission is not None:
            shape["emitter"] = {"type": "area", "radiance": {"type": "rgb", "value": list(emission)}}
        d[name] = shape
    return d


def sphere_parts():
    """The box with a glass and a mirror sphere in place of the two blocks: ``[(name, v, t,
    albedo, emission, kind)]``, kind "diffuse", "glass" or "mirror"."""
    from softgl.scene import Mesh
    out = [(*p, "diffuse") for p in parts() if p[0] not in ("tall", "short")]
    for name, centre, kind in (("glass", (-0.4, 0.4, -0.2), "glass"), ("mirror", (0.45, 0.35, 0.3), "mirror")):
        m = Mesh.sphere(0.35 if kind == "mirror" else 0.4, 32, 16)
        out.append((name, m.positions + np.array(centre), m.indices.copy(), (1.0, 1.0, 1.0), None, kind))
    return out


def sphere_scene():
    s = Scene(background=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    for name, v, t, albedo, emission, kind in sphere_parts():
        extra = {"glass": {"ior": 1.5}, "mirror": {"reflection": 1.0}}.get(kind, {})
        m = Material(diffuse=albedo, specular=(0, 0, 0), emission=emission or (0.0, 0.0, 0.0), **extra)
        mesh = Mesh(v[t].reshape(-1, 3), np.arange(3 * len(t)).reshape(-1, 3), material=m)
        s.add(mesh)
    cam = PerspectiveCamera(fov=CAMERA["fov"], near=0.1, far=20.0)
    s.add(cam.look_at(CAMERA["position"], CAMERA["target"]))
    return s


def mitsuba_sphere_scene(folder, width, height, spp, max_depth):
    d = mitsuba_scene(folder, width, height, spp, max_depth)
    for key in ("tall", "short"):
        del d[key]
    for name, v, t, albedo, emission, kind in sphere_parts():
        if kind == "diffuse":
            continue
        path = f"{folder}/{name}.obj"
        with open(path, "w") as f:
            f.writelines("v %r %r %r\n" % tuple(map(float, p)) for p in v)
            f.writelines("f %d %d %d\n" % tuple(int(i) + 1 for i in tri) for tri in t)
        bsdf = ({"type": "dielectric", "int_ior": 1.5, "ext_ior": 1.0} if kind == "glass"
                else {"type": "conductor", "material": "none"})
        d[name] = {"type": "obj", "filename": path, "face_normals": True, "bsdf": bsdf}
    return d
