"""The path tracer's scenes (:mod:`softgl.path.scenes`) as softgl draws them and as Mitsuba 3
scene dicts of the same triangles (written as OBJ files), materials and camera, and the
comparison of the two renders."""
import numpy as np

from softgl.path.scenes import CAMERA, ROUGHNESS, cornell_box, cornell_parts  # noqa: F401 - cornell_box for the tests


def scene():
    return cornell_box()


def sphere_scene():
    return cornell_box(spheres=True)


def _scene_dict(camera, width, height, spp, max_depth):
    """A Mitsuba scene dict with its path integrator (``max_depth`` in softgl's counting:
    bounces) and a box-filtered perspective camera at ``camera`` (position, target, fov)."""
    import mitsuba as mi
    return {"type": "scene",
            "integrator": {"type": "path", "max_depth": max_depth + 1},
            "sensor": {"type": "perspective", "fov": camera["fov"], "fov_axis": "y",
                       "to_world": mi.ScalarTransform4f().look_at(origin=list(camera["position"]),
                                                                  target=list(camera["target"]), up=[0, 1, 0]),
                       "sampler": {"type": "independent", "sample_count": spp},
                       "film": {"type": "hdrfilm", "width": width, "height": height, "rfilter": {"type": "box"},
                                "pixel_format": "rgb"}}}


def _shape(folder, name, v, t, albedo, kind):
    """One part as an OBJ file of flat faces and its Mitsuba BSDF."""
    path = f"{folder}/{name}.obj"
    with open(path, "w") as f:
        f.writelines("v %r %r %r\n" % tuple(map(float, p)) for p in v)
        f.writelines("f %d %d %d\n" % tuple(int(i) + 1 for i in tri) for tri in t)
    bsdf = {"glass": {"type": "dielectric", "int_ior": 1.5, "ext_ior": 1.0},
            "mirror": {"type": "conductor", "material": "none"},
            "rough": {"type": "roughconductor", "material": "none", "distribution": "ggx", "alpha": ROUGHNESS}}.get(
        kind, {"type": "diffuse", "reflectance": {"type": "rgb", "value": list(albedo)}})
    return {"type": "obj", "filename": path, "face_normals": True, "bsdf": bsdf}


def mitsuba_scene(folder, width, height, spp, max_depth, spheres=False):
    """The box as a Mitsuba 3 scene dict."""
    d = _scene_dict(CAMERA, width, height, spp, max_depth)
    for name, v, t, albedo, emission, kind in cornell_parts(spheres):
        d[name] = _shape(folder, name, v, t, albedo, kind)
        if emission is not None:
            d[name]["emitter"] = {"type": "area", "radiance": {"type": "rgb", "value": list(emission)}}
    return d


def mitsuba_sphere_scene(folder, width, height, spp, max_depth):
    return mitsuba_scene(folder, width, height, spp, max_depth, spheres=True)


def mitsuba_sky_scene(folder, width, height, spp, max_depth):
    """:func:`softgl.path.scenes.sky_scene` as a Mitsuba 3 scene dict: its sky an ``envmap``
    (Mitsuba's u starts at -z where softgl's is centred on it: the image turned half round)."""
    import mitsuba as mi
    from softgl.path.scenes import SKY_CAMERA, sky, sky_parts
    img = sky()
    d = _scene_dict(SKY_CAMERA, width, height, spp, max_depth)
    d["sky"] = {"type": "envmap",
                "bitmap": mi.Bitmap(np.ascontiguousarray(np.roll(img, -img.shape[1] // 2, axis=1), np.float32))}
    for name, v, t, albedo, kind in sky_parts():
        d[name] = _shape(folder, name, v, t, albedo, kind)
    return d


def mitsuba_render(make_dict, width, height, spp, max_depth):
    """Mitsuba's ``scalar_rgb`` render ``(H, W, 3)`` of ``make_dict(folder, ...)``, seed 1."""
    import tempfile
    import mitsuba as mi
    mi.set_variant("scalar_rgb")
    with tempfile.TemporaryDirectory() as folder:
        scene = mi.load_dict(make_dict(folder, width, height, spp, max_depth))
        return np.array(mi.render(scene, spp=spp, seed=1))[..., :3]


def assert_matches(name, ours, theirs, mae_bound=1.0, p99_bound=8.0):
    """The issue's bound on two renders clamped to [0, 1]: mean absolute error <= 1/255 and
    the 99th percentile <= 8/255; both images saved as ``name`` when it fails."""
    err = np.abs(np.clip(ours, 0, 1) - np.clip(theirs, 0, 1))
    mae, p99 = err.mean() * 255, np.percentile(err, 99) * 255
    if not (mae <= mae_bound and p99 <= p99_bound):
        from ..conftest import save_failure
        shown = [(np.clip(a, 0, 1) * 255).round().astype(np.uint8) for a in (theirs, ours)]
        save_failure(name, *shown)
    assert mae <= mae_bound and p99 <= p99_bound, (mae, p99)
    print(f"MAE {mae:.2f}/255, p99 {p99:.2f}/255")
