"""How softgl's Numba kernels are cached on disk and what a first run says while they compile.

Every kernel is ``@njit(cache=True)``. Numba compiles a kernel the first time it is called
with a new set of argument types and keeps the machine code in the kernel cache
(:func:`softgl.kernel_cache_dir`), so the compile happens once per machine. This module
adds three things to Numba's own caching:

- **One cache for every copy of the same source.** Numba files a kernel under a hash of
  its module's absolute folder, so a wheel in site-packages and an editable checkout of
  the same commit compiled everything twice. softgl's kernels are filed under the module's
  path inside the package and a hash of the module's source and of every softgl module it
  imports, transitively (``softgl.core/<module>-<hash>``): any install of the same source
  reuses them, and an edit to a kernel's module or to one it takes constants from (the
  state slots of ``core.state``, say) gets a folder of its own, never a stale kernel.
- **A progress report.** The first compile of a process prints, on standard error, that
  the kernels are being compiled once for this machine; each kernel compiled then prints
  ``n/N`` (kernels in the cache so far, of all softgl's kernels).
  ``SOFTGL_QUIET_COMPILE=1`` silences it.
- **Counts.** :func:`compiled_in_this_process` lists what this process compiled (the
  tests use it to prove that a program compiles nothing new after ``softgl demo``).

Helpers are inlined one of two ways. ``forceinline=True`` (LLVM's alwaysinline) is the
default: Numba types and compiles the helper once per argument types and LLVM inlines the
machine code, where ``inline="always"`` copies the helper's Numba IR into every call site
and types each copy again; for the triangle rasterizer's fragment loop that was 27 of its
30 s of compile. ``inline="always"`` stays where it measures faster or is needed: helpers
called in a ``prange`` body (Numba's parallel loops; as calls there the clipping stage ran
1.8x slower) and ``coverage.cover`` (once per triangle; 3% of the raster stage). The
lighting sum and the BRDF lobes keep it too: as LLVM-inlined helpers they compiled and ran
no differently.
"""
import ast
import functools
import hashlib
import importlib
import os
import sys

import numba
from numba.core import caching, event

from .. import kernel_cache_dir

_PACKAGE_PARENT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_PACKAGE = os.path.join(_PACKAGE_PARENT, "softgl")

# every module that defines kernels (tests/core/test_kernel_cache.py checks the list is whole)
KERNEL_MODULES = ("softgl.core.brdf", "softgl.core.clipping", "softgl.core.coverage", "softgl.core.deferred",
                  "softgl.core.fragment", "softgl.core.image_light", "softgl.core.lighting", "softgl.core.lines",
                  "softgl.core.pipeline", "softgl.core.points", "softgl.core.sampling", "softgl.core.shadow_map",
                  "softgl.core.spans", "softgl.core.texenv", "softgl.core.tone", "softgl.core.triangles", "softgl.core.varyings",
                  "softgl.core.vertex", "softgl.core.programmable", "softgl.glsl.runtime", "softgl.path.bsdf",
                  "softgl.path.kernels")


def _module_file(package_dir, dotted):
    """The file of module ``dotted`` (relative to ``package_dir``), or None if it is no module."""
    base = os.path.join(package_dir, *dotted.split(".")) if dotted else package_dir
    for candidate in (base + ".py", os.path.join(base, "__init__.py")):
        if os.path.isfile(candidate):
            return candidate
    return None


@functools.cache
def _softgl_imports(path):
    """The files of the softgl modules that the module at ``path`` imports (parsed once per
    process: every kernel of a module asks, and parsing them all again took 2 s of a first
    frame)."""
    with open(path, "rb") as f:
        tree = ast.parse(f.read(), path)
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level > 0:
            package = os.path.dirname(path)
            for _ in range(node.level - 1):
                package = os.path.dirname(package)
        elif isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] == "softgl":
            package = _PACKAGE_PARENT
        else:
            continue
        target = _module_file(package, node.module) if node.module else None   # not the package's __init__
        if target is not None:
            found.append(target)
        for alias in node.names:      # ``from . import scratch``: the names may be modules too
            sub = _module_file(package, ".".join(filter(None, (node.module, alias.name))))
            if sub is not None:
                found.append(sub)
    return tuple(found)


@functools.cache
def _source_hash(path):
    """A hash of the module's source and of every softgl module it imports, transitively: a
    kernel bakes in the constants it imports (``core.state``'s slots, the texture layout), so
    an edit to any of them must file it anew."""
    seen, todo, digest = set(), [os.path.abspath(path)], hashlib.sha256()
    while todo:
        current = todo.pop()
        if current in seen:
            continue
        seen.add(current)
        todo.extend(os.path.abspath(f) for f in _softgl_imports(current))
    for name in sorted(seen):
        with open(name, "rb") as f:
            digest.update(os.path.relpath(name, _PACKAGE_PARENT).encode() + b"\0" + f.read())
    return digest.hexdigest()[:16]


class _PackageLocator(caching._SourceFileBackedLocatorMixin, caching._CacheLocator):
    """Files softgl's kernels by package path and source hash (see the module docstring)."""

    def __init__(self, py_func, py_file):
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        module_dir = os.path.relpath(os.path.dirname(os.path.abspath(py_file)), _PACKAGE_PARENT)
        root = numba.config.CACHE_DIR or kernel_cache_dir()
        self._cache_path = os.path.join(root, module_dir.replace(os.sep, "."),
                                        f"{os.path.basename(py_file)[:-3]}-{_source_hash(py_file)}")

    def get_cache_path(self):
        return self._cache_path

    @classmethod
    def from_function(cls, py_func, py_file):
        if not os.path.abspath(py_file).startswith(_PACKAGE + os.sep):
            return None
        return super().from_function(py_func, py_file)


if _PackageLocator not in caching.CacheImpl._locator_classes:
    caching.CacheImpl._locator_classes.insert(0, _PackageLocator)


def _is_helper(dispatcher):
    """Whether ``dispatcher`` is a helper its callers inline: into their Numba IR
    (``inline="always"``) or, by LLVM, into their machine code (``forceinline=True``). A
    helper has no life of its own: it is compiled as part of each caller, for whatever
    argument types that caller passes."""
    options = dispatcher.targetoptions
    return options.get("inline", "never") == "always" or bool(options.get("forceinline", False))


def _kernels():
    """Every softgl kernel Numba compiles on its own (not the helpers inlined into them)."""
    found = []
    for name in KERNEL_MODULES:
        module = importlib.import_module(name)
        for value in vars(module).values():
            if (isinstance(value, numba.core.registry.CPUDispatcher) and value.py_func.__module__ == name
                    and not _is_helper(value)):
                found.append(value)
    return found


def _is_cached(kernel):
    try:
        return os.path.exists(kernel._cache._cache_file._index_path)
    except AttributeError:
        return False


def cached_signatures(kernel):
    """The argument types of every version of ``kernel`` in the cache (for this machine)."""
    try:
        index = kernel._cache._cache_file._load_index()
    except AttributeError:
        return []
    return [str(key[0]) for key in index]


def versions_in_this_process():
    """``{kernel name: [argument types, ...]}`` for each kernel this process used (compiled or
    loaded) with more than one set of argument types; empty when every kernel has one version."""
    return {f"{k.py_func.__module__}.{k.py_func.__name__}": [str(sig) for sig in k.overloads]
            for k in _kernels() if len(k.overloads) > 1}


def cache_status():
    """``(cached, total)``: how many of softgl's kernels have machine code in the cache."""
    kernels = _kernels()
    return sum(map(_is_cached, kernels)), len(kernels)


_compiled = []


def compiled_in_this_process():
    """``[(kernel name, argument types), ...]`` that this process compiled (cache misses)."""
    return list(_compiled)


class _Progress(event.Listener):
    """Prints the first-run notice, then one line as each kernel starts compiling, counted
    ``n/N``: the kernels in the cache when the first compile began plus those this process
    has compiled since, of all softgl's kernels."""

    def __init__(self):
        self.cached_before = None
        self.started = set()

    def on_start(self, ev):
        dispatcher = ev.data["dispatcher"]
        if not dispatcher.py_func.__module__.startswith("softgl."):
            return
        name = f"{dispatcher.py_func.__module__}.{dispatcher.py_func.__name__}"
        _compiled.append((name, tuple(ev.data["args"])))
        if os.environ.get("SOFTGL_QUIET_COMPILE") or name in self.started or _is_helper(dispatcher):
            return
        if self.cached_before is None:
            self.cached_before, self.total = cache_status()
            print(f"softgl: compiling rendering kernels for this machine, once (a minute or two on two cores; "
                  f"each line counts against all {self.total} of softgl's kernels, of which a program compiles "
                  f"those it uses; later runs load them from {kernel_cache_dir()})", file=sys.stderr, flush=True)
        self.started.add(name)
        n = min(self.cached_before + len(self.started), self.total)
        print(f"softgl: compiling kernel {n}/{self.total} ({dispatcher.py_func.__name__}) ...",
              file=sys.stderr, flush=True)

    def on_end(self, ev):
        pass


if not any(isinstance(x, _Progress) for x in event._registered.get("numba:compile", ())):
    event.register("numba:compile", _Progress())
