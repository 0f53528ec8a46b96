"""The leading-pulse laws (theory/leading_pulse.py): derivation identities, and the excited
spectrum's normalization law against the exact modes of the discrete chain."""

import numpy as np
import pytest
import sympy as sp

from numerics.chain import contact_stiffness
from numerics.scene import Scene
from numerics.spectrum import continuum_modes, discrete_modes
from theory import model as M
from theory.derivation import RULES, vanishes
from theory.exponents import SETS
from theory.leading_pulse import correction_exponent, derivation, exponents
from theory.mode_chain import mode_chain


def test_every_step_is_a_named_rule():
    assert derivation().steps and all(s.rule in RULES for s in derivation().steps)


def test_sturm_liouville_weight_is_uniform_mass():
    assert derivation().weight == 1


def test_free_top_mode_is_finite_and_wkb_normalizable():
    d = derivation()
    assert d.top_power == 0  # h^xi J_{-nu}(theta h^gamma) -> constant at the top
    assert d.wkb_power == 0  # w E^2 dh/ds independent of h


def test_excited_spectrum_exponent_is_one_half_minus_nu():
    nu = mode_chain().values["nu"]
    assert vanishes(derivation().top_spectral - (sp.Rational(1, 2) - nu))[0]
    assert vanishes(derivation().spectral["velocity"] - (sp.Rational(1, 2) - nu))[0]


def test_wkb_amplitude_is_the_papers_eq10():
    assert vanishes(derivation().amplitude - mode_chain().mode.amplitude_exponent)[0]


@pytest.mark.parametrize("p, A, v, T, N", [
    (sp.Rational(3, 2), sp.Rational(-1, 10), sp.Rational(-4, 15), sp.Rational(1, 6),
     sp.Rational(1, 3)),
    (2, sp.Rational(-5, 36), sp.Rational(-2, 9), sp.Rational(1, 12), sp.Rational(1, 3)),
    (1, 0, sp.Rational(-1, 3), sp.Rational(1, 3), sp.Rational(1, 3)),  # Airy, flat spectrum
])
def test_laws_at_hand_computed_points(p, A, v, T, N):
    # hand computation of the closed forms in the lead's brief (not the code's output)
    e = {k: sp.simplify(x.subs(M.p, p)) for k, x in exponents().items()}
    assert (e["displacement"], e["grain_velocity"], e["period"], e["wavelength"]) == (A, v, T, N)


def test_laws_are_continuous_at_p_three_and_meet_lattice_dispersion_beyond():
    ours, lattice = exponents(), SETS["lattice-dispersion"]()
    for name in ("displacement", "grain_velocity", "period", "wavelength"):
        below = sp.limit(ours[name].args[0][0], M.p, 3)
        assert below == ours[name].subs(M.p, 3), name
        for p in (sp.Rational(7, 2), 4, 6, 10):
            assert sp.simplify(ours[name].subs(M.p, p) - lattice[name].subs(M.p, p)) == 0


def test_correction_exponents():
    # J's lower limit h^-(3-p)/(2p) against the Airy term h^-2/3; logarithm at p = 3
    assert correction_exponent(1) == sp.Rational(2, 3)
    assert correction_exponent(2) == sp.Rational(1, 4)
    assert correction_exponent(3) == 0
    assert correction_exponent(6) == sp.Rational(1, 4)


# the top's own band edge omega_top = 2 sqrt(mu_1/m) bends the law; below 0.05 omega_top
# the measured deviation is <= 0.005 (p = 1.25 .. 6, N = 16000): 0.01 is twice that
SLOPE_TOL = 0.01


@pytest.mark.parametrize("p", [1.25, 1.5, 2.0, 3.0, 6.0])
def test_modal_weights_at_the_top_scale_as_omega_to_one_minus_two_nu(p):
    scene = Scene(p=p, N=16000)
    w_top = 2 * np.sqrt(contact_stiffness(scene)[0] / scene.m)
    law = float((1 - 2 * mode_chain().values["nu"]).subs(M.p, p))
    for modes in (discrete_modes(scene, 16), continuum_modes(scene, 16)):
        keep = modes.omega < 0.05 * w_top
        keep[:3] = False  # modes 4.. : past the lowest, where h^gamma theta ~ 1 at the wall
        w, top2 = modes.omega[keep], modes.shapes[0, keep] ** 2
        assert len(w) >= 8
        slope = np.polyfit(np.log(w), np.log(top2), 1)[0]
        assert abs(slope - law) < SLOPE_TOL, (p, slope, law)
