"""The same random numbers and clock for a program on both sides of a comparison.

Programs of the demo corpus pick random colours and positions (``random``,
``numpy.random``) and animate by ``time.time()``: each run would draw something else.
:func:`install` seeds both generators (``random.seed()`` with no argument too), and gives
the program's code (its module and the modules beside it, in the folder ``root``) a clock
that starts at ``START`` and advances ``STEP`` seconds per reading, so the k-th reading is
the same number on softgl and on Mesa; every other caller (softgl, PyOpenGL, the harness)
keeps the real clock.
"""
import os
import random
import sys
import time

SEED = 2026
START = 1_000_000.0
STEP = 1.0 / 60.0


def install(root="."):
    real_time, real_seed = time.time, random.seed
    readings = [0]
    root = os.path.join(os.path.realpath(root), "")

    def program_time():
        if not os.path.realpath(sys._getframe(1).f_code.co_filename).startswith(root):
            return real_time()
        readings[0] += 1
        return START + STEP * readings[0]

    def seed(a=None, version=2):
        real_seed(SEED if a is None else a, version)

    random.seed = seed
    random.seed()
    time.time = program_time
    time.clock = getattr(time, "clock", program_time)
    import numpy as np
    np.random.seed(SEED)
