"""Run softgl's benchmark scenes against Mesa llvmpipe: ``python benchmarks/run.py [options]``.

The same as ``softgl bench`` (``--frames N``, ``--json F``, ``--threads N``, ``--scaling``,
``--scene-file F``); see softgl/bench.py for the scenes. The table in the README came from::

    python benchmarks/run.py --frames 8 --scaling \
        --scene-file ../shared/conformance/bench/bench_mesh_1m.py \
        --scene-file ../shared/conformance/bench/bench_textured_fog.py \
        --scene-file ../shared/conformance/bench/bench_immediate_mode.py
"""
import sys

from softgl.cli import main

if __name__ == "__main__":
    sys.exit(main(["bench", *sys.argv[1:]]))
