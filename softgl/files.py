"""Writing files whole or not at all, and never leaving a temporary behind.

Every file softgl writes (the commands' outputs, :meth:`RenderResult.save`, the gallery,
offscreen GLUT frames, ``softgl bench --json``) goes to a temporary file beside it,
``.NAME.tmpPID-N.EXT`` (the same folder, so the rename stays on one file system, and the
same extension, so the writer picks the same format), which is then renamed into place
with :func:`os.replace`: a reader sees the old file or the new one, never half of one.
Files that belong together (a gallery's pictures and page, a GLUT run's frames) are
written as one :class:`Batch` and renamed only once every one is written.

A failed write removes its temporary. A signal does too while
:func:`removing_temporaries_on_signals` is in force (the ``softgl`` commands and offscreen
GLUT): SIGTERM, SIGINT and SIGHUP remove every temporary of this process and end it with
exit code 128 + the signal's number, after one line on stderr. A signal the process
ignores (``nohup``'s SIGHUP) stays ignored.
"""
import contextlib
import itertools
import os
import signal
import sys
import threading
from pathlib import Path

SIGNALS = ("SIGTERM", "SIGINT", "SIGHUP")

_pending = set()            # temporaries that exist, or are about to
_lock = threading.Lock()
_numbers = itertools.count(1)


def temporary_path(path):
    """A fresh temporary path beside ``path``: ``DIR/.NAME.tmpPID-N.EXT``."""
    path = Path(path)
    return path.with_name(f".{path.name}.tmp{os.getpid()}-{next(_numbers)}{path.suffix}")


def _remove(tmp):
    try:
        os.unlink(tmp)
    except FileNotFoundError:
        pass
    with _lock:
        _pending.discard(tmp)


def remove_temporaries():
    """Remove every temporary this process has not yet renamed into place."""
    with _lock:
        pending = list(_pending)
    for tmp in pending:
        try:
            os.unlink(tmp)
        except OSError:
            pass


class Batch:
    """Files written together: :meth:`write` writes each to a temporary, :meth:`commit`
    renames them all into place. Leaving the ``with`` block without committing (an error,
    an interrupt) removes the temporaries, so the folder keeps what it held before.

    Examples
    --------
    >>> with Batch() as batch:                                   # doctest: +SKIP
    ...     batch.write("a.png", lambda tmp: image.save(tmp))
    ...     batch.write("index.html", lambda tmp: Path(tmp).write_text(page))
    ...     batch.commit()
    """

    def __init__(self):
        self._staged = []         # (temporary, path)

    def write(self, path, write):
        """Call ``write(tmp)`` to write what belongs at ``path`` into the temporary ``tmp``
        (a :class:`~pathlib.Path` with ``path``'s extension); returns ``path``."""
        path = Path(path)
        tmp = temporary_path(path)
        with _lock:
            _pending.add(tmp)
        self._staged.append((tmp, path))
        write(tmp)
        if not tmp.exists():
            raise OSError(f"writing {path}: nothing was written")
        return path

    def commit(self):
        """Rename every temporary into place; returns the paths, in the order written."""
        paths = []
        for tmp, path in self._staged:
            os.replace(tmp, path)
            with _lock:
                _pending.discard(tmp)
            paths.append(path)
        self._staged = []
        return paths

    def discard(self):
        """Remove the temporaries not yet committed."""
        for tmp, _ in self._staged:
            _remove(tmp)
        self._staged = []

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.discard()


def write_file(path, write):
    """Write one file whole or not at all: ``write(tmp)`` writes a temporary beside ``path``
    (same extension), renamed onto ``path`` when it returns. Returns ``path`` (a Path)."""
    with Batch() as batch:
        batch.write(path, write)
        return batch.commit()[0]


def refuse_existing(paths, overwrite, hint):
    """Raise :class:`FileExistsError` naming the first of ``paths`` that exists, followed by
    ``hint`` (what to do), unless ``overwrite``."""
    if overwrite:
        return
    existing = [Path(p) for p in paths if os.path.lexists(p)]
    if existing:
        more = f" (and {len(existing) - 1} more)" if len(existing) > 1 else ""
        raise FileExistsError(f"{existing[0]} exists{more}; {hint}")


@contextlib.contextmanager
def removing_temporaries_on_signals(label):
    """While in force, SIGTERM, SIGINT and SIGHUP remove this process's temporaries, print
    ``LABEL: interrupted by SIGTERM; no partial file left`` on stderr and end the process
    with exit code 128 + the signal's number. Only the main thread can install signal
    handlers; elsewhere this does nothing (the ``with`` blocks still remove their own
    temporaries on an exception)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = _install(label)
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler if handler is not None else signal.SIG_DFL)


def _install(label):
    """Handlers for :data:`SIGNALS` that remove this process's temporaries and end it (a line
    on stderr unless ``label`` is None); returns the handlers they replace."""
    def on_signal(signum, frame):
        remove_temporaries()
        if label is not None:
            try:
                sys.stdout.flush()
                sys.stderr.write(f"{label}: interrupted by {signal.Signals(signum).name}; no partial file left\n")
                sys.stderr.flush()
            except (OSError, ValueError):
                pass
        os._exit(128 + signum)

    previous = {}
    for name in SIGNALS:
        sig = getattr(signal, name, None)
        if sig is not None and signal.getsignal(sig) is not signal.SIG_IGN:
            previous[sig] = signal.signal(sig, on_signal)
    return previous


def remove_temporaries_on_signals_quietly():
    """For the rest of this process (a worker of ``softgl batch``, in its main thread): the
    signals remove its temporaries and end it without a word (its parent reports)."""
    if threading.current_thread() is threading.main_thread():
        _install(None)
