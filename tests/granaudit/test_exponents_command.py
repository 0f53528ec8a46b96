"""`granaudit exponents`, `sweep` and `check-formula`: contracts and exit codes."""

import json

import pytest

from granaudit.cli import main


def test_exponents_json_contract(capsys):
    assert main(["exponents", "--N", "300", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert set(doc) >= {"scene", "fit_range", "observables", "wall_s"}
    for name in ("A_max", "v_max", "T_max", "N_lead"):
        assert set(doc["observables"][name]) >= {"exponent", "stat_err", "sys_err", "theory",
                                                  "z", "verdict"}


def test_sweep_json_is_a_list_with_regimes(capsys, tmp_path):
    assert main(["sweep", "--p", "1.5:2:2", "--vi", "0.1", "--N", "300", "--cache-dir",
                 str(tmp_path), "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert [r["scene"]["p"] for r in doc["results"]] == [1.5, 2.0]
    assert "A_max" in doc["regimes"]


def test_check_formula_exit_codes(capsys, tmp_path):
    # --depth 300: fits at N = 300 (what --N 300 meant before the asymptotic default)
    args = ["--observable", "A_max", "--p", "1.5:2:2", "--depth", "300", "--cache-dir",
            str(tmp_path)]
    assert main(["check-formula", "5", *args]) == 1
    assert "worst p" in capsys.readouterr().out
    assert main(["exponents", "--p", "1.5", "--N", "300", "--json"]) == 0
    measured = json.loads(capsys.readouterr().out)["observables"]["A_max"]["exponent"]
    # the measured exponent at p = 1.5 as a constant formula is within budget there
    assert main(["check-formula", repr(measured), *args[:2], "--p", "1.5", *args[4:]]) == 0


@pytest.mark.parametrize("argv", [
    ["check-formula", "__import__('os')", "--observable", "A_max"],
    ["check-formula", "1/p", "--observable", "B_max"],
    ["sweep", "--p", "1:x:3"], ["sweep", "--p", "1:2:0"], ["sweep", "--vi", "nan"],
    ["exponents", "--p", "-2"], ["sweep", "--workers", "0"],
])
def test_bad_input_exits_2(argv, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
