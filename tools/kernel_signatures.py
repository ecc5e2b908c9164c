"""List every softgl kernel with the argument types it has in the kernel cache.

    python tools/kernel_signatures.py            # kernels with more than one version
    python tools/kernel_signatures.py --all      # every kernel

A kernel with several versions compiled once per set of argument types: normalise the
inputs (dtype, layout, scalar types) before they reach it, so it compiles once.
"""
import sys

from softgl.core import kernel_cache


def main(argv):
    show_all = "--all" in argv
    several = 0
    for kernel in kernel_cache._kernels():
        sigs = kernel_cache.cached_signatures(kernel)
        several += len(sigs) > 1
        if show_all or len(sigs) > 1:
            print(f"{kernel.py_func.__module__}.{kernel.py_func.__name__}: {len(sigs)} version(s)")
            if len(sigs) > 1:
                for s in sigs:
                    print("    " + s)
    cached, total = kernel_cache.cache_status()
    print(f"{cached}/{total} kernels cached, {several} with more than one version")


if __name__ == "__main__":
    main(sys.argv[1:])
