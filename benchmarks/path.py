"""The path tracer's speed on the Cornell box (``tests/path/cornell.py``), against Mitsuba 3's
``scalar_rgb`` and ``llvm_ad_rgb`` in the same run: ``python benchmarks/path.py``.

- rays per second (softgl counts every ray it traces, shadow rays included; Mitsuba reports
  none, so its paths per second stand beside softgl's);
- time to a given error: the mean absolute error (of the image clamped to [0, 1], in 8-bit
  steps) against a reference (``scalar_rgb`` at 1024 samples, another seed) after 16, 64 and
  256 samples per pixel, and the time each renderer needs to reach 2/255.

Each Mitsuba render runs in a process of its own, so a variant that cannot run here is
reported and the rest go on. ``llvm_ad_rgb`` needs an LLVM of version 17 or later: Dr.Jit
loads the system's ``libLLVM``, and Debian 12's default (15) aborts on the ``fminimum`` its
kernels use ("LLVM ERROR: Cannot select"). The benchmark points ``DRJIT_LIBLLVM_PATH`` at the
newest ``libLLVM`` it finds (``apt-get install libllvm19``) unless it is set. Times are the
render calls' alone (scene loading and, for softgl, kernel compilation excluded; for
``llvm_ad_rgb`` the second of two renders, its kernels compiled by the first).
"""
import subprocess
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

W, H, DEPTH = 128, 128, 6


CHILD = r"""
import sys, time
import numpy as np
sys.path.insert(0, {repo!r})
import mitsuba as mi
mi.set_variant({variant!r})
from tests.path import cornell
scene = mi.load_dict(cornell.mitsuba_scene({folder!r}, {w}, {h}, {spp}, {depth}))
if {variant!r}.startswith("llvm"):
    mi.render(scene, spp={spp}, seed={seed})          # its kernels compiled (and cached) here
t = time.perf_counter()
img = np.array(mi.render(scene, spp={spp}, seed={seed}))[..., :3]
np.save({out!r}, img)
print(time.perf_counter() - t)
"""


def _mitsuba(variant, spp, folder, seed=0):
    """``(image, seconds)`` from Mitsuba's ``variant`` in a child process, or ``(None, why)``."""
    out = os.path.join(folder, f"{variant}_{spp}_{seed}.npy")
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    code = CHILD.format(repo=repo, variant=variant, folder=folder, w=W, h=H, spp=spp, depth=DEPTH, seed=seed, out=out)
    env = dict(os.environ)
    if variant.startswith("llvm") and "DRJIT_LIBLLVM_PATH" not in env and _newest_llvm():
        env["DRJIT_LIBLLVM_PATH"] = _newest_llvm()
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=1800, env=env)
    if r.returncode != 0:
        last = (r.stderr.strip().splitlines() or ["no output"])[0][:120]
        return None, f"failed here (exit {r.returncode}: {last})"
    return np.load(out), float(r.stdout.strip().splitlines()[-1])


def _newest_llvm():
    """The newest system ``libLLVM`` of version 17 or later, or None."""
    import glob
    import re
    found = []
    for path in glob.glob("/usr/lib/*/libLLVM*.so*") + glob.glob("/usr/lib/llvm-*/lib/libLLVM*.so*"):
        m = re.search(r"libLLVM[-.](?:so\.)?(\d+)", os.path.basename(path))
        if m and int(m.group(1)) >= 17:
            found.append((int(m.group(1)), path))
    return max(found)[1] if found else None


def _mae(a, ref):
    return float(np.abs(np.clip(a, 0, 1) - np.clip(ref, 0, 1)).mean() * 255)


def _time_to(points, target=2.0):
    """Interpolated in log-log between the (seconds, error) points; None if never reached."""
    points = sorted(points)
    for (t0, e0), (t1, e1) in zip(points, points[1:]):
        if e1 <= target < e0:
            k = (np.log(target) - np.log(e0)) / (np.log(e1) - np.log(e0))
            return float(np.exp(np.log(t0) + k * (np.log(t1) - np.log(t0))))
    return points[0][0] if points and points[0][1] <= target else None


def main():
    from softgl.path import render_path
    from tests.path import cornell
    folder = tempfile.mkdtemp()
    print(f"Cornell box {W}x{H}, {DEPTH} bounces, {os.cpu_count()} cores")
    ref, t_ref = _mitsuba("scalar_rgb", 1024, folder, seed=123)
    print(f"reference: scalar_rgb, 1024 spp, {t_ref:.1f} s")
    render_path(cornell.scene(), 8, 8, spp=1, max_depth=1)          # compile and load first
    rows = {"softgl": [], "scalar_rgb": [], "llvm_ad_rgb": []}
    for spp in (16, 64, 256):
        stats = {}
        img = render_path(cornell.scene(), W, H, spp=spp, max_depth=DEPTH, seed=1, stats=stats)
        rows["softgl"].append((stats["seconds"], _mae(img, ref)))
        paths = W * H * spp
        print(f"softgl      {spp:4d} spp: {stats['seconds']:6.2f} s, {stats['rays'] / stats['seconds'] / 1e6:5.2f} "
              f"Mrays/s, {paths / stats['seconds'] / 1e6:5.3f} Mpaths/s, MAE {_mae(img, ref):5.2f}/255")
        for variant in ("scalar_rgb", "llvm_ad_rgb"):
            img, seconds = _mitsuba(variant, spp, folder)
            if img is None:
                print(f"{variant:11s} {spp:4d} spp: {seconds}")
                continue
            rows[variant].append((seconds, _mae(img, ref)))
            print(f"{variant:11s} {spp:4d} spp: {seconds:6.2f} s, {'':14s} {paths / seconds / 1e6:5.3f} Mpaths/s, "
                  f"MAE {_mae(img, ref):5.2f}/255")
    for name, points in rows.items():
        if not points:
            continue
        t = _time_to(points)
        print(f"{name:11s}: MAE 2/255 in {t:.2f} s" if t else f"{name:11s}: MAE 2/255 not reached by 256 spp")
    ours = _time_to(rows["softgl"])
    for variant in ("scalar_rgb", "llvm_ad_rgb"):
        theirs = _time_to(rows[variant]) if rows[variant] else None
        if ours and theirs:
            print(f"softgl / {variant} time to 2/255: {ours / theirs:.1f}x")


if __name__ == "__main__":
    main()
