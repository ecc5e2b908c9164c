"""The longer run of the GL fuzzer in tests/gl/test_gl_fuzz.py: random call sequences on softgl
and Mesa llvmpipe, glGetError compared after every call.

    python tools/fuzz_gl.py [--sequences 2000] [--first-seed 0]

Prints sequences, calls, mismatches and exceptions; exits 1 if any mismatch or exception.
"""
import argparse
import sys
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sequences", type=int, default=2000)
    ap.add_argument("--first-seed", type=int, default=0)
    ap.add_argument("--verbose", action="store_true", help="print each seed as it starts")
    args = ap.parse_args(argv)
    warnings.simplefilter("ignore", RuntimeWarning)      # NaN arithmetic is the point
    from softgl import gl
    from tests.conftest import Mesa
    from tests.gl.test_gl_fuzz import random_calls
    from tests.gl.test_gl_totality import errors_after_each_call
    mesa = Mesa()
    calls_total = mismatches = exceptions = 0
    for seed in range(args.first_seed, args.first_seed + args.sequences):
        if args.verbose:
            print("seed", seed, flush=True)
        calls = random_calls(seed)
        expected = []
        mesa.render(lambda GL: (GL.glEnable(GL.GL_LIGHTING), expected.extend(errors_after_each_call(GL, calls))), 8, 8)
        gl.create_context(8, 8)
        gl.glEnable(gl.GL_LIGHTING)
        try:
            got = errors_after_each_call(gl, calls)
            gl.glFinish()
        except Exception as e:                          # noqa: BLE001 - counted and reported
            exceptions += 1
            print(f"seed {seed}: {type(e).__name__}: {e}")
            continue
        calls_total += len(got)
        bad = [(i, g, e) for i, (g, e) in enumerate(zip(got, expected)) if g != e]
        if bad:
            mismatches += len(bad)
            print(f"seed {seed}: (call, softgl, mesa) {bad[:3]}")
    print(f"sequences {args.sequences}, calls {calls_total}, mismatches {mismatches}, exceptions {exceptions}")
    return 1 if mismatches or exceptions else 0


if __name__ == "__main__":
    sys.exit(main())
