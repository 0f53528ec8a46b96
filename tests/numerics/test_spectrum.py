"""numerics/spectrum.py and granaudit spectrum: discrete [HJK eq. 3] against continuum [eq. 5]."""

import json

import mpmath as mp
import numpy as np
import pytest
import scipy.special as sc
from scipy.optimize import brentq

from granaudit.cli import main
from numerics.chain import contact_stiffness
from numerics.scene import Scene
from numerics.spectrum import (
    LADDER,
    bessel_zeros,
    compare,
    continuum_modes,
    convergence,
    discrete_modes,
    wall_mismatch,
)


def check_rel(actual, desired, rtol, what):
    """Relative check that names the worst points on failure."""
    actual, desired = np.asarray(actual, float), np.asarray(desired, float)
    rel = np.abs(actual - desired) / np.abs(desired)
    if not np.all(rel <= rtol):
        worst = np.argsort(rel)[::-1][:5]
        rows = ", ".join(f"[{i}] {actual[i]!r} vs {desired[i]!r} ({rel[i]:.2e})" for i in worst)
        raise AssertionError(f"{what}: rel err > {rtol:.1e} at {rows}")


def test_harmonic_chain_exact():
    # p = 1: uniform chain, free top, wall: omega_k = 2 w0 sin((2k-1) pi / (2(2N+1)))
    # (standing waves u_n = cos((n - 1/2) q), q = (2k-1) pi / (2N+1)) -- all N modes
    s = Scene(p=1.0, N=300)
    d = discrete_modes(s, 300)
    k = np.arange(1, 301)
    exact = 2 * np.sqrt(s.eta / s.m) * np.sin((2 * k - 1) * np.pi / (2 * (2 * s.N + 1)))
    check_rel(d.omega, exact, 8 * s.N * np.finfo(float).eps, "harmonic omega")  # ~N eps
    shapes = np.cos(np.outer(np.arange(1, 301) - 0.5, (2 * k - 1) * np.pi / (2 * s.N + 1)))
    shapes /= np.linalg.norm(shapes, axis=0)
    assert np.max(np.abs(d.shapes - shapes)) < 1e-11  # eigenvector roundoff ~ eps / gap


def mp_wall_mismatch(lam, mu, dps=40):
    with mp.workdps(dps):
        u, f = mp.mpf(1), mp.mpf(0)
        for m_n in mu:
            f += lam * u
            u -= f / mp.mpf(float(m_n))
        return u


def test_polished_lowest_mode_against_mpmath():
    # 40-digit shooting root of the same discrete chain (p = 3/2, N = 400, m = 1)
    s = Scene(p=1.5, N=400)
    mu = contact_stiffness(s)
    lam0 = discrete_modes(s, 1).omega[0] ** 2
    with mp.workdps(40):
        lam = mp.findroot(lambda x: mp_wall_mismatch(x, mu), mp.mpf(lam0))
        omega = float(mp.sqrt(lam))
    check_rel(discrete_modes(s, 1).omega, [omega], 4 * s.N * np.finfo(float).eps,
              "polished omega_1")  # N eps claimed in Modes.rel_accuracy
    assert discrete_modes(s, 1).rel_accuracy[0] <= 4 * s.N * np.finfo(float).eps


def test_wall_mismatch_vanishes_at_modes():
    s = Scene(p=2.0, N=150)
    lam = discrete_modes(s, 4).omega ** 2
    mu = contact_stiffness(s)
    r = wall_mismatch(lam, mu, s.m)
    slope = np.abs(wall_mismatch(lam * (1 + 1e-8), mu, s.m) - r) / 1e-8
    assert np.all(np.abs(r) / slope < 1e-12)  # root located to < 1e-12 relative in lam


@pytest.mark.parametrize("order", [-0.5, -0.4, -1 / 11, 0.0, 0.3])
def test_bessel_zeros_against_scipy(order):
    zeros = bessel_zeros(order, 6)
    for z in zeros:
        ref = brentq(lambda x: sc.jv(order, x), float(z) - 0.1, float(z) + 0.1, xtol=1e-15)
        assert abs(float(z) - ref) < 1e-13  # brentq in double
    if order == -0.5:  # J_{-1/2} = sqrt(2/(pi x)) cos x: zeros (k - 1/2) pi
        with mp.workdps(30):
            for k, z in enumerate(zeros, 1):
                assert abs(z - (k - mp.mpf(1) / 2) * mp.pi) < mp.mpf(10) ** -28
    if order == 0.0:  # mpmath's own zeros of J_0
        with mp.workdps(30):
            assert abs(zeros[0] - mp.besseljzero(0, 1)) < mp.mpf(10) ** -28


@pytest.mark.parametrize("p", [1.0, 1.5, 3.0])
def test_frequency_order_two(p):
    # wall at H = N + 1/2: the lowest mode's relative error is O(N^-2)
    fit = convergence(p, LADDER)
    assert abs(fit.order - 2) < 0.06  # p = 3 is still pre-asymptotic: 1.97 on this ladder
    e = np.asarray(fit.errors)
    local = np.log2(e[-2] / e[-1])
    assert abs(local - 2) < 0.03  # last doubling: local order approaches 2


@pytest.mark.parametrize("p", [3.0, 10.0])
def test_frequency_error_model(p):
    # err = A N^-2 + B N^-(2+1/p): the singular top (u ~ 1 - c h^(2 gamma)) adds a correction
    # of relative size N^-1/p, which is why the local order creeps up to 2 so slowly at large p
    ladder = np.array(LADDER, float)
    e = np.asarray(convergence(p, LADDER).errors)

    def misfit(q2):
        x = np.stack([ladder**-2, ladder**-q2], 1) / e[:, None]
        c, *_ = np.linalg.lstsq(x, np.ones_like(e), rcond=None)
        return np.max(np.abs(x @ c - 1))

    assert misfit(2 + 1 / p) < 0.005  # 0.3% at p = 3 and 10 (errors known to ~1e-6 rel)
    assert misfit(2 + 1 / p) < 0.5 * misfit(3.0)  # better than a smooth O(N^-3) correction


def test_frequency_order_large_p():
    # p = 100: A and B nearly cancel; the fitted order on the ladder is 2.09, not yet settled
    fit = convergence(100.0, LADDER)
    assert abs(fit.order - 2) < 0.15  # pre-asymptotic, see test_frequency_error_model


@pytest.mark.parametrize("offset", [0.0, 1.0])
def test_other_maps_first_order(offset):
    # grains at h = n (wall at N + 1) or wall at N: an O(1/N) shift of H, first order
    fit = convergence(1.5, LADDER[:5], wall_offset=offset)
    assert abs(fit.order - 1) < 0.02  # clean first order


@pytest.mark.parametrize("p", [1.5, 3.0, 10.0])
def test_shape_order_is_two_gamma(p):
    # the top's non-smooth term h^(2 gamma) limits the max-norm shape error to O(N^-2gamma)
    fit = convergence(p, LADDER, quantity="shape")
    assert abs(fit.order - (1 + 1 / p)) < 0.1  # p = 1.5: local order rises 1.51 -> 1.63


def test_free_top_selects_j_minus_nu():
    # J_{+nu} (finite flux at the top) gives the wrong spectrum: O(1) frequency error
    s = Scene(p=1.5, N=400)
    p = s.p
    gamma, nu = (1 + 1 / p) / 2, 1 / (1 + p)
    wrong = np.sqrt(contact_stiffness(s)[0]) * gamma * float(bessel_zeros(nu, 1)[0]) \
        * (s.N + 0.5) ** -gamma
    right = continuum_modes(s, 1).omega[0]
    d = discrete_modes(s, 1).omega[0]
    assert abs(wrong - d) / d > 0.1 and abs(right - d) / d < 1e-4  # 1e-4: ~C/N^2 at N=400


def test_higher_modes_grow_like_k_squared():
    cmp = compare(Scene(p=1.5, N=1000), 8)
    k = np.arange(1, 9)
    slope = np.polyfit(np.log(k[2:]), np.log(cmp.rel_err[2:]), 1)[0]
    assert abs(slope - 2) < 0.3  # (k/N)^2 dispersion of the lattice, k << N


def test_cli_json(capsys):
    assert main(["spectrum", "--p", "1.5", "--N", "200", "--modes", "3", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert [m["k"] for m in doc["modes"]] == [1, 2, 3]
    assert set(doc["modes"][0]) >= {"k", "omega_discrete", "omega_continuum", "rel_err"}
    assert abs(doc["order"] - 2) < 0.06  # as in test_frequency_order_two
    assert doc["ladder"] == list(LADDER)


@pytest.mark.parametrize("argv", [["--p", "0"], ["--p", "nan"], ["--p", "inf"], ["--N", "1"],
                                  ["--N", "5", "--modes", "6"], ["--modes", "0"],
                                  ["--N", "x"]])
def test_cli_bad_input(argv, capsys):
    try:
        rc = main(["spectrum", *argv])
    except SystemExit as exc:  # argparse's own type errors
        rc = exc.code
    assert rc == 2
    err = capsys.readouterr().err.strip()
    assert err and "\n" not in err and "Traceback" not in err


@pytest.mark.parametrize("k", [1, 3])
def test_standing_mode_is_the_hankel_mode(k):
    # h^xi J_{-nu}(theta h^gamma) = Re(e^{i nu pi} u_zeta(h)) for real arguments
    # (DLMF 10.4.6 with H^(2) = conj H^(1), 10.11.9): the wall's standing wave is built from
    # the travelling normal mode of [HJK eq. 7] at zeta = gamma j_{-nu,k} / H^gamma
    from numerics.hankel import u_zeta

    s = Scene(p=1.5, N=200)
    c = continuum_modes(s, k)
    p, H = s.p, s.N + 0.5
    gamma, nu = (1 + 1 / p) / 2, 1 / (1 + p)
    with mp.workdps(30):
        zeta = gamma * bessel_zeros(-nu, k)[k - 1] / mp.mpf(H) ** gamma
        grains = [1, 7, 60, 200]
        ref = [mp.re(mp.expjpi(mp.mpf(nu)) * u_zeta(n - 0.5, zeta, p, dps=30)) for n in grains]
    ratio = [float(r / ref[0]) for r in ref]
    shape = c.shapes[np.array(grains) - 1, k - 1]
    check_rel(shape / shape[0], ratio, 1e-12, "J_{-nu} shape vs Hankel mode")  # scipy jv
