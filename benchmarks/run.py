"""Run softgl's benchmark scenes against Mesa llvmpipe: ``python benchmarks/run.py [--frames N] [--json F]``.

The same as ``softgl bench``; see softgl/bench.py for the scenes. The shared
conformance scenes can also be timed with ``../shared/conformance/glcompare.py compare
SCENE --frames 4``.
"""
import sys

from softgl.cli import main

if __name__ == "__main__":
    sys.exit(main(["bench", *sys.argv[1:]]))
