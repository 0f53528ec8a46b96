"""`granaudit depth`: the JSON contract, the cache, exit codes."""

import json

import pytest

from granaudit.cli import main

OBSERVABLES = ("A_max", "v_max", "T_max", "N_lead")


def test_depth_json_contract_and_cache(capsys, tmp_path):
    argv = ["depth", "--p", "1.5", "--vi", "0.001", "--N", "400", "--cache-dir", str(tmp_path),
            "--json"]
    assert main(argv) == 0
    doc = json.loads(capsys.readouterr().out)
    assert set(doc) >= {"scene", "plan", "wall_s", "local", "asymptotic", "theory", "verdicts"}
    assert set(doc["theory"]) == {"paper", "lattice_dispersion", "leading_pulse"}
    for name in OBSERVABLES:
        assert len(doc["local"][name]) >= 8
        assert set(doc["local"][name][0]) >= {"h", "exponent", "err"}
        assert set(doc["asymptotic"][name]) >= {"exponent", "err", "method"}
        for which in doc["theory"]:
            assert set(doc["verdicts"][name][which]) == {"z", "verdict"}
    assert doc["cached"] is False
    assert main(argv) == 0
    again = json.loads(capsys.readouterr().out)
    assert again["cached"] is True and again["asymptotic"] == doc["asymptotic"]


@pytest.mark.parametrize("argv", [
    ["depth", "--N", "100"], ["depth", "--p", "0.1"], ["depth", "--vi", "nan"],
    ["depth", "--N", "x"],
])
def test_depth_bad_input_exits_2(argv, capsys, tmp_path):
    try:
        code = main([*argv, "--cache-dir", str(tmp_path)])
    except SystemExit as exc:  # argparse's own errors (cli._Parser: one line, status 2)
        code = exc.code
    assert code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "error" in err
