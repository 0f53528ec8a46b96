"""granaudit/destination.py: every --out is checked before any work (one line, exit 2)."""

import os
import subprocess
import sys

import pytest

from granaudit.destination import writable_file, writable_folder

# /proc refuses new entries even to root: a folder that cannot be created or written
UNWRITABLE = "/proc/granaudit-x"


def test_folder_is_created_and_probed(tmp_path):
    folder = writable_folder(str(tmp_path / "a" / "b"))
    assert folder.is_dir() and list(folder.iterdir()) == []  # the probe leaves nothing
    with pytest.raises(ValueError, match="cannot be created"):
        writable_folder(UNWRITABLE)
    (tmp_path / "f").write_text("")
    with pytest.raises(ValueError, match="must be a folder"):
        writable_folder(str(tmp_path / "f"))


def test_file_needs_an_existing_writable_folder(tmp_path):
    assert writable_file(str(tmp_path / "run.npz")).name == "run.npz"
    assert not (tmp_path / "run.npz").exists()
    with pytest.raises(ValueError, match="does not exist"):
        writable_file(str(tmp_path / "nowhere" / "run.npz"))
    with pytest.raises(ValueError, match="must name a file"):
        writable_file(str(tmp_path))
    with pytest.raises(ValueError, match="cannot be written"):
        writable_file("/proc/run.npz")


@pytest.mark.parametrize("args", [
    ["report", "--quick", "--out", UNWRITABLE],
    ["precision", "--quick", "--out", UNWRITABLE],
    ["simulate", "--N", "20", "--out", UNWRITABLE + "/run.npz"],
    ["lammps", "--N", "20", "--out", UNWRITABLE],
])
def test_unwritable_out_fails_before_any_work_with_one_line(args, tmp_path):
    cache = tmp_path / "cache"
    proc = subprocess.run([sys.executable, "-m", "granaudit", *args], capture_output=True,
                          text=True, timeout=120, env={**os.environ, "GRANAUDIT_CACHE": str(cache)})
    assert proc.returncode == 2, proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1 and "Traceback" not in proc.stderr
    assert "--out" in proc.stderr
    assert not cache.exists()  # before any work: nothing computed, nothing cached
