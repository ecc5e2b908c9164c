"""The Cornell box of :mod:`softgl.path.scenes` as softgl draws it and as a Mitsuba 3 scene
dict of the same triangles (written as OBJ files), materials and camera."""
from softgl.path.scenes import CAMERA, ROUGHNESS, cornell_box, cornell_parts  # noqa: F401 - cornell_box for the tests


def scene():
    return cornell_box()


def sphere_scene():
    return cornell_box(spheres=True)


def mitsuba_scene(folder, width, height, spp, max_depth, spheres=False):
    """The box as a Mitsuba 3 scene dict (``max_depth`` in softgl's counting: bounces)."""
    import mitsuba as mi
    d = {"type": "scene",
         "integrator": {"type": "path", "max_depth": max_depth + 1},
         "sensor": {"type": "perspective", "fov": CAMERA["fov"], "fov_axis": "y",
                    "to_world": mi.ScalarTransform4f().look_at(origin=list(CAMERA["position"]),
                                                               target=list(CAMERA["target"]), up=[0, 1, 0]),
                    "sampler": {"type": "independent", "sample_count": spp},
                    "film": {"type": "hdrfilm", "width": width, "height": height, "rfilter": {"type": "box"},
                             "pixel_format": "rgb"}}}
    for name, v, t, albedo, emission, kind in cornell_parts(spheres):
        path = f"{folder}/{name}.obj"
        with open(path, "w") as f:
            f.writelines("v %r %r %r\n" % tuple(map(float, p)) for p in v)
            f.writelines("f %d %d %d\n" % tuple(int(i) + 1 for i in tri) for tri in t)
        bsdf = {"glass": {"type": "dielectric", "int_ior": 1.5, "ext_ior": 1.0},
                "mirror": {"type": "conductor", "material": "none"},
                "rough": {"type": "roughconductor", "material": "none", "distribution": "ggx",
                          "alpha": ROUGHNESS}}.get(
            kind, {"type": "diffuse", "reflectance": {"type": "rgb", "value": list(albedo)}})
        shape = {"type": "obj", "filename": path, "face_normals": True, "bsdf": bsdf}
        if emission is not None:
            shape["emitter"] = {"type": "area", "radiance": {"type": "rgb", "value": list(emission)}}
        d[name] = shape
    return d


def mitsuba_sphere_scene(folder, width, height, spp, max_depth):
    return mitsuba_scene(folder, width, height, spp, max_depth, spheres=True)


def mitsuba_sky_scene(folder, width, height, spp, max_depth):
    """:func:`softgl.path.scenes.sky_scene` as a Mitsuba 3 scene dict: its sky an ``envmap``
    (Mitsuba's u starts at -z where softgl's is centred on it: the image turned half round)."""
    import mitsuba as mi
    import numpy as np
    from softgl.path.scenes import SKY_CAMERA, sky, sky_parts
    img = sky()
    d = {"type": "scene",
         "integrator": {"type": "path", "max_depth": max_depth + 1},
         "sensor": {"type": "perspective", "fov": SKY_CAMERA["fov"], "fov_axis": "y",
                    "to_world": mi.ScalarTransform4f().look_at(origin=list(SKY_CAMERA["position"]),
                                                               target=list(SKY_CAMERA["target"]), up=[0, 1, 0]),
                    "sampler": {"type": "independent", "sample_count": spp},
                    "film": {"type": "hdrfilm", "width": width, "height": height, "rfilter": {"type": "box"},
                             "pixel_format": "rgb"}},
         "sky": {"type": "envmap",
                 "bitmap": mi.Bitmap(np.ascontiguousarray(np.roll(img, -img.shape[1] // 2, axis=1), np.float32))}}
    for name, v, t, albedo, kind in sky_parts():
        path = f"{folder}/{name}.obj"
        with open(path, "w") as f:
            f.writelines("v %r %r %r\n" % tuple(map(float, p)) for p in v)
            f.writelines("f %d %d %d\n" % tuple(int(i) + 1 for i in tri) for tri in t)
        bsdf = {"glass": {"type": "dielectric", "int_ior": 1.5, "ext_ior": 1.0},
                "rough": {"type": "roughconductor", "material": "none", "distribution": "ggx", "alpha": ROUGHNESS}
                }.get(kind, {"type": "diffuse", "reflectance": {"type": "rgb", "value": list(albedo)}})
        d[name] = {"type": "obj", "filename": path, "face_normals": True, "bsdf": bsdf}
    return d
