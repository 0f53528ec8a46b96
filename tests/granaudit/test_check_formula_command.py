"""`granaudit check-formula`: depths (asymptotic, paper, N), the leading minus, --known, and
the exit codes (0 agrees, 1 disagrees naming the worst p, 2 bad input)."""

import json

import pytest

from granaudit.cli import main
from theory.exponents import OBSERVABLE_EXPONENTS, SETS
from verification.decide.formula import parse_formula

N = "400"  # the smallest chain with eight one-decade windows (a second per study)


@pytest.fixture(scope="module")
def cache(tmp_path_factory):
    return str(tmp_path_factory.mktemp("cache"))


def check(capsys, *argv):
    code = main(["check-formula", *argv])
    return code, capsys.readouterr()


@pytest.mark.parametrize("argv", [
    ["-(1-1/p)/4", "--observable", "A_max"],
    ["--observable", "A_max", "-(1-1/p)/4"],
    ["--observable", "A_max", "--", "-(1-1/p)/4"],
])
def test_a_formula_starting_with_minus_is_the_formula(argv, capsys, cache):
    code, out = check(capsys, "--p", "1.5", "--N", N, "--cache-dir", cache, "--json", *argv)
    doc = json.loads(out.out)
    assert code == (0 if doc["verdict"] == "agrees" else 1)
    assert parse_formula(doc["formula"]) == parse_formula("-(1-1/p)/4")


def test_asymptotic_json_shows_the_deepest_running_exponent(capsys, cache):
    code, out = check(capsys, "-(p-1)/(4*p)", "--observable", "v_max", "--p", "1.5,2",
                      "--N", N, "--cache-dir", cache, "--json")
    doc = json.loads(out.out)
    assert (doc["depth"], doc["mode"], doc["N"]) == ("asymptotic", "asymptotic", int(N))
    assert doc["v_i"] == 1e-3 and "h -> infinity" in doc["what"]
    assert [pt["p"] for pt in doc["points"]] == [1.5, 2.0]
    for pt in doc["points"]:
        assert set(pt) >= {"measured", "err", "candidate", "z", "method", "deepest"}
        assert set(pt["deepest"]) == {"h", "exponent", "err"} and pt["deepest"]["h"] > 10
    assert code == (0 if doc["verdict"] == "agrees" else 1)


def test_table_names_the_depth_and_a_disagreement_names_the_worst_p(capsys, cache):
    code, out = check(capsys, "5", "--observable", "T_max", "--p", "1.5,2", "--N", N,
                      "--cache-dir", cache)
    assert code == 1
    assert "disagrees: worst p = " in out.out and "deepest h" in out.out
    assert "as h -> infinity" in out.out


def test_depth_integer_fits_at_that_chain(capsys, cache):
    code, out = check(capsys, "5", "--observable", "A_max", "--p", "1.5", "--depth", "300",
                      "--cache-dir", cache, "--json")
    doc = json.loads(out.out)
    assert code == 1 and (doc["mode"], doc["N"], doc["v_i"]) == ("fit", 300, 0.1)
    assert doc["points"][0]["deepest"] is None and "fit over" in doc["what"]


def test_known_ranks_every_formula_per_observable_and_depth(capsys, cache, tmp_path):
    mine = tmp_path / "formulas.txt"
    mine.write_text("# a user's candidates\nquarter A_max -1/4\n\nflat N_lead 0  # none\n")
    code, out = check(capsys, "--known", "--formulas", str(mine), "--p", "1.5,2",
                      "--depth", f"asymptotic,{300}", "--N", N, "--cache-dir", cache, "--json")
    assert code == 0
    doc = json.loads(out.out)
    assert [d["depth"] for d in doc["depths"]] == ["asymptotic", "300"]
    assert set(doc["ranking"]) == set(OBSERVABLE_EXPONENTS)
    for obs, entries in doc["ranking"].items():
        names = {e["name"] for e in entries}
        assert names >= set(SETS)
        assert ("quarter" in names) == (obs == "A_max") and ("flat" in names) == (obs == "N_lead")
        ranked = [e["depths"]["asymptotic"]["abs_z"] for e in entries]
        assert ranked == sorted(ranked)
        for e in entries:
            assert set(e["depths"]) == {"asymptotic", "300"}
            assert set(e["depths"]["300"]) == {"worst_p", "z", "abs_z", "verdict"}


@pytest.mark.parametrize("argv", [
    ["1/p", "--observable", "A_max", "--depth", "deep"],
    ["1/p", "--observable", "A_max", "--depth", "paper", "--N", "8000"],
    ["1/p", "--observable", "A_max", "--N", "100"],
    ["1/p", "--observable", "A_max", "--bogus"],
    ["1/p", "-p/4", "--observable", "A_max"],
    ["--observable", "A_max"],
    ["1/p"],
    ["1/p", "--known"],
    ["1/p", "--observable", "A_max", "--formulas", "x.txt"],
    ["--known", "--formulas", "/nonexistent/formulas.txt"],
    ["sqrt(p-2)", "--observable", "A_max", "--p", "1.5", "--N", N],
])
def test_bad_input_exits_2_with_one_line(argv, capsys, cache):
    try:
        code, out = check(capsys, *argv, "--cache-dir", cache)
    except SystemExit as exc:  # argparse's own errors (cli._Parser: one line, status 2)
        code, out = exc.code, capsys.readouterr()
    assert code == 2
    assert len(out.err.strip().splitlines()) == 1 and "Traceback" not in out.err


def test_a_bad_line_in_the_formulas_file_is_named(capsys, cache, tmp_path):
    mine = tmp_path / "formulas.txt"
    mine.write_text("ok A_max -1/4\nbroken B_max 1/p\n")
    code, out = check(capsys, "--known", "--formulas", str(mine), "--cache-dir", cache)
    assert code == 2 and f"{mine}:2" in out.err
