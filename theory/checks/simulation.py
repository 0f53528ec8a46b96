"""Checks of the simulation section: its parameters, [HJK eq. 19], the fitted exponents of the
text and the captions of Figs. 2 and 3."""

from __future__ import annotations

import sympy as sp

from theory import model as M
from theory.checks.comparison import dims, fmt, formula, same
from theory.checks.registry import check, verdict
from theory.derivation import Derivation
from theory.exponents import exponent as _exp
from theory.exponents import lattice_dispersion_exponents, paper_exponents
from theory.linearization import force_constant
from theory.request import NumericRequest, PaperFit
from theory.simulation import FIG3_P, IMPULSE_SCAN, fit_request, half_unit, scenes, z_score
from theory.units import (
    grain_density,
    gravity,
    implied_modulus,
    impulse_strength,
    time_unit_readings,
)
from theory.verdict import Z_AGREE, decide

p, n = M.p, M.n
# "<<" of [HJK eq. 4] read as: strain at most a tenth of the static overlap
WEAK_RATIO = sp.Rational(1, 10)
OBS_ALL = ("A_max", "v_max", "T_max", "N_lead")
FITS = ("text:fit-displacement", "text:fit-grain-velocity", "text:fit-period",
        "text:fit-wavelength")


@check("text:chain-length")
def _chain_length(c, claims):
    units = claims["text:units-g"].asserted
    grain = claims["text:grain"].asserted
    dens = grain_density(units, grain)
    eta_val = claims["text:elastic-constant"].asserted["eta"].subs(p, M.HERTZ_P)
    N = c.asserted["N"]
    d_N = sp.N((N / eta_val) ** (1 / M.HERTZ_P), 4)  # m = g = 1 in program units
    # long-wave speed a sqrt(mu_N/m) at the bottom (text after [HJK eq. 5]), m = g = 1
    mu_N = force_constant(N).subs({M.p: M.HERTZ_P, M.m: 1, M.g: 1, M.eta: eta_val})
    speed = sp.N(grain["diameter"] * sp.sqrt(mu_N) * units["length_m"] / units["time_s"], 3)
    size_mm = sp.N(dens["diameter_m"] * 1000, 3)
    d_um = sp.N(d_N * units["length_m"] * 1e6, 3)
    strain = sp.N(d_N / grain["diameter"], 3)
    return verdict(c, "not-checkable", f"a parameter: {N} grains of {size_mm} mm "
                   f"= {sp.N(N * dens['diameter_m'], 3)} m; bottom overlap (p=3/2) {d_N} program "
                   f"units = {d_um} µm, strain {strain}; sound speed there {speed} m/s",
                   rules=("unit conversion",))


@check("text:units-g")
def _units_g(c, claims):
    readings = time_unit_readings(c.asserted)
    matched = [r for r in readings if r["rounds"]]
    gr = gravity(c.asserted)
    lo, hi = gr["normal_g_range"]
    local = not matched and lo <= gr["g_implied_SI"] <= hi
    unit = formula("sqrt(L/g)", sp.sqrt(sp.Symbol("L") / M.g))
    ev = "; ".join(f"g = {float(r['g_SI']):g} m/s^2: {unit} = {float(r['time_s']):.6e} s "
                   f"{'rounds' if r['rounds'] else 'does not round'} to the printed "
                   f"{float(c.asserted['time_s']):.4e} s (g = {sp.N(r['g_program'], 7)} in "
                   "these units)" for r in readings)
    where = (f"the normal gravity at latitude {gr['latitude_deg']} deg" if gr["latitude_deg"]
             else "no sea-level normal gravity")
    ev += (f"; g = 1 exactly for {sp.N(gr['g_implied_SI'], 6)} m/s^2, {where} (GRS80; Seoul "
           f"37.57 N: {gr['normal_g_seoul']})")
    d = Derivation("time unit for g = 1")
    for r in readings:
        d.add("unit conversion", ["text:units-g"], sp.Eq(sp.Symbol("t_0"), sp.N(r["time_s"], 7)),
              f"{unit} for g = {sp.N(r['g_SI'], 6)} m/s^2")
    return verdict(c, decide(bool(matched), corrected=local), ev,
                   None if matched or not local else
                   f"g = 1 holds for local g = {sp.N(gr['g_implied_SI'], 5)} m/s^2 only",
                   ("unit conversion",), derivation=d)


@check("text:grain")
def _grain(c, claims):
    dens = grain_density(claims["text:units-g"].asserted, c.asserted)
    ok = dens["density_if_diameter"] <= dens["densest_solid"]
    radius_ok = dens["density_if_radius"] <= dens["densest_solid"]
    return verdict(c, decide(ok, corrected=radius_ok), f"a 1 mm sphere of 2.36e-5 kg has "
                   f"density {dens['density_if_diameter']} kg/m^3 (densest solid, osmium: "
                   f"{dens['densest_solid']}); with 100 as the radius "
                   f"{dens['density_if_radius']} kg/m^3",
                   None if ok else "physical only if 100 is the radius (2 mm grains); the "
                   "diameter does not enter eq. 1 (Delta_0 cancels in the overlaps)",
                   ("unit conversion",))


@check("text:elastic-constant")
def _elastic(c, claims):
    mod = implied_modulus(claims["text:units-g"].asserted, claims["text:grain"].asserted,
                          c.asserted["eta"])
    ok = same(c.asserted["eta"].subs(p, M.HERTZ_P), sp.Rational(5, 2) * c.asserted["b"])
    return verdict(c, "not-checkable" if ok else "fails", f"a parameter; at p=3/2 eta = "
                   f"{mod['eta_SI']} N m^(-3/2), i.e. E/(1-nu^2) = {mod['E_plane_if_diameter']} Pa "
                   f"for d = 1 mm ({mod['E_plane_if_radius']} Pa if R = 1 mm; Johnson eq. "
                   f"4.22); steel {mod['typical']['steel']}, glass {mod['typical']['glass']} Pa: "
                   "a soft material", rules=("unit conversion",))


@check("eq19")
def _eq19(c, claims):
    F = sp.Function("F")
    j = sp.Symbol("j", integer=True, nonnegative=True)
    # rest of grain j in eq. 1: F(j) - F(j-1) = m g (F: force eta delta^p of contact j), free top
    load = sp.rsolve(F(j) - F(j - 1) - M.m * M.g, F(j), {F(0): 0}).subs(j, n)
    ok = same(c.asserted["lhs"], load) and same(c.asserted["rhs"], M.contact_force(M.delta_n))
    grain_ok = same(c.asserted["contact_above_grain"] - 1, n)
    d = Derivation.single("static overlap", "equilibrium", ["eq1"], M.static_overlap(n),
                          "delta_n at rest")
    return verdict(c, decide(ok and grain_ok), f"eq. 1 at rest with a free top: eta delta_n^p = "
                   f"{fmt(load)} for contact n (below grain n, above grain {fmt(n + 1)})",
                   rules=("equilibrium", "solve a linear system"),
                   dims=dims(c.asserted["lhs"], c.asserted["rhs"]), derivation=d)


@check("text:weak-impulse")
def _weak(c, claims):
    eta_val = claims["text:elastic-constant"].asserted["eta"]
    beta = _exp("grain_velocity").subs(p, M.HERTZ_P)
    imp = impulse_strength(c.asserted["v_i"], eta_val, beta, WEAK_RATIO)
    weak = imp["ratio_top"] <= WEAK_RATIO
    decays = imp["decay_exponent"] < 0
    units = claims["text:units-g"].asserted
    v_si = sp.N(c.asserted["v_i"] * units["length_m"] / units["time_s"], 3)
    outcome = decide(weak) if weak else ("regime-limited" if decays else "fails")
    strain = formula("v/sqrt(p n g delta_n)", sp.Symbol("v") / sp.sqrt(
        p * M.n * M.g * sp.Symbol("delta_n")))
    return verdict(c, outcome, f"strain/overlap {strain} at the top contact "
                   f"(p=3/2): {imp['ratio_top']} {'<=' if weak else '>'} {WEAK_RATIO}; it falls "
                   f"as n^({imp['decay_exponent']}) below {WEAK_RATIO} for n > "
                   f"{imp['depth_below_threshold']}; v_i = {v_si} m/s",
                   None if weak else "eq. 4 holds only deeper than grain ~"
                   f"{sp.ceiling(imp['depth_below_threshold'])}; the top of the chain is "
                   "strongly nonlinear",
                   ("unit conversion", "power counting"))


@check(*FITS)
def _fit(c, claims):
    a = c.asserted
    theory, z = z_score(a["observable"], a["value"], a["err"], a["p"])
    digits = int(-sp.floor(sp.log(a["err"], 10)))  # as quoted: the error's last decimal
    return verdict(c, "needs-numerics", f"theory at p=3/2: {fmt(theory)} = "
                   f"{sp.N(theory, 4)}, paper's fit {float(a['value']):.{digits}f}±"
                   f"{float(a['err']):.{digits}f}: z (paper's fit vs formula, paper's error) = "
                   f"{sp.N(z, 3)}; the simulated chain must reproduce the fit",
                   rules=("statistics",),
                   request=fit_request(a, claims["text:chain-length"].asserted["N"]))


@check("text:fit-agreement")
def _agreement(c, claims):
    zs = {}
    for cid in FITS:
        a = claims[cid].asserted
        zs[a["observable"]] = z_score(a["observable"], a["value"], a["err"], c.asserted["p"])[1]
    worst = max(abs(z) for z in zs.values())
    chi2 = sum(z**2 for z in zs.values())
    return verdict(c, decide(worst <= Z_AGREE), "the paper's own fits at its chain length, "
        "z = (fit - formula)/(paper's error): " + ", ".join(
        f"{k} {sp.N(z, 3)}" for k, z in zs.items()) + f"; chi^2 = {sp.N(chi2, 3)} for 4; "
        f"|z| <= {Z_AGREE}", rules=("statistics",))


@check("text:fig2-caption")
def _fig2(c, claims):
    text = {claims[cid].asserted["observable"]: claims[cid].asserted["value"]
            for cid in ("text:fit-displacement", "text:fit-grain-velocity")}
    tol = {"A_max": half_unit("-0.0835"), "v_max": half_unit("-0.250")}
    ok = all(abs(c.asserted[k] - text[k]) <= tol[k] for k in tol)
    return verdict(c, decide(ok), "caption slopes vs the fitted exponents of the text, to the "
                   "caption's rounding", rules=("compare",))


def _names_differ(q) -> list[str]:
    """Exponents where the lattice-dispersion set differs from the paper's at p = q."""
    lat, pap = lattice_dispersion_exponents(), paper_exponents()
    return [k for k in pap if lat[k].subs(p, q) - pap[k].subs(p, q) != 0]


def _fig3(c, claims, p_values, kind):
    lat, pap = lattice_dispersion_exponents(), paper_exponents()
    diffs = {float(q): {o: float(lat[o].subs(p, q) - pap[o].subs(p, q))
                        for o in ("displacement", "grain_velocity")} for q in p_values}
    req = NumericRequest(kind, tuple(c.asserted["observables"]), scenes(claims, p_values),
                         theory="paper", alternative="lattice-dispersion")
    differ = sorted({name for q in p_values for name in _names_differ(q)})
    names = ", ".join(n.replace("_", " ") for n in differ)
    gap = ("the lattice-dispersion exponents equal the paper's at every one of these p"
           if not differ else f"lattice dispersion differs from the paper in the {names} "
           "exponents at some of these p; lattice-dispersion minus paper grain-velocity "
           "exponent: " + ", ".join(f"p={q:g}: {d['grain_velocity']:+.3f}"
                                    for q, d in diffs.items())
           + "; displacement: "
           + ", ".join(f"{d['displacement']:+.3f}" for d in diffs.values()))
    return verdict(c, "needs-numerics", gap
                   + "; decided by simulated sweeps over p",
                   rules=("compare",), request=req)


@check("text:fig3-fit")
def _fig3_fit(c, claims):
    ps = [q for q in FIG3_P if q <= c.asserted["p_max"]]
    return _fig3(c, claims, ps, "agreement-up-to")


@check("text:fig3-deviation")
def _fig3_dev(c, claims):
    ps = [q for q in FIG3_P if q > c.asserted["p_min"]]
    return _fig3(c, claims, ps, "deviation-at-large-p")


@check("text:fig3-cause")
def _fig3_cause(c, claims):
    """Nonlinearity as the cause: only a run at an impulse weak enough to be linear can tell."""
    ps = [q for q in FIG3_P if q > c.asserted["p_min"]]
    req = NumericRequest("cause-is-nonlinearity", tuple(c.asserted["observables"]),
                         scenes(claims, ps), theory="paper", cause=c.asserted["cause"])
    return verdict(c, "needs-numerics", "a deviation caused by nonlinearity must vanish as "
                   "v_i -> 0, where eq. 1 is linear to first order; decided by simulating the "
                   "same p at a weak impulse", rules=("compare",), request=req)


def _smallest_fit(claims) -> PaperFit:
    """The paper's fitted exponent with the smallest quoted error (the finest it claims)."""
    a = min((claims[cid].asserted for cid in FITS), key=lambda a: a["err"])
    theory, _ = z_score(a["observable"], a["value"], a["err"], a["p"])
    return PaperFit(float(a["value"]), float(a["err"]), float(theory),
                    a["observable"])


@check("text:gear")
def _gear(c, claims):
    """Gear's predictor-corrector for x'' = f (Allen & Tildesley 1987, sect. 3.2.2): "order"
    q keeps x and its first q derivatives, q + 1 values."""
    q = c.asserted["order"]
    req = NumericRequest("integrator-error", ("v_max",), scenes(claims, (M.HERTZ_P,)),
                         paper_fit=_smallest_fit(claims))
    return verdict(c, "needs-numerics", f"order {q} in Allen & Tildesley's sense: the "
                   f"position and its first {q} derivatives, {q + 1} values; for second-order "
                   "equations their corrector coefficients (app. E) are 1/6, 5/6, 1, 1/3 at 4 "
                   "values, granaudit's integrator 'gear'; the work-precision study says how "
                   "far its error moves the exponents", rules=("compare",), request=req)


@check("text:impulse-regime")
def _impulse_regime(c, claims):
    req = NumericRequest("impulse-regime", tuple(OBS_ALL), scenes(claims, (c.asserted["p"],)),
                         impulses=tuple(float(v) for v in IMPULSE_SCAN))
    inside = min(IMPULSE_SCAN) <= c.asserted["v_i"] <= max(IMPULSE_SCAN)
    return verdict(c, "needs-numerics", f"decided by an impulse scan at p = "
                   f"{sp.nsimplify(c.asserted['p'])}: v_i = "
                   + ", ".join(f"{float(v):g}" for v in IMPULSE_SCAN)
                   + f" (the paper's v_i = {float(c.asserted['v_i']):g} "
                   f"{'inside' if inside else 'outside'} the scan)", rules=("compare",),
                   request=req)


@check("text:fig1-correspondence")
def _fig1(c, claims):
    """A_max is the leading velocity pulse integrated over its duration: A ~ v T."""
    relation = sp.Eq(sp.Symbol("e_A"), sp.Symbol("e_v") + sp.Symbol("e_T"))
    d = Derivation.single("leading pulse", "integrate", ["text:fig1-correspondence"], relation,
                          "u(t) is the integral of v: the leading displacement peak is the "
                          "leading velocity pulse times its duration")
    req = NumericRequest("leading-signal", ("A_max", "v_max", "T_max"),
                         scenes(claims, (c.asserted["p"],)))
    return verdict(c, "needs-numerics", "the displacement is the time integral of the "
                   "velocity, so the leading displacement peak belongs to the leading velocity "
                   "pulse when A_max ~ v_max T_max along the chain; decided by the fitted "
                   "exponents", rules=("integrate",), request=req, derivation=d)
