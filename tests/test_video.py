"""MP4 writing (softgl.video): frames through ffmpeg, and when ffmpeg fails or closes its input
early, one line of ours with at most ffmpeg's last stderr line, never its whole stderr."""
import os
import stat
import subprocess
import sys

import imageio.v3 as iio
import numpy as np
import pytest

from softgl.gallery.models import data_path
from softgl.video import VideoError, write_mp4

NOISE = [f"ffmpeg noise line {k}" for k in range(50)]


def fake_ffmpeg(tmp_path, reads_input, last_line="Error: the encoder exploded"):
    """A stand-in ffmpeg that prints many lines to stderr, then ``last_line``, and exits 1;
    it reads all of its input first, or none of it (an input closed early)."""
    script = tmp_path / ("ffmpeg-reads" if reads_input else "ffmpeg-closes")
    lines = "".join(f"echo '{line}' >&2\n" for line in NOISE)
    script.write_text("#!/bin/sh\n" + lines + ("cat > /dev/null\n" if reads_input else "exec 0<&-\n")
                      + f"echo '{last_line}' >&2\nexit 1\n")
    script.chmod(script.stat().st_mode | stat.S_IXUSR)
    return str(script)


def frames(n=4, h=36, w=48, colour=(200, 60, 30)):
    return [np.broadcast_to(np.array(colour, np.uint8), (h, w, 3)).copy() for _ in range(n)]


def test_an_mp4_holds_the_frames(tmp_path):
    path = tmp_path / "c.mp4"
    write_mp4(path, frames(5, 37, 49), 10)
    back = iio.imread(path, index=None)
    assert back.shape == (5, 36, 48, 3)                               # odd sizes lose a row and a column
    assert np.abs(back.astype(int) - (200, 60, 30)).max() <= 6          # H.264 of a flat colour, 4:2:0


def test_a_failing_ffmpeg_is_one_line_with_its_last_line_only(tmp_path):
    with pytest.raises(VideoError) as e:
        write_mp4(tmp_path / "x.mp4", frames(), 10, exe=fake_ffmpeg(tmp_path, reads_input=True))
    text = str(e.value)
    assert len(text.splitlines()) == 1 and "ffmpeg failed (exit code 1)" in text
    assert "the encoder exploded" in text and "noise" not in text


def test_an_input_closed_early_is_one_line(tmp_path):
    many = frames(200)                                   # more than a pipe holds
    with pytest.raises(VideoError) as e:
        write_mp4(tmp_path / "x.mp4", many, 10, exe=fake_ffmpeg(tmp_path, reads_input=False))
    text = str(e.value)
    assert len(text.splitlines()) == 1 and "stopped reading its input" in text and "noise" not in text


def test_a_long_last_line_is_cut(tmp_path):
    with pytest.raises(VideoError) as e:
        write_mp4(tmp_path / "x.mp4", frames(), 10, exe=fake_ffmpeg(tmp_path, True, "x" * 5000))
    assert len(str(e.value)) < 400


@pytest.mark.parametrize("images, fps, problem", [
    ([], 10, "at least one frame"), (frames(1, 1, 1), 10, "at least 2x2"),
    ([np.zeros((4, 4, 3)), np.zeros((4, 4, 3))], 10, "uint8"), (frames(2) + frames(1, 8, 8), 10, "one size"),
    (frames(2), 0, "fps"), (frames(2), float("nan"), "fps")])
def test_bad_input_is_a_value_error(tmp_path, images, fps, problem):
    with pytest.raises(ValueError, match=problem):
        write_mp4(tmp_path / "x.mp4", images, fps)


@pytest.mark.parametrize("reads_input", [True, False])
def test_turntable_prints_one_line_of_ours_when_ffmpeg_fails(tmp_path, reads_input):
    env = dict(os.environ, IMAGEIO_FFMPEG_EXE=fake_ffmpeg(tmp_path, reads_input))
    out = tmp_path / "out" / "spin.mp4"
    out.parent.mkdir()
    p = subprocess.run([sys.executable, "-m", "softgl.cli", "turntable", data_path("gear.stl"), "-o", str(out),
                        "--frames", "60", "--size", "64x48", "--quiet"], capture_output=True, text=True,
                       timeout=600, env=env)
    lines = p.stderr.strip().splitlines()
    assert p.returncode == 2 and len(lines) == 1, p.stderr
    assert lines[0].startswith("softgl turntable: error: ffmpeg") and "noise" not in p.stderr
    assert "Traceback" not in p.stderr and list(out.parent.iterdir()) == []      # no output, no temporary
