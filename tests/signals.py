"""Running a softgl command in a subprocess and signalling it while a file is being written.

:func:`run_signalled_while_writing` starts the command through a wrapper that sends the
process a signal right after the first temporary file is written, before it is renamed
into place: the moment a real SIGTERM would do the most harm. The command must then remove
the temporary, leave the old file alone and exit with 128 + the signal's number."""
import signal
import subprocess
import sys
from pathlib import Path

WRAPPER = """
import os, signal, sys, time
import softgl.files as files
real = files.Batch.write
def write(self, path, write):
    def then_signal(tmp):
        write(tmp)
        assert os.path.exists(tmp)
        os.kill(os.getpid(), {signum})
        time.sleep(60)
    return real(self, path, then_signal)
files.Batch.write = write
if sys.argv[1] == "-m":
    from softgl.cli import main
    sys.exit(main(sys.argv[2:]))
import runpy
runpy.run_path(sys.argv[1], run_name="__main__")
"""


def default_signals():
    """In the child: SIGINT and SIGHUP as a terminal's process gets them (a test runner in
    the background may have them ignored, and an ignored signal stays ignored)."""
    for sig in (signal.SIGINT, signal.SIGHUP, signal.SIGTERM):
        signal.signal(sig, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.default_int_handler)


def run_signalled_while_writing(args, signum=signal.SIGTERM, env=None, cwd=None):
    """``(exit code, stderr)`` of ``softgl ARGS`` (or of the Python file ``args[0]`` when it
    ends in .py) signalled with ``signum`` once its first temporary file is written."""
    argv = list(map(str, args)) if str(args[0]).endswith(".py") else ["-m", *map(str, args)]
    p = subprocess.run([sys.executable, "-c", WRAPPER.format(signum=int(signum)), *argv], capture_output=True,
                       text=True, timeout=600, env=env, cwd=cwd, preexec_fn=default_signals)
    return p.returncode, p.stderr


def temporaries(folder):
    return sorted(str(p) for p in Path(folder).rglob(".*tmp*"))


def snapshot(folder):
    return {p.name: p.read_bytes() for p in sorted(Path(folder).iterdir())}
