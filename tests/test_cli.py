"""The command line: every command's --help, render/turntable/info on model and scene files,
exit codes, one-line errors and never overwriting a file without --force."""
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from softgl.cli import main
from softgl.gallery.models import data_path


def run(*args):
    """``(exit code, stdout, stderr)`` of ``softgl ARGS`` in a fresh process."""
    p = subprocess.run([sys.executable, "-m", "softgl.cli", *map(str, args)], capture_output=True, text=True,
                       timeout=600)
    return p.returncode, p.stdout, p.stderr


@pytest.mark.parametrize("command", [[], ["render"], ["turntable"], ["view"], ["info"], ["demo"], ["bench"]])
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
