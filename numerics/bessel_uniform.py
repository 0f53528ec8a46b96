"""J_nu(x) of large order near its transition region, by the uniform Airy expansion (DLMF
10.20.4), in mpmath: the reference for the p = 1 chain at depths where scipy's and mpmath's
own Bessel routines cannot go (order 2h - 1 up to 2e9; numerics/linear.py's closed form).

    J_nu(nu z) = (4 zeta/(1 - z^2))^(1/4) [Ai(nu^(2/3) zeta)/nu^(1/3) (1 + O(nu^-2))
                 + Ai'(nu^(2/3) zeta)/nu^(5/3) (B_0(zeta) + O(nu^-2))],

zeta by DLMF 10.20.2 (both sides of z = 1), B_0 by DLMF 10.20.11.  With A_0 and B_0 only,
the relative error is O(nu^-2): below 1e-10 for nu >= 1e5 (the A_1 term; tests compare
with scipy at nu = 1e3 .. 1e4).  Evaluated at EXTRA_DPS digits: the 1 - z^2 ~ 1e-6 of the
transition region costs no accuracy.
"""

from __future__ import annotations

import mpmath as mp

EXTRA_DPS = 50  # working digits: 1 - z^2 ~ nu^(-2/3) and the B_0 cancellation near z = 1


def zeta(z):
    """DLMF 10.20.2: (2/3) zeta^(3/2) = ln((1 + sqrt(1 - z^2))/z) - sqrt(1 - z^2) (z <= 1),
    (2/3) (-zeta)^(3/2) = sqrt(z^2 - 1) - arcsec z (z >= 1)."""
    if z == 1:
        return mp.mpf(0)
    if z < 1:
        w = mp.sqrt(1 - z * z)
        return (mp.mpf(3) / 2 * (mp.log((1 + w) / z) - w)) ** (mp.mpf(2) / 3)
    w = mp.sqrt(z * z - 1)
    return -((mp.mpf(3) / 2 * (w - mp.asec(z))) ** (mp.mpf(2) / 3))


def b0(zt, z):
    """B_0(zeta) of DLMF 10.20.11, both signs of zeta (analytic through 0)."""
    if zt > 0:
        w = mp.sqrt(1 - z * z)
        return -mp.mpf(5) / (48 * zt**2) + zt ** (-0.5) * (mp.mpf(5) / (24 * w**3) - 1 / (8 * w))
    w = mp.sqrt(z * z - 1)
    return -mp.mpf(5) / (48 * zt**2) + (-zt) ** (-0.5) * (mp.mpf(5) / (24 * w**3) + 1 / (8 * w))


def besselj_uniform(nu, x) -> float:
    """J_nu(x) for large nu, x near nu (module doc)."""
    with mp.workdps(EXTRA_DPS):
        nu, x = mp.mpf(nu), mp.mpf(x)
        z = x / nu
        zt = zeta(z)
        pre = (4 * zt / (1 - z * z)) ** mp.mpf(0.25) if z != 1 else mp.mpf(2) ** (mp.mpf(1) / 3)
        arg = nu ** (mp.mpf(2) / 3) * zt
        lead = mp.airyai(arg) / nu ** (mp.mpf(1) / 3)
        corr = mp.airyai(arg, derivative=1) / nu ** (mp.mpf(5) / 3) * b0(zt, z)
        return float(pre * (lead + corr))
