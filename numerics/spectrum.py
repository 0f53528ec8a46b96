"""Normal modes of the linearized chain [HJK eq. 3] against its continuum limit [HJK eq. 5].

Discrete: m u_n'' = mu_{n-1}(u_{n-1} - u_n) - mu_n(u_n - u_{n+1}), n = 1..N, mu_0 = 0 (free
top), u_{N+1} = 0 (the wall), mu_n = contact_stiffness(scene)[n-1] = mu_1 n^(1-1/p)
(indexing of numerics/scene.py; the paper's eq. 3 labels the same bond mu_{n+1}).

Continuum map (lengths in grain spacings a): contact n sits at depth h = n, so that
mu(h) = mu_1 h^(1-1/p) holds exactly at every contact and the free top (mu = 0, the
fictitious contact 0) sits at h = 0; grain n sits halfway between its contacts, at
h_n = n - 1/2, and the wall (the fixed fictitious grain N+1) at H = N + 1/2.  Then
m omega^2 u = -(mu(h) u')'  [HJK eq. 5] with u = u_zeta e^{-i omega t}, zeta^2 = m omega^2/mu_1
is [HJK eq. 6]; its solutions are h^xi C_{+-nu}(theta h^gamma) [HJK eq. 7].  Near h = 0,
h^xi J_{+nu} ~ h^(1/p) carries a finite flux mu u' -> const, h^xi J_{-nu} ~ const carries
mu u' ~ h -> 0: the free top selects J_{-nu}.  The wall u(H) = 0 gives
theta H^gamma = j_{-nu,k}, the zeros of J_{-nu}, so omega_k = sqrt(mu_1/m) gamma j_{-nu,k} H^-gamma.
With H = N + 1/2 the lowest mode's relative error is O(N^-2); putting the wall at N or N + 1
(grains at h = n) makes it O(N^-1) (tests/numerics/test_spectrum.py fits both).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import mpmath as mp
import numba
import numpy as np
import scipy.special as sc
from scipy.linalg import eigh_tridiagonal

from numerics import budget
from numerics.chain import contact_stiffness
from numerics.scene import Scene

WALL_OFFSET = 0.5  # H = N + 1/2: the depth of the fixed fictitious grain N + 1
LADDER = (50, 100, 200, 400, 800, 1600, 3200)  # chain lengths of the 1/N convergence fit
POLISH_BELOW = 0.05  # polish eigenvalues below this fraction of |K| (see polish_eigenvalues)
BISECTION_STEPS = 45  # halvings of the polishing bracket: 1e-6 * 2^-45 < 1e-19


@dataclass(frozen=True)
class Modes:
    """The lowest normal modes: frequencies omega_k and unit-norm shapes (N, K), top > 0.

    ``rel_accuracy`` estimates |omega_k - exact| / omega_k for the computation (not proven):
    N eps for polished discrete modes, eps |K| / lam_k for eigh's, 4 eps for continuum ones.
    """

    omega: np.ndarray
    shapes: np.ndarray
    rel_accuracy: np.ndarray


def tridiagonal(scene: Scene) -> tuple[np.ndarray, np.ndarray]:
    """(diagonal, off-diagonal) of K/m, K the stiffness matrix of [HJK eq. 3] (free top, wall)."""
    budget.check_size(scene)  # before the arrays of N contacts
    mu = contact_stiffness(scene)
    diag = (np.concatenate(([0.0], mu[:-1])) + mu) / scene.m
    return diag, -mu[:-1] / scene.m


@numba.njit(cache=True)
def _wall_mismatch(lam: np.ndarray, mu: np.ndarray, m: float) -> np.ndarray:
    out = np.empty_like(lam)
    for k in range(lam.shape[0]):
        u, f, mlam = 1.0, 0.0, m * lam[k]
        for n in range(mu.shape[0]):
            f += mlam * u
            u -= f / mu[n]
            if abs(u) > 1e100:
                f /= abs(u)
                u /= abs(u)
        out[k] = u
    return out


def wall_mismatch(lam, mu: np.ndarray, m: float) -> np.ndarray:
    """u_{N+1} of the top-down recurrence at m omega^2 = m lam (one value per lam) [HJK eq. 3].

    u_1 = 1, F_0 = 0; F_n = F_{n-1} + m lam u_n (force in contact n), u_{n+1} = u_n - F_n/mu_n.
    A mode is a lam with u_{N+1} = 0.  For the low modes every term has one sign, so the
    recurrence loses no digits: it fixes omega_k to ~N eps relative, where eigh_tridiagonal
    is only good to ~eps |K| / lam_k ~ eps N^2.  Rescaled as it goes, so it cannot overflow.
    """
    lam = np.atleast_1d(np.asarray(lam, dtype=float))
    return _wall_mismatch(lam, np.ascontiguousarray(mu, dtype=float), float(m))


def polish_eigenvalues(lam: np.ndarray, mu: np.ndarray, m: float, norm: float) -> np.ndarray:
    """Bisect wall_mismatch around eigh's low eigenvalues (where no sign change: eigh's value)."""
    n = len(lam)
    gaps = np.diff(lam)
    near = np.minimum(np.append(gaps, np.inf), np.insert(gaps, 0, np.inf)) if n > 1 else [np.inf]
    half = np.minimum(0.4 * np.asarray(near), np.maximum(1e-6 * lam, 1e3 * np.finfo(float).eps
                                                         * norm))
    lo, hi = lam - half, lam + half
    flo, fhi = wall_mismatch(lo, mu, m), wall_mismatch(hi, mu, m)
    # eigh is already good to ~eps |K| / lam < 20 eps above lam = |K|/20: polish below it only
    ok = (np.sign(flo) * np.sign(fhi) < 0) & (lam < POLISH_BELOW * norm)
    lo, hi, flo = lo[ok], hi[ok], flo[ok]
    for _ in range(BISECTION_STEPS):
        mid = 0.5 * (lo + hi)
        fmid = wall_mismatch(mid, mu, m)
        left = np.sign(fmid) == np.sign(flo)
        lo, flo = np.where(left, mid, lo), np.where(left, fmid, flo)
        hi = np.where(left, hi, mid)
    out = lam.copy()
    out[ok] = 0.5 * (lo + hi)
    return out


def discrete_modes(scene: Scene, modes: int, polish: bool = True) -> Modes:
    """Lowest ``modes`` normal modes of [HJK eq. 3] by scipy.linalg.eigh_tridiagonal.

    ``polish`` refines each eigenvalue to ~N eps relative by bisection on wall_mismatch.
    """
    if not 1 <= modes <= scene.N:
        raise ValueError(f"modes must be in 1..N={scene.N}, got {modes!r}")
    diag, off = tridiagonal(scene)
    if modes <= 64:  # bisection + inverse iteration: cheap for a few modes
        lam, vec = eigh_tridiagonal(diag, off, select="i", select_range=(0, modes - 1))
    else:  # MRRR for all modes is far faster than inverse iteration for many
        lam, vec = eigh_tridiagonal(diag, off)
        lam, vec = lam[:modes], vec[:, :modes]
    eps = np.finfo(float).eps
    norm = float(np.max(np.abs(diag)) + 2 * np.max(np.abs(off), initial=0.0))
    acc = eps * norm / lam / 2  # omega's relative error is half lam's
    if polish:
        polished = polish_eigenvalues(lam, contact_stiffness(scene), scene.m, norm)
        acc = np.where(polished != lam, scene.N * eps, acc)
        lam = polished
    vec = vec * np.sign(vec[0])
    return Modes(np.sqrt(lam), vec, np.maximum(acc, eps))


def bessel_zeros(order, count: int, dps: int = 30) -> list:
    """The first ``count`` positive zeros of J_order, -1 < order (DLMF 10.21(i)), at dps.

    Sign changes of scipy's J on a 0.05 grid (zeros are ~pi apart) bracket each zero; mpmath
    then refines it (Anderson-Bjorck) at ``dps``.  (mpmath.besseljzero needs order >= 0.)
    """
    order = float(order)
    if not order > -1:
        raise ValueError(f"order must be > -1, got {order}")
    top = (count + 1 + abs(order)) * np.pi + 1.0
    x = np.arange(0.05, top, 0.05)
    f = sc.jv(order, x)
    idx = np.nonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)[0][:count]
    if len(idx) < count:
        raise ArithmeticError(f"found {len(idx)} of {count} zeros of J_{order}")
    out = []
    with mp.workdps(dps):
        v = mp.mpf(order)
        for i in idx:
            bracket = (mp.mpf(float(x[i])), mp.mpf(float(x[i + 1])))
            out.append(mp.findroot(lambda t: mp.besselj(v, t), bracket, solver="anderson"))
    return out


def grain_depth(N: int, wall_offset: float = WALL_OFFSET) -> np.ndarray:
    """h_n = n - 1/2 for the default map (module doc); other maps shift by wall_offset - 1/2."""
    return np.arange(1, N + 1, dtype=float) - 0.5 + (wall_offset - WALL_OFFSET)


def continuum_modes(scene: Scene, modes: int, wall_offset: float = WALL_OFFSET) -> Modes:
    """omega_k = sqrt(mu_1/m) gamma j_{-nu,k} H^-gamma and u = h^xi J_{-nu}(theta_k h^gamma).

    [HJK eq. 5] [HJK eq. 6] [HJK eq. 7] with free top and the wall at H = N + wall_offset
    (module doc); shapes are sampled at the grains' depths and normalized like the discrete ones.
    """
    if not 1 <= modes <= scene.N:
        raise ValueError(f"modes must be in 1..N={scene.N}, got {modes!r}")
    p = float(scene.p)
    xi, gamma = 1 / (2 * p), 0.5 * (1 + 1 / p)
    nu = xi / gamma
    mu1 = float(contact_stiffness(scene)[0])
    H = scene.N + wall_offset
    zeros = np.array([float(z) for z in bessel_zeros(-nu, modes)])
    omega = np.sqrt(mu1 / scene.m) * gamma * zeros * H**-gamma
    h = np.clip(grain_depth(scene.N, wall_offset), 1e-300, None)
    theta = zeros / H**gamma
    shapes = h[:, None] ** xi * sc.jv(-nu, theta[None, :] * h[:, None] ** gamma)
    shapes = shapes / np.linalg.norm(shapes, axis=0)
    acc = np.full(modes, 4 * np.finfo(float).eps)
    return Modes(omega, shapes * np.sign(shapes[0]), acc)


@dataclass(frozen=True)
class Comparison:
    """Discrete against continuum for one chain: per mode, the relative frequency error and
    the shape error max_n |phi_n - u_n| / max_n |u_n| (both unit-norm, same sign at the top)."""

    discrete: Modes
    continuum: Modes
    rel_err: np.ndarray
    shape_err: np.ndarray


def compare(scene: Scene, modes: int, wall_offset: float = WALL_OFFSET) -> Comparison:
    """[HJK eq. 3] against [HJK eq. 5] for the lowest ``modes`` modes of one chain."""
    d = discrete_modes(scene, modes)
    c = continuum_modes(scene, modes, wall_offset)
    rel = np.abs(d.omega - c.omega) / c.omega
    shape = np.max(np.abs(d.shapes - c.shapes), axis=0) / np.max(np.abs(c.shapes), axis=0)
    return Comparison(d, c, rel, shape)


@dataclass(frozen=True)
class OrderFit:
    """Fitted order q of err ~ C N^-q over a ladder of chain lengths (least squares in logs)."""

    ladder: tuple[int, ...]
    errors: tuple[float, ...]
    order: float
    constant: float


def fit_order(ladder, errors) -> OrderFit:
    """Least-squares slope of log(err) against log(1/N)."""
    slope, icpt = np.polyfit(np.log(1.0 / np.asarray(ladder, float)), np.log(errors), 1)
    return OrderFit(tuple(int(n) for n in ladder), tuple(float(e) for e in errors),
                    float(slope), float(np.exp(icpt)))


def convergence(chain: Scene | float, ladder=LADDER, mode: int = 1,
                wall_offset: float = WALL_OFFSET, quantity: str = "omega") -> OrderFit:
    """Order in 1/N of the continuum's error for mode ``mode`` ("omega" or "shape"), over
    the scene's chain at the ladder's lengths (a bare p: the paper's chain at that p)."""
    scene = chain if isinstance(chain, Scene) else Scene(p=chain)
    errs = []
    for n in ladder:
        cmp = compare(dataclasses.replace(scene, N=int(n)), mode, wall_offset)
        errs.append((cmp.rel_err if quantity == "omega" else cmp.shape_err)[mode - 1])
    return fit_order(ladder, errs)
