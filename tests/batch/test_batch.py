"""Batch rendering (softgl.batch, softgl batch): a 200-view sweep gives the same bytes on one
and two worker processes and on a local Ray cluster; a worker killed mid-task and a scene
that raises are retried and reported, and nothing complete is rendered again; an
interrupted run resumes; bad specs fail before any rendering, naming the place."""
import functools
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from softgl.batch import Job, View, load_spec, render_many, run_sweep
from softgl.batch.views import STATE

from . import scenes

REPO = Path(__file__).resolve().parents[2]


def _obj(path, verts, faces):
    with open(path, "w") as f:
        f.writelines("v %r %r %r\n" % tuple(map(float, v)) for v in verts)
        f.writelines("f %d %d %d\n" % tuple(i + 1 for i in t) for t in faces)


def _spec(folder, views_per_model=50, extra=""):
    """Two models, two lightings, an orbit of views_per_model / 2 views (a jitter from the seed)."""
    models = folder / "models"
    models.mkdir(parents=True, exist_ok=True)
    cube = [[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    _obj(models / "cube.obj", cube, [(0, 1, 3), (0, 3, 2), (4, 6, 7), (4, 7, 5), (0, 4, 5), (0, 5, 1), (2, 3, 7),
                                     (2, 7, 6), (0, 2, 6), (0, 6, 4), (1, 5, 7), (1, 7, 3)])
    _obj(models / "wedge.obj", [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
         [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)])
    spec = folder / "spec.toml"
    spec.write_text(f"""
[sweep]
models = ["models/*.obj"]
size = [32, 24]
outputs = ["color", "depth", "normals", "ids"]
lights = ["default", "camera"]
views_per_task = 6
seed = 7
{extra}
[orbit]
azimuth = {{ start = 0, stop = 360, count = {views_per_model // 4} }}
elevation = [10, 45]
jitter = {{ azimuth = 5, elevation = 2 }}
""")
    return spec


def _tree(out):
    """Every file under ``out`` but the records and temporaries: relative path -> bytes."""
    return {str(p.relative_to(out)): p.read_bytes() for p in sorted(Path(out).rglob("*"))
            if p.is_file() and STATE not in p.parts}


def test_a_200_view_sweep_is_the_same_bytes_on_every_backend(tmp_path):
    spec = _spec(tmp_path, 100)
    sweep = load_spec(spec)
    assert sweep.view_count == 200
    trees = {}
    for backend, workers in (("process", 1), ("process", 2), ("ray", 2)):
        out = tmp_path / f"out_{backend}_{workers}"
        rendered, kept, failed = run_sweep(sweep, str(out), workers=workers, backend=backend, progress=False)
        assert (rendered, kept, failed) == (200, 0, 0)
        trees[backend, workers] = _tree(out)
    first = trees["process", 1]
    rows = [json.loads(line) for line in first["manifest.jsonl"].decode().splitlines()]
    assert len(rows) == 200 and all(r["status"] == "ok" for r in rows)
    assert len(first) == 1 + 200 * 6            # colour, depth (2), normals (2), ids per view
    for key, tree in trees.items():
        assert tree.keys() == first.keys(), key
        assert [k for k in tree if tree[k] != first[k]] == [], key
    # what the files hold: an image of the model, depth within the camera's range, unit normals
    row = rows[17]
    color = np.asarray(Image.open(tmp_path / "out_process_1" / row["files"]["color"][0]))
    depth = np.load(tmp_path / "out_process_1" / row["files"]["depth"][1])
    normals = np.load(tmp_path / "out_process_1" / row["files"]["normals"][1])
    hit = depth > 0
    assert color.shape == (24, 32, 4) and 0.1 < hit.mean() < 0.95
    assert row["near"] <= depth[hit].min() and depth[hit].max() <= row["far"]
    assert np.allclose(np.linalg.norm(normals[hit], axis=-1), 1.0, atol=1e-3)
    ids = Image.open(tmp_path / "out_process_1" / row["files"]["ids"][0])
    assert ids.mode.startswith("I") and np.asarray(ids).max() == 1 and (np.asarray(ids) > 0).mean() == hit.mean()
    k = np.array(row["intrinsics"]["K"])
    assert k[0, 2] == 16 and k[1, 2] == 12 and k[0, 0] == k[1, 1] > 0


def test_a_dead_worker_and_a_raising_scene_are_retried_and_reported(tmp_path):
    marker = tmp_path / "died"
    views = [View(k, orbit=(30.0 * k, 20.0, None)) for k in range(4)]
    jobs = [Job(functools.partial(scenes.dies_once, str(marker)), views, "dies", size=(32, 24)),
            Job(scenes.raises, views[:2], "raises", size=(32, 24)),
            Job(scenes.plain, views, "plain", size=(32, 24), outputs=("color", "depth"))]
    out = tmp_path / "out"
    results = list(render_many(jobs, workers=2, out=out, progress=False, retries=2, views_per_task=4))
    assert marker.exists()                      # the worker did die
    by_job = {}
    for r in results:
        by_job.setdefault(r.job.name, []).append(r)
    assert all(r.ok for r in by_job["dies"]) and len(by_job["dies"]) == 4
    assert all(r.ok for r in by_job["plain"]) and len(by_job["plain"]) == 4
    failed = by_job["raises"]
    assert [r.record["status"] for r in failed] == ["failed", "failed"]
    assert all("ValueError: this scene cannot be made" in r.record["error"] and r.record["attempts"] == 3
               for r in failed)
    rows = [json.loads(line) for line in (out / "manifest.jsonl").read_text().splitlines()]
    assert [r["id"] for r in rows] == [f"{j}/{k:06d}" for j, n in (("dies", 4), ("raises", 2), ("plain", 4))
                                       for k in range(n)]
    assert [r["status"] for r in rows].count("failed") == 2
    # the view the dying worker finished before it died was kept, not rendered again
    kept = [r for r in by_job["dies"] if r.kept]
    assert [r.view.index for r in kept] == [0]
    # a rerun renders only the failed views (which fail again), and rewrites no file
    before = {p: p.stat().st_mtime_ns for p in out.rglob("*.png")}
    again = list(render_many(jobs[1:], workers=1, out=out, progress=False, retries=0))
    assert sum(r.kept for r in again) == 4 and sum(not r.ok for r in again) == 2
    assert {p: p.stat().st_mtime_ns for p in out.rglob("*.png")} == before


def test_results_come_back_as_arrays_in_order(tmp_path):
    views = [View(k, orbit=(40.0 * k, 15.0, 4.0)) for k in range(5)]
    jobs = [Job(scenes.plain, views, "a", size=(24, 16), outputs=("color", "depth", "normals", "ids")),
            Job(scenes.plain, views[:2], "b", size=(24, 16))]
    results = list(render_many(jobs, workers=2, ordered=True, progress=False, views_per_task=2))
    assert [(r.job.name, r.view.index) for r in results] == [("a", k) for k in range(5)] + [("b", 0), ("b", 1)]
    a0 = results[0].arrays
    assert a0["color"].shape == (16, 24, 4) and a0["depth"].dtype == np.float32 and a0["ids"].max() == 1
    position = np.array(results[0].record["world_from_camera"])[:3, 3]
    assert np.isclose(np.linalg.norm(position), 4.0)         # 4 units from the sphere's centre


def _records(out, complete=False):
    """The views' records (with ``complete``, only those of views finished: not "writing")."""
    found = sorted((out / STATE / "records").rglob("*.json")) if (out / STATE).exists() else []
    return [p for p in found if not complete or json.loads(p.read_text()).get("status") == "ok"]


def test_an_interrupted_run_resumes_with_what_was_missing(tmp_path):
    spec = _spec(tmp_path, 40)
    out = tmp_path / "out"
    env = dict(os.environ, PYTHONPATH=str(REPO))
    cmd = [sys.executable, "-m", "softgl", "batch", str(spec), "--out", str(out), "--workers", "1", "--quiet"]
    proc = subprocess.Popen(cmd, env=env, stderr=subprocess.PIPE, text=True, start_new_session=True)
    deadline = time.time() + 120
    # ten views finished (a view being written has a "writing" record: not yet one of them)
    while len(_records(out, complete=True)) < 10 and time.time() < deadline and proc.poll() is None:
        time.sleep(0.05)
    assert proc.poll() is None, "the run ended before it could be interrupted"
    os.killpg(proc.pid, signal.SIGINT)          # Ctrl-C reaches the whole process group
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    done = {p: p.stat().st_mtime_ns for p in _records(out, complete=True)}
    assert 10 <= len(done) < 80
    assert not [p for p in out.rglob(".*tmp*")]          # no temporary left behind
    finished = subprocess.run(cmd[:-1], env=env, capture_output=True, text=True, timeout=300)
    assert finished.returncode == 0, finished.stderr
    assert f"{80 - len(done)} views rendered, {len(done)} kept from an earlier run, 0 failed" in finished.stdout
    assert {p: p.stat().st_mtime_ns for p in done} == done
    assert len((out / "manifest.jsonl").read_text().splitlines()) == 80


@pytest.mark.parametrize("change, message", [
    (("[orbit]", "[orbit]\nazimuths = [1]"), "spec.toml:orbit.azimuths: unknown key 'azimuths'"),
    (('models = ["models/*.obj"]', 'models = ["models/*.obj", "models/missing.obj"]'),
     "spec.toml:sweep.models[1]: no such file 'models/missing.obj'"),
    (('models = ["models/*.obj"]', 'models = ["scenes/*.toml"]'), "sweep.models[0]: 'scenes/*.toml' matches no model or scene file"),
    (("azimuth = { start = 0, stop = 360, count = 10 }", "azimuth = []"),
     "spec.toml:orbit.azimuth: [] should be non-empty"),
    (("size = [32, 24]", "size = [-32, 24]"), "spec.toml:sweep.size[0]: -32 is less than the minimum of 1"),
    (('models = ["models/*.obj"]', 'models = ["../outside.obj"]'), "must be a path inside the spec's folder"),
    (('models = ["models/*.obj"]', 'models = ["spec.toml"]'), "'spec.toml' is not a scene file: "),
    (('models = ["models/*.obj"]', 'models = ["models/cube.obj", "spec.toml.bak"]'), "no such file"),
])
def test_bad_specs_fail_before_rendering_naming_the_place(tmp_path, change, message):
    spec = _spec(tmp_path, 40)
    spec.write_text(spec.read_text().replace(*change))
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "softgl", "batch", str(spec), "--out", str(out)],
                       env=dict(os.environ, PYTHONPATH=str(REPO)), capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0], r.stderr
    assert not out.exists()


@pytest.mark.parametrize("call, message", [
    (lambda: render_many([], backend="gpu"), "backend is one of process, ray"),
    (lambda: render_many([], workers=0), "workers must be a positive integer"),
    (lambda: render_many([Job(scenes.plain, [], "a/b")]), "name 'a/b' must be a folder name"),
    (lambda: render_many([Job(scenes.plain, [], "a"), Job(scenes.plain, [], "a")]), "is another job's too"),
    (lambda: render_many([Job(scenes.plain, [], "a", size=(0, 4))]), "size must be two integers"),
    (lambda: render_many([Job(scenes.plain, [], "a", outputs=("colour",))]), "outputs are some of"),
    (lambda: render_many([Job(scenes.plain, [View(0)], "a")]), "each view is a View with an orbit or a pose"),
    (lambda: render_many([Job(scenes.plain, [View(0, orbit=(0, 0, None), material=2)], "a")]),
     "names material 2, but the job has 0"),
])
def test_bad_jobs_are_value_errors_naming_the_problem(call, message):
    with pytest.raises(ValueError, match=message):
        list(call())
