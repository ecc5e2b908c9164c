"""Batch rendering throughput: ``python benchmarks/batch.py [--views N] [--size WxH]``.

A sweep of small scenes (four models of 2k-20k triangles, an orbit of views each, colour +
depth + normals + ids at 128x96 by default) rendered by ``softgl.batch`` into a fresh folder:

- views per second on the process backend with 1 and 2 workers, and on a local Ray cluster
  with 1 and 2 CPUs (Ray's start-up timed apart);
- the per-task overhead: the same sweep in tasks of one view against tasks of 16;
- the peak memory (VmHWM) of each worker process.

Each run starts its workers cold (processes spawned, kernels loaded from the cache), so the
numbers include what a user waits for. Nothing else should run on the machine meanwhile.
"""
import argparse
import os
import resource
import shutil
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))


def _write_obj(path, mesh):
    with open(path, "w") as f:
        f.writelines("v %.6f %.6f %.6f\n" % tuple(p) for p in mesh.positions)
        f.writelines("vn %.6f %.6f %.6f\n" % tuple(n) for n in mesh.normals)
        f.writelines("f %d//%d %d//%d %d//%d\n" % tuple(i + 1 for i in t for _ in (0, 1)) for t in mesh.indices)


def make_sweep(folder, views, size):
    from softgl.scene import Mesh
    models = os.path.join(folder, "models")
    os.makedirs(models)
    for name, mesh in (("sphere", Mesh.sphere(1.0, 96, 48)), ("torus", Mesh.torus(0.3, 1.0, 48, 96)),
                       ("cube", Mesh.cube(1.5)), ("teapot", Mesh.teapot())):
        _write_obj(os.path.join(models, f"{name}.obj"), mesh)
    per_model = max(views // 4, 2)
    spec = os.path.join(folder, "spec.toml")
    with open(spec, "w") as f:
        f.write(f"""[sweep]
models = ["models/*.obj"]
size = [{size[0]}, {size[1]}]
outputs = ["color", "depth", "normals", "ids"]
views_per_task = 16

[orbit]
azimuth = {{ start = 0, stop = 360, count = {per_model // 2} }}
elevation = [15, 45]
""")
    return spec


def _peak_rss_mb(pids):
    out = []
    for pid in pids:
        try:
            with open(f"/proc/{pid}/status") as f:
                for line in f:
                    if line.startswith("VmHWM:"):
                        out.append(int(line.split()[1]) / 1024)
        except OSError:
            pass
    return out


def _ray_workers():
    pids = []
    for pid in os.listdir("/proc"):
        if pid.isdigit():
            try:
                with open(f"/proc/{pid}/cmdline", "rb") as f:
                    if f.read().startswith(b"ray::"):       # a worker, named for what it runs
                        pids.append(int(pid))
            except OSError:
                pass
    return pids


def run(spec, backend, workers, views_per_task=None, threads=None):
    from softgl import batch
    sweep = batch.load_spec(spec)
    if views_per_task:
        sweep.views_per_task = views_per_task
    out = tempfile.mkdtemp(prefix="softgl-batch-bench-")
    engine_start = 0.0
    if backend == "ray":
        import ray
        t = time.perf_counter()
        ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False, _node_ip_address="127.0.0.1")
        engine_start = time.perf_counter() - t
    peaks = []
    try:
        t = time.perf_counter()
        counts = {"ok": 0}
        it = batch.render_many(sweep.jobs, workers=workers, backend=backend, out=out, progress=False,
                               views_per_task=sweep.views_per_task, threads=threads)
        first = None
        for r in it:
            counts["ok"] += r.ok
            if first is None:        # a first task's views are back: a worker is up
                first = time.perf_counter()
            if backend == "ray" and counts["ok"] == sweep.view_count:
                peaks = _peak_rss_mb(_ray_workers())
        end = time.perf_counter()
        seconds = end - t
        steady = (sweep.view_count - sweep.views_per_task) / (end - first)
    finally:
        if backend == "ray":
            import ray
            ray.shutdown()
        shutil.rmtree(out, ignore_errors=True)
    if backend == "process":       # the pool's workers have ended: the largest child's peak
        peaks = [resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024]
    assert counts["ok"] == sweep.view_count, counts
    return sweep.view_count, seconds, engine_start, peaks, steady


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--views", type=int, default=240)
    p.add_argument("--size", default="128x96")
    args = p.parse_args()
    size = tuple(int(v) for v in args.size.split("x"))
    folder = tempfile.mkdtemp(prefix="softgl-batch-sweep-")
    try:
        spec = make_sweep(folder, args.views, size)
        print(f"{os.cpu_count()} cores; {args.views} views of 4 models at {size[0]}x{size[1]}, "
              "colour + depth + normals + ids, tasks of 16 views")
        rates = {}
        cores = os.cpu_count() or 1
        for backend, workers, threads in (("process", 1, 1), ("process", 1, None), ("process", 2, None),
                                          ("ray", 1, 1), ("ray", 1, None), ("ray", 2, None)):
            n, seconds, start, peaks, steady = run(spec, backend, workers, threads=threads)
            threads = threads or max(1, cores // workers)
            rates[backend, workers, threads] = steady
            extra = f", Ray started in {start:.1f} s" if backend == "ray" else ""
            peak = f"{max(peaks):.0f} MB" if peaks else "n/a"
            print(f"{backend:8s} {workers} worker(s) x {threads} thread(s): {steady:6.1f} views/s once started, "
                  f"{n / seconds:6.1f} overall ({seconds:5.1f} s), peak per worker {peak}{extra}")
        two = max(1, cores // 2)
        for backend in ("process", "ray"):
            print(f"{backend}, once started: 2 workers / 1 worker on 1 thread = "
                  f"{rates[backend, 2, two] / rates[backend, 1, 1]:.2f}x; / 1 worker on {cores} threads = "
                  f"{rates[backend, 2, two] / rates[backend, 1, cores]:.2f}x")
        from softgl.batch import load_spec
        per_job = [len(j.views) for j in load_spec(spec).jobs]
        n, one, _, _, _ = run(spec, "process", 2, views_per_task=1)
        n, many, _, _, _ = run(spec, "process", 2, views_per_task=16)
        tasks_one, tasks_many = n, sum(-(-k // 16) for k in per_job)
        overhead = (one - many) / max(tasks_one - tasks_many, 1) * 2     # per task, on 2 workers
        print(f"per-task overhead (process, 2 workers): {overhead * 1000:.1f} ms "
              f"(tasks of 1 view: {one:.1f} s, of 16: {many:.1f} s)")
    finally:
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
