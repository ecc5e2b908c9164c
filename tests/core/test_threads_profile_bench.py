"""Thread count, per-stage timing and the benchmark runner (no wall-clock assertions)."""
import json
import subprocess
import sys

import numpy as np
import pytest

import softgl
from softgl import bench, gl
from softgl.core import profile

SCENE = '''
WIDTH, HEIGHT = 64, 48
def draw(gl):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(40):
        x = -1 + k / 20.0
        gl.glColor3f(k / 40.0, 0.5, 1 - k / 40.0)
        gl.glVertex3f(x, -0.8, 0.5 - k / 40.0)
        gl.glVertex3f(x + 0.3, -0.8, 0.0)
        gl.glVertex3f(x + 0.15, 0.8, -0.5 + k / 40.0)
    gl.glEnd()
'''


def _render():
    gl.create_context(120, 90)
    ns = {}
    exec(SCENE, ns)
    gl.glViewport(0, 0, 120, 90)
    ns["draw"](gl)
    return gl.read_image()


def test_thread_count_does_not_change_pixels():
    n = softgl.get_num_threads()
    try:
        softgl.set_num_threads(1)
        assert softgl.get_num_threads() == 1
        one = _render()
    finally:
        softgl.set_num_threads(n)
    assert np.array_equal(one, _render())
    assert len(np.unique(one.reshape(-1, 4), axis=0)) > 20


@pytest.mark.parametrize("bad", [0, -1, 10 ** 6, 1.5, "2", True, None])
def test_set_num_threads_rejects_bad_counts(bad):
    n = softgl.get_num_threads()
    with pytest.raises(ValueError, match="set_num_threads"):
        softgl.set_num_threads(bad)
    assert softgl.get_num_threads() == n


def test_profile_counts_stages_and_triangles():
    profile.reset()
    _render()
    st = profile.totals()
    assert set(st) == set(profile.STAGES)
    assert all(v >= 0 for v in st.values()) and st["raster"] > 0
    assert profile.triangles() == 40
    profile.reset()
    assert profile.triangles() == 0 and sum(profile.totals().values()) == 0


def test_run_one_reports_a_scene_file(tmp_path):
    path = tmp_path / "scene.py"
    path.write_text(SCENE)
    r = bench.run_one("softgl", str(path), 3)
    assert len(r["frames"]) == 3 and r["steady_s"] == min(r["frames"][1:])
    assert r["triangles"] == 40 and r["width"] == 64
    assert set(r["stages_s"]) == set(bench.STAGE_COLUMNS)
    assert r["import_to_first_frame_s"] > 0 and r["peak_rss_mb"] > 0


def test_bench_command_prints_a_table_and_json_against_mesa(tmp_path):
    path = tmp_path / "scene.py"
    path.write_text(SCENE)
    out = tmp_path / "bench.json"
    r = subprocess.run([sys.executable, "-m", "softgl.cli", "bench", "--scene", str(path), "--frames", "2",
                        "--threads", "1", "--json", str(out), "--quiet"], capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    rows = json.loads(out.read_text())["rows"]
    assert [row["scene"] for row in rows] == ["scene.py"]
    assert rows[0]["softgl"]["threads"] == 1
    assert "steady_s" in rows[0]["mesa"], rows[0]["mesa"]     # the Mesa column ran
    assert rows[0]["mesa"]["triangles"] == 40
    line = [ln for ln in r.stdout.splitlines() if ln.startswith("scene.py")][0]
    assert len(line.split()) == 15   # scene, 8 numbers, '|', 5 stages


@pytest.mark.parametrize("argv, message", [
    (["--frames", "1"], "--frames"),
    (["--threads", "0"], "--threads"),
    (["--scene", "nope"], "unknown scene"),
    (["--scene", "mesh_1m", "--frames", "0"], "--frames"),
    (["--scene-file", "/nonexistent/scene.py"], "no such scene file"),
])
def test_bench_command_rejects_bad_arguments(argv, message, capsys):
    from softgl.cli import main
    assert main(["bench", "--no-mesa", *argv]) == 2
    assert message in capsys.readouterr().err


def test_scene_file_without_draw_is_rejected(tmp_path):
    path = tmp_path / "empty.py"
    path.write_text("WIDTH = HEIGHT = 8\n")
    with pytest.raises(ValueError, match="draw"):
        bench.FileScene(str(path))


def test_bench_json_keeps_an_existing_file_without_force(tmp_path, capsys):
    from softgl.cli import main
    path = tmp_path / "scene.py"
    path.write_text(SCENE)
    out = tmp_path / "bench.json"
    out.write_text("precious")
    argv = ["bench", "--scene", str(path), "--frames", "2", "--threads", "1", "--no-mesa", "--json", str(out),
            "--quiet"]
    assert main(argv) == 2                           # refused before any scene runs
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "exists; add --force" in err and out.read_text() == "precious"
    assert main(argv + ["--force"]) == 0
    assert json.loads(out.read_text())["rows"][0]["scene"] == "scene.py"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bench.json", "scene.py"]


def test_bench_json_into_a_missing_folder_is_refused_before_running(tmp_path, capsys):
    from softgl.cli import main
    assert main(["bench", "--no-mesa", "--json", str(tmp_path / "nowhere" / "b.json")]) == 2
    assert "does not exist" in capsys.readouterr().err


@pytest.mark.parametrize("signum", ["SIGTERM", "SIGINT", "SIGHUP"])
def test_bench_json_signalled_while_writing_keeps_the_old_file(tmp_path, signum):
    import signal
    from ..signals import run_signalled_while_writing, snapshot, temporaries
    path = tmp_path / "scene.py"
    path.write_text(SCENE)
    (tmp_path / "bench.json").write_text("precious")
    before = snapshot(tmp_path)
    code, err = run_signalled_while_writing(["bench", "--scene", path, "--frames", 2, "--threads", 1,
                                             "--no-mesa", "--json", tmp_path / "bench.json", "--force", "--quiet"],
                                            getattr(signal, signum))
    assert code == 128 + getattr(signal, signum), err
    assert snapshot(tmp_path) == before and temporaries(tmp_path) == []


def test_a_signalled_bench_leaves_no_scene_running(tmp_path):
    import os
    import signal
    import time
    from ..signals import default_signals
    path = tmp_path / "slow.py"
    path.write_text(f"import os, time\nopen({str(tmp_path / 'pid')!r}, 'w').write(str(os.getpid()))\n"
                    "WIDTH = HEIGHT = 8\ndef draw(gl):\n    time.sleep(60)\n")
    p = subprocess.Popen([sys.executable, "-m", "softgl.cli", "bench", "--scene", str(path), "--no-mesa",
                          "--json", str(tmp_path / "b.json"), "--quiet"], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, preexec_fn=default_signals)
    deadline = time.monotonic() + 120
    while not (tmp_path / "pid").exists() or not (tmp_path / "pid").read_text():
        assert p.poll() is None and time.monotonic() < deadline
        time.sleep(0.05)
    child = int((tmp_path / "pid").read_text())
    p.send_signal(signal.SIGTERM)
    assert p.wait(timeout=60) == 128 + signal.SIGTERM
    for _ in range(200):                             # the scene's process ends with it
        try:
            os.kill(child, 0)
        except ProcessLookupError:
            break
        time.sleep(0.05)
    else:
        os.kill(child, signal.SIGKILL)
        pytest.fail("the scene's process outlived softgl bench")
    assert not (tmp_path / "b.json").exists()
