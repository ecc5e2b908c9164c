"""The longer runs of the GL fuzzers: random call sequences on softgl and Mesa llvmpipe.

    python tools/fuzz_gl.py [--sequences 2000] [--first-seed 0]
        the numpy-seeded sequences of tests/gl/test_gl_fuzz.py, glGetError after every call
    python tools/fuzz_gl.py --hypothesis [--examples 3000] [--seed 0] [--shrink]
        hypothesis sequences over the whole facade (tests/gl/fuzzing.py): glGetError after
        every call, the glGet state after each sequence and the framebuffer; --shrink stops at
        the first mismatch and prints hypothesis's minimal failing sequence

Prints sequences, calls, mismatches and exceptions; exits 1 if any mismatch or exception.
The differences kept on purpose are fuzzing.ALLOWED and fuzzing.ALLOWED_DIFFERENCES; the one
call pattern Mesa itself crashes on is never played (fuzzing.MESA_CRASH).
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
    ap.add_argument("--hypothesis", action="store_true", help="property-based sequences over the whole facade")
    ap.add_argument("--examples", type=int, default=3000, help="--hypothesis: how many sequences")
    ap.add_argument("--seed", type=int, default=0, help="--hypothesis: the random seed")
    ap.add_argument("--shrink", action="store_true", help="--hypothesis: stop at the first mismatch, shrink it")
    args = ap.parse_args(argv)
    if args.examples < 1 or args.sequences < 1:
        ap.error("--examples and --sequences must be at least 1")
    if args.hypothesis:
        return run_hypothesis(args)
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


def run_hypothesis(args):
    from hypothesis import HealthCheck, given, seed, settings
    from tests.conftest import Mesa
    from tests.gl import fuzzing
    fuzzing.quiet()
    mesa, names = Mesa(), fuzzing._state_names()
    n = {"sequences": 0, "calls": 0, "mismatches": 0, "exceptions": 0}

    @seed(args.seed)
    @settings(max_examples=args.examples, database=None, deadline=None, suppress_health_check=list(HealthCheck))
    @given(calls=fuzzing.sequences())
    def run(calls):
        n["sequences"] += 1
        # every GL call: a glBegin group counts its glBegin, its calls and its glEnd; and the
        # closing glEndList
        n["calls"] += 1 + sum(len(a[1]) + 2 if name == "begin" else 1 for name, a in calls)
        try:
            diffs = fuzzing.compare(calls, mesa, names)
        except Exception as e:                # noqa: BLE001 - counted and reported
            n["exceptions"] += 1
            print(f"exception {type(e).__name__}: {e}\n  sequence {calls}", flush=True)
            if args.shrink:
                raise
            return
        if diffs:
            n["mismatches"] += len(diffs)
            print(f"{len(diffs)} mismatches: " + "; ".join(diffs[:4]) + f"\n  sequence {calls}", flush=True)
            assert not args.shrink, diffs

    try:
        run()
    except Exception as e:                    # noqa: BLE001 - the shrunk example, printed by hypothesis
        print(f"shrunk: {type(e).__name__}: {str(e)[:2000]}")
    print(f"sequences {n['sequences']}, calls {n['calls']}, mismatches {n['mismatches']}, "
          f"exceptions {n['exceptions']} (allowed differences: {len(fuzzing.ALLOWED) + len(fuzzing.ALLOWED_DIFFERENCES)})")
    return 1 if n["mismatches"] or n["exceptions"] else 0


if __name__ == "__main__":
    sys.exit(main())
