"""The linearized chain [HJK eq. 3], exactly: its impulse response by normal modes, and for
p = 1 in closed form by Bessel functions.

The scene's impulse: at t = 0 all grains rest in equilibrium and grain 1 (the free top)
moves down with v_i.  With the modes K phi_k = m omega_k^2 phi_k (numerics/spectrum.py,
unit-norm phi_k, M = m I) the response is, with no time stepping,

    u_n(t) = v_i sum_k phi_k[n] phi_k[1] sin(omega_k t) / omega_k,
    v_n(t) = v_i sum_k phi_k[n] phi_k[1] cos(omega_k t).

p = 1 (harmonic chain, mu_n = eta, omega0 = sqrt(eta/m), tau = 2 omega0 t).  On the infinite
uniform chain a unit initial velocity at grain j gives v_n = J_{2(n-j)}(tau) (Schrodinger
1914; J_{2n}(tau) solves the lattice equation by DLMF 10.6.1 and equals delta_{n0} at 0).
The free top is a mirror about n = 1/2 with the same sign (u_0 = u_1: no force in contact
0), the wall a mirror about n = N + 1 with opposite sign (u_{N+1} = 0); together they make
the images j = 1 + l(2N+1) and j = -l(2N+1), each with sign (-1)^l, l in Z:

    v_n(t) = v_i sum_l (-1)^l [J_{2(n-1-l(2N+1))}(tau) + J_{2(n+l(2N+1))}(tau)],
    u_n(t) = v_i/(2 omega0) sum_l (-1)^l [I_{2(n-1-l(2N+1))}(tau) + I_{2(n+l(2N+1))}(tau)],

I_k(tau) = int_0^tau J_k = 2 sum_{j>=0} J_{k+2j+1}(tau) (DLMF 10.22.2 / A&S 11.1.2),
I_{-k} = I_k for even k.  Exact at all times.  Before the wall's echo (l = 0 only, the
semi-infinite chain), by J_{k-1} + J_{k+1} = (2k/tau) J_k (DLMF 10.6.1):

    v_n(t) = v_i (2n-1) J_{2n-1}(tau) / (omega0 t),
    u_n(t) = (v_i/omega0) [J_{2n-1}(tau) + 2 sum_{j>=1} J_{2n-1+2j}(tau)].
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.special as sc
from scipy.linalg import eigh_tridiagonal

from numerics.chain import contact_stiffness
from numerics.scene import Scene
from numerics.spectrum import POLISH_BELOW, polish_eigenvalues, tridiagonal

BESSEL_TAIL = 40  # J_k(tau) < 1e-25 for k > tau + 12 tau^(1/3) + BESSEL_TAIL (DLMF 10.20)


def _grains_times(scene: Scene, grains, times) -> tuple[np.ndarray, np.ndarray]:
    g = np.atleast_1d(np.asarray(grains))
    if g.size == 0 or not np.issubdtype(g.dtype, np.integer) or g.min() < 1 or g.max() > scene.N:
        raise ValueError(f"grains must be integers in 1..N={scene.N}")
    t = np.atleast_1d(np.asarray(times, dtype=float))
    if not np.all(np.isfinite(t)) or np.any(t < 0):
        raise ValueError("times must be finite and >= 0")
    return g.astype(int), t


@dataclass(frozen=True)
class LinearChain:
    """All N normal modes of [HJK eq. 3] for one scene, and its impulse response."""

    scene: Scene
    omega: np.ndarray  # (N,)
    phi: np.ndarray  # (N, N): column k is mode k, unit norm

    @classmethod
    def of(cls, scene: Scene) -> LinearChain:
        """Full eigendecomposition (MRRR), low frequencies polished to ~N eps (spectrum.py)."""
        diag, off = tridiagonal(scene)
        lam, phi = eigh_tridiagonal(diag, off)
        norm = float(np.max(np.abs(diag)) + 2 * np.max(np.abs(off), initial=0.0))
        low = lam < POLISH_BELOW * norm
        lam = lam.copy()
        lam[low] = polish_eigenvalues(lam[low], contact_stiffness(scene), scene.m, norm)
        return cls(scene, np.sqrt(lam), phi)

    def response(self, grains, times) -> tuple[np.ndarray, np.ndarray]:
        """(u, v), each (len(times), len(grains)), of the impulse v_i on grain 1 (module doc)."""
        g, t = _grains_times(self.scene, grains, times)
        w = self.phi[0] * self.phi[g - 1]  # (G, N): phi_k[n] phi_k[1]
        phase = np.outer(t, self.omega)
        u = self.scene.v_i * (np.sin(phase) / self.omega) @ w.T
        v = self.scene.v_i * np.cos(phase) @ w.T
        return u, v


def impulse_response(scene: Scene, grains, times) -> tuple[np.ndarray, np.ndarray]:
    """(u, v) of the linearized chain [HJK eq. 3] at the given grains and times, by modes."""
    return LinearChain.of(scene).response(grains, times)


def _bessel_table(tau: np.ndarray, kmax: int) -> np.ndarray:
    """J_k(tau) for k = 0..kmax (rows: tau), zero-padded by two columns."""
    k = np.arange(kmax + 1)
    table = np.zeros((len(tau), kmax + 3))
    table[:, : kmax + 1] = sc.jv(k[None, :], tau[:, None])
    return table


def _bessel_integrals(table: np.ndarray) -> np.ndarray:
    """I_k = int_0^tau J_k = 2 sum_{j>=0} J_{k+1+2j} (DLMF 10.22.2), k = 0..kmax."""
    s = np.zeros_like(table)  # s[:, k] = sum_{j>=0} J_{k+2j}
    s[:, -1], s[:, -2] = table[:, -1], table[:, -2]
    for k in range(table.shape[1] - 3, -1, -1):
        s[:, k] = table[:, k] + s[:, k + 2]
    return 2.0 * s[:, 1:-1]


def harmonic_closed_form(scene: Scene, grains, times, images: bool = True):
    """(u, v) of the p = 1 chain in Bessel functions (module doc): exact at every time.

    ``images=False`` keeps only l = 0: the semi-infinite free-top chain (no wall), exact
    until the wall's echo arrives.
    """
    if scene.p != 1:
        raise ValueError(f"the closed form is for the harmonic chain p = 1, got p = {scene.p}")
    g, t = _grains_times(scene, grains, times)
    w0 = math.sqrt(scene.eta / scene.m)
    tau = 2 * w0 * t
    tmax = float(tau.max())
    reach = tmax + 12 * tmax ** (1 / 3) + BESSEL_TAIL  # beyond: |J| < 1e-25
    kmax = int(math.ceil(reach)) + 2
    table = _bessel_table(tau, kmax)
    integ = _bessel_integrals(table)
    period = 2 * scene.N + 1
    lmax = int(math.ceil((reach / 2 + scene.N) / period)) + 1 if images else 0
    u = np.zeros((len(t), len(g)))
    v = np.zeros((len(t), len(g)))
    for l in range(-lmax, lmax + 1):
        sign = -1.0 if l % 2 else 1.0
        for src in (1 + l * period, -l * period):
            order = np.abs(2 * (g - src))  # J_{-2k} = J_{2k}, I_{-2k} = I_{2k}
            ok = order <= kmax
            if not np.any(ok):
                continue
            v[:, ok] += sign * table[:, order[ok]]
            u[:, ok] += sign * integ[:, order[ok]]
    return scene.v_i * u / (2 * w0), scene.v_i * v


def wall_echo_time(scene: Scene, grain: int) -> float:
    """Earliest time the wall's image (order 2(2N+1-n)) can reach grain n at p = 1 (to 1e-25).

    Solves 2(2N+1-n) = tau + 12 tau^(1/3) + BESSEL_TAIL for tau = 2 omega0 t by bisection.
    """
    target = 2 * (2 * scene.N + 1 - grain)
    lo, hi = 0.0, float(target)
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        if mid + 12 * mid ** (1 / 3) + BESSEL_TAIL < target:
            lo = mid
        else:
            hi = mid
    return lo / (2 * math.sqrt(scene.eta / scene.m))
