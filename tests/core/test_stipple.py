"""Line stipple's pixel counter (softgl.core.stipple.stipple_segments) against
draw_pipe_stipple.c's rule: each segment steps ceil(float32 length) pixels."""
import numpy as np

from softgl.core.stipple import stipple_segments


def test_counter_steps_by_the_float32_length_rounded_up():
    # Mesa's float32 window x of 8 and 28 in a 96-pixel glOrtho: their float32 difference,
    # 20.00000095, rounds to 20, so the first segment steps 20 pixels, not 21
    x0, x1 = np.float32(8.000000953674316), np.float32(28.000001907348633)
    assert x1 - x0 == np.float32(20.0)
    win = np.array([[x0, 0, 0, 1], [x1, 0, 0, 1], [x1, 30, 0, 1]], np.float64)
    var = np.zeros((3, 1))
    segs = np.array([[0, 1], [1, 2]], np.int32)
    out = stipple_segments(win, var, segs, np.zeros(2, np.int32), np.ones(2, np.uint8),
                           np.array([1, 0], np.uint8), 1, 0x0001, win[:, :2].astype(np.float32))
    new_win, pieces = out[0], out[2]
    # pattern bit 0 only: the pixels where the counter is a multiple of 16: 0 and 16 along
    # the first segment, then 32 and 48, 12 and 28 pixels into the second (11 and 27 if the
    # first had stepped 21)
    starts = np.array([new_win[a, :2] for a, _ in pieces])
    np.testing.assert_allclose(starts, [[x0, 0], [x0 + 16, 0], [x1, 12], [x1, 28]])
