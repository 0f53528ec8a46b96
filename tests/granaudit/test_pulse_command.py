"""`granaudit pulse`: the JSON contract (the issue's keys), exit codes, bad input."""

import json

import pytest

from granaudit.cli import main


def test_pulse_json_contract(capsys):
    assert main(["pulse", "--p", "1.5", "--h", "1e8", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert set(doc) >= {"p", "X_A", "X_v", "C_A", "C_v", "shape_ratio", "deep", "rel_diff",
                        "formulas"}
    assert set(doc["deep"]) >= {"h", "A_max", "v_max", "shape_ratio"}
    assert set(doc["rel_diff"]) == {"A_max", "v_max", "shape_ratio"}
    assert doc["deep"]["h"] == 1e8 and doc["X_A"] == pytest.approx(-0.1, abs=1e-15)


def test_p1_carries_the_bessel_check(capsys):
    assert main(["pulse", "--p", "1", "--h", "1e6", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    check = doc["bessel_check"]
    assert 0 < check["rel_diff"] < check["epsilon"] and check["h"] == 1e6


def test_beyond_p3_the_prefactors_are_null(capsys):
    assert main(["pulse", "--p", "4", "--h", "1e6", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["C_A"] is None and doc["C_v"] is None and doc["applies"] is False


@pytest.mark.parametrize("argv", [
    ["--p", "0.9"], ["--vi", "0"], ["--vi", "-1e-3"], ["--h", "1000"], ["--h", "1e17"],
    ["--p", "nan"], ["--h", "x"],
])
def test_bad_input_one_line_exit_2(argv, capsys):
    try:
        code = main(["pulse", *argv])
    except SystemExit as exc:  # argparse's own errors (cli._Parser: one line, status 2)
        code = exc.code
    assert code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "Traceback" not in err
