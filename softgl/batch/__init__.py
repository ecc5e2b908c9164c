"""Batch rendering: many views of many scenes on a pool of local processes or a Ray cluster.

::

    from softgl.batch import Job, View, render_many

    views = [View(k, orbit=(45.0 * k, 20.0, None)) for k in range(8)]
    for r in render_many([Job("teapot.obj", views, "teapot", size=(256, 256),
                              outputs=("color", "depth"))], workers=2):
        r.arrays["depth"]          # or, with out="DIR", files and a manifest

A job is one scene and the views of it to render (:class:`softgl.batch.spec.Job`); the
work goes out as tasks of several views of one job, so a worker loads a scene once per
task (and keeps the last few it loaded) and compiles or loads its kernels once. Each
view's pixels come from the same function on every backend and worker count
(:func:`softgl.batch.views.render_view`), so they are the same bits wherever they ran.

With an output folder, each view's files and then its record are written whole or not at
all as the view finishes; a view whose record and files agree is never rendered again (a
rerun resumes, a retried task skips what it finished before its worker died); at the end
``manifest.jsonl`` holds one row per view, in job and view order, the failed ones with
their error.
"""
import collections
import dataclasses
import json
import os
import traceback

from .spec import Job, Sweep, View, load_spec, OUTPUTS  # noqa: F401 - the package's names

__all__ = ["Job", "View", "Sweep", "load_spec", "render_many", "run_sweep", "check_folder", "ViewResult"]
from . import views as V

BACKENDS = ("process", "ray")
MANIFEST = "manifest.jsonl"


@dataclasses.dataclass
class ViewResult:
    """One finished view: its job and view, its manifest row (``record``; ``status`` "ok"
    or "failed", with ``error``), and without an output folder its ``arrays``
    (:func:`softgl.batch.views.arrays_of`); ``kept`` when an earlier run had made it."""
    job: Job
    view: View
    record: dict
    arrays: dict = None
    kept: bool = False

    @property
    def ok(self):
        return self.record.get("status") == "ok"


# --- the worker's side ----------------------------------------------------------------------

_SCENES = collections.OrderedDict()      # a worker's last few scenes, by job name and source
_KEEP_SCENES = 4


def _scene_of(job, scene=None):
    from ..scene import Scene
    if scene is not None:
        return scene
    key = (job.name, job.source, id(job.scene) if not isinstance(job.scene, (str, os.PathLike)) else job.scene)
    if key in _SCENES:
        _SCENES.move_to_end(key)
        return _SCENES[key]
    s = job.scene
    if isinstance(s, Scene):
        made = s
    elif callable(s):
        made = s()
        if not isinstance(made, Scene):
            raise TypeError(f"job {job.name!r}: its scene function returned {type(made).__name__}, not a Scene")
    else:
        from ..io import load
        made = load(s, allow=job.allow)
    _SCENES[key] = made
    while len(_SCENES) > _KEEP_SCENES:
        _SCENES.popitem(last=False)
    return made


def _error(e):
    last = traceback.extract_tb(e.__traceback__)[-1:] if e.__traceback__ else []
    where = f" ({os.path.basename(last[0].filename)}:{last[0].lineno})" if last else ""
    return f"{type(e).__name__}: {' '.join(str(e).split())[:500]}{where}"


def run_task(job, out, scene=None):
    """Render ``job``'s views (a task: one job with the views to do) in this process:
    ``[(view index, record or None, arrays or None, error or None, kept)]``."""
    results = []
    try:
        scene = _scene_of(job, scene)
    except Exception as e:
        return [(v.index, None, None, _error(e), False) for v in job.views]
    for view in job.views:
        if out is not None:
            record = V.complete_record(out, job, view)
            if record is not None:
                results.append((view.index, record, None, None, True))
                continue
        try:
            arrays, camera = V.render_view(scene, job, view)
            if out is not None:
                results.append((view.index, V.write_view(out, job, view, arrays, camera), None, None, False))
            else:
                results.append((view.index, {**V.base_row(job, view), **camera, "status": "ok"}, arrays, None,
                                False))
        except Exception as e:
            results.append((view.index, None, None, _error(e), False))
    return results


def _threads_per_worker(workers, threads=None):
    """Kernel threads per worker: ``threads``, else this machine's cores shared out."""
    return threads or max(1, (os.cpu_count() or 1) // max(workers, 1))


# --- backends ---------------------------------------------------------------------------------

class _ProcessBackend:
    """A pool of local worker processes (spawned: nothing of the parent's state is shared),
    started again when one dies (which ends every task it was running)."""
    one_death_ends_all = True

    def __init__(self, workers, threads=None):
        self.workers, self.threads = workers, threads
        self.pool = None

    def _start(self):
        import concurrent.futures
        import multiprocessing
        # the pool starts its processes as tasks arrive: each sets its thread count first
        self.pool = concurrent.futures.ProcessPoolExecutor(
            self.workers, mp_context=multiprocessing.get_context("spawn"), initializer=_start_worker,
            initargs=(_threads_per_worker(self.workers, self.threads),))

    def submit(self, job, out):
        if self.pool is None:
            self._start()
        return self.pool.submit(run_task, job, out)

    def wait(self, pending):
        import concurrent.futures
        done, _ = concurrent.futures.wait(pending, return_when=concurrent.futures.FIRST_COMPLETED)
        return done

    def result(self, handle):
        """The task's results, or raises :class:`WorkerDied` (the pool is then restarted)."""
        from concurrent.futures.process import BrokenProcessPool
        try:
            return handle.result()
        except BrokenProcessPool:
            self.restart()
            raise WorkerDied("a worker process died") from None

    @staticmethod
    def finished(handle):
        """Whether a task ended with its results (not with its pool)."""
        return handle.done() and not handle.cancelled() and handle.exception() is None

    def restart(self):
        if self.pool is not None:
            self.pool.shutdown(wait=False, cancel_futures=True)
            self.pool = None

    def close(self, now=False):
        if self.pool is not None:
            if now:
                for p in list(getattr(self.pool, "_processes", {}).values()):
                    p.terminate()
            self.pool.shutdown(wait=not now, cancel_futures=True)
            self.pool = None


class _RayBackend:
    """Ray tasks: each job's scene is loaded here once and put in the object store, so tasks
    carry a reference to it, never the scene; tasks are not retried by Ray (render_many
    retries them, the same on every backend)."""
    one_death_ends_all = False

    def __init__(self, workers, address=None, threads=None):
        try:
            import ray
        except ImportError:
            raise RuntimeError("the ray backend needs Ray: pip install 'softgl[ray]'") from None
        self.ray = ray
        self.started = not ray.is_initialized()
        if self.started:
            if address:
                # a cluster's workers run this driver's softgl, shipped with the job (its other
                # packages, NumPy and Numba, must be on the nodes)
                ray.init(address=address, log_to_driver=False,
                         runtime_env={"py_modules": [os.path.dirname(os.path.dirname(os.path.abspath(__file__)))]})
            else:       # no runtime_env here: one makes Ray start an agent, tens of seconds
                ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False,
                         _node_ip_address="127.0.0.1")
        self._check_workers()
        self.threads = threads if address else _threads_per_worker(workers, threads)
        self.remote = ray.remote(num_cpus=1, max_retries=0)(_ray_task)
        self.scenes = {}

    def _check_workers(self):
        """One task first: a worker that cannot import softgl.batch fails the run at once, in one line."""
        from . import __name__ as here
        try:
            self.ray.get(self.ray.remote(num_cpus=1, max_retries=0)(_probe).remote(), timeout=600)
        except Exception as e:
            self.close()
            raise RuntimeError(f"the Ray workers cannot run {here} ({' '.join(str(e).split())[-300:]}): install "
                               "softgl's dependencies (pip install 'softgl[ray]') on every node") from None

    def submit(self, job, out):
        key = job.name
        if key not in self.scenes:
            try:
                self.scenes[key] = self.ray.put(_scene_of(dataclasses.replace(job, views=[])))
            except Exception as e:          # a model that does not load fails its views, not the run
                self.scenes[key] = _Failed(_error(e))
        if isinstance(self.scenes[key], _Failed):
            return _Failed(self.scenes[key].error)
        return self.remote.remote(dataclasses.replace(job, scene=None), out, self.scenes[key], self.threads)

    def wait(self, pending):
        failed = [h for h in pending if isinstance(h, _Failed)]
        if failed:
            return failed
        done, _ = self.ray.wait(list(pending), num_returns=1)
        return done

    def result(self, handle):
        from ray.exceptions import RayTaskError
        if isinstance(handle, _Failed):
            raise _TaskFailed(handle.error)
        try:
            return self.ray.get(handle)
        except RayTaskError as e:
            raise RuntimeError(str(e).splitlines()[-1] if str(e) else type(e).__name__) from None
        except Exception as e:          # the worker died (WorkerCrashedError) or its node went away
            raise WorkerDied(f"a Ray worker died ({type(e).__name__})") from None

    def forget(self, job):
        self.scenes.pop(job.name, None)

    def close(self, now=False):
        if self.started:
            self.ray.shutdown()


def _probe():
    from .. import __version__
    return __version__


def _ray_task(job, out, scene, threads):
    if threads:         # a local cluster's workers share this machine's cores
        _use_threads(threads)
    return run_task(job, out, scene)


def _start_worker(threads):
    """A local worker: its kernels on ``threads`` threads, and a signal (Ctrl-C reaches the
    whole process group; the driver ends its pool with SIGTERM) removes the temporaries of
    the files it was writing before it ends."""
    from ..files import remove_temporaries_on_signals_quietly
    remove_temporaries_on_signals_quietly()
    _use_threads(threads)


def _use_threads(threads):
    """Run this worker's kernels on ``threads`` threads (workers on one machine share its
    cores). Before the first kernel the thread pool itself is made that size: a larger
    pool's idle OpenMP threads spin after each kernel, taking the other workers' cores."""
    import numba
    from numba.np.ufunc import parallel
    if not parallel._is_initialized:
        os.environ["NUMBA_NUM_THREADS"] = str(threads)
        numba.config.NUMBA_NUM_THREADS = threads
    numba.set_num_threads(max(1, min(threads, numba.config.NUMBA_NUM_THREADS)))


class WorkerDied(Exception):
    """A worker ended while running a task."""


class _TaskFailed(Exception):
    """A task that could not run, with its error's text."""


class _Failed:
    """A task handle that stands for a scene the driver could not load."""

    def __init__(self, error):
        self.error = error


# --- the driver -----------------------------------------------------------------------------

def _tasks(jobs, views_per_task):
    for job in jobs:
        for k in range(0, len(job.views), views_per_task):
            yield dataclasses.replace(job, views=job.views[k:k + views_per_task])


def render_many(jobs, workers=1, backend="process", out=None, ordered=False, progress=True, retries=2,
                views_per_task=8, address=None, in_flight=None, threads=None):
    """Render every view of ``jobs``; yield a :class:`ViewResult` per view as it finishes
    (in job and view order with ``ordered``).

    Parameters
    ----------
    jobs : list of :class:`softgl.batch.spec.Job`
    workers : int
        Worker processes (``process``) or CPUs asked of Ray (``ray``).
    backend : "process" or "ray"
    out : path or None
        The output folder: each view's files and record go there as it finishes, and
        ``manifest.jsonl`` at the end. Views already complete there are kept, not rendered.
        None: the arrays come back in the results.
    progress : bool
        A progress line on stderr.
    retries : int
        Tries after the first for a view whose rendering raised or whose worker died; then
        its row says ``"status": "failed"`` with the error, and the rest go on.
    views_per_task : int
        Views of one job a worker renders per task.
    address : str or None
        Ray: a running cluster's address; None starts a local one (on 127.0.0.1).
    in_flight : int or None
        Tasks submitted and not yet finished, at most (back-pressure; default 2 per worker).
    threads : int or None
        Kernel threads per worker; default: this machine's cores shared among the workers
        (a remote Ray cluster's workers: their own default).
    """
    jobs = list(jobs)
    if backend not in BACKENDS:
        raise ValueError(f"backend is one of {', '.join(BACKENDS)}, got {backend!r}")
    if not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be a positive integer, got {workers!r}")
    if not isinstance(views_per_task, int) or views_per_task < 1:
        raise ValueError(f"views_per_task must be a positive integer, got {views_per_task!r}")
    if not isinstance(retries, int) or retries < 0:
        raise ValueError(f"retries must be a non-negative integer, got {retries!r}")
    _check_jobs(jobs)
    if out is not None:
        out = os.fspath(out)
        os.makedirs(out, exist_ok=True)
    total = sum(len(j.views) for j in jobs)
    from ..cli import Progress
    bar = Progress(total, "views", quiet=not progress, rate=True)
    if threads is not None and (not isinstance(threads, int) or threads < 1):
        raise ValueError(f"threads must be a positive integer, got {threads!r}")
    engine = _ProcessBackend(workers, threads) if backend == "process" else _RayBackend(workers, address, threads)
    limit = in_flight or 2 * workers
    queue = collections.deque((task, 0) for task in _tasks(jobs, views_per_task))
    running = {}
    rows = {}
    waiting = {}        # ordered: results not yet yielded, by (job, view)
    order = [(j.name, v.index) for j in jobs for v in j.views]
    next_out = 0
    done = failed = 0
    try:
        while queue or running:
            while queue and len(running) < limit:
                task, attempt = queue.popleft()
                running[engine.submit(task, out)] = (task, attempt)
            for handle in engine.wait(running):
                if handle not in running:       # given back to the queue when a worker died
                    continue
                task, attempt = running.pop(handle)
                try:
                    results = engine.result(handle)
                except WorkerDied as e:
                    # the task is tried again one view at a time, so that a view that kills its
                    # worker fails alone; a pool's other tasks died with it and go again as they were
                    if engine.one_death_ends_all:
                        for other in [h for h in running if not engine.finished(h)]:
                            queue.append(running.pop(other))
                    results = [(v.index, None, None, str(e), False) for v in task.views]
                except _TaskFailed as e:
                    results = [(v.index, None, None, str(e), False) for v in task.views]
                except Exception as e:
                    results = [(v.index, None, None, _error(e), False) for v in task.views]
                again = []
                for index, record, arrays, error, kept in results:
                    view = next(v for v in task.views if v.index == index)
                    if error is not None and attempt < retries:
                        again.append(view)
                        continue
                    if error is not None:
                        record = {**V.base_row(task, view), "status": "failed", "error": error,
                                  "attempts": attempt + 1}
                        failed += 1
                    done += 1
                    rows[(task.name, index)] = record
                    result = ViewResult(task, view, record, arrays, kept)
                    if ordered:
                        waiting[(task.name, index)] = result
                    else:
                        yield result
                for view in again:
                    queue.append((dataclasses.replace(task, views=[view]), attempt + 1))
                bar.update(done, failed)
                while ordered and next_out < len(order) and order[next_out] in waiting:
                    yield waiting.pop(order[next_out])
                    next_out += 1
    except BaseException:
        engine.close(now=True)
        raise
    else:
        engine.close()
    finally:
        if out is not None and rows:
            write_manifest(out, [rows[k] for k in order if k in rows])


def _check_jobs(jobs):
    names = set()
    for i, job in enumerate(jobs):
        if not isinstance(job, Job):
            raise ValueError(f"jobs[{i}] must be a softgl.batch.Job, got {type(job).__name__}")
        if not isinstance(job.name, str) or not job.name or "/" in job.name or "\\" in job.name \
                or job.name.startswith("."):
            raise ValueError(f"jobs[{i}]: name {job.name!r} must be a folder name (no slashes, not hidden)")
        if job.name in names:
            raise ValueError(f"jobs[{i}]: name {job.name!r} is another job's too")
        names.add(job.name)
        w, h = job.size
        if not (isinstance(w, int) and isinstance(h, int) and 1 <= w <= 16384 and 1 <= h <= 16384):
            raise ValueError(f"jobs[{i}] ({job.name}): size must be two integers from 1 to 16384, got {job.size}")
        bad = [o for o in job.outputs if o not in OUTPUTS]
        if bad or not job.outputs:
            raise ValueError(f"jobs[{i}] ({job.name}): outputs are some of {', '.join(OUTPUTS)}, got {job.outputs}")
        seen = set()
        for v in job.views:
            if not isinstance(v, View) or (v.orbit is None) == (v.pose is None):
                raise ValueError(f"jobs[{i}] ({job.name}): each view is a View with an orbit or a pose")
            if v.index in seen:
                raise ValueError(f"jobs[{i}] ({job.name}): view index {v.index} twice")
            if v.material is not None and not 0 <= v.material < len(job.materials):
                raise ValueError(f"jobs[{i}] ({job.name}): view {v.index} names material {v.material}, "
                                 f"but the job has {len(job.materials)}")
            seen.add(v.index)


def write_manifest(out, rows):
    """``manifest.jsonl`` in ``out``: one JSON object per line, written whole."""
    from ..files import write_file
    text = "".join(json.dumps(r, sort_keys=True) + "\n" for r in rows).encode()
    write_file(os.path.join(out, MANIFEST), lambda tmp: V.write_bytes(tmp, text))


def check_folder(out, jobs, force=False):
    """Before a run into ``out``: refuse (FileExistsError) when it holds another sweep's
    outputs for these views (a record of other parameters, or files without a record),
    unless ``force``, which lets the run replace them."""
    if force or not os.path.isdir(out):
        return
    for job in jobs:
        for view in job.views:
            record = V.read_record(out, job, view)
            files = [os.path.join(out, p) for ps in V.output_files(job, view).values() for p in ps]
            if record is not None:
                if record.get("key") != V.view_key(job, view):
                    raise FileExistsError(f"{out} holds view {V.view_id(job.name, view)} of another sweep "
                                          "(other parameters); add --force to replace it, or use a new folder")
            elif any(os.path.exists(f) for f in files):
                existing = next(f for f in files if os.path.exists(f))
                raise FileExistsError(f"{existing} exists and is not this sweep's; add --force to replace it")


def run_sweep(sweep, out, workers=1, backend="process", progress=True, address=None):
    """Render a :class:`Sweep` (:func:`softgl.batch.spec.load_spec`) into ``out``; returns
    ``(rendered, kept, failed)`` counts."""
    counts = collections.Counter()
    for r in render_many(sweep.jobs, workers=workers, backend=backend, out=out, progress=progress,
                         retries=sweep.retries, views_per_task=sweep.views_per_task, address=address):
        counts["failed" if not r.ok else "kept" if r.kept else "rendered"] += 1
    return counts["rendered"], counts["kept"], counts["failed"]
