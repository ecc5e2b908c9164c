"""The command line: every command's --help, render/turntable/info on model and scene files,
exit codes, one-line errors, never overwriting a file without --force, no temporary or partial
file left by a signal, and out of memory as one line and exit 2."""
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from PIL import Image

from softgl.cli import main
from softgl.gallery.models import data_path

from .signals import default_signals, run_signalled_while_writing, snapshot, temporaries


def run(*args):
    """``(exit code, stdout, stderr)`` of ``softgl ARGS`` in a fresh process."""
    p = subprocess.run([sys.executable, "-m", "softgl.cli", *map(str, args)], capture_output=True, text=True,
                       timeout=600)
    return p.returncode, p.stdout, p.stderr


@pytest.mark.parametrize("command", [[], ["render"], ["turntable"], ["view"], ["info"], ["demo"], ["bench"], ["run"]])
def test_help(command, capsys):
    with pytest.raises(SystemExit) as e:
        main(command + ["--help"])
    assert e.value.code == 0 and "usage: softgl" in capsys.readouterr().out


def test_render_a_model_with_every_output(tmp_path, capsys):
    out = tmp_path / "cube.png"
    assert main(["render", data_path("brick_cube.obj"), "-o", str(out), "--size", "64x48",
                 "--outputs", "color,depth,normals,ids"]) == 0
    img = np.asarray(Image.open(out))
    assert img.shape == (48, 64, 4) and len(np.unique(img.reshape(-1, 4), axis=0)) > 20
    depth = np.load(tmp_path / "cube.depth.npy")
    assert depth.shape == (48, 64) and np.isfinite(depth).sum() > 300
    assert np.load(tmp_path / "cube.normals.npy").shape == (48, 64, 3)
    assert set(np.unique(np.load(tmp_path / "cube.ids.npy"))) == {0, 1}
    for name in ("depth", "normals", "ids"):
        assert (tmp_path / f"cube.{name}.png").exists()
    assert "wrote" in capsys.readouterr().out


def test_render_a_scene_file_uses_its_size(tmp_path):
    out = tmp_path / "s.png"
    assert main(["render", data_path("shininess.json"), "-o", str(out), "--quiet"]) == 0
    assert Image.open(out).size == (720, 180)


def test_existing_output_is_kept_without_force(tmp_path):
    out = tmp_path / "x.png"
    out.write_bytes(b"precious")
    code, _, err = run("render", data_path("gear.stl"), "-o", out, "--size", "32x24")
    assert code == 2 and "exists; add --force" in err and out.read_bytes() == b"precious"
    code, _, _ = run("render", data_path("gear.stl"), "-o", out, "--size", "32x24", "--force")
    assert code == 0 and out.read_bytes()[:4] == b"\x89PNG"


def test_an_existing_side_output_blocks_the_whole_render(tmp_path):
    (tmp_path / "x.depth.npy").write_bytes(b"keep")
    assert main(["render", data_path("gear.stl"), "-o", str(tmp_path / "x.png"), "--outputs", "color,depth"]) == 2
    assert not (tmp_path / "x.png").exists() and (tmp_path / "x.depth.npy").read_bytes() == b"keep"


@pytest.mark.parametrize("content, name, message", [
    ("v 0 0 0\nf 1 2 3\n", "bad.obj", "bad.obj:2: face vertex index 2 is out of range"),
    ('[camera]\nfov = "x"\n', "bad.toml", "bad.toml:camera.fov"),
    ("solid x\nfacet normal 0 0 1\n", "bad.stl", "bad.stl"),
])
def test_bad_input_is_one_line_and_exit_code_2(tmp_path, content, name, message):
    (tmp_path / name).write_text(content)
    code, out, err = run("render", tmp_path / name, "-o", tmp_path / "o.png")
    assert code == 2 and message in err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o.png").exists()


@pytest.mark.parametrize("args, message", [
    (["render", "nowhere.obj", "-o", "o.png"], "no such file"),
    (["render", "m.obj", "-o", "o.png", "--size", "big"], "size must look like"),
    (["render", "m.obj", "-o", "o.png", "--outputs", "albedo"], "outputs are"),
    (["turntable", "m.obj", "-o", "spin.avi"], "must end in .gif or .mp4"),
    (["render", "m.obj", "-o", "out.txt"], "should end in .png"),
    (["info", "m.fbx"], "unknown file type"),
])
def test_bad_arguments(tmp_path, args, message):
    (tmp_path / "m.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    (tmp_path / "m.fbx").write_text("x")
    p = subprocess.run([sys.executable, "-m", "softgl.cli", *args], capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode == 2 and message in p.stderr and "Traceback" not in p.stderr


def test_missing_texture_warns_and_still_renders(tmp_path):
    (tmp_path / "t.mtl").write_text("newmtl a\nKd 1 0 0\nmap_Kd gone.png\n")
    (tmp_path / "t.obj").write_text("mtllib t.mtl\nusemtl a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
                                    "f 1/1 2/2 3/3\n")
    code, _, err = run("render", tmp_path / "t.obj", "-o", tmp_path / "t.png", "--size", "32x32")
    assert code == 0 and "warning" in err and "gone.png" in err and (tmp_path / "t.png").exists()


def test_turntable_gif_and_mp4(tmp_path):
    code, _, err = run("turntable", data_path("torus_knot.ply"), "-o", tmp_path / "spin.gif", "--frames", 6,
                       "--size", "48x36")
    assert code == 0 and "6/6" in err                                      # the progress bar
    gif = Image.open(tmp_path / "spin.gif")
    frames = []
    for k in range(gif.n_frames):
        gif.seek(k)
        frames.append(np.asarray(gif.convert("RGB")).astype(int))
    assert len(frames) == 6 and np.abs(frames[0] - frames[3]).max() > 50   # it turns
    code, _, _ = run("turntable", data_path("gear.stl"), "-o", tmp_path / "spin.mp4", "--frames", 4,
                     "--size", "48x36", "--quiet")
    assert code == 0 and (tmp_path / "spin.mp4").stat().st_size > 1000


def test_info(capsys):
    assert main(["info", data_path("pedestal.gltf")]) == 0
    out = capsys.readouterr().out
    assert "3 meshes" in out and "gold" in out and "SpotLight" in out and "PerspectiveCamera" in out
    assert "bounds" in out


def test_demo_says_where_and_ends_with_the_page_url(gallery):
    assert gallery.stderr.splitlines()[0] == f"softgl demo: rendering the course gallery into {gallery.path}"
    assert gallery.stdout.strip().endswith((gallery.path / "index.html").as_uri())


def test_version(capsys):
    import softgl
    with pytest.raises(SystemExit) as e:
        main(["--version"])
    assert e.value.code == 0 and capsys.readouterr().out.strip() == f"softgl {softgl.__version__}"


@pytest.mark.parametrize("command, options", [
    ("render", ["--view", "--camera-pose", "--background", "--lights", "azimuth", "world-from-camera"]),
    ("turntable", ["--pbr", "--view", "--background", "--lights", "headlight"]),
])
def test_help_documents_the_camera_and_look_options(command, options, capsys):
    with pytest.raises(SystemExit):
        main([command, "--help"])
    out = capsys.readouterr().out
    assert all(o in out for o in options), [o for o in options if o not in out]


def render_arrays(tmp_path, *options, model="brick_cube.obj", size="32x24"):
    """``(colour, depth, normals)`` of ``softgl render MODEL OPTIONS``, in this process."""
    out = tmp_path / "r.png"
    assert main(["render", data_path(model), "-o", str(out), "--size", size, "--outputs", "color,depth,normals",
                 "--force", "--quiet", *map(str, options)]) == 0
    return (np.asarray(Image.open(out)).astype(int), np.load(tmp_path / "r.depth.npy"),
            np.load(tmp_path / "r.normals.npy"))


@pytest.mark.parametrize("view, normal", [
    ("0,0,5", (0, 0, 1)), ("90,0,5", (1, 0, 0)), ("180,0,5", (0, 0, -1)), ("-90,0,5", (-1, 0, 0)),
    ("0,90,5", (0, 1, 0)), ("0,-90,5", (0, -1, 0)),
])
def test_view_puts_the_camera_on_a_sphere_about_the_centre(tmp_path, view, normal):
    # the unit cube about the origin, seen straight on: the centre pixel shows the face whose
    # normal points at the camera, 5 - 0.5 units away along the view axis
    _, depth, normals = render_arrays(tmp_path, "--view", view)
    assert np.allclose(normals[12, 16], normal, atol=1e-3)
    assert depth[12, 16] == pytest.approx(4.5, abs=1e-3)


def test_view_distance_auto_is_the_framed_distance(tmp_path, capsys):
    framed, _, _ = render_arrays(tmp_path, "--view", "30,20")
    auto, _, _ = render_arrays(tmp_path, "--view", "30,20,auto")
    assert np.array_equal(framed, auto)
    far, _, _ = render_arrays(tmp_path, "--view", "30,20,6")
    assert (far[..., :3].sum(-1) > 0).sum() < 0.5 * (framed[..., :3].sum(-1) > 0).sum()   # smaller when further
    out = tmp_path / "v.png"
    assert main(["render", data_path("brick_cube.obj"), "-o", str(out), "--size", "32x24", "--view=-45,10"]) == 0
    assert "view -45,10," in capsys.readouterr().out                   # the distance it used


def test_camera_pose_from_a_file_or_numbers_matches_the_view(tmp_path):
    import softgl
    from softgl.cli import view_camera
    pose = view_camera(softgl.load(data_path("brick_cube.obj")), 30, 20, 4.0, aspect=32 / 24).pose
    np.save(tmp_path / "pose.npy", pose)
    seen, depth, _ = render_arrays(tmp_path, "--view", "30,20,4")
    from_file, depth_file, _ = render_arrays(tmp_path, "--camera-pose", tmp_path / "pose.npy")
    from_numbers, _, _ = render_arrays(tmp_path, "--camera-pose", ",".join(f"{v:.17g}" for v in pose.ravel()))
    assert np.array_equal(from_file, from_numbers)
    assert np.abs(from_file - seen).max() <= 2                             # near and far differ, nothing else
    assert np.allclose(depth_file[np.isfinite(depth)], depth[np.isfinite(depth)], atol=1e-4)


def test_background(tmp_path):
    red, _, _ = render_arrays(tmp_path, "--background", "#ff0000")
    assert red[0, 0].tolist() == [255, 0, 0, 255]
    clear, _, _ = render_arrays(tmp_path, "--background", "0,0.5,1,0")
    assert clear[0, 0].tolist() == [0, 128, 255, 0]


def brightness(img):
    return img[..., :3].sum(-1)[img[..., :3].sum(-1) > 0].mean()


def test_lights(tmp_path, capsys):
    default, _, _ = render_arrays(tmp_path, "--view", "20,20", size="64x48")
    headlight, _, _ = render_arrays(tmp_path, "--view", "20,20", "--lights", "camera", size="64x48")
    none, _, _ = render_arrays(tmp_path, "--view", "20,20", "--lights", "file", size="64x48")
    assert "the file has no lights" in capsys.readouterr().err
    assert brightness(none) < 0.4 * brightness(default) and brightness(headlight) > 2 * brightness(none)
    assert np.abs(headlight - default).max() > 30
    # a file with lights: 'file' is what 'default' gives; 'camera' replaces them
    spot, _, _ = render_arrays(tmp_path, model="pedestal.gltf", size="64x48")
    spot_file, _, _ = render_arrays(tmp_path, "--lights", "file", model="pedestal.gltf", size="64x48")
    spot_camera, _, _ = render_arrays(tmp_path, "--lights", "camera", model="pedestal.gltf", size="64x48")
    assert np.array_equal(spot, spot_file) and np.abs(spot_camera - spot).max() > 30


def test_turntable_pbr_background_lights(tmp_path):
    out = tmp_path / "t.gif"
    assert main(["turntable", data_path("pedestal.glb"), "-o", str(out), "--frames", "2", "--size", "40x30",
                 "--pbr", "--background", "#00ff00", "--lights", "camera", "--view", "0,30", "--quiet"]) == 0
    gif = Image.open(out)
    assert gif.n_frames == 2 and gif.convert("RGB").getpixel((0, 0)) == (0, 255, 0)


@pytest.mark.parametrize("options, message", [
    (["--view", "30"], "expected AZIMUTH,ELEVATION[,DISTANCE]"),
    (["--view", "1,2,3,4"], "expected AZIMUTH,ELEVATION[,DISTANCE]"),
    (["--view", "east,up"], "expected AZIMUTH,ELEVATION[,DISTANCE]"),
    (["--view", "0,95"], "elevation -90 to 90"),
    (["--view", "nan,0"], "finite"),
    (["--view", "0,0,0"], "positive number of scene units or auto"),
    (["--view", "0,0,-3"], "positive number of scene units or auto"),
    (["--camera-pose", "1,2,3"], "a .npy file or 16 numbers"),
    (["--camera-pose", "gone.npy"], "gone.npy: no such file"),
    (["--camera-pose", "not_array.npy"], "not a NumPy array"),
    (["--camera-pose", "1,0,0,0, 0,1,0,0, 0,0,1,5, 1,0,0,1"], "last row must be 0,0,0,1"),
    (["--camera-pose", "2,0,0,0, 0,2,0,0, 0,0,2,5, 0,0,0,1"], "must be a rotation"),
    (["--camera-pose", "-1,0,0,0, 0,1,0,0, 0,0,1,5, 0,0,0,1"], "must be a rotation"),   # a mirror
    (["--view", "0,0", "--camera-pose", "1,0,0,0,0,1,0,0,0,0,1,5,0,0,0,1"], "not allowed with"),
    (["--background", "2,0,0"], "0 to 1 (for 0-255 write #rrggbb)"),
    (["--background", "#12345"], "#rrggbb"),
    (["--background", "red"], "R,G,B"),
    (["--lights", "sun"], "invalid choice: 'sun'"),
])
@pytest.mark.parametrize("command", ["render", "turntable"])
def test_bad_camera_and_look_values_are_one_line_and_exit_code_2(tmp_path, monkeypatch, capsys, command,
                                                                  options, message):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "not_array.npy").write_text("hello")
    out = "o.png" if command == "render" else "o.gif"
    with pytest.raises(SystemExit) as e:
        main([command, data_path("brick_cube.obj"), "-o", out, *options])
    err = capsys.readouterr().err
    assert e.value.code == 2 and message in err, err
    assert len(err.strip().splitlines()) == 1 and err.startswith(f"softgl {command}: error:")
    assert not (tmp_path / out).exists()


def test_camera_pose_keeps_a_scene_files_projection(tmp_path):
    # still_life.toml has a 38 degree camera: --view and the same --camera-pose both use it
    import softgl
    from softgl.cli import pose_camera, view_camera
    scene = softgl.load(data_path("still_life.toml"))
    pose = view_camera(scene, 150, 30, 8.0, aspect=4 / 3).pose
    assert pose_camera(scene, pose).fov == scene.camera.fov == 38.0
    np.save(tmp_path / "pose.npy", pose)
    seen, _, _ = render_arrays(tmp_path, "--view", "150,30,8", model="still_life.toml", size="64x48")
    posed, _, _ = render_arrays(tmp_path, "--camera-pose", tmp_path / "pose.npy", model="still_life.toml",
                                size="64x48")
    assert np.abs(posed - seen).mean() < 0.5 and seen[..., :3].std() > 10


def test_demo_renders_chosen_figures_at_a_scale(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path), "--only", "lighting_terms", "--scale", "0.5", "--quiet"]) == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["index.html", "lighting_terms.png"]
    width, height = Image.open(tmp_path / "lighting_terms.png").size
    assert width == 300 and height > 75                      # half of 600 x 150, and the label strip
    index = (tmp_path / "index.html").read_text()
    assert f"width='600' height='{round(height * 2)}'" in index     # shown at full size


@pytest.mark.parametrize("args", [["--only", "no_such_figure"], ["--scale", "0"]])
def test_demo_bad_arguments(tmp_path, args, capsys):
    assert main(["demo", "--out", str(tmp_path), *args]) == 2
    assert "softgl demo: error:" in capsys.readouterr().err


# --- writing: never over a file without --force; no temporary or partial file on a signal ----

def test_turntable_keeps_an_existing_file_without_force(tmp_path):
    out = tmp_path / "spin.gif"
    out.write_bytes(b"precious")
    args = ["turntable", data_path("gear.stl"), "-o", out, "--frames", 2, "--size", "24x18", "--quiet"]
    code, _, err = run(*args)
    assert code == 2 and "exists; add --force" in err and out.read_bytes() == b"precious"
    code, _, _ = run(*args, "--force")
    assert code == 0 and out.read_bytes()[:3] == b"GIF" and temporaries(tmp_path) == []


def _start_turntable(out, frames, size):
    return subprocess.Popen([sys.executable, "-m", "softgl.cli", "turntable", data_path("torus_knot.ply"), "-o",
                             str(out), "--frames", str(frames), "--size", size, "--force"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, preexec_fn=default_signals)


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP])
def test_turntable_signalled_while_rendering_exits_128_plus_signal(tmp_path, signum):
    out = tmp_path / "spin.gif"
    out.write_bytes(b"precious")
    p = _start_turntable(out, 200, "48x36")
    seen = b""
    while b"1/200" not in seen:                              # the first progress step
        chunk = os.read(p.stderr.fileno(), 256)
        assert chunk, f"the turntable ended before its first frame: {seen!r}"
        seen += chunk
    p.send_signal(signum)
    err = (seen + p.communicate(timeout=120)[1]).decode()
    assert p.returncode == 128 + signum, err
    assert f"interrupted by {signal.Signals(signum).name}" in err and "Traceback" not in err
    assert out.read_bytes() == b"precious" and temporaries(tmp_path) == []


def test_turntable_sigterm_once_the_temporary_appears_leaves_no_file(tmp_path):
    # a real SIGTERM from outside, sent the moment the GIF's temporary shows up
    out = tmp_path / "spin.gif"
    out.write_bytes(b"precious")
    p = _start_turntable(out, 200, "160x120")
    deadline = time.monotonic() + 300
    while not temporaries(tmp_path):
        assert p.poll() is None, "the turntable finished before its temporary was seen"
        assert time.monotonic() < deadline
        time.sleep(0.002)
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 128 + signal.SIGTERM, err.decode()
    assert out.read_bytes() == b"precious" and temporaries(tmp_path) == []


@pytest.mark.parametrize("command, name, extra", [
    ("render", "x.png", ["--size", "32x24", "--outputs", "color,depth"]),
    ("turntable", "x.gif", ["--frames", "2", "--size", "24x18", "--quiet"]),
])
@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP])
def test_a_signal_while_writing_keeps_the_old_files(tmp_path, command, name, extra, signum):
    out = tmp_path / name
    out.write_bytes(b"precious")
    if command == "render":
        (tmp_path / "x.depth.npy").write_bytes(b"precious too")
    before = snapshot(tmp_path)
    code, err = run_signalled_while_writing([command, data_path("gear.stl"), "-o", out, *extra, "--force"], signum)
    assert code == 128 + signum, err
    assert err.strip().splitlines()[-1] == (f"softgl {command}: interrupted by {signal.Signals(signum).name}; "
                                           "no partial file left")
    assert snapshot(tmp_path) == before and temporaries(tmp_path) == []


def test_demo_refuses_a_folder_holding_a_gallery_without_force(tmp_path, capsys):
    (tmp_path / "index.html").write_text("my page")
    (tmp_path / "lighting_terms.png").write_bytes(b"keep")
    (tmp_path / "notes.txt").write_text("mine")
    argv = ["demo", "--out", str(tmp_path), "--only", "lighting_terms", "--scale", "0.25", "--quiet"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "holds a gallery: add --force" in err
    code, _, err = run(*argv[:-1])                           # as a user sees it: one line, no progress
    assert code == 2 and err.startswith("softgl demo: error: ") and err.count("\n") == 1
    assert snapshot(tmp_path) == {"index.html": b"my page", "lighting_terms.png": b"keep", "notes.txt": b"mine"}
    # --only with --force replaces only that figure and the page
    Image.new("RGBA", (120, 60)).save(tmp_path / "coloured_lights.png")        # an earlier run's figure
    earlier = (tmp_path / "coloured_lights.png").read_bytes()
    assert main(argv + ["--force"]) == 0
    after = snapshot(tmp_path)
    assert after["lighting_terms.png"][:4] == b"\x89PNG" and b"lighting_terms.png" in after["index.html"]
    assert after["notes.txt"] == b"mine" and after["coloured_lights.png"] == earlier
    assert b"coloured_lights.png" in after["index.html"]
    assert temporaries(tmp_path) == []


def test_demo_into_a_folder_without_a_gallery_needs_no_force(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    assert main(["demo", "--out", str(tmp_path), "--only", "lighting_terms", "--scale", "0.25", "--quiet"]) == 0
    assert sorted(os.listdir(tmp_path)) == ["index.html", "lighting_terms.png", "notes.txt"]


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP])
def test_demo_signalled_while_writing_leaves_the_gallery_as_it_was(tmp_path, signum):
    (tmp_path / "index.html").write_text("my page")
    (tmp_path / "lighting_terms.png").write_bytes(b"keep")
    before = snapshot(tmp_path)
    code, err = run_signalled_while_writing(["demo", "--out", tmp_path, "--only", "lighting_terms", "--only",
                                             "coloured_lights", "--scale", "0.25", "--force"], signum)
    assert code == 128 + signum, err
    assert snapshot(tmp_path) == before and temporaries(tmp_path) == []


def _limited_memory():
    import resource
    default_signals()
    limit = 3 * 2 ** 30                   # enough for Python, NumPy and Numba; not for 16384² buffers
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


@pytest.mark.parametrize("command, name", [("render", "big.png"), ("turntable", "big.gif")])
def test_running_out_of_memory_is_one_line_and_exit_2(tmp_path, command, name):
    extra = ["--frames", "2"] if command == "turntable" else []
    p = subprocess.run([sys.executable, "-m", "softgl.cli", command, data_path("gear.stl"), "-o",
                        str(tmp_path / name), "--size", "16384x16384", "--quiet", *extra],
                       capture_output=True, text=True, timeout=600, preexec_fn=_limited_memory)
    lines = p.stderr.strip().splitlines()
    assert p.returncode == 2 and len(lines) == 1, p.stderr[-2000:]
    assert lines[0].startswith(f"softgl {command}: error: out of memory") and "smaller --size" in lines[0]
    assert os.listdir(tmp_path) == []
