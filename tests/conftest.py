"""Test fixtures: the Mesa llvmpipe reference (PyOpenGL + OSMesa, in this process) and image comparison.

softgl never imports PyOpenGL, so both implementations live side by side here:
PyOpenGL is pinned to OSMesa before its first import.
"""
import os
import sys
from pathlib import Path

os.environ["PYOPENGL_PLATFORM"] = "osmesa"
# Mesa answers a shader it compiled before from its disk cache, with an empty info log: the
# GLSL tests compare the logs, so every compile must be a real one
os.environ["MESA_SHADER_CACHE_DISABLE"] = "true"

# the tests, and the programs they start, import this checkout's softgl, whatever is installed
REPO = Path(__file__).resolve().parent.parent
if sys.path[0] != str(REPO):
    sys.path.insert(0, str(REPO))
os.environ["PYTHONPATH"] = os.pathsep.join([str(REPO)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p])

import numpy as np
import pytest

from .pixel_agreement import agreement, clear_colour_bytes

FAILURES = Path(os.environ.get("SOFTGL_TEST_OUT", Path(__file__).resolve().parent.parent / "test-failures"))


def _load_mesa():
    try:
        import ctypes
        from OpenGL import GL, osmesa
        osmesa.OSMesaCreateContextExt  # noqa: B018 - resolves the library
    except Exception as e:  # pragma: no cover - reported as a failure, never a skip
        raise RuntimeError(
            "the Mesa reference needs PyOpenGL and Debian's libosmesa6: run ./run-tests, "
            f"which installs both ({type(e).__name__}: {e})") from e
    return GL, osmesa, ctypes


class Mesa:
    """Draws a GL program on Mesa llvmpipe through OSMesa."""

    def __init__(self):
        self.GL, self.osmesa, self.ctypes = _load_mesa()

    def render(self, draw, width, height):
        GL, osmesa, ctypes = self.GL, self.osmesa, self.ctypes
        # the buffers a softgl context has: 24-bit depth, 8-bit stencil, a 16-bit accumulation buffer
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 8, 16, None)
        if not ctx:
            raise RuntimeError("OSMesaCreateContextExt failed")
        buf = (ctypes.c_ubyte * (width * height * 4))()
        try:
            if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, width, height):
                raise RuntimeError("OSMesaMakeCurrent failed")
            GL.glViewport(0, 0, width, height)
            draw(GL)
            GL.glFinish()
            px = GL.glReadPixels(0, 0, width, height, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
            return np.frombuffer(bytes(px), np.uint8).reshape(height, width, 4)[::-1].copy()
        finally:
            osmesa.OSMesaDestroyContext(ctx)


def render_softgl(draw, width, height):
    from softgl import gl
    gl.create_context(width, height)
    gl.glViewport(0, 0, width, height)
    draw(gl)
    gl.glFinish()
    assert gl.glGetError() == gl.GL_NO_ERROR
    return gl.read_image()


def save_failure(name, expected, actual):
    """Write expected / actual / difference (x8) images for a failed comparison."""
    from PIL import Image
    FAILURES.mkdir(parents=True, exist_ok=True)
    d = np.abs(expected[..., :3].astype(int) - actual[..., :3].astype(int)).max(axis=2)
    Image.fromarray(expected).save(FAILURES / f"{name}.expected.png")
    Image.fromarray(actual).save(FAILURES / f"{name}.actual.png")
    Image.fromarray(np.clip(d * 8, 0, 255).astype(np.uint8)).save(FAILURES / f"{name}.diff.png")
    return FAILURES / f"{name}.diff.png"


def assert_images_match(name, expected, actual, tol=2, min_share=0.995, background=None, allow_blank=False):
    """At least ``min_share`` of the pixels either image draws within ``tol`` of 255 in every
    RGB channel (tests/pixel_agreement.py: the share is over the union of the pixels that
    differ from ``background``, by default the colour of the reference's corners). When
    neither image draws anything the test fails, unless ``allow_blank`` (drawing nothing is
    the point), where both images must then be the background alone."""
    assert expected.shape == actual.shape, f"{name}: shape {actual.shape} != {expected.shape}"
    a = agreement(expected, actual, tol, background)
    if a.drawn == 0:
        if allow_blank:
            return 1.0
        pytest.fail(f"{name}: neither image draws anything: every pixel is the background {a.background}")
    if a.share < min_share:
        where = save_failure(name, expected, actual)
        pytest.fail(f"{name}: {a.share:.4%} of the {a.drawn} pixels either image draws (on background "
                    f"{a.background}) within {tol}/255 (need {min_share:.1%}): {a.mismatched} differ, "
                    f"max difference {a.max_difference}; images in {where.parent}")
    return a.share


@pytest.fixture(scope="session")
def mesa():
    return Mesa()


@pytest.fixture
def compare(mesa, request):
    """``compare(draw, w, h)``: draw on Mesa and softgl, assert they agree; returns both images."""
    def run(draw, width=96, height=72, tol=2, min_share=0.995, name=None, allow_blank=False):
        clear = {}

        def draw_and_note_clear(GL):
            draw(GL)
            clear["rgba"] = GL.glGetFloatv(GL.GL_COLOR_CLEAR_VALUE)

        ref = mesa.render(draw_and_note_clear, width, height)
        got = render_softgl(draw, width, height)
        # a program whose reference is one flat colour would pass whatever softgl drew, unless
        # drawing nothing is the point (GL_NEVER); then softgl must draw nothing too
        if not allow_blank:
            assert len(np.unique(ref[..., :3].reshape(-1, 3), axis=0)) > 1, "the reference image is blank"
        # the background the union of drawn pixels is taken against: the program's clear colour
        assert_images_match(name or request.node.name, ref, got, tol, min_share,
                            background=clear_colour_bytes(clear["rgba"]), allow_blank=allow_blank)
        return ref, got
    return run


@pytest.fixture(scope="session")
def gallery(tmp_path_factory, worker_id):
    """``softgl demo`` run once for the whole run, as a user runs it: its folder and output.
    Under pytest-xdist the first worker to ask runs it in the run's shared temporary folder
    and the others wait for it and read the same folder (each running it would cost a demo
    per worker, and compile the same kernels in each at once on a cold cache)."""
    import fcntl
    import json
    import subprocess
    from types import SimpleNamespace
    root = tmp_path_factory.getbasetemp()
    root = root if worker_id == "master" else root.parent
    out, record = root / "gallery" / "softgl-gallery", root / "gallery.json"
    with open(root / "gallery.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)            # released when the file closes
        if not record.exists():
            out.parent.mkdir(exist_ok=True)
            p = subprocess.run([sys.executable, "-m", "softgl.cli", "demo", "--out", str(out)], capture_output=True,
                               text=True, timeout=1800)
            record.write_text(json.dumps(dict(returncode=p.returncode, stdout=p.stdout, stderr=p.stderr)))
        result = json.loads(record.read_text())
    assert result["returncode"] == 0, \
        f"softgl demo failed (exit {result['returncode']}):\n{result['stderr'][-3000:]}"
    return SimpleNamespace(path=out, stdout=result["stdout"], stderr=result["stderr"])


def _kernels_with_several_signatures():
    """The report of kernels this process used with two sets of argument types, or ''."""
    if "softgl.core.kernel_cache" not in sys.modules:
        return ""
    several = sys.modules["softgl.core.kernel_cache"].versions_in_this_process()
    return "\n".join(f"  {name}:\n" + "\n".join(f"    {s[:200]}" for s in sigs) for name, sigs in several.items())


_WORKER_REPORTS = []          # in the controller of a pytest-xdist run: what each worker found


def pytest_testnodedown(node, error):
    """(pytest-xdist, in the controller) a worker's report, for pytest_sessionfinish."""
    report = getattr(node, "workeroutput", {}).get("several_signatures")
    if report:
        _WORKER_REPORTS.append(report)


def pytest_sessionfinish(session, exitstatus):
    """Fail the run when a kernel was used with two sets of argument types: each kernel
    compiles once, for inputs normalised before they reach it (issue: compile once). A
    pytest-xdist worker hands its report to the controller, which fails the run."""
    text = _kernels_with_several_signatures()
    workeroutput = getattr(session.config, "workeroutput", None)
    if workeroutput is not None:
        if text:
            workeroutput["several_signatures"] = text
        return
    text = "\n".join(r for r in [text, *_WORKER_REPORTS] if r)
    if text:
        reporter = session.config.pluginmanager.get_plugin("terminalreporter")
        message = f"kernels used with more than one set of argument types (normalise their inputs):\n{text}"
        if reporter:
            reporter.write_line(message, red=True)
        else:
            print(message, file=sys.stderr)
        session.exitstatus = 1


@pytest.fixture(scope="session")
def browser():
    """Headless Chromium (Debian's) through Playwright, for the viewer and gallery pages."""
    import shutil
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as e:    # pragma: no cover - a failure, never a skip
        raise RuntimeError("the browser tests need Playwright: ./run-tests installs it") from e
    exe = next((shutil.which(c) for c in ("chromium", "chromium-browser") if shutil.which(c)), None)
    if exe is None:             # pragma: no cover
        raise RuntimeError("the browser tests need Debian's chromium: ./run-tests installs it (apt-get install chromium)")
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=exe, headless=True, args=["--no-sandbox"])
        yield b
        b.close()
