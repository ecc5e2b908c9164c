"""Every code block of the README runs as written, so the examples cannot rot.

Each ``python`` block runs as a script, and each ``bash`` block under ``bash -e`` (with
``softgl`` meaning this checkout's command line), in a fresh folder laid out as the
checkout is (``softgl/data``, ``examples``), since the README's commands name those
files. Blocks run one after another in the same folder, as a reader going down the page
would run them.

A block is not run only when the line before it says why: ``<!-- not run: REASON -->``
(the set-up commands, which would start this suite again; long benchmarks). A python block
whose first line is ``# pyrender (for comparison, not run)`` shows another library's code.
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent
README = REPO / "README.md"
DATA = REPO / "softgl" / "data"
FENCE = re.compile(r"^```(\w*)\s*$")
NOT_RUN = re.compile(r"^<!-- not run: (.+) -->$")
OTHER_LIBRARY = "# pyrender (for comparison, not run)"


def readme_blocks(text):
    """``[(line, language, code, reason_not_run or None)]`` for every fenced block."""
    blocks, lines, i = [], text.splitlines(), 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        start, language = i, m.group(1)
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        code = "\n".join(lines[i + 1:j]) + "\n"
        before = next((lines[k].strip() for k in range(start - 1, -1, -1) if lines[k].strip()), "")
        reason = NOT_RUN.match(before)
        reason = reason.group(1) if reason else (
            "another library's code" if code.startswith(OTHER_LIBRARY) else None)
        blocks.append((start + 1, language, code, reason))
        i = j + 1
    return blocks


BLOCKS = readme_blocks(README.read_text())
RUNNABLE = [b for b in BLOCKS if b[1] in ("python", "bash") and b[3] is None]


def test_every_block_is_run_or_says_why():
    for line, language, _code, reason in BLOCKS:
        assert language in ("python", "bash", "toml", "json", "text"), \
            f"README.md:{line}: a ```{language} block (use python, bash, toml, json or text)"
        if language in ("python", "bash") and reason is None:
            assert any(b[0] == line for b in RUNNABLE)
    assert len(RUNNABLE) >= 6


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    """A folder laid out as the checkout is for a reader: ``softgl/data`` and ``examples``."""
    work = tmp_path_factory.mktemp("readme")
    shutil.copytree(DATA, work / "softgl" / "data")
    shutil.copytree(REPO / "examples", work / "examples", ignore=shutil.ignore_patterns("__pycache__"))
    return work


@pytest.mark.parametrize("line,language,code", [b[:3] for b in RUNNABLE], ids=[f"line{b[0]}" for b in RUNNABLE])
def test_readme_block_runs(line, language, code, workdir):
    env = dict(os.environ, SOFTGL_GLUT="offscreen", MPLBACKEND="Agg")
    if language == "python":
        script = workdir / f"readme_{line}.py"
        script.write_text(code)
        cmd = [sys.executable, str(script)]
    else:
        prelude = f'softgl() {{ "{sys.executable}" -m softgl.cli "$@"; }}\npython() {{ "{sys.executable}" "$@"; }}\n'
        cmd = ["bash", "-e", "-c", prelude + code]
    p = subprocess.run(cmd, cwd=workdir, env=env, capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, f"README.md:{line}: the {language} block failed (exit {p.returncode})\n" \
                              f"--- stdout\n{p.stdout[-3000:]}\n--- stderr\n{p.stderr[-3000:]}"
