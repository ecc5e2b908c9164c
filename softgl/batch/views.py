"""Rendering one view of a job and writing its outputs: the work a batch worker does, the
same function on every backend, so a view's pixels never depend on where it ran.

Outputs of view ``k`` of job ``NAME`` under the output folder, each written whole or not at
all (:mod:`softgl.files`)::

    NAME/color/00000k.png      RGBA, 8 bits
    NAME/depth/00000k.png      16-bit depth in units of the manifest's depth_scale (0: nothing)
    NAME/depth/00000k.npy      float32 depth along the view axis in scene units (0: nothing)
    NAME/normals/00000k.png    world-space normals as 0.5 n + 0.5, 8 bits (0: nothing)
    NAME/normals/00000k.npy    float32 (H, W, 3)
    NAME/ids/00000k.png        16-bit object ids (0: nothing)

and a record, ``.softgl-batch/records/NAME/00000k.json``, written last: the manifest row,
with each file's SHA-256. A view whose record and files agree is complete; a rerun (or a
retry after a worker died) keeps it as it is.
"""
import copy
import hashlib
import io
import json
import math
import os

import numpy as np

DEPTH_SCALE = 0.001         # a 16-bit depth PNG's unit, in scene units (millimetres for metres)
STATE = ".softgl-batch"


def view_id(job_name, view):
    return f"{job_name}/{view.index:06d}"


def output_files(job, view):
    """``{output: [relative paths]}`` of a view's outputs."""
    stem = f"{view.index:06d}"
    files = {}
    for name in job.outputs:
        exts = {"color": ("png",), "depth": ("png", "npy"), "normals": ("png", "npy"), "ids": ("png",)}[name]
        files[name] = [f"{job.name}/{name}/{stem}.{ext}" for ext in exts]
    return files


def record_path(out, job, view):
    return os.path.join(out, STATE, "records", job.name, f"{view.index:06d}.json")


def view_key(job, view):
    """A hash of everything that decides a view's pixels but the model's contents."""
    what = {"source": job.source if job.source is not None else job.name, "view": view.describe(),
            "size": list(job.size), "outputs": list(job.outputs), "background": job.background,
            "supersample": job.supersample,
            "material": repr(sorted(job.materials[view.material].items())) if view.material is not None else None}
    return hashlib.sha256(json.dumps(what, sort_keys=True, default=repr).encode()).hexdigest()[:16]


def _sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def read_record(out, job, view):
    """The view's record as written (``{}`` for one that cannot be read), or None if there is none."""
    path = record_path(out, job, view)
    if not os.path.exists(path):
        return None
    try:
        with open(path, encoding="utf-8") as f:
            record = json.load(f)
    except (OSError, ValueError):
        return {}
    return record if isinstance(record, dict) else {}


def complete_record(out, job, view):
    """The view's record if the view is complete (its record names this view's parameters and
    every file it names is there with its hash), else None."""
    record = read_record(out, job, view)
    if not record or record.get("key") != view_key(job, view) or record.get("status") != "ok":
        return None
    for rel, digest in record.get("sha256", {}).items():
        try:
            if _sha256(os.path.join(out, rel)) != digest:
                return None
        except OSError:
            return None
    return record


def prepare(scene, job, view):
    """A copy of ``scene`` set up for ``view`` (background, lighting, material) and its camera."""
    from ..cli import apply_lights, pose_camera, view_camera
    scene = copy.copy(scene)
    scene.lights = list(scene.lights)
    if job.background is not None:
        bg = [float(v) for v in job.background]
        scene.background = np.array(bg + [1.0] * (4 - len(bg)), np.float64)      # RGB: opaque
    apply_lights(scene, view.lighting)
    if view.material is not None:
        params = job.materials[view.material]
        scene = copy.deepcopy(scene)
        for node, _ in scene.root.walk():
            if node.mesh is not None:
                node.mesh.material = node.mesh.material.copy(**params)
    w, h = job.size
    if view.orbit is not None:
        a, e, d = view.orbit
        camera = view_camera(scene, a, e, d, aspect=w / h)
    else:
        camera = pose_camera(scene, np.array(view.pose, np.float64))
    return scene, camera


def intrinsics(camera, width, height):
    """Pinhole intrinsics in pixels (x right, y down, the origin at the top left corner of
    the top left pixel), or None for an orthographic camera."""
    from ..scene import IntrinsicsCamera, PerspectiveCamera
    if isinstance(camera, IntrinsicsCamera):
        sx, sy = width / camera.width, height / camera.height
        fx, fy, cx, cy = camera.fx * sx, camera.fy * sy, camera.cx * sx, camera.cy * sy
    elif isinstance(camera, PerspectiveCamera):
        fy = 0.5 * height / math.tan(math.radians(camera.fov) / 2)
        aspect = camera.aspect if camera.aspect is not None else width / height
        fx = fy * (width / height) / aspect
        cx, cy = width / 2, height / 2
    else:
        return None
    return {"fx": fx, "fy": fy, "cx": cx, "cy": cy, "K": [[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]]}


OPENCV_FROM_OPENGL = np.diag([1.0, -1.0, -1.0, 1.0])


def camera_row(camera, width, height):
    """The manifest's camera: intrinsics, world_from_camera in GL's convention (the camera
    looks down its -z, y up) and camera_from_world in OpenCV's (+z forward, y down)."""
    pose = np.asarray(camera.pose, np.float64)
    cv = OPENCV_FROM_OPENGL @ np.linalg.inv(pose)
    return {"intrinsics": intrinsics(camera, width, height), "near": float(camera.near), "far": float(camera.far),
            "world_from_camera": pose.tolist(), "camera_from_world_opencv": cv.tolist()}


def _png(array):
    from PIL import Image
    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(array)).save(buf, format="PNG")     # uint16: a 16-bit PNG
    return buf.getvalue()


def _npy(array):
    buf = io.BytesIO()
    np.save(buf, array)
    return buf.getvalue()


def arrays_of(result, job):
    """``{output: array}`` of a rendered view: colour (H, W, 4) uint8, depth (H, W) float32
    (0 where nothing is), normals (H, W, 3) float32, ids (H, W) int32."""
    out = {}
    for name in job.outputs:
        if name == "color":
            out[name] = result.color
        elif name == "depth":
            out[name] = np.where(result.mask, result.depth, 0.0).astype(np.float32)
        elif name == "normals":
            out[name] = result.normals.astype(np.float32)
        else:
            out[name] = result.ids.astype(np.int32)
    return out


def encode(arrays, job, view):
    """``{relative path: bytes}`` of a view's outputs (:func:`output_files`)."""
    out = {}
    for name in job.outputs:
        a = arrays[name]
        if name == "color":
            data = [_png(a)]
        elif name == "depth":
            data = [_png(np.clip(np.rint(a / DEPTH_SCALE), 0, 65535).astype(np.uint16)), _npy(a)]
        elif name == "normals":
            img = np.rint((a * 0.5 + 0.5) * 255).astype(np.uint8)
            img[~np.any(a != 0, axis=-1)] = 0
            data = [_png(img), _npy(a)]
        else:
            data = [_png(np.clip(a, 0, 65535).astype(np.uint16))]
        out.update(zip(output_files(job, view)[name], data))
    return out


def render_view(scene, job, view):
    """Render one view: ``(arrays, camera row)`` (:func:`arrays_of`, :func:`camera_row`)."""
    from ..scene import render
    w, h = job.size
    prepared, camera = prepare(scene, job, view)
    result = render(prepared, w, h, camera=camera, supersample=job.supersample)
    return arrays_of(result, job), camera_row(camera, w, h)


def base_row(job, view):
    """The manifest row's fields that do not depend on the rendering."""
    w, h = job.size
    return {"id": view_id(job.name, view), "model": job.source if job.source is not None else job.name,
            "job": job.name, "index": view.index, "view": view.describe(), "width": w, "height": h,
            "outputs": list(job.outputs), "depth_scale": DEPTH_SCALE if "depth" in job.outputs else None,
            "settings": {"background": list(job.background) if job.background is not None else None,
                         "supersample": job.supersample},
            "key": view_key(job, view)}


def write_view(out, job, view, arrays, camera):
    """Write a view's files and then its record; returns the record (its manifest row). A
    record saying "writing" goes first, so that files a run was stopped among are known as
    this sweep's (to render again), never taken for someone else's."""
    from ..files import Batch, write_file
    files = encode(arrays, job, view)
    record_file = record_path(out, job, view)
    os.makedirs(os.path.dirname(record_file), exist_ok=True)
    pending = json.dumps({"key": view_key(job, view), "status": "writing"}).encode()
    write_file(record_file, lambda tmp: write_bytes(tmp, pending))
    with Batch() as batch:
        for rel, data in files.items():
            target = os.path.join(out, rel)
            os.makedirs(os.path.dirname(target), exist_ok=True)
            batch.write(target, lambda tmp, data=data: write_bytes(tmp, data))
        batch.commit()
    record = {**base_row(job, view), **camera, "status": "ok",
              "files": {name: paths for name, paths in output_files(job, view).items()},
              "sha256": {rel: hashlib.sha256(data).hexdigest() for rel, data in files.items()}}
    text = json.dumps(record, sort_keys=True)
    write_file(record_file, lambda tmp: write_bytes(tmp, text.encode()))
    return record


def write_bytes(path, data):
    with open(path, "wb") as f:
        f.write(data)
