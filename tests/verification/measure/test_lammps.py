"""verification/measure/lammps_check.py, verification/measure/lammps_inprocess.py and
``granaudit lammps`` against LAMMPS: PyPI's (the test extra's lammps[mpi]: the module in this
process, and the venv's lmp under the venv's MPICH mpirun), or an lmp on PATH (Debian's) where
that is the one installed.

Without LAMMPS these tests fail with the install hint rather than pass unseen.  Each of
LAMMPS's known traps has a test that shows it on a tiny deck and shows that the generated
deck avoids it.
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
from verification.measure import lammps_check, lammps_inprocess
from verification.measure.lammps_check import (
    INSTALL_HINT,
    cross_check,
    find_lmp,
    find_mpirun,
    lammps_info,
    mpi_command,
    run_lammps,
)

SMALL = Scene(p=1.5, v_i=0.1, N=200, record=(2, 10, 50, 150))


@pytest.fixture(scope="module")
def lmp():
    """The lmp executable cross_check runs for several ranks: the venv's (beside
    sys.executable: ``.venv/bin/python -m pytest`` leaves .venv/bin off PATH), else PATH's."""
    try:
        return find_lmp()
    except lammps_check.LammpsMissing:
        pytest.fail(INSTALL_HINT)


@pytest.fixture(scope="module")
def module():
    """PyPI's lammps module, loaded (the in-process engine)."""
    found = lammps_inprocess.load()
    if found is None:
        pytest.fail(INSTALL_HINT)
    return found


def mpirun_of(lmp: str) -> str:
    mpirun = find_mpirun(lmp)
    if mpirun is None:
        pytest.fail("mpirun not found beside lmp or on PATH: pip install mpich (PyPI's lmp), "
                    "or openmpi-bin (Debian's)")
    return mpirun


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


def test_the_mpirun_found_is_the_mpi_lmp_links(lmp):
    """Debian's lmp links Open MPI (/usr/bin/mpirun), PyPI's MPICH (the venv's mpirun)."""
    mpirun = mpirun_of(lmp)
    built = lammps_info(lmp)["mpi"] or ""
    assert ("Open MPI" in built) == lammps_check._open_mpi(mpirun), (built, mpirun)
    if "MPICH" in built:
        out = subprocess.run([mpirun, "--version"], capture_output=True, text=True, timeout=60)
        assert "HYDRA" in out.stdout  # MPICH's process manager
        assert mpi_command(2, lmp)[:3] == [mpirun, "-np", "2"]  # MPICH: root or not, no flag


def test_find_lmp_prefers_the_venvs_lmp_then_path(tmp_path, monkeypatch):
    venv_lmp = tmp_path / "bin" / "lmp"
    venv_lmp.parent.mkdir()
    venv_lmp.write_text("#!/bin/sh\n")
    venv_lmp.chmod(0o755)
    monkeypatch.setattr(sys, "executable", str(tmp_path / "bin" / "python"))
    assert find_lmp() == str(venv_lmp)
    assert find_lmp("sh") == shutil.which("sh")  # a named executable wins
    venv_lmp.unlink()
    monkeypatch.setattr(shutil, "which", lambda name: f"/usr/bin/{name}")
    assert find_lmp() == "/usr/bin/lmp"  # Debian's, where it is the one installed


def test_two_mpi_ranks_give_the_serial_peaks(lmp, tmp_path):
    mpirun_of(lmp)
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
    for key in ("lammps_version", "deck", "rows", "tolerance", "wall_s", "engine", "build"):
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
    assert doc["engine"] == "executable" and doc["path"] == lmp
    absent = lammps_check.provenance(exe="no-such-lmp")
    assert absent == {"available": False, "reason": INSTALL_HINT}


def test_the_reports_provenance_carries_the_cross_check():
    """verification/report_jobs.lammps_job: the small Hertzian chain in both engines, within
    the stated tolerances, or the reason it could not run (never silent)."""
    from verification.collect.report_jobs import lammps_job
    from verification.measure.lammps_check import provenance

    doc = lammps_job()
    assert doc["available"] and doc["ok"], doc
    assert doc["engine"] in ("python-module", "executable") and doc["lammps_version"]
    assert doc["scene"] == {"p": 1.5, "v_i": 0.1, "N": 200}
    assert doc["max_rel_diff"] <= doc["tolerance"]["v_max_rel"]
    missing = provenance(exe="/nonexistent/lmp")
    assert missing["available"] is False and missing["reason"]


def test_in_process_frames_are_the_dumps_to_the_last_bit(module, lmp, tmp_path):
    """The module run in chunks of the sampling interval reads what the dump writes."""
    deck = make_deck(SMALL)
    folder = str(tmp_path)
    write_deck(deck, folder)
    run_lammps(folder, lmp)
    dumped = lammps_check.read_dump(os.path.join(folder, lammps_deck.DUMP_FILE), deck)
    frames = lammps_inprocess.run(deck, folder)
    inproc = lammps_check.series(deck, frames.steps, frames.zvf)
    if frames.info["lammps_version"] != lammps_info(lmp)["lammps_version"]:
        pytest.fail(f"{lmp} is not the module's LAMMPS: compare like with like")
    assert np.array_equal(inproc.t, dumped.t)
    for name in ("u", "v", "a"):  # the same binary, the same operations: bit for bit
        assert np.array_equal(getattr(inproc, name), getattr(dumped, name)), name
    assert 0 < frames.loop_s < frames.wall_s


def test_the_default_engine_is_pypis_lammps_in_this_process(module, tmp_path):
    doc = cross_check(SMALL, str(tmp_path))
    assert doc["ok"], doc["rows"]
    assert doc["engine"] == "python-module" and doc["path"] == os.path.dirname(module.__file__)
    assert re.match(r"\d+ \w+ \d{4}", doc["lammps_version"])
    assert doc["build"].startswith("PyPI lammps ") and "GRANULAR" in doc["packages"]
    assert doc["has_mpi"] and doc["mpi"].startswith("MPICH")
    assert not (tmp_path / lammps_deck.DUMP_FILE).exists()  # arrays, no dump to parse
    assert 0 < doc["wall_s"]["lammps_loop"] < doc["wall_s"]["lammps"]


def test_in_process_errors_carry_lammps_error_line(module, tmp_path):
    scene = Scene(p=2.0, v_i=0.1, N=10)
    deck = make_deck(scene)
    write_deck(deck, str(tmp_path))
    (tmp_path / lammps_deck.TABLE_FILE).unlink()
    with pytest.raises(lammps_check.LammpsFailed, match=r"ERROR.*(open|file)"):
        lammps_inprocess.run(deck, str(tmp_path))


def test_two_ranks_of_the_venvs_mpich_give_the_in_process_peaks(module, lmp, tmp_path):
    mpirun_of(lmp)
    one = cross_check(SMALL, str(tmp_path / "one"))
    two = cross_check(SMALL, str(tmp_path / "two"), ranks=2)
    assert one["engine"] == "python-module" and two["engine"] == "executable"
    assert two["mpirun"] == find_mpirun(two["path"]) and two["ok"]
    v1 = np.array([r["v_max_lammps"] for r in one["rows"]])
    v2 = np.array([r["v_max_lammps"] for r in two["rows"]])
    # a domain split reorders the force sums of two grains only: roundoff, far below 1e-9
    assert np.allclose(v2, v1, rtol=1e-9, atol=0)


def test_without_mpichs_library_the_module_gives_way_to_lmp(module):
    """lammps without its mpi extra cannot load liblammps.so (no libmpi.so.12): load() says
    None and the cross-check runs the lmp executable instead of failing in the module."""
    code = ("from verification.measure import lammps_check, lammps_inprocess as m\n"
            "m._preload_mpi = lambda: None\n"
            "print(m.load(), lammps_check.engine())")
    env = {k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=env, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["None", find_lmp()]
