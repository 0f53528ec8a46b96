"""store/atomic_file.py: whole files or none, never a temporary file left behind."""

import numpy as np
import pytest

from store.atomic_file import copy_file, write_file, write_text


def test_text_is_written_and_replaces_the_old_file(tmp_path):
    path = tmp_path / "sub" / "a.json"  # the folder is created
    write_text(path, "old")
    write_text(path, "new ü")
    assert path.read_text(encoding="utf-8") == "new ü"
    assert [p.name for p in path.parent.iterdir()] == ["a.json"]


def test_a_failing_writer_leaves_the_old_file_and_no_temporary(tmp_path):
    path = tmp_path / "a.txt"
    write_text(path, "old")

    def half(tmp):
        tmp.write_text("half")
        raise KeyboardInterrupt  # Ctrl-C in the middle of writing

    with pytest.raises(KeyboardInterrupt):
        write_file(path, half)
    assert path.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]


def test_the_temporary_keeps_the_suffix_so_numpy_writes_that_very_file(tmp_path):
    path = tmp_path / "run.npz"
    write_file(path, lambda tmp: np.savez(tmp, x=np.arange(3)))  # savez adds .npz if absent
    assert np.array_equal(np.load(path)["x"], np.arange(3))
    assert [p.name for p in tmp_path.iterdir()] == ["run.npz"]


def test_copy(tmp_path):
    src = write_text(tmp_path / "src.txt", "payload")
    copy_file(src, tmp_path / "out" / "dst.txt")
    assert (tmp_path / "out" / "dst.txt").read_text() == "payload"
