"""The exponents module and its one numeric bridge."""

import math

import numpy as np
import pytest
import sympy as sp

from theory import model as M
from theory.exponents import (
    NAMES,
    OBSERVABLE_EXPONENTS,
    exponent,
    lambdify_exponent,
    lattice_dispersion_exponents,
    numeric,
    paper_exponents,
)


def test_all_names_are_expressions_in_p():
    table = paper_exponents()
    assert set(table) == set(NAMES)
    assert all(e.free_symbols <= {M.p} for e in table.values())


def test_hertz_values():
    f = {name: numeric(name) for name in NAMES}
    assert math.isclose(f["grain_velocity"](1.5), -0.25, abs_tol=1e-15)  # exact rational -1/4
    assert math.isclose(f["wavelength"](7.0), 1 / 3, abs_tol=1e-15)
    assert math.isclose(numeric("A_max")(1.5), -1 / 12, abs_tol=1e-15)


def test_observable_mapping():
    assert OBSERVABLE_EXPONENTS == {"A_max": "displacement", "v_max": "grain_velocity",
                                    "T_max": "period", "N_lead": "wavelength"}
    assert exponent("T_max") == paper_exponents()["period"]


def test_numpy_bridge_on_piecewise():
    f = numeric("period", "lattice-dispersion", modules="numpy")
    out = f(np.array([1.0, 1.5, 4.0]))
    assert np.allclose(out, [1 / 3, 1 / 6, 0.0], rtol=0, atol=1e-15)  # exact rationals


def test_bad_input():
    with pytest.raises(ValueError):
        exponent("speed")
    with pytest.raises(ValueError):
        lambdify_exponent(M.p + M.h)
    assert isinstance(lattice_dispersion_exponents()["period"], sp.Piecewise)


def test_theory_never_imports_numpy():
    from pathlib import Path

    theory = Path(__file__).resolve().parents[2] / "theory"
    offenders = [f.name for f in theory.glob("*.py")
                 if "import numpy" in f.read_text() or "from numpy" in f.read_text()]
    assert not offenders
