"""Kernels compile once per machine, say so while they do, and once is enough.

- every module with kernels is known to the cache (its progress counts them all);
- kernels are filed by package path and source hash, so any install of the same source
  shares them;
- a first compile announces itself and counts n/N;
- after ``softgl demo``, a second process running every shared conformance program
  compiles nothing: each kernel has one version, for inputs normalised before they reach it
  (and tests/conftest.py fails the run if any kernel was used with two sets of argument
  types in the test process).
"""
import json
import os
import re
import subprocess
import sys
from pathlib import Path

from softgl import kernel_cache_dir
from softgl.core import kernel_cache

REPO = Path(__file__).resolve().parents[2]
PROGRAMS = REPO.parent / "shared" / "conformance" / "programs"


def test_every_kernel_module_is_listed():
    defining = set()
    for path in (REPO / "softgl").rglob("*.py"):
        if re.search(r"^@njit", path.read_text(), re.M):
            defining.add(".".join(path.relative_to(REPO).with_suffix("").parts))
    assert defining == set(kernel_cache.KERNEL_MODULES)


def test_kernels_are_filed_by_package_path_and_source_hash():
    from softgl.core import vertex
    path = Path(vertex._vertex_kernel._cache._cache_path)
    assert path.parent == Path(os.environ.get("NUMBA_CACHE_DIR") or kernel_cache_dir()) / "softgl.core"
    assert re.fullmatch(r"vertex-[0-9a-f]{16}", path.name)
    cached, total = kernel_cache.cache_status()
    assert 0 <= cached <= total and total >= 30


def test_an_edit_to_an_imported_module_files_kernels_anew(tmp_path):
    # kernels bake in the constants they import (core.state's slots): a stale kernel must never load
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "kernels.py").write_text("from .slots import A\nfrom . import helper\n")
    (pkg / "slots.py").write_text("from .sub.deep import B\nA = 1\n")
    (pkg / "helper.py").write_text("H = 1\n")
    (pkg / "sub" / "deep.py").write_text("B = 1\n")
    (pkg / "unrelated.py").write_text("U = 1\n")
    kernels = str(pkg / "kernels.py")

    def source_hash():
        # a process reads each module's source once (the hashes are memoised); here the
        # files change within one process, as they do between two processes
        kernel_cache._source_hash.cache_clear()
        kernel_cache._softgl_imports.cache_clear()
        return kernel_cache._source_hash(kernels)

    before = source_hash()
    (pkg / "unrelated.py").write_text("U = 2\n")
    assert source_hash() == before
    for name in ("slots.py", "helper.py", "sub/deep.py"):
        (pkg / name).write_text((pkg / name).read_text() + "# edited\n")
        after = source_hash()
        assert after != before, name
        before = after
    from softgl.core import triangles
    assert Path(triangles._raster_triangles._cache._cache_path).name == \
        f"triangles-{kernel_cache._source_hash(triangles.__file__)}"


def test_first_compile_announces_and_counts(tmp_path):
    program = ("from softgl.core import lighting, kernel_cache\n"
               "lighting._spec_power(0.5, 2.0)\n"
               "print(kernel_cache.compiled_in_this_process()[0][0])\n")
    env = dict(os.environ, SOFTGL_CACHE_DIR=str(tmp_path), NUMBA_CACHE_DIR="")
    env.pop("SOFTGL_QUIET_COMPILE", None)
    p = subprocess.run([sys.executable, "-c", program], env=env, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == "softgl.core.lighting._spec_power"
    lines = p.stderr.splitlines()
    assert lines[0].startswith("softgl: compiling rendering kernels for this machine, once")
    assert re.fullmatch(r"softgl: compiling kernel 1/\d+ \(_spec_power\) \.\.\.", lines[1])
    # the second process finds it in the cache, compiles nothing and says nothing
    p = subprocess.run([sys.executable, "-c", program.replace("print(kernel_cache.compiled_in_this_process()[0][0])",
                                                              "print(kernel_cache.compiled_in_this_process())")],
                       env=env, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0 and p.stdout.strip() == "[]" and p.stderr == ""


RUN_PROGRAMS = """
import importlib.util, json, sys
from pathlib import Path
from softgl import gl
from softgl.core import kernel_cache
folder = Path(sys.argv[1])
sys.path.insert(0, str(folder))
ran = []
for path in sorted(folder.glob("*.py")):
    if path.name.startswith("_"):
        continue
    spec = importlib.util.spec_from_file_location(path.stem, path)
    program = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(program)
    gl.create_context(program.WIDTH, program.HEIGHT)
    gl.glViewport(0, 0, program.WIDTH, program.HEIGHT)
    program.draw(gl)
    gl.glReadPixels(0, 0, program.WIDTH, program.HEIGHT, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    ran.append(path.stem)
print(json.dumps({"ran": ran, "compiled": [name for name, _ in kernel_cache.compiled_in_this_process()]}))
"""


def test_conformance_programs_compile_nothing_after_the_demo(gallery):
    assert PROGRAMS.is_dir(), f"the shared conformance programs are missing: {PROGRAMS}"
    p = subprocess.run([sys.executable, "-c", RUN_PROGRAMS, str(PROGRAMS)], capture_output=True, text=True,
                       timeout=900)
    assert p.returncode == 0, p.stderr
    result = json.loads(p.stdout.splitlines()[-1])
    assert len(result["ran"]) >= 13
    assert result["compiled"] == [], f"compiled after softgl demo: {result['compiled']}"
