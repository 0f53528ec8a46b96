"""The leading pulse in the report (report/pulse.py): the collapse figure with its CSV and the
prefactor table, from a synthetic Bundle.pulse (verification/collect/pulse_data.py's shape)."""

import csv
from types import SimpleNamespace

import pytest

from report import pulse as P

X = [-2.0, -1.0, 0.0, 1.0]


def curve(h, bump):
    return {"h": h, "u": [1.0 + bump] * 4, "v": [0.5 + bump] * 4, "epsilon": bump}


def trend(scale):
    rows = [{"h": h, "epsilon": e, "rel_diff": {"A_max": scale * e, "v_max": 2 * scale * e,
                                                "shape_ratio": scale * e / 3},
             "rel_diff_corrected": {"A_max": -e * e, "v_max": e * e, "shape_ratio": 0.0}}
            for h, e in ((1e8, 1e-2), (1e12, 1e-3))]
    return {"rows": rows, "kappa": {"A_max": scale, "v_max": 2 * scale, "shape_ratio": scale / 3},
            "q": dict.fromkeys(("A_max", "v_max", "shape_ratio"), 1.0),
            "h_target": dict.fromkeys(("A_max", "v_max", "shape_ratio"), 1e9)}


@pytest.fixture
def pulse():
    rows = [{"p": p, "C_A": 0.05, "C_v": 0.9, "X_A": -0.1, "X_v": -0.27, "shape_ratio": 1.84,
             "trend": trend(0.05 * p)} for p in (1.0, 1.5)]
    collapse = [{"p": p, "x": X, "closed_u": [1.0] * 4, "closed_v": [0.5] * 4,
                 "depths": [curve(1e4, 0.1), curve(1e8, 0.01)]} for p in (1.5, 2.5)]
    return {"rows": rows, "target": 1e-3, "depths": [1e8, 1e12], "bessel": [],
            "collapse": collapse, "derivation": {"steps": []}, "formulas": {}}


def test_collapse_figure_and_its_csv(tmp_path, pulse):
    fig = P.collapse(pulse, tmp_path)
    assert (tmp_path / fig.pdf).stat().st_size > 0 and (tmp_path / fig.png).stat().st_size > 0
    rows = list(csv.DictReader((tmp_path / fig.csv).read_text().splitlines()))
    # two p, u and v, two depths and the closed form, four x each
    assert len(rows) == 2 * 2 * 3 * 4
    assert {r["h"] for r in rows} == {"10000.0", "100000000.0", "closed"}


def test_table_rows_and_csv_come_from_the_bundle(tmp_path, pulse):
    rows = P.table_rows(pulse)
    assert [r["p"] for r in rows] == [1.0, 1.5]
    assert rows[1]["kappa"]["v_max"] == pytest.approx(0.15)
    assert rows[0]["rel"][-1]["corrected"] == {"A_max": -1e-6, "v_max": 1e-6, "shape_ratio": 0.0}
    assert {k: v for k, v in rows[0]["rel"][-1].items() if k != "corrected"} == {
        "h": 1e12, "epsilon": 1e-3, "A_max": 5e-5, "v_max": 1e-4,
        "shape_ratio": pytest.approx(5e-5 / 3)}
    (path,) = P.write_tables(SimpleNamespace(pulse=pulse), tmp_path)
    table = list(csv.DictReader((tmp_path / path).read_text().splitlines()))
    assert len(table) == 4 and table[0]["C_A"] == "0.05"
    assert P.write_tables(SimpleNamespace(pulse=None), tmp_path) == []
