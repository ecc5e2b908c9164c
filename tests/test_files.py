"""softgl.files: every file whole or not at all, no temporary left, and no overwrite when
the caller says so."""
import os

import numpy as np
import pytest

from softgl.files import Batch, refuse_existing, temporary_path, write_file

from .signals import temporaries


def test_write_file_replaces_whole_and_leaves_no_temporary(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("old")
    assert write_file(path, lambda tmp: tmp.write_text("new")) == path
    assert path.read_text() == "new" and os.listdir(tmp_path) == ["a.txt"]


def test_a_failed_write_keeps_the_old_file(tmp_path):
    path = tmp_path / "a.txt"
    path.write_text("old")

    def half(tmp):
        tmp.write_text("ha")
        raise OSError("disk full")
    with pytest.raises(OSError, match="disk full"):
        write_file(path, half)
    assert path.read_text() == "old" and temporaries(tmp_path) == []


def test_a_batch_renames_nothing_until_it_commits(tmp_path):
    (tmp_path / "a.txt").write_text("old")
    with pytest.raises(KeyboardInterrupt):
        with Batch() as batch:
            batch.write(tmp_path / "a.txt", lambda tmp: tmp.write_text("new"))
            batch.write(tmp_path / "b.txt", lambda tmp: tmp.write_text("new"))
            raise KeyboardInterrupt
    assert os.listdir(tmp_path) == ["a.txt"] and (tmp_path / "a.txt").read_text() == "old"
    with Batch() as batch:
        batch.write(tmp_path / "a.txt", lambda tmp: tmp.write_text("new"))
        batch.write(tmp_path / "b.txt", lambda tmp: tmp.write_text("new"))
        assert batch.commit() == [tmp_path / "a.txt", tmp_path / "b.txt"]
    assert sorted(os.listdir(tmp_path)) == ["a.txt", "b.txt"]


def test_temporaries_keep_the_extension_and_are_hidden_beside_the_file(tmp_path):
    a, b = temporary_path(tmp_path / "spin.gif"), temporary_path(tmp_path / "spin.gif")
    assert a != b and a.parent == tmp_path and a.name.startswith(".spin.gif.tmp") and a.suffix == ".gif"


def test_refuse_existing(tmp_path):
    refuse_existing([tmp_path / "none"], False, "hint")
    (tmp_path / "x").write_text("")
    refuse_existing([tmp_path / "x"], True, "hint")
    with pytest.raises(FileExistsError, match="x exists; hint"):
        refuse_existing([tmp_path / "x"], False, "hint")


def test_render_result_save_overwrites_by_default_and_refuses_when_asked(tmp_path):
    import softgl
    from softgl.gallery.models import data_path
    result = softgl.render(softgl.load(data_path("gear.stl")), 16, 12)
    for name in ("x.png", "x.npy"):
        path = tmp_path / name
        path.write_bytes(b"keep")
        with pytest.raises(FileExistsError, match="overwrite=True"):
            result.save(path, "depth", overwrite=False)
        assert path.read_bytes() == b"keep"
        result.save(path, "depth")                           # the library default: replace
        assert path.read_bytes() != b"keep"
    assert np.load(tmp_path / "x.npy").shape == (12, 16) and temporaries(tmp_path) == []
