"""``softgl run PROGRAM.py [ARGS]``: an unmodified PyOpenGL program, run on softgl.

The program runs as ``python PROGRAM.py ARGS`` would run it: ``sys.argv`` is
``[PROGRAM.py, ARGS...]``, ``__name__`` is ``"__main__"``, its folder is first on
``sys.path``, and its exit code is the command's (``sys.exit(n)``: n; an uncaught exception:
its traceback on stderr and 1). Its ``OpenGL`` imports are answered by softgl
(:mod:`softgl.pyopengl`). Its GLUT window opens in the ``softgl view`` page, or, offscreen,
runs a given number of frames with scripted input and writes each frame shown as
``frame0000.png``, ... (:mod:`softgl.glut_window`, ``SOFTGL_GLUT_*``).
"""
import json
import os
import runpy
import sys
import traceback
from pathlib import Path

from . import install, uninstall


# the names softgl run's messages give the GLUT settings it makes from its options
RUN_SETTING_NAMES = {"program": "softgl run", "SOFTGL_GLUT_FRAMES": "--frames", "SOFTGL_GLUT_EVENTS": "--events",
                     "SOFTGL_GLUT_OUT": "--out", "SOFTGL_GLUT_FORCE": "--force"}


def events_setting(text, frames=1):
    """``--events``: a JSON list, or ``@FILE`` / a ``.json`` file holding one, as the JSON text
    SOFTGL_GLUT_EVENTS takes; each event checked, and its frame one of the ``frames`` shown.
    Raises ValueError saying what is wrong."""
    from ..glut_window import event_error
    if text.startswith("@") or (text.endswith(".json") and not text.lstrip().startswith("[")):
        path = Path(text[1:] if text.startswith("@") else text)
        try:
            text = path.read_text()
        except OSError as e:
            raise ValueError(f"--events: cannot read {path}: {e.strerror or e}") from None
    try:
        events = json.loads(text)
    except ValueError as e:
        raise ValueError(f"--events is not JSON ({e}); it is a list such as "
                         '\'[{"frame": 2, "key": "w"}, {"frame": 5, "special": 100}]\' or @events.json') from None
    if not isinstance(events, list) or not all(isinstance(e, dict) for e in events):
        raise ValueError('--events must be a JSON list of objects, such as [{"frame": 2, "key": "w"}]')
    for e in events:
        error = event_error(e)
        if error:
            raise ValueError(f"--events: {error}; got {json.dumps(e)}")
        if e.get("frame", 0) >= frames:
            raise ValueError(f"--events: an event at frame {e['frame']} never happens: --frames {frames} "
                             f"shows frames 0 to {frames - 1}")
    return json.dumps(events)


def glut_environment(offscreen, frames=None, out=None, events=None, force=False, port=None, browser=True):
    """The SOFTGL_GLUT_* (and SOFTGL_VIEW_*) settings that make softgl.glut run the window so."""
    env = {"SOFTGL_GLUT": "offscreen" if offscreen else "view"}
    if offscreen:
        env["SOFTGL_GLUT_FRAMES"] = str(frames if frames is not None else 1)
        env["SOFTGL_GLUT_EVENTS"] = events if events is not None else "[]"
        env["SOFTGL_GLUT_FORCE"] = "1" if force else "0"
        if out is not None:
            env["SOFTGL_GLUT_OUT"] = str(out)
    else:
        if port is not None:
            env["SOFTGL_VIEW_PORT"] = str(port)
        env["SOFTGL_VIEW_BROWSER"] = "1" if browser else "0"
    return env


def check_program(program):
    """The program's path; a ValueError says why it cannot run (missing, a folder)."""
    path = Path(program)
    if not path.exists():
        raise ValueError(f"no program {program}: the file does not exist")
    if path.is_dir():
        raise ValueError(f"{program} is a folder; softgl run takes a Python file")
    return path


def run_program(program, args=(), env=None):
    """Run ``program`` (a path) with ``args`` under softgl; returns its exit code.

    ``env`` (a dict) is set in ``os.environ`` for the run and restored after it, as are
    ``sys.argv``, ``sys.path`` and the ``OpenGL`` import finder.
    """
    path = check_program(program)
    saved_env = {k: os.environ.get(k) for k in (env or {})}
    saved_argv, saved_path = sys.argv[:], sys.path[:]
    os.environ.update(env or {})
    sys.argv = [str(program), *args]
    sys.path.insert(0, str(path.resolve().parent))
    install()
    try:
        runpy.run_path(str(path), run_name="__main__")
        return 0
    except SystemExit as e:
        return exit_code(e.code)
    except KeyboardInterrupt:
        return 130
    except BaseException:                            # the program's own error: Python's report
        exc_type, exc, tb = sys.exc_info()
        traceback.print_exception(exc_type, exc, _program_frames(tb, path))
        return 1
    finally:
        sys.stdout.flush()
        uninstall()
        sys.argv, sys.path[:] = saved_argv, saved_path
        for k, v in saved_env.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def exit_code(code):
    """``sys.exit(code)``'s exit status, as Python's: None 0, an int itself, else printed and 1."""
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    print(code, file=sys.stderr)
    return 1


def _program_frames(tb, path):
    """The traceback from the program's first frame on (not runpy's and this module's)."""
    start = tb
    while start is not None and start.tb_frame.f_code.co_filename != str(path):
        start = start.tb_next
    return start or tb
