"""The current context is per thread: N threads x M frames, each thread drawing into its own
context (facade) or rendering its own scene (scene API) at the same time, give exactly the
images one thread gives for the same calls."""
import threading

import numpy as np
import pytest

import softgl
from softgl import gl, glut
from softgl.scene import DirectionalLight, Material, Mesh, PerspectiveCamera, Scene

N_THREADS, N_FRAMES, W, H = 4, 3, 40, 32


def lit_frame(k, frame):
    """A lit teapot (even k) or sphere (odd k) whose colour, light and angle depend on k and frame."""
    gl.glClearColor(0.1 * k, 0.0, 0.2, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.6, 0.6, -0.5, 0.5, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (1.0 - k, 1.0, 2.0, 0.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.3 + 0.15 * k, 0.8 - 0.1 * frame, 0.4, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10.0 + 20 * k)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.5, 0.5, 0.5, 1.0))
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glRotatef(30.0 * frame + 10 * k, 0.3, 1.0, 0.0)
    if k % 2 == 0:
        glut.glutSolidTeapot(0.6)
    else:
        glut.glutSolidSphere(0.8, 24, 16)
    gl.glFinish()
    return gl.read_image().copy()


def facade_frames(k):
    gl.create_context(W + k, H)
    return [lit_frame(k, f) for f in range(N_FRAMES)]


def scene_frames(k):
    out = []
    for f in range(N_FRAMES):
        scene = Scene(ambient=(0.1, 0.1, 0.1, 1))
        mesh = Mesh.sphere(0.8, 24, 16) if k % 2 else Mesh.cube(1.0)
        mesh.material = Material(diffuse=(0.3 + 0.15 * k, 0.8 - 0.1 * f, 0.4), shininess=10 + 20 * k)
        scene.add(mesh)
        scene.add(PerspectiveCamera(fov=50).look_at((1.0 + 0.3 * f, 1.5, 3.0 - 0.2 * k)))
        scene.lights = [DirectionalLight((-1 + k * 0.5, -1, -1))]
        r = softgl.render(scene, W + k, H)
        out.append((r.color.copy(), np.asarray(r.depth).copy(), np.asarray(r.ids).copy()))
    return out


def run_in_threads(work):
    """``work(k)`` for k in 0..N-1, each in its own thread, started together; returns the results
    by k and re-raises the first exception a thread raised."""
    results, errors = [None] * N_THREADS, []
    start = threading.Barrier(N_THREADS)

    def body(k):
        try:
            start.wait()
            results[k] = work(k)
        except BaseException as e:            # noqa: BLE001 - handed to the main thread
            errors.append(e)
        finally:
            gl.make_current(None)

    threads = [threading.Thread(target=body, args=(k,), name=f"draw-{k}") for k in range(N_THREADS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if errors:
        raise errors[0]
    return results


def test_threads_drawing_into_their_own_contexts_give_the_single_thread_images():
    alone = [facade_frames(k) for k in range(N_THREADS)]
    gl.make_current(None)
    together = run_in_threads(facade_frames)
    for k in range(N_THREADS):
        for f in range(N_FRAMES):
            assert np.array_equal(together[k][f], alone[k][f]), f"thread {k}, frame {f}"
    assert len({a[0].tobytes() for a in alone}) == N_THREADS         # the threads really differ


def test_scene_api_renders_in_threads_give_the_single_thread_images():
    alone = [scene_frames(k) for k in range(N_THREADS)]
    together = run_in_threads(scene_frames)
    for k in range(N_THREADS):
        for f in range(N_FRAMES):
            for a, b in zip(together[k][f], alone[k][f]):
                assert np.array_equal(a, b), f"thread {k}, frame {f}"


def test_a_thread_sees_only_its_own_current_context():
    main = gl.create_context(8, 8)
    seen = []
    t = threading.Thread(target=lambda: seen.append(gl.context.CURRENT.ctx))
    t.start(); t.join()
    assert seen == [None] and gl.context.CURRENT.ctx is main
    gl.make_current(None)


def test_one_context_is_current_in_one_thread_at_a_time():
    ctx = gl.create_context(8, 8)
    errors = []

    def take():
        try:
            gl.make_current(ctx)
        except gl.GLError as e:
            errors.append(str(e))

    t = threading.Thread(target=take, name="taker")
    t.start(); t.join()
    assert errors and "one thread at a time" in errors[0]
    gl.make_current(None)                     # released here, another thread may take it
    got = []
    t = threading.Thread(target=lambda: (gl.make_current(ctx), gl.glClearColor(1, 0, 0, 1),
                                         gl.glClear(gl.GL_COLOR_BUFFER_BIT), got.append(gl.glGetError()),
                                         gl.make_current(None)))
    t.start(); t.join()
    assert got == [gl.GL_NO_ERROR]
    gl.make_current(ctx)                      # and back here, with what that thread drew
    assert tuple(gl.read_image()[0, 0]) == (255, 0, 0, 255)
    gl.make_current(None)


def test_without_a_current_context_a_thread_gets_the_clear_error():
    errors = []

    def body():
        try:
            gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        except gl.GLError as e:
            errors.append(e)

    t = threading.Thread(target=body)
    t.start(); t.join()
    assert len(errors) == 1


def test_threads_under_numbas_workqueue_layer_do_not_abort():
    """workqueue aborts the process on concurrent parallel launches; softgl serialises them there."""
    import os
    import subprocess
    import sys
    code = ("import sys; sys.path.insert(0, 'tests/gl'); import numba, test_threads as T; "
            "T.run_in_threads(T.facade_frames); T.run_in_threads(T.scene_frames); "
            "print(numba.threading_layer())")
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env = dict(os.environ, NUMBA_THREADING_LAYER="workqueue",
               PYTHONPATH=os.pathsep.join([root, os.environ.get("PYTHONPATH", "")]))
    out = subprocess.run([sys.executable, "-c", code], cwd=root, env=env, capture_output=True, text=True,
                         timeout=600)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.split()[-1] == "workqueue"
