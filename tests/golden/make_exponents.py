"""Write tests/golden/exponents.json: theory's formulas and measured exponents on a p grid.

    .venv/bin/python tests/golden/make_exponents.py

Regression anchors, not expectations: tests/test_golden.py fails when a formula changes
or a re-simulated exponent leaves the error bar recorded here.
"""

import datetime
import json
import pathlib

from theory.exponents import SETS
from verification.atomic_file import write_text
from verification.cache import code_version
from verification.sweep import sweep

GRID_P = (1.0, 1.5, 2.0, 3.0, 4.5, 6.0)
V_I, N = 0.1, 2000
KEEP = ("exponent", "stat_err", "sys_err", "theory", "z", "verdict")


def main() -> None:
    results = sweep(GRID_P, (V_I,), N)
    doc = {
        "made_by": "python tests/golden/make_exponents.py",
        "made_on": datetime.date.today().isoformat(),
        "code_version": code_version(),
        "formulas": {which: {k: str(v) for k, v in table().items()}
                     for which, table in SETS.items()},
        "grid": [{"p": r["scene"]["p"], "v_i": V_I, "N": N,
                  "observables": {name: {k: o[k] for k in KEEP}
                                  for name, o in r["observables"].items()}}
                 for r in results],
    }
    path = pathlib.Path(__file__).with_name("exponents.json")
    write_text(path, json.dumps(doc, indent=1) + "\n")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
