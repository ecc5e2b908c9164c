"""Print the Mitsuba 3 comparison of tests/scene/test_against_mitsuba.py as a table: mean and
largest absolute error (/255) inside the sphere for every case. Run from the repository root:

    python tools/mitsuba_table.py
"""
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
from softgl.scene import Material                                                      # noqa: E402
from tests.scene.test_against_mitsuba import CASES, erode, mitsuba_image, softgl_image  # noqa: E402

print("| case | MAE /255 | max /255 |\n|---|---|---|")
for name, (bsdf, params) in CASES.items():
    ref = mitsuba_image(bsdf)
    got, mask = softgl_image(Material(ambient=(0, 0, 0), **params))
    d = np.abs(ref - got)[erode(mask, 2)] * 255
    print(f"| {name} | {d.mean():.2f} | {d.max():.1f} |")
