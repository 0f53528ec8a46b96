"""Program units in SI (text before [HJK eq. 19])."""

import sympy as sp

from theory.claims import by_id
from theory.units import grain_density, gravity, hertz_plane_modulus, implied_modulus

C = by_id()
UNITS = C["text:units-g"].asserted
GRAIN = C["text:grain"].asserted


def test_program_g():
    g = gravity(UNITS)
    # 9.80665 * (1.0102e-3)^2 / 1e-5, by hand: 1.000772...
    assert abs(float(g["g_program"]) - 9.80665 * 1.0102e-3**2 / 1e-5) < 1e-12
    assert 9.780 < float(g["g_implied_SI"]) < 9.832


def test_density_of_a_one_millimetre_grain():
    d = grain_density(UNITS, GRAIN)
    assert abs(float(d["density_if_diameter"]) - 2.36e-5 / (3.14159265358979 * 1e-9 / 6)) < 1.0


def test_hertz_formula_for_equal_spheres():
    formula, R = hertz_plane_modulus()
    eta = sp.Symbol("eta", positive=True)
    assert sp.simplify(formula - 3 * eta / sp.sqrt(2 * R)) == 0


def test_modulus_order_of_magnitude():
    mod = implied_modulus(UNITS, GRAIN, C["text:elastic-constant"].asserted["eta"])
    assert 1e9 < float(mod["E_plane_if_diameter"]) < 1e11


def test_the_g_of_1999_gives_the_printed_time_unit():
    from theory.units import time_unit_readings

    rounds = {float(r["g_SI"]): r["rounds"] for r in time_unit_readings(UNITS)}
    # sqrt(1e-5/9.8) = 1.0101525e-3 s rounds to 1.0102e-3; 9.80665 gives 1.00981e-3
    assert rounds == {9.8: True, 9.81: False, 9.80665: False}
    other = dict(UNITS, time_s=sp.Rational("1.0098e-3"))
    assert {float(r["g_SI"]) for r in time_unit_readings(other) if r["rounds"]} == {9.80665}
