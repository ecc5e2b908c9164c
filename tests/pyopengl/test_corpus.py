"""Each program of the PyOpenGL corpus (tests/pyopengl/programs), unmodified, run by
``softgl run --offscreen`` and by real PyOpenGL + freeglut on Mesa llvmpipe: the same
frames, each >= 99.5% of the pixels either side draws within 2/255, and the same exit code."""
import numpy as np
import pytest

from ..conftest import assert_images_match
from .corpus import CORPUS, run_mesa, run_softgl


@pytest.mark.parametrize("name", sorted(CORPUS))
def test_program_frames_match_mesa(name, tmp_path):
    expected_code = CORPUS[name][2]
    ours, code, err = run_softgl(name, tmp_path / "softgl")
    assert code == expected_code, f"softgl run exited {code}:\n{err[-3000:]}"
    ref, ref_code, ref_err, renderer = run_mesa(name, tmp_path / "mesa")
    assert ref_code == expected_code, f"the reference exited {ref_code}:\n{ref_err[-3000:]}"
    assert "llvmpipe" in renderer
    assert len(ours) == len(ref) >= 1
    for k, (a, b) in enumerate(zip(ref, ours)):
        assert len(np.unique(a[..., :3].reshape(-1, 3), axis=0)) > 1, f"frame {k} of the reference is blank"
        assert_images_match(f"corpus_{name}_{k}", a, b)


def test_animated_programs_change_between_frames(tmp_path):
    """The corpus' animation and input are exercised: frames of the spinning and
    keyboard-driven programs differ (else comparing them frame by frame proves little)."""
    for name in ("nehe05_solid_objects", "nehe07_lighting_keys", "redbook_teapots", "redbook_varray"):
        ours, code, err = run_softgl(name, tmp_path / name)
        assert code == 0, err
        assert np.abs(ours[0].astype(int) - ours[-1].astype(int)).max() > 50, name
