"""verification/measure/lammps_check.py and ``granaudit lammps`` against Debian's LAMMPS (lmp).

CI installs the lammps package (.ci/run); without lmp these tests fail with the install
hint rather than pass unseen.  Each of LAMMPS's known traps has a test that shows it on a
tiny deck and shows that the generated deck avoids it.
"""

import json
import os
import pathlib
import re
import shutil
import subprocess
import sys

import numpy as np
import pytest

import numerics.lammps_deck as lammps_deck
from numerics.lammps_deck import INPUT_FILE, make_deck, write_deck
from numerics.scene import Scene
from verification.measure import lammps_check
from verification.measure.lammps_check import INSTALL_HINT, cross_check, mpi_command, run_lammps

SMALL = Scene(p=1.5, v_i=0.1, N=200, record=(2, 10, 50, 150))


@pytest.fixture(scope="module")
def lmp():
    path = shutil.which("lmp")
    if path is None:
        pytest.fail(INSTALL_HINT)
    return path


def thermo_first_row(folder) -> dict:
    """Step 0 of the thermo table in folder/log.lammps, by column name."""
    lines = pathlib.Path(folder, "log.lammps").read_text().splitlines()
    head = next(i for i, ln in enumerate(lines) if ln.split()[:1] == ["Step"])
    return dict(zip(lines[head].split(), map(float, lines[head + 1].split()), strict=True))


def edited_deck(tmp_path, scene, *edits, run="run 0"):
    """The generated deck with lines removed (edits: prefixes) and the run replaced."""
    folder = str(tmp_path)
    write_deck(make_deck(scene), folder)
    path = os.path.join(folder, INPUT_FILE)
    lines = [ln for ln in pathlib.Path(path).read_text().splitlines()
             if not any(ln.startswith(e) for e in edits) and not ln.startswith("run ")]
    with open(path, "w") as fh:
        fh.write("\n".join(lines + [run]) + "\n")
    return folder


def test_cross_check_agrees_within_its_stated_tolerance(lmp, tmp_path):
    doc = cross_check(SMALL, str(tmp_path), exe=lmp)
    assert doc["ok"], doc["rows"]
    assert [r["grain"] for r in doc["rows"]] == list(SMALL.record)
    assert re.match(r"\d+ \w+ \d{4}", doc["lammps_version"])
    for key in ("v_max_granaudit", "v_max_lammps", "t_v_max_granaudit", "t_v_max_lammps",
                "rel_diff"):
        assert all(np.isfinite(r[key]) for r in doc["rows"])
    assert set(doc["wall_s"]) == {"lammps", "lammps_loop", "granaudit"}
    assert 0 < doc["wall_s"]["lammps_loop"] < doc["wall_s"]["lammps"]


def test_cross_check_catches_a_stiffness_error_of_a_tenth_of_a_percent(lmp, tmp_path,
                                                                       monkeypatch):
    true_kn = lammps_deck.hertz_kn
    monkeypatch.setattr(lammps_deck, "hertz_kn", lambda s: 1.001 * true_kn(s))
    doc = cross_check(SMALL, str(tmp_path), exe=lmp)
    assert not doc["ok"]
    # the placement no longer balances the stiffer contacts, and the pulse runs faster
    assert doc["max_rel_diff"] > doc["tolerance"]["v_max_rel"]
    assert doc["max_abs_t_diff"] > doc["tolerance"]["t_v_max_abs"]


def test_table_style_for_p_2_agrees(lmp, tmp_path):
    doc = cross_check(Scene(p=2.0, v_i=0.1, N=120, record=(2, 20, 100)), str(tmp_path), exe=lmp)
    assert doc["deck"]["pair_style"] == "table"
    assert doc["deck"]["table"]["error_rel"] <= lammps_deck.TABLE_FORCE_ERROR
    assert doc["ok"], doc["rows"]


def test_trap_granular_styles_report_no_pair_energy(lmp, tmp_path):
    scene = Scene(p=1.5, N=3, v_i=0.0)
    folder = edited_deck(tmp_path, scene)
    run_lammps(folder, lmp)
    overlaps = lammps_deck.static_overlap(scene)
    elastic = float(np.sum(scene.eta * overlaps ** (scene.p + 1) / (scene.p + 1)))
    assert elastic > 0 and thermo_first_row(folder)["PotEng"] == 0.0  # pe is not the energy


def test_trap_thermo_is_normalized_by_atom_count_without_norm_no(lmp, tmp_path):
    scene = Scene(p=1.5, N=4, v_i=0.1)
    kinetic = 0.5 * scene.m * scene.v_i**2
    ours = edited_deck(tmp_path / "norm_no", scene)
    run_lammps(ours, lmp)
    # 1e-7: thermo prints 8 significant digits
    assert thermo_first_row(ours)["KinEng"] == pytest.approx(kinetic, rel=1e-7)
    default = edited_deck(tmp_path / "default", scene, "thermo_modify")
    run_lammps(default, lmp)
    atoms = scene.N + 1
    assert thermo_first_row(default)["KinEng"] == pytest.approx(kinetic / atoms, rel=1e-7)


def test_trap_per_atom_references_need_the_atom_map(lmp, tmp_path):
    scene = Scene(p=1.5, N=4, v_i=0.1)
    probe = 'variable top equal vz[1]\nrun 0\nprint "VZ1 ${top}"'
    with_map = edited_deck(tmp_path / "map", scene, run=probe)
    run_lammps(with_map, lmp)
    assert "VZ1 -0.1" in pathlib.Path(with_map, "log.lammps").read_text()
    without = edited_deck(tmp_path / "nomap", scene, "atom_modify", run=probe)
    with pytest.raises(lammps_check.LammpsFailed, match="without atom map"):
        run_lammps(without, lmp)


def test_trap_mpi_as_root_needs_its_flag(monkeypatch):
    monkeypatch.setattr(shutil, "which", lambda name: f"/usr/bin/{name}")
    monkeypatch.setattr(lammps_check, "_open_mpi", lambda mpirun: True)
    monkeypatch.setattr(os, "geteuid", lambda: 0)
    assert "--allow-run-as-root" in mpi_command(2, "lmp")
    monkeypatch.setattr(os, "geteuid", lambda: 1000)
    assert "--allow-run-as-root" not in mpi_command(2, "lmp")
    assert mpi_command(1, "lmp") == ["lmp"]  # serial lmp needs no mpirun and no flag
    monkeypatch.setattr(lammps_check, "_open_mpi", lambda mpirun: False)
    monkeypatch.setattr(os, "geteuid", lambda: 0)
    assert mpi_command(2, "lmp") == ["/usr/bin/mpirun", "-np", "2", "lmp"]  # MPICH: no flags


def test_installed_mpirun_is_open_mpi_as_debians_lammps_links():
    mpirun = shutil.which("mpirun")
    if mpirun is None:
        pytest.fail("mpirun not found: install openmpi-bin (Debian's lammps links Open MPI)")
    assert lammps_check._open_mpi(mpirun)


def test_two_mpi_ranks_give_the_serial_peaks(lmp, tmp_path):
    if shutil.which("mpirun") is None:
        pytest.fail("mpirun not found: install openmpi-bin (Debian's lammps links Open MPI)")
    one = cross_check(SMALL, str(tmp_path / "one"), exe=lmp, ranks=1)
    two = cross_check(SMALL, str(tmp_path / "two"), exe=lmp, ranks=2)
    v1 = np.array([r["v_max_lammps"] for r in one["rows"]])
    v2 = np.array([r["v_max_lammps"] for r in two["rows"]])
    # a domain split reorders the force sums of two grains only: roundoff, far below 1e-9
    assert np.allclose(v2, v1, rtol=1e-9, atol=0)


def test_cli_json_contract_and_bad_out(lmp, tmp_path):
    proc = subprocess.run([sys.executable, "-m", "granaudit", "lammps", "--N", "60", "--record",
                           "2,30", "--out", str(tmp_path / "deck"), "--run", "--json"],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(proc.stdout)
    for key in ("lammps_version", "deck", "rows", "tolerance", "wall_s"):
        assert key in doc
    assert set(doc["rows"][0]) >= {"grain", "v_max_granaudit", "v_max_lammps",
                                   "t_v_max_granaudit", "t_v_max_lammps", "rel_diff"}
    bad = subprocess.run([sys.executable, "-m", "granaudit", "lammps", "--N", "20", "--out",
                          "/proc/x/deck"], capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1
    missing = subprocess.run([sys.executable, "-m", "granaudit", "lammps", "--N", "20", "--out",
                              str(tmp_path / "m"), "--run", "--lmp", "no-such-lmp"],
                             capture_output=True, text=True, timeout=120)
    assert missing.returncode == 2 and "apt-get install lammps" in missing.stderr


def test_provenance_reports_the_check_or_why_not(lmp):
    doc = lammps_check.provenance(exe=lmp)
    assert doc["available"] and doc["ok"] and "files" not in doc["deck"]
    absent = lammps_check.provenance(exe="no-such-lmp")
    assert absent == {"available": False, "reason": INSTALL_HINT}


def test_the_reports_provenance_carries_the_cross_check():
    """verification/report_jobs.lammps_job: the small Hertzian chain in both engines, within
    the stated tolerances, or the reason it could not run (never silent)."""
    from verification.collect.report_jobs import lammps_job
    from verification.measure.lammps_check import provenance

    doc = lammps_job()
    assert doc["available"] and doc["ok"], doc
    assert doc["scene"] == {"p": 1.5, "v_i": 0.1, "N": 200}
    assert doc["max_rel_diff"] <= doc["tolerance"]["v_max_rel"]
    missing = provenance(exe="/nonexistent/lmp")
    assert missing["available"] is False and missing["reason"]
