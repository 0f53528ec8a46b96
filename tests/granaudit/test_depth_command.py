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


def test_auto_gives_the_deep_study_validated_on_the_time_domain(capsys, tmp_path):
    argv = ["depth", "--p", "1.5", "--vi", "1e-6", "--N", "400", "--h-max", "1e4",
            "--cache-dir", str(tmp_path), "--json"]
    assert main(argv) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["method"] == "deep" and doc["h_max"] == 1e4 and doc["scene"]["v_i"] == 0.0
    assert set(doc["peaks"]) == set(OBSERVABLES)
    assert all(r["h"] >= 10 and r["value"] > 0 for r in doc["peaks"]["v_max"])
    v = doc["validation"]
    assert v["v_i"] == 1e-6 and v["N"] == 400 and v["h_checked"][0] >= 10
    # at v_i = 1e-6 the chain is linear to ~1e-6 and the time domain's step error is ~1e-6
    # (README: 6e-7 and 1.2e-6 at N = 8000): a propagator off by more than 1e-4 fails here
    assert max(v["max_rel_diff"].values()) < 1e-4, v
    # with the time domain extrapolated to dt -> 0 what is left is the impulse's mark, ~v_i
    assert max(v["max_rel_diff_dt0"].values()) < 1e-5, v["max_rel_diff_dt0"]
    assert set(v["mark"]) == {"A_max", "v_max"}
    assert len(v["mark"]["v_max"]["h"]) == len(v["mark"]["v_max"]["value"]) > 0


@pytest.mark.parametrize("argv, words", [
    (["depth", "--method", "time", "--h-max", "1e9"], "--h-max is the deep"),
    (["depth", "--method", "deep", "--h-max", "10"], "below"),
    (["depth", "--method", "deep", "--h-max", "1e16"], "double precision"),
])
def test_deep_bad_depth_exits_2(argv, words, capsys, tmp_path):
    assert main([*argv, "--cache-dir", str(tmp_path)]) == 2
    assert words in capsys.readouterr().err
