"""The simulation's program units in SI and what they imply (text before [HJK eq. 19]).

Unit conversion with sympy.physics.units; exact rationals from the paper's decimal strings.
Sources of the reference numbers are named where they are used.
"""

from __future__ import annotations

import sympy as sp
from sympy.physics import units as U

from theory import model as M
from theory.linearization import force_constant

R = sp.Rational

# International Gravity Formula 1980 (GRS80; H. Moritz, Bull. Geodesique 54, 395 (1980)):
# normal gravity at sea level, g(phi) = 9.780327 (1 + 0.0053024 sin^2 phi - 0.0000058 sin^2 2phi)
GRS80 = (R("9.780327"), R("0.0053024"), R("0.0000058"))
# the g a physicist of 1999 would type: the round 9.8 and 9.81 m/s^2 of textbooks, and the
# standard gravity 9.80665 m/s^2 (3rd CGPM, 1901); readings of the paper's units, not answers
ROUND_G = (R("9.8"), R("9.81"), R("9.80665"))
TIME_DIGITS = 5  # significant digits of the printed time unit, 1.0102e-3 s
SEOUL_LATITUDE_DEG = R("37.57")  # Seoul, where the paper was written (Seoul National University)
# densest solid at room conditions: osmium, 22.59 g/cm^3 (CRC Handbook of Chemistry and Physics)
DENSEST_SOLID = R(22590)
# typical E/(1-nu^2) in Pa: steel E = 200 GPa, nu = 0.29; soda-lime glass E = 70 GPa, nu = 0.22
TYPICAL_PLANE_MODULUS = {"steel": R(200 * 10**9) / (1 - R("0.29") ** 2),
                         "glass": R(70 * 10**9) / (1 - R("0.22") ** 2)}


def program_units(asserted: dict) -> dict:
    """Length, mass and time units as sympy Quantities expressions (SI)."""
    return {"length": asserted["length_m"] * U.meter, "mass": asserted["mass_kg"] * U.kilogram,
            "time": asserted["time_s"] * U.second}


def to_program(quantity, unit) -> sp.Expr:
    """A SI quantity expressed as a number of program ``unit`` (unit conversion)."""
    ratio = U.convert_to(quantity / unit, [U.meter, U.kilogram, U.second])
    if ratio.free_symbols or ratio.atoms(U.Quantity):
        raise ValueError(f"{quantity} and {unit} have different dimensions")
    return sp.nsimplify(ratio, rational=True) if ratio.is_Float else ratio


def gravity(asserted: dict) -> dict:
    """g in program units (standard gravity), and the g for which the units give exactly 1."""
    u = program_units(asserted)
    acc_unit = u["length"] / u["time"] ** 2
    g_prog = to_program(U.acceleration_due_to_gravity, acc_unit)
    implied = U.convert_to(acc_unit, U.meter / U.second**2) / (U.meter / U.second**2)
    # the time unit is quoted to 5 digits (1.0102e-3 s): half a unit of the last digit,
    # relative, doubled because g scales as 1/t^2
    rounding = 2 * R("0.00005e-3") / asserted["time_s"]
    phi = sp.Symbol("phi")
    g0, c1, c2 = GRS80
    normal = g0 * (1 + c1 * sp.sin(phi) ** 2 - c2 * sp.sin(2 * phi) ** 2)
    seoul = normal.subs(phi, SEOUL_LATITUDE_DEG * sp.pi / 180)
    lo, hi = sp.N(normal.subs(phi, 0), 6), sp.N(normal.subs(phi, sp.pi / 2), 6)
    # a latitude only where some sea-level normal gravity equals the implied g
    latitude = (sp.N(sp.nsolve(normal - implied, phi, 0.6) * 180 / sp.pi, 4)
                if lo <= implied <= hi else None)
    return {"g_program": g_prog, "g_implied_SI": implied, "relative_rounding": rounding,
            "latitude_deg": latitude, "normal_g_seoul": sp.N(seoul, 6),
            "normal_g_range": (lo, hi)}


def time_unit_readings(asserted: dict) -> list[dict]:
    """For each g of ``ROUND_G``: the time unit sqrt(L/g) that makes g = 1, whether it rounds
    to the printed time unit (half a unit of its last digit), and g in the printed units."""
    digits = asserted["time_s"]
    half = R(1, 2) * 10 ** (sp.floor(sp.log(digits, 10)) + 1 - TIME_DIGITS)
    out = []
    for g_si in ROUND_G:
        t = sp.sqrt(asserted["length_m"] / g_si)
        out.append({"g_SI": g_si, "time_s": t, "rounds": bool(abs(t - digits) <= half),
                    "g_program": g_si * digits**2 / asserted["length_m"],
                    "half_unit_s": half})
    return out


def grain_density(asserted_units: dict, asserted_grain: dict) -> dict:
    """Density of a sphere of the program mass and size, read as diameter and as radius."""
    u = program_units(asserted_units)
    size = asserted_grain["diameter"] * u["length"]
    mass = asserted_grain["mass"] * u["mass"]
    kgm3 = U.kilogram / U.meter**3
    as_diameter = U.convert_to(mass / (sp.pi * size**3 / 6), kgm3) / kgm3
    as_radius = U.convert_to(mass / (4 * sp.pi * size**3 / 3), kgm3) / kgm3
    return {"diameter_m": U.convert_to(size, U.meter) / U.meter,
            "density_if_diameter": sp.N(as_diameter, 5), "density_if_radius": sp.N(as_radius, 5),
            "densest_solid": DENSEST_SOLID}


def hertz_plane_modulus() -> sp.Expr:
    """``E/(1-nu^2)`` from the Hertz coefficient eta of two equal spheres of radius R.

    Johnson, Contact Mechanics (1985) eq. 4.22: F = (4/3) E* sqrt(R*) delta^(3/2) with
    1/R* = 2/R and 1/E* = 2 (1-nu^2)/E; solved for E/(1-nu^2) = 3 eta / sqrt(2 R).
    """
    Rr, Ep = sp.symbols("R Eprime", positive=True)  # Eprime = E/(1-nu^2)
    coefficient = sp.Rational(4, 3) * (Ep / 2) * sp.sqrt(Rr / 2)
    return sp.solve(sp.Eq(coefficient, M.eta), Ep)[0], Rr


def implied_modulus(asserted_units: dict, asserted_grain: dict, eta_value: sp.Expr) -> dict:
    """Plane-strain modulus implied by eta at p = 3/2, with R = diameter/2 and R = diameter."""
    u = program_units(asserted_units)
    force_unit = u["mass"] * u["length"] / u["time"] ** 2
    eta_si = eta_value.subs(M.p, M.HERTZ_P) * force_unit / u["length"] ** M.HERTZ_P
    eta_si = U.convert_to(eta_si, [U.newton, U.meter]) / (U.newton / U.meter ** M.HERTZ_P)
    formula, Rr = hertz_plane_modulus()
    size = U.convert_to(asserted_grain["diameter"] * u["length"], U.meter) / U.meter
    return {"eta_SI": sp.N(eta_si, 5),
            "E_plane_if_diameter": sp.N(formula.subs({M.eta: eta_si, Rr: size / 2}), 4),
            "E_plane_if_radius": sp.N(formula.subs({M.eta: eta_si, Rr: size}), 4),
            "typical": {k: sp.N(v, 3) for k, v in TYPICAL_PLANE_MODULUS.items()}}


def strain_ratio() -> sp.Expr:
    """Bond strain over static overlap at contact n for grain velocity v: v sqrt(m/mu_n)/delta_n.

    A linear wave of grain velocity v carries the strain v / c with c = sqrt(mu_n/m) grains per
    unit time; the small-oscillation condition [HJK eq. 4] asks for this ratio to be << 1.
    """
    vel = sp.Symbol("v", positive=True)
    ratio = vel * sp.sqrt(M.m / force_constant(M.n)) / M.static_overlap(M.n)
    return sp.simplify(sp.powsimp(sp.expand_power_base(ratio, force=True), force=True)), vel


def impulse_strength(v_i: sp.Expr, eta_value: sp.Expr, grain_velocity_exponent: sp.Expr,
                     threshold: sp.Expr) -> dict:
    """Strain ratio of the impulse at the top contact (program units, p = 3/2, m = g = 1) and the
    depth below which it falls under ``threshold``, with the grain velocity decaying as
    ``n^grain_velocity_exponent`` from ``v_i``."""
    ratio, vel = strain_ratio()
    at = {M.m: 1, M.g: 1, M.eta: eta_value, vel: v_i * M.n**grain_velocity_exponent}
    r_n = sp.powsimp(ratio.subs(at).subs(M.p, M.HERTZ_P), force=True)
    r_1 = sp.N(r_n.subs(M.n, 1), 6)
    decay = sp.simplify(sp.expand_log(sp.log(r_n).diff(M.n) * M.n, force=True))
    depth = sp.N((threshold / r_1) ** (1 / decay), 4) if r_1 > threshold else sp.S(1)
    return {"ratio_top": r_1, "decay_exponent": decay, "depth_below_threshold": depth,
            "v_i_SI_note": "v_i in program units of length/time"}
