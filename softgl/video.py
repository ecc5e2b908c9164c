"""MP4 writing: frames piped to ffmpeg (the binary imageio-ffmpeg ships), H.264 at even sizes.

ffmpeg's own output never reaches the terminal: its stderr is captured, and when it fails
(it exits non-zero, or stops reading its input before the last frame) :func:`write_mp4`
raises one :class:`VideoError` of ours, with ffmpeg's last line of stderr in it when there
is one. The command line turns it into one ``softgl turntable: error: ...`` line.
"""
import subprocess
import tempfile

import numpy as np

STDERR_SHOWN = 200          # characters of ffmpeg's last stderr line kept in the message


class VideoError(OSError):
    """ffmpeg could not write the video; ``str(e)`` is one line."""


def ffmpeg_exe():
    """The ffmpeg binary of imageio-ffmpeg (``IMAGEIO_FFMPEG_EXE`` overrides it)."""
    try:
        import imageio_ffmpeg
    except ImportError:
        raise VideoError("MP4 output needs imageio-ffmpeg: pip install 'softgl[video]' (or write a .gif)") from None
    return imageio_ffmpeg.get_ffmpeg_exe()


def write_mp4(path, images, fps, exe=None):
    """Write ``images`` as an H.264 MP4 at ``fps`` frames a second.

    Parameters
    ----------
    path : str or PathLike
        The file to write (ffmpeg overwrites it; callers write a temporary, then rename).
    images : sequence of (H, W, 3 or 4) uint8 arrays
        The frames, all one size; alpha is dropped, and an odd width or height loses its
        last column or row (H.264's 4:2:0 chroma needs even sizes).
    fps : float
        Frames per second, > 0.
    exe : str, optional
        The ffmpeg binary (default :func:`ffmpeg_exe`).

    Raises
    ------
    VideoError
        ffmpeg failed or closed its input early; one line, never ffmpeg's whole stderr.
    """
    frames = [np.asarray(img) for img in images]
    if not frames:
        raise ValueError("an MP4 needs at least one frame")
    h, w = frames[0].shape[:2]
    if any(f.shape[:2] != (h, w) or f.dtype != np.uint8 or f.ndim != 3 or f.shape[2] not in (3, 4) for f in frames):
        raise ValueError("MP4 frames must all be (H, W, 3 or 4) uint8 arrays of one size")
    if not (isinstance(fps, (int, float)) and 0 < fps <= 1000):
        raise ValueError(f"fps must be in (0, 1000], got {fps!r}")
    h, w = h - h % 2, w - w % 2
    if h < 2 or w < 2:
        raise ValueError("MP4 frames must be at least 2x2")
    command = [exe or ffmpeg_exe(), "-y", "-hide_banner", "-loglevel", "error",
               "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{w}x{h}", "-r", f"{fps:g}", "-i", "pipe:0",
               "-an", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-f", "mp4", str(path)]
    with tempfile.TemporaryFile() as stderr:          # a file, not a pipe: ffmpeg never blocks on it
        try:
            proc = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=stderr)
        except OSError as e:
            raise VideoError(f"ffmpeg could not be started ({e.strerror or type(e).__name__})") from None
        closed_early = False
        try:
            try:
                for f in frames:
                    proc.stdin.write(np.ascontiguousarray(f[:h, :w, :3]).tobytes())
            except (BrokenPipeError, ConnectionResetError):
                closed_early = True
            finally:
                try:
                    proc.stdin.close()
                except (BrokenPipeError, ConnectionResetError):
                    closed_early = True
            code = proc.wait()
        finally:
            if proc.poll() is None:                    # interrupted: do not leave ffmpeg running
                proc.kill()
                proc.wait()
        if code != 0 or closed_early:
            stderr.seek(0)
            last = _last_line(stderr.read())
            what = (f"ffmpeg stopped reading its input after fewer than {len(frames)} frames"
                    if closed_early else "ffmpeg failed")
            raise VideoError(f"{what} (exit code {code}){': ' + last if last else ''}")


def _last_line(data):
    """ffmpeg's last non-empty stderr line, on one line and at most :data:`STDERR_SHOWN` characters."""
    lines = [line.strip() for line in data.decode("utf-8", "replace").splitlines() if line.strip()]
    if not lines:
        return ""
    last = " ".join(lines[-1].split())
    return last if len(last) <= STDERR_SHOWN else last[:STDERR_SHOWN - 3] + "..."
