"""`granaudit simulate`: the JSON contract, the .npz, and exit code 2 on bad input."""

import json
import subprocess
import sys

import numpy as np
import pytest

from granaudit.cli import main


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "granaudit", *args], capture_output=True,
                          text=True, timeout=300)


def test_json_has_the_contract_fields(tmp_path, capsys):
    out = tmp_path / "run.npz"
    assert main(["simulate", "--N", "200", "--record", "1,10,100", "--out", str(out),
                 "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    for key in ("scene", "plan", "integrator", "dt", "steps", "wall_s", "ns_per_contact_step",
                "energy_drift_rel", "peaks"):
        assert key in doc
    assert [p["grain"] for p in doc["peaks"]] == [1, 10, 100]
    assert set(doc["peaks"][1]) == {"grain", "u_max", "t_u_max", "v_max", "t_v_max"}
    data = np.load(out)
    assert data["u"].shape == (len(data["t"]), 3) and data["snapshot_u"].shape[1] == 200


@pytest.mark.parametrize("args", [
    ["--p", "nan"], ["--p", "-1"], ["--N", "1"], ["--N", "abc"], ["--dt", "-0.1"],
    ["--integrator", "euler"], ["--vi", "inf"], ["--record", "0,3"], ["--record", "a,b"],
    ["--out", "x.txt"],
])
def test_bad_input_is_one_line_and_exit_code_2(args):
    proc = run_cli("simulate", "--N", "20", *args)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1, proc.stderr


def test_g_zero_is_the_horizontal_chain_with_the_usual_peaks(capsys):
    assert main(["simulate", "--g", "0", "--N", "200", "--record", "50,100", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["scene"]["g"] == 0.0 and "absolute-overlap" in doc["plan"]["reasons"][0]
    assert [p["grain"] for p in doc["peaks"]] == [50, 100]
    v50, v100 = (p["v_max"] for p in doc["peaks"])
    assert abs(v100 / v50 - 1) < 1e-4  # a solitary wave: the same peak at both grains


@pytest.mark.parametrize("args", [["--g", "-1"], ["--g", "nan"], ["--g", "0", "--vi", "-0.1"],
                                  ["--g", "0", "--p", "0.7"], ["--g", "x"]])
def test_bad_gravity_is_one_line_and_exit_code_2(args):
    proc = run_cli("simulate", "--N", "20", *args)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
