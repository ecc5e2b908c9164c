"""softgl.core.tone: the sRGB byte table against the curve it stands for.

The deferred stage stores an sRGB channel as ``srgb_byte(table, c)`` instead of
``to_unorm8(srgb_encode(c))``; the two must give the same byte for every input, the
values next to each of the 255 steps included.
"""
import numpy as np
from numba import njit

from softgl.core.fragment import to_unorm8
from softgl.core.tone import srgb_byte, srgb_encode, srgb_thresholds


@njit(cache=False)
def _bytes(c, table):
    by_formula = np.empty(len(c), np.int64)
    by_table = np.empty(len(c), np.int64)
    for i in range(len(c)):
        by_formula[i] = to_unorm8(srgb_encode(c[i]))
        by_table[i] = srgb_byte(table, c[i])
    return by_formula, by_table


def _iec_byte(c):
    """IEC 61966-2-1's encoding, then llvmpipe's float32 conversion to 8 bits (NumPy)."""
    c = np.clip(c, 0.0, 1.0)
    e = np.where(c <= 0.0031308, 12.92 * c, 1.055 * c ** (1 / 2.4) - 0.055)
    return np.rint(np.minimum(e, 1.0).astype(np.float32) * np.float32(255.0)).astype(np.int64)


def test_table_steps_once_per_byte():
    t = srgb_thresholds()
    assert t.shape == (256,) and t[0] == -np.inf
    assert np.all(np.diff(t) > 0)
    assert 0.0 < t[1] < 1e-3 and t[255] < 1.0
    # the step to byte 128 is where the encoded value reaches 127.5 / 255 (the curve's inverse)
    e = 127.5 / 255
    assert abs(t[128] - ((e + 0.055) / 1.055) ** 2.4) < 1e-6


def test_table_and_curve_give_the_same_byte_everywhere():
    t = srgb_thresholds()
    steps = t[1:]
    near = np.concatenate([np.nextafter(steps, -np.inf), steps, np.nextafter(steps, np.inf),
                           steps - 1e-9, steps + 1e-9])
    grid = np.linspace(-0.5, 1.5, 400_001)
    odd = np.array([np.nan, -np.inf, np.inf, 0.0, -0.0, 1.0, 5e-324, 0.0031308])
    c = np.concatenate([near, grid, odd])
    by_formula, by_table = _bytes(c, t)
    assert np.array_equal(by_formula, by_table)
    # and both are the standard's curve, away from the steps themselves
    i = np.clip(np.searchsorted(steps, grid), 1, len(steps) - 1)
    clear = np.minimum(np.abs(grid - steps[i - 1]), np.abs(grid - steps[i])) > 1e-7
    assert np.array_equal(by_table[len(near):len(near) + len(grid)][clear], _iec_byte(grid[clear]))
