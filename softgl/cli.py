"""The ``softgl`` command line.

``softgl render`` draws a model or scene file, ``softgl turntable`` spins a model into a GIF
or MP4, ``softgl info`` describes a model, ``softgl demo`` writes the course gallery,
``softgl bench`` times softgl against Mesa and ``softgl run`` runs an unmodified PyOpenGL
program (:mod:`softgl.pyopengl.run`). Bad input (a bad option value included) ends with
one line on stderr and exit code 2, and so does running out of memory.

Writing: no command overwrites a file unless ``--force`` is given (``render``'s and
``turntable``'s outputs, ``bench --json``, and ``demo``'s pictures and page: see
:func:`_demo` for ``--only``). Every file is written whole through a temporary file beside
it (:mod:`softgl.files`); SIGTERM, SIGINT or SIGHUP removes the temporaries and ends the
command with exit code 128 + the signal's number, the old file untouched.

The camera, background and lights of ``render`` and ``turntable``:

- ``--view AZIMUTH,ELEVATION[,DISTANCE]`` puts a perspective camera on a sphere about the
  centre of the scene's bounding box: azimuth in degrees about the vertical (y) axis, 0 on
  the +z side and 90 on the +x side; elevation in degrees above the horizontal, -90 to 90;
  distance from the centre in scene units, or ``auto`` (the default): the framed distance,
  the nearest at which the whole box is in view. Its field of view is the scene camera's
  when that is a perspective one, else 40 degrees; near and far enclose the box.
- ``--camera-pose FILE.npy | 16 numbers``: the camera's 4x4 ``world_from_camera`` matrix
  (row by row), the camera looking down its -z axis with +y up. The scene's camera keeps
  its projection (field of view, intrinsics); without one, a 40 degree perspective
  camera. Near and far are fitted to the box as seen from the pose.
- ``--background R,G,B[,A]`` (0 to 1) or ``#rrggbb[aa]``: the clear colour.
- ``--lights default``: the file's lights, or the three default ones when it has none;
  ``camera``: one white headlight at the camera shining along its view, instead of the
  file's lights; ``file``: only the file's lights, none when it has none (then only the
  ambient light and emission show). The global ambient (the scene file's
  ``render.ambient``, else GL's 0.2) stays in every mode.
"""
import argparse
import os
import sys
import time
import warnings
from pathlib import Path

EXIT_BAD_INPUT = 2
LIGHTS = ("default", "camera", "file")
WRITING_COMMANDS = ("render", "turntable", "demo", "bench")
VIEW_FOV = 40.0            # degrees, the framed camera's (Scene.frame)


class UsageError(ValueError):
    """A bad argument or an output that would overwrite a file."""


class Parser(argparse.ArgumentParser):
    """argparse whose errors are one line (``softgl render: error: ...``) and exit code 2."""

    def error(self, message):
        self.exit(EXIT_BAD_INPUT, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _size(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"size must look like 1920x1080, got {text!r}") from None
    if not (1 <= w <= 16384 and 1 <= h <= 16384):
        raise argparse.ArgumentTypeError(f"size must be 1x1 to 16384x16384, got {text!r}")
    return w, h


def _outputs(text):
    from .scene.result import OUTPUTS
    names = [t.strip() for t in text.split(",") if t.strip()]
    bad = [n for n in names if n not in OUTPUTS]
    if bad or not names:
        raise argparse.ArgumentTypeError(f"outputs are a comma-separated list of {', '.join(OUTPUTS)}; got {text!r}")
    return names


def _color(text):
    """``R,G,B[,A]`` in [0, 1] or ``#rrggbb[aa]`` -> an RGBA tuple."""
    t = text.strip()
    if t.startswith("#"):
        digits = t[1:]
        if len(digits) not in (6, 8) or any(c not in "0123456789abcdefABCDEF" for c in digits):
            raise argparse.ArgumentTypeError(f"a colour is #rrggbb or #rrggbbaa in hexadecimal, got {text!r}")
        rgba = [int(digits[i:i + 2], 16) / 255 for i in range(0, len(digits), 2)]
    else:
        try:
            rgba = [float(v) for v in t.split(",")]
        except ValueError:
            rgba = []
        if len(rgba) not in (3, 4):
            raise argparse.ArgumentTypeError(f"a colour is R,G,B (or R,G,B,A) from 0 to 1, or #rrggbb; got {text!r}")
        if not all(0.0 <= v <= 1.0 for v in rgba):       # also refuses nan
            raise argparse.ArgumentTypeError(f"colour components are 0 to 1 (for 0-255 write #rrggbb), got {text!r}")
    return tuple(rgba) + (1.0,) * (4 - len(rgba))


def _view_angles(text):
    """``AZIMUTH,ELEVATION[,DISTANCE|auto]`` -> ``(azimuth, elevation, distance or None)``."""
    import math
    parts = [v.strip() for v in text.split(",")]
    usage = f"expected AZIMUTH,ELEVATION[,DISTANCE] (degrees, degrees, scene units or auto), got {text!r}"
    if len(parts) not in (2, 3):
        raise argparse.ArgumentTypeError(usage)
    try:
        azimuth, elevation = float(parts[0]), float(parts[1])
        distance = None if len(parts) == 2 or parts[2].lower() == "auto" else float(parts[2])
    except ValueError:
        raise argparse.ArgumentTypeError(usage) from None
    if not (math.isfinite(azimuth) and -90.0 <= elevation <= 90.0):
        raise argparse.ArgumentTypeError(f"the azimuth is a finite number of degrees and the elevation "
                                         f"-90 to 90, got {text!r}")
    if distance is not None and not (math.isfinite(distance) and distance > 0):
        raise argparse.ArgumentTypeError(f"the distance is a positive number of scene units or auto, "
                                         f"got {text!r}")
    return azimuth, elevation, distance


def _pose(text):
    """A ``.npy`` file or 16 numbers -> a rigid ``(4, 4)`` world_from_camera matrix."""
    import numpy as np
    if text.lower().endswith(".npy"):
        try:
            m = np.load(text, allow_pickle=False)
        except FileNotFoundError:
            raise argparse.ArgumentTypeError(f"camera pose file {text}: no such file") from None
        except (OSError, ValueError) as e:
            raise argparse.ArgumentTypeError(f"camera pose file {text}: not a NumPy array ({e})") from None
    else:
        try:
            m = [float(v) for v in text.replace(",", " ").split()]
        except ValueError:
            m = []
        if len(m) != 16:
            raise argparse.ArgumentTypeError(f"expected a .npy file or 16 numbers (the 4x4 matrix row by "
                                             f"row), got {text!r}")
    try:
        m = np.asarray(m, np.float64).reshape(4, 4)
    except (TypeError, ValueError):
        raise argparse.ArgumentTypeError(f"a camera pose is a 4x4 matrix, got shape {np.shape(m)}") from None
    if not np.isfinite(m).all():
        raise argparse.ArgumentTypeError("a camera pose must be finite numbers")
    if not np.allclose(m[3], (0.0, 0.0, 0.0, 1.0), atol=1e-6):
        raise argparse.ArgumentTypeError(f"a camera pose's last row must be 0,0,0,1, got {m[3].tolist()}")
    r = m[:3, :3]
    if not (np.allclose(r.T @ r, np.eye(3), atol=1e-3) and np.linalg.det(r) > 0):
        raise argparse.ArgumentTypeError("a camera pose's upper 3x3 must be a rotation (orthonormal columns, "
                                         "determinant +1): it turns and moves the camera, never scales it")
    return m


def view_camera(scene, azimuth, elevation, distance=None, aspect=4 / 3):
    """A perspective camera on a sphere about the centre of the scene's bounding box.

    Parameters
    ----------
    scene : Scene
    azimuth : float
        Degrees about the vertical (y) axis: 0 looks from the +z side, 90 from the +x side.
    elevation : float
        Degrees above the horizontal, -90 (from below) to 90 (from above).
    distance : float or None
        From the centre, in scene units; None: the framed distance (:meth:`Scene.frame`, the
        nearest at which the whole box is in view).
    aspect : float
        The image's width / height.

    Returns
    -------
    PerspectiveCamera
        With the scene camera's field of view if that is perspective, else 40 degrees; near
        and far enclose the box.
    """
    import numpy as np
    from .scene import PerspectiveCamera
    a, e = np.radians(azimuth), np.radians(elevation)
    towards_camera = np.array([np.cos(e) * np.sin(a), np.sin(e), np.cos(e) * np.cos(a)])
    fov = scene.camera.fov if isinstance(scene.camera, PerspectiveCamera) else VIEW_FOV
    camera = scene.frame(aspect, direction=towards_camera, fov=fov)
    if distance is not None:
        box = scene.bounds()
        centre = np.zeros(3) if box is None else box.mean(0)
        radius = 1.0 if box is None else max(float(np.linalg.norm(box[1] - box[0])) / 2, 1e-6)
        camera.pose[:3, 3] = centre + distance * camera.pose[:3, 2]       # along its own +z, away from the centre
        camera.near = max(distance - 1.01 * radius, distance * 1e-3)
        camera.far = distance + 1.01 * radius
    return camera


def pose_camera(scene, world_from_camera):
    """A camera at ``world_from_camera``: a copy of the scene's camera (its projection: field
    of view, intrinsics or orthographic size), else a 40 degree perspective camera; either
    way near and far are fitted to enclose the scene's bounding box as seen from there (the
    file's near and far were chosen for its own pose)."""
    import copy
    import numpy as np
    from .scene import PerspectiveCamera
    if scene.camera is not None:
        camera = copy.copy(scene.camera)
        camera.pose = np.array(world_from_camera, np.float64)
    else:
        camera = PerspectiveCamera(fov=VIEW_FOV, pose=world_from_camera)
    box = scene.bounds()
    if box is None:
        box = np.array([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]])
    corners = np.array([[box[i, 0], box[j, 1], box[k, 2]] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    eye_from_world = np.linalg.inv(camera.pose)
    depth = -(corners @ eye_from_world[:3, :3].T + eye_from_world[:3, 3])[:, 2]      # in front is -z
    if depth.max() <= 0:
        warnings.warn("the scene is behind the camera: the image shows only the background", UserWarning)
        return camera
    camera.far = 1.01 * float(depth.max())
    camera.near = max(0.99 * float(depth.min()), camera.far * 1e-4)
    return camera


def apply_lights(scene, mode):
    """Set ``scene``'s lights for ``--lights``: ``default`` gives a scene with none the three
    default lights (the rasterizer's for such a scene; set here, so that the path tracer,
    which lights a scene by its emissive surfaces where it has any, uses them too),
    ``camera`` puts one white headlight in their place, ``file`` keeps only the file's (none,
    when it has none: the path tracer then has only the emitters and the environment)."""
    from .scene import AmbientLight, DirectionalLight
    if mode == "default" and not scene.lights:
        scene.lights = scene.default_lights()
    elif mode == "camera":
        scene.lights = [DirectionalLight((0.0, 0.0, -1.0), color=(1.0, 1.0, 1.0), frame="camera", name="headlight")]
    elif mode == "file" and not scene.lights:
        warnings.warn("--lights file: the file has no lights, so only ambient light and emission show", UserWarning)
        # a scene with no lights at all is lit by the defaults; a black ambient light is nothing
        scene.lights = [AmbientLight(color=(0.0, 0.0, 0.0, 1.0), name="no lights")]
    elif mode not in LIGHTS:
        raise UsageError(f"--lights is one of {', '.join(LIGHTS)}, got {mode!r}")


def _look(scene, args, aspect):
    """Apply --background and --lights to ``scene``; the camera --view or --camera-pose asks
    for (None: the scene's own, or framed)."""
    if args.background is not None:
        import numpy as np
        scene.background = np.array(args.background, np.float64)
    apply_lights(scene, args.lights)
    if args.view is not None:
        return view_camera(scene, *args.view, aspect=aspect)
    if args.camera_pose is not None:
        return pose_camera(scene, args.camera_pose)
    return None


def _check_writable(paths, force):
    for p in paths:
        if p.exists() and not force:
            raise UsageError(f"{p} exists; add --force to overwrite it")
        if not p.parent.exists():
            raise UsageError(f"folder {p.parent} does not exist")


def output_paths(out, outputs):
    """``{output: [paths]}``: colour to ``out``; each other output to ``<stem>.<name>.png``
    (a preview) and ``<stem>.<name>.npy`` (the array)."""
    out = Path(out)
    paths = {}
    for name in outputs:
        if name == "color":
            paths[name] = [out]
        else:
            stem = out.with_suffix("")
            paths[name] = [Path(f"{stem}.{name}.png"), Path(f"{stem}.{name}.npy")]
    return paths


def _load(path, pbr=False, allow=None):
    from .io import load
    return load(path, pbr=pbr, allow=allow)


def _allow_option(p):
    p.add_argument("--allow", action="append", metavar="FOLDER", default=None,
                   help="a folder the model's files (textures, MTL, buffers) may also be read from "
                        "(default: only the model's own folder); may be repeated")


IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tga", ".tif", ".tiff", ".exr")


def _render(args):
    from . import render
    scene = _load(args.input, pbr=args.pbr, allow=args.allow)
    settings = getattr(scene, "render_settings", {})
    width, height = args.size or (settings.get("width", 1280), settings.get("height", 960))
    outputs = args.outputs or settings.get("outputs", ["color"])
    paths = output_paths(args.output, outputs)
    if Path(args.output).suffix.lower() not in IMAGE_SUFFIXES:
        raise UsageError(f"output {args.output} should end in {', '.join(IMAGE_SUFFIXES)} "
                         "(GIF and MP4 are for softgl turntable)")
    _check_writable([p for ps in paths.values() for p in ps], args.force)
    camera = _look(scene, args, width / height)
    if args.integrator == "path" and (args.supersample or args.multisample):
        raise UsageError("--integrator path anti-aliases by its samples: leave out --supersample and --multisample")
    _path_options(args, ("spp", "max_depth", "seed", "denoise"))
    path = (dict(spp=64 if args.spp is None else args.spp, max_depth=8 if args.max_depth is None else args.max_depth,
                 seed=args.seed or 0, denoise=args.denoise) if args.integrator == "path" else {})
    aa = {} if path else dict(supersample=args.supersample or settings.get("supersample", 1),
                              multisample=args.multisample or settings.get("multisample", 1))
    try:
        result = render(scene, width, height, camera=camera, integrator=args.integrator, **aa, **path)
    except RuntimeError as e:          # the path tracer without Embree
        raise UsageError(str(e)) from None
    for name, ps in paths.items():
        for p in ps:
            result.save(p, name, overwrite=args.force)
    written = [str(p) for ps in paths.values() for p in ps]
    if not args.quiet:
        where = ""
        if args.view is not None:
            import numpy as np
            box = scene.bounds()
            centre = np.zeros(3) if box is None else box.mean(0)
            where = f", view {args.view[0]:g},{args.view[1]:g},{np.linalg.norm(camera.position - centre):.4g}"
        print(f"wrote {', '.join(written)} ({width}x{height}, {scene.triangle_count()} triangles{where})")
    return 0


class Progress:
    """A one-line progress bar on stderr. With ``rate``, it also shows the throughput and the
    time left, and is redrawn at most twice a second (and at the end)."""

    def __init__(self, total, label, quiet=False, rate=False, stream=None):
        self.total, self.label, self.quiet, self.rate = total, label, quiet or total <= 0, rate
        self.stream = stream or sys.stderr
        self.start = time.perf_counter()
        self.last = 0.0

    def update(self, done, failed=0):
        if self.quiet:
            return
        now = time.perf_counter()
        if self.rate and done < self.total and (done == 0 or now - self.last < 0.5):
            return
        self.last = now
        width = 30
        fill = int(width * done / self.total)
        text = f"\r{self.label} [{'#' * fill}{'.' * (width - fill)}] {done}/{self.total}"
        if failed:
            text += f", {failed} failed"
        if self.rate:
            per_second = done / max(now - self.start, 1e-9)
            text += f" {per_second:.1f}/s, {(self.total - done) / per_second:.0f} s left "
        self.stream.write(text)
        if done >= self.total:
            self.stream.write("\n")
            self.quiet = True            # the last line is written once
        self.stream.flush()


def turntable_frames(scene, frames, width, height, progress=None, camera=None):
    """Images of ``scene`` seen from ``frames`` camera positions on a circle about the
    vertical (y) axis through the scene's centre; the camera (``camera``, else the scene's,
    else framed) keeps its height and distance."""
    import numpy as np
    from . import render
    from .scene.transform import look_at, rotate
    camera = camera or scene.camera or scene.frame(width / height)
    box = scene.bounds()
    centre = np.zeros(3) if box is None else box.mean(0)
    start = camera.pose.copy()
    images = []
    for k in range(frames):
        spin = rotate(360.0 * k / frames, (0, 1, 0))
        eye = centre + (spin[:3, :3] @ (start[:3, 3] - centre))
        up = spin[:3, :3] @ start[:3, 1]
        camera.pose = look_at(eye, centre, up) if np.linalg.norm(eye - centre) > 0 else start
        images.append(render(scene, width, height, camera=camera).color)
        if progress:
            progress.update(k + 1)
    camera.pose = start
    return images


def _turntable(args):
    from .files import write_file
    out = Path(args.output)
    ext = out.suffix.lower()
    if ext not in (".gif", ".mp4"):
        raise UsageError(f"turntable output must end in .gif or .mp4, got {args.output}")
    if args.frames < 1 or args.frames > 3600:
        raise UsageError(f"--frames must be 1 to 3600, got {args.frames}")
    if not 0 < args.fps <= 120:
        raise UsageError(f"--fps must be in (0, 120], got {args.fps}")
    _check_writable([out], args.force)
    writer = _mp4_writer() if ext == ".mp4" else None
    scene = _load(args.input, pbr=args.pbr, allow=args.allow)
    width, height = args.size or (480, 360)
    camera = _look(scene, args, width / height)
    images = turntable_frames(scene, args.frames, width, height, Progress(args.frames, "rendering", args.quiet),
                              camera=camera)
    if ext == ".gif":
        from PIL import Image
        frames = [Image.fromarray(img[..., :3]) for img in images]
        write_file(out, lambda tmp: frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:],
                                                   duration=int(round(1000 / args.fps)), loop=0))
    else:
        write_file(out, lambda tmp: writer(tmp, images, args.fps))
    if not args.quiet:
        print(f"wrote {out} ({args.frames} frames, {width}x{height})")
    return 0


def _mp4_writer():
    """``write(path, images, fps)``, once ffmpeg is known to be there (:mod:`softgl.video`:
    ffmpeg's stderr is captured, a failure is one line of ours)."""
    from .video import VideoError, ffmpeg_exe, write_mp4
    try:
        exe = ffmpeg_exe()
    except VideoError as e:
        raise UsageError(str(e)) from None
    return lambda path, images, fps: write_mp4(path, images, fps, exe=exe)


def describe(scene):
    """Lines describing a scene: counts, bounds, materials, lights and camera."""
    import numpy as np
    inst = scene.instances()
    verts = sum(len(n.mesh.positions) for n, _, _ in inst)
    lines = [f"{scene.name or 'scene'}: {len(inst)} meshes, {verts} vertices, {scene.triangle_count()} triangles"]
    box = scene.bounds()
    if box is not None:
        size = box[1] - box[0]
        lines.append(f"bounds: min {np.round(box[0], 4).tolist()} max {np.round(box[1], 4).tolist()} "
                     f"size {np.round(size, 4).tolist()}")
    mats = {}
    for n, _, _ in inst:
        mats.setdefault(id(n.mesh.material), n.mesh.material)
    lines.append(f"materials: {len(mats)}")
    for m in mats.values():
        maps = [slot for slot in ("diffuse_texture", "alpha_texture", "specular_texture", "normal_texture",
                                  "bump_texture", "emission_texture", "metallic_roughness_texture",
                                  "occlusion_texture") if getattr(m, slot) is not None]
        lines.append(f"  {m.name or '(unnamed)'}: diffuse {np.round(m.diffuse[:3], 3).tolist()} specular "
                     f"{np.round(m.specular[:3], 3).tolist()} shininess {m.shininess:g} alpha {m.alpha:g} "
                     f"{m.alpha_mode}" + (f" maps: {', '.join(maps)}" if maps else ""))
    lines.append("meshes:")
    for n, _, oid in inst:
        m = n.mesh
        attrs = [a for a in ("texcoords", "colors", "tangents") if getattr(m, a) is not None]
        lines.append(f"  [{oid}] {n.name or m.name or '(unnamed)'}: {len(m.positions)} vertices, "
                     f"{len(m.indices)} triangles" + (f", {', '.join(attrs)}" if attrs else ""))
    lines.append(f"lights: {len(scene.lights) or 'none (default lights when rendered)'}")
    for light in scene.lights:
        lines.append(f"  {type(light).__name__} {light.name or ''}".rstrip())
    cam = scene.camera
    lines.append(f"camera: {type(cam).__name__ + ' at ' + str(np.round(cam.position, 4).tolist()) if cam else 'none (framed when rendered)'}")
    return lines


def _path_options(args, names):
    """The path tracer's options are refused without ``--integrator path`` (else a typo'd
    command would render something else in silence)."""
    if args.integrator == "path":
        return
    given = [name for name in names if getattr(args, name) not in (None, False)]
    if given:
        flag = "--" + given[0].replace("_", "-")
        what = "filters the path tracer's image" if given[0] == "denoise" else "is the path tracer's"
        raise UsageError(f"{flag} {what}: add --integrator path")


def _view(args):
    from .viewer.server import SceneApp, Server, is_loopback, serve
    from .viewer.session import Session
    width, height = args.size or (640, 480)
    if width > 1920 or height > 1920:
        raise UsageError("the viewer's frames may be at most 1920 a side")
    if not (is_loopback(args.host) or args.allow_remote):
        raise UsageError(f"--host {args.host} serves beyond this machine: add --allow-remote if you mean it")
    for name in args.allow_host or ():
        try:
            Server._name(name)
        except ValueError as e:
            raise UsageError(f"--allow-host: {e}") from None
    _path_options(args, ("spp", "max_depth", "denoise"))
    args.spp = 1024 if args.spp is None else args.spp
    args.max_depth = 8 if args.max_depth is None else args.max_depth
    from .path import MAX_DEPTH, MAX_SPP
    if not 1 <= args.spp <= MAX_SPP:
        raise UsageError(f"--spp must be 1 to {MAX_SPP}, got {args.spp}")
    if args.denoise:
        from .path.denoise import need_oidn
        try:
            need_oidn()
        except RuntimeError as e:
            raise UsageError(str(e)) from None
    if not 0 <= args.max_depth <= MAX_DEPTH:
        raise UsageError(f"--max-depth must be 0 to {MAX_DEPTH}, got {args.max_depth}")
    scene = _load(args.input, pbr=args.pbr, allow=args.allow)
    session = Session(scene, source=args.input, width=width, height=height,     # named relative to the cwd
                      integrator=args.integrator, spp=args.spp, max_depth=args.max_depth, denoise=args.denoise)
    if args.shader is not None:
        from .viewer.shader_watch import ShaderWatch
        if not os.path.isfile(args.shader):
            raise UsageError(f"--shader {args.shader}: no such file")
        session.shader = ShaderWatch(args.shader)
        session.shader.poll(scene)
    serve(SceneApp(session), host=args.host, port=args.port, open_browser=not args.no_browser,
          allow_remote=args.allow_remote, allow_hosts=args.allow_host or ())
    return 0


def _info(args):
    print("\n".join(describe(_load(args.input, allow=args.allow))))
    return 0


def _demo(args):
    """``softgl demo``: the gallery into ``--out``. A folder that already holds any file it
    would write (index.html, a figure's PNG) is refused unless ``--force``. ``--only``
    re-renders some figures of an existing gallery and keeps the others on the page, so it
    too needs ``--force`` there (it replaces index.html and the named figures' PNGs, and
    leaves every other file as it was)."""
    from .gallery import check_writable, figures, write_gallery
    out = Path(args.out)

    def progress(i, n, name):
        print(f"[{i}/{n}] {name}", file=sys.stderr, flush=True)
    names = {f.name for f in figures()}
    bad = sorted(set(args.only or ()) - names)
    if bad:
        raise UsageError(f"no gallery figure named {', '.join(bad)}; the figures are {', '.join(sorted(names))}")
    if not 0.05 <= args.scale <= 4:
        raise UsageError(f"--scale must be 0.05 to 4, got {args.scale}")
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {out} is a file, not a folder")
    check_writable(out, args.only, args.force)          # before the first line, so a refusal is one line
    if not args.quiet:
        print(f"softgl demo: rendering the course gallery into {out.resolve()}", file=sys.stderr, flush=True)
    written = write_gallery(out, only=args.only, progress=None if args.quiet else progress, scale=args.scale,
                            overwrite=args.force)
    n = len(written) - 1
    print(f"wrote {n} figure{'s' if n != 1 else ''}; open {(out / 'index.html').resolve().as_uri()}")
    return 0


def _bench(args):
    from .bench import main as bench_main
    return bench_main(args)


def _run(args):
    """``softgl run``: a PyOpenGL program on softgl (:mod:`softgl.pyopengl.run`). Its own
    errors and exit code are the program's; only softgl run's arguments end in exit 2."""
    from . import glut_window
    from .pyopengl.run import RUN_SETTING_NAMES
    saved = dict(glut_window.SETTING_NAMES)
    glut_window.SETTING_NAMES.update(RUN_SETTING_NAMES)    # messages name softgl run's options
    try:
        return _run_program(args)
    finally:
        glut_window.SETTING_NAMES.update(saved)


def _run_program(args):
    from .pyopengl.run import check_program, events_setting, glut_environment, run_program
    check_program(args.program)
    offscreen = args.offscreen
    given = [o for o, v in (("--frames", args.frames), ("--out", args.out), ("--events", args.events)) if v is not None]
    if given and not offscreen:
        raise UsageError(f"{given[0]} is for --offscreen runs; the viewer page shows the window live")
    if args.frames is not None and not 1 <= args.frames <= 100000:
        raise UsageError(f"--frames must be 1 to 100000, got {args.frames}")
    events = events_setting(args.events, args.frames or 1) if args.events is not None else None
    if offscreen and args.out is not None and args.out.lower() != "none":     # none: write no frames
        from .glut_window import frames_folder
        try:
            frames_folder(args.out, force=args.force)
        except FileExistsError as e:
            raise UsageError(str(e)) from None
    env = glut_environment(offscreen, frames=args.frames, out=args.out, events=events, force=args.force,
                           port=args.port, browser=not args.no_browser)
    return run_program(args.program, args.args, env)


def _batch(args):
    from .batch import check_folder, load_spec, run_sweep
    from .io import LoadError
    try:
        sweep = load_spec(args.spec)
    except LoadError as e:
        raise UsageError(str(e)) from None
    if args.workers < 1:
        raise UsageError(f"--workers must be at least 1, got {args.workers}")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {out} is a file, not a folder")
    try:
        check_folder(str(out), sweep.jobs, args.force)
    except FileExistsError as e:
        raise UsageError(str(e)) from None
    backend = "ray" if args.ray is not None else "process"
    address = args.ray or None
    try:
        rendered, kept, failed = run_sweep(sweep, str(out), workers=args.workers, backend=backend,
                                           progress=not args.quiet, address=address)
    except RuntimeError as e:          # Ray missing, or a cluster whose workers cannot run softgl
        raise UsageError(str(e)) from None
    except KeyboardInterrupt:
        print("softgl batch: interrupted; run the same command again to render what is missing", file=sys.stderr)
        return 130
    if failed:      # the first few errors, even with --quiet: the rest are in the manifest
        import json
        rows = [json.loads(line) for line in (out / "manifest.jsonl").read_text().splitlines()]
        bad = [r for r in rows if r.get("status") == "failed"]
        for r in bad[:3]:
            print(f"softgl batch: {r['id']} ({r['model']}) failed: {r['error']}", file=sys.stderr)
        if len(bad) > 3:
            print(f"softgl batch: ... and {len(bad) - 3} more failed views (\"status\": \"failed\" in the manifest)",
                  file=sys.stderr)
    if not args.quiet:
        print(f"{rendered} views rendered, {kept} kept from an earlier run, {failed} failed; "
              f"manifest: {out / 'manifest.jsonl'}")
    return 1 if failed else 0


def _look_options(p):
    """--view or --camera-pose, --background and --lights."""
    g = p.add_mutually_exclusive_group()
    g.add_argument("--view", type=_view_angles, default=None, metavar="AZ,EL[,DIST]",
                   help="orbit camera about the scene's centre: azimuth (degrees about the vertical axis, 0 "
                        "from +z, 90 from +x), elevation (degrees, -90 to 90) and distance from the centre "
                        "in scene units or 'auto' (default: the framed distance, the whole model in view); "
                        "e.g. --view 30,20 or --view=-45,10,3.5")
    g.add_argument("--camera-pose", type=_pose, default=None, metavar="FILE.npy|16 NUMBERS",
                   help="the camera's 4x4 world-from-camera matrix (row by row, comma-separated, or a .npy "
                        "file), looking down its -z axis with +y up; keeps the scene camera's projection, "
                        "else a 40 degree perspective camera; near and far enclose the scene")
    p.add_argument("--background", type=_color, default=None, metavar="R,G,B|#rrggbb",
                   help="background colour: R,G,B[,A] from 0 to 1 or #rrggbb[aa] (default: the scene file's, "
                        "else black)")
    p.add_argument("--lights", choices=LIGHTS, default="default",
                   help="default: the file's lights, or three default lights when it has none (on both "
                        "integrators); camera: one white headlight moving with the camera instead; file: only "
                        "the file's lights (none for a model without lights: ambient and emission only, and "
                        "for the path tracer its emitters and environment)")


def parser():
    p = Parser(prog="softgl", description="softgl: OpenGL 1.x and a scene renderer on the CPU, no GPU needed.")
    from . import __version__
    p.add_argument("--version", action="version", version=f"softgl {__version__}")
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    r = sub.add_parser("render", help="render a model (OBJ, glTF/GLB, PLY, STL) or a scene file (TOML, JSON)",
                       description="Render a model or scene file to an image. A model alone is framed "
                                   "automatically and lit by default lights.")
    r.add_argument("input", metavar="SCENE_OR_MODEL")
    r.add_argument("-o", "--output", required=True, help="output image (.png); other outputs go beside it as "
                                                         "<stem>.<output>.png and .npy")
    r.add_argument("--size", type=_size, default=None, help="WIDTHxHEIGHT (default: the scene file's, else 1280x960)")
    r.add_argument("--outputs", type=_outputs, default=None,
                   help="comma-separated: color,depth,normals,ids (default: color)")
    r.add_argument("--supersample", type=int, default=None, choices=(1, 2, 3, 4),
                   help="anti-aliasing: render N x N samples per pixel (default: the scene file's, else 1)")
    r.add_argument("--multisample", type=int, default=None, choices=(1, 2, 3, 4),
                   help="anti-aliasing: N x N coverage samples per pixel, shaded once (not with --supersample)")
    r.add_argument("--pbr", action="store_true",
                   help="glTF materials lit per pixel by the glTF metallic-roughness model (default: GL's Phong)")
    r.add_argument("--integrator", choices=("raster", "path"), default="raster",
                   help="raster (default): the real-time pipeline; path: a path tracer over the same scene")
    r.add_argument("--spp", type=int, default=None, help="with --integrator path: samples per pixel (default 64)")
    r.add_argument("--max-depth", type=int, default=None,
                   help="with --integrator path: bounces per path, 0 (emitters only) to 64 (default 8)")
    r.add_argument("--seed", type=int, default=None,
                   help="with --integrator path: the random numbers' seed (default 0)")
    r.add_argument("--denoise", action="store_true",
                   help="with --integrator path: filter the image with Intel Open Image Denoise, guided by albedo "
                        "and normals (pip install 'softgl[denoise]')")
    _look_options(r)
    r.add_argument("--force", action="store_true", help="overwrite existing output files")
    r.add_argument("--quiet", action="store_true", help="print nothing on success")
    _allow_option(r)
    r.set_defaults(run=_render)
    t = sub.add_parser("turntable", help="spin a model or scene into an animated GIF or MP4",
                       description="Render frames from a camera circling the vertical axis through the scene's "
                                   "centre, starting from the scene's camera, --view or --camera-pose.")
    t.add_argument("input", metavar="MODEL")
    t.add_argument("-o", "--output", required=True, help="spin.gif or spin.mp4 (MP4 needs softgl[video])")
    t.add_argument("--frames", type=int, default=36, help="frames in one turn (default 36)")
    t.add_argument("--fps", type=float, default=24.0, help="frames per second (default 24)")
    t.add_argument("--size", type=_size, default=None, help="WIDTHxHEIGHT (default 480x360)")
    t.add_argument("--pbr", action="store_true",
                   help="glTF materials lit per pixel by the glTF metallic-roughness model (default: GL's Phong)")
    _look_options(t)
    t.add_argument("--force", action="store_true", help="overwrite an existing output file")
    t.add_argument("--quiet", action="store_true", help="no progress bar")
    _allow_option(t)
    t.set_defaults(run=_turntable)
    v = sub.add_parser("view", help="view a model or scene in the browser, with the course's parameters",
                       description="Serve a page (on this machine only by default) that shows the scene rendered by "
                                   "softgl: drag to orbit, shift-drag to pan, wheel to zoom, panels for lights, "
                                   "materials, shading, fog and textures.")
    v.add_argument("input", metavar="SCENE_OR_MODEL")
    v.add_argument("--port", type=int, default=8765, help="port (default 8765; 0 picks a free one)")
    v.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1: this machine only)")
    v.add_argument("--allow-remote", action="store_true",
                   help="let --host be an address beyond loopback (anyone who can reach the port sees the page); "
                        "requests must still name that address (on 0.0.0.0 or ::, an address of this machine) "
                        "or an --allow-host name in their Host header")
    v.add_argument("--allow-host", action="append", metavar="NAME", default=None,
                   help="also accept requests whose Host is NAME (a DNS name or address by which this machine "
                        "is reached, e.g. --allow-host viewer.lan); repeatable. Other names are refused "
                        "(DNS rebinding), and so are foreign Origins")
    v.add_argument("--size", type=_size, default=None, help="frame size WIDTHxHEIGHT (default 640x480)")
    v.add_argument("--pbr", action="store_true", help="glTF materials on the glTF metallic-roughness model")
    v.add_argument("--no-browser", action="store_true", help="do not open a browser")
    v.add_argument("--integrator", choices=("raster", "path"), default="raster",
                   help="raster (default): the rasterizer's frames; path: the path tracer's, refined while the view "
                        "is still and restarted on every change")
    v.add_argument("--spp", type=int, default=None, help="path: stop refining at this many samples per pixel "
                                                          "(default 1024)")
    v.add_argument("--max-depth", type=int, default=None,
                   help="path: bounces per path, 0 (emitters only) to 64 (default 8, as render's)")
    v.add_argument("--denoise", action="store_true", help="path: show each refinement through Intel Open Image "
                                                          "Denoise (pip install 'softgl[denoise]')")
    v.add_argument("--shader", metavar="FILE.frag", default=None,
                   help="a GLSL fragment shader for every material, compiled again when the file changes "
                        "(its log in the page)")
    _allow_option(v)
    v.set_defaults(run=_view)
    i = sub.add_parser("info", help="describe a model or scene: counts, bounds, materials, lights",
                       description="Print a model's or scene's meshes, bounds, materials, lights and camera.")
    i.add_argument("input", metavar="MODEL")
    _allow_option(i)
    i.set_defaults(run=_info)
    d = sub.add_parser("demo", help="render the course gallery (PNG files and index.html)",
                       description="Render every figure of the course gallery into a folder with an index.html.")
    d.add_argument("--out", default="softgl-gallery", help="output folder (default: ./softgl-gallery)")
    d.add_argument("--only", action="append", default=None, metavar="FIGURE",
                   help="only this figure, e.g. lighting_terms (repeatable)")
    d.add_argument("--scale", type=float, default=1.0,
                   help="render the pictures this many times their size, shown at their usual size: 0.25 for a "
                        "quick look, 2 for sharp pictures on a projector or a zoomed page (default: 1)")
    d.add_argument("--force", action="store_true",
                   help="replace the gallery already in the folder (with --only: only the named figures' "
                        "pictures and index.html; the other figures stay on the page)")
    d.add_argument("--quiet", action="store_true", help="no progress lines")
    d.set_defaults(run=_demo)
    g = sub.add_parser("run", help="run an unmodified PyOpenGL program (GLUT window in the viewer page, or offscreen)",
                       description="Run a PyOpenGL program on softgl: its OpenGL.GL, GLU and GLUT imports are "
                                   "answered by softgl (no libGL needed). Its GLUT window opens in the viewer page, "
                                   "or with --offscreen runs --frames frames and writes each frame shown as "
                                   "DIR/frame0000.png ... The program gets ARGS as sys.argv[1:] and its exit code "
                                   "is the command's. Options go before PROGRAM.")
    g.add_argument("--offscreen", action="store_true", help="no window: run frames and write them as PNG files")
    g.add_argument("--frames", type=int, default=None, help="with --offscreen: frames of the GLUT loop to run (default 1)")
    g.add_argument("--out", default=None, metavar="DIR",
                   help="with --offscreen: folder for frame0000.png ... (default ./glut-frames, or the first "
                        "./glut-frames-N holding no frames; none: write no frames)")
    g.add_argument("--events", default=None, metavar="JSON|@FILE",
                   help='with --offscreen: input events as a JSON list, e.g. \'[{"frame": 2, "key": "a"}, '
                        '{"frame": 4, "special": 100}, {"frame": 5, "mouse": [0, 0, 10, 20]}]\' (also motion, '
                        'passive, reshape), or @FILE holding one')
    g.add_argument("--force", action="store_true", help="replace the frames already in --out")
    g.add_argument("--port", type=int, default=None, help="the viewer page's port (default 8765)")
    g.add_argument("--no-browser", action="store_true", help="do not open a browser for the viewer page")
    g.add_argument("program", metavar="PROGRAM.py")
    g.add_argument("args", nargs=argparse.REMAINDER, metavar="ARGS", help="the program's own arguments")
    g.set_defaults(run=_run)
    sb = sub.add_parser("batch", help="render a sweep of views (models x cameras x variations) into a dataset",
                        description="Render every view a sweep spec (TOML or JSON) describes: colour, depth, "
                                    "normals and ids per view, and manifest.jsonl with each view's camera. A rerun "
                                    "keeps the views already complete and renders the rest.")
    sb.add_argument("spec", metavar="SPEC")
    sb.add_argument("--out", required=True, metavar="DIR", help="the output folder (made if missing)")
    sb.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                    help="worker processes, or CPUs asked of Ray (default: this machine's cores)")
    sb.add_argument("--ray", nargs="?", const="", default=None, metavar="ADDRESS",
                    help="run on Ray: a cluster's ADDRESS, or a local cluster without one (pip install softgl[ray])")
    sb.add_argument("--force", action="store_true", help="replace another sweep's outputs in DIR")
    sb.add_argument("--quiet", action="store_true", help="no progress line, no summary")
    sb.set_defaults(run=_batch)
    b = sub.add_parser("bench", help="time the benchmark scenes on softgl and, if available, Mesa llvmpipe",
                       description="Time each benchmark scene on softgl and Mesa llvmpipe in fresh processes.")
    b.add_argument("--frames", type=int, default=4, help="frames per scene; steady = fastest after the first")
    b.add_argument("--json", default=None, help="also write the results as JSON to this file")
    b.add_argument("--force", action="store_true", help="overwrite an existing --json file")
    b.add_argument("--no-mesa", action="store_true", help="skip the Mesa reference")
    b.add_argument("--scene", action="append", default=None, help="only this scene: a built-in name or a GL program file (repeatable)")
    b.add_argument("--scene-file", action="append", default=None,
                   help="also this GL program file with WIDTH, HEIGHT and draw(gl), e.g. the shared bench scenes")
    b.add_argument("--scaling", action="store_true",
                   help="also the scaling scenes: 4M triangles, and 1M triangles at 3840x2160")
    b.add_argument("--threads", type=int, default=None, help="threads for softgl and llvmpipe (default: all cores)")
    b.add_argument("--quiet", action="store_true", help="no progress lines")
    b.set_defaults(run=_bench)
    return p


def _join_negative_values(argv):
    """``--view -30,20`` as ``--view=-30,20``: argparse takes a value that starts with '-'
    (and is not one plain number) for an option."""
    out = list(argv)
    for i in range(len(out) - 2, -1, -1):
        if out[i] in ("--view", "--camera-pose") and out[i + 1].startswith("-"):
            out[i:i + 2] = [f"{out[i]}={out[i + 1]}"]
        # batch's --ray takes an optional address: a spec file after it is the spec, not an address
        elif out[i] == "--ray" and out[i + 1].lower().endswith((".toml", ".json")):
            out[i] = "--ray="
    return out


def main(argv=None):
    args = parser().parse_args(_join_negative_values(sys.argv[1:] if argv is None else argv))
    from .io import LoadWarning
    warnings.simplefilter("default", LoadWarning)
    warnings.simplefilter("default", UserWarning)
    warnings.showwarning = lambda message, category, *rest: print(f"softgl {args.command}: warning: {message}",
                                                                  file=sys.stderr)
    import contextlib
    from .files import removing_temporaries_on_signals
    # the commands that write; view's server keeps its own Ctrl-C shutdown
    guard = (removing_temporaries_on_signals(f"softgl {args.command}") if args.command in WRITING_COMMANDS
             else contextlib.nullcontext())
    try:
        with guard:
            return args.run(args)
    except (OSError, ValueError) as e:
        print(f"softgl {args.command}: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except MemoryError as e:
        hint = " (try a smaller --size)" if hasattr(args, "size") else ""
        print(f"softgl {args.command}: error: out of memory{': ' + str(e) if str(e) else ''}{hint}",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print(f"softgl {args.command}: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
