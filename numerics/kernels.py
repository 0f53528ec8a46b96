"""Compiled hot loops for the chain of [HJK eq. 1] (numba); numerics/chain.py is the reference.

The state arrays have one extra slot, ``u[N] = 0``: the wall below grain N.  All loops
run over the *active window* ``0..w-1``: every grain at index >= w is exactly at rest
(u = v = 0 bit for bit), so leaving it out changes no bit of the result.  After each
step the window is re-measured: ``w = last nonzero index + 1 + stages`` (one force
evaluation can set in motion at most one more grain).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

HERTZ = 1  # ContactLaw.kind for p = 3/2
ABSOLUTE = 2  # ContactLaw.kind at g = 0: r is the absolute overlap, f(r) = max(r, 0)^p


@njit(inline="always")
def series(r, c):
    """sum_{j=1..9} c[j-1] r^j by Horner, unrolled so the loop over contacts vectorizes."""
    return r * (c[0] + r * (c[1] + r * (c[2] + r * (c[3] + r * (c[4] + r * (
        c[5] + r * (c[6] + r * (c[7] + r * c[8]))))))))


@njit(inline="always")
def relative_force_far(r, kind, p):
    """f(r) = max(1 + r, 0)^p - 1 for |r| beyond the series radius, without cancellation
    (ABSOLUTE, g = 0: max(r, 0)^p on the absolute overlap, every contact)."""
    if kind == ABSOLUTE:
        if r <= 0.0:
            return 0.0  # open or just touching: no force [HJK eq. 1]
        if p == 1.5:
            return r * math.sqrt(r)
        return r ** p
    if r <= -1.0:
        return -1.0  # the contact is open: it pushes, never pulls [HJK eq. 1]
    if kind == HERTZ:
        s = math.sqrt(1.0 + r)  # (1+r)^(3/2) - 1 = r (2 + r + s)/(1 + s)
        return r * (2.0 + r + s) / (1.0 + s)
    return math.expm1(p * math.log1p(r))


@njit(cache=True)
def relative_force(r, kind, p, coef, radius):
    """f(r) = max(1 + r, 0)^p - 1 [HJK eq. 1]: the series inside ``radius``, else closed."""
    if abs(r) < radius:
        return series(r, coef)
    return relative_force_far(r, kind, p)


@njit(cache=True)
def contact_forces(u, w, q, kind, p, load, invd, coef, radius):
    """q[k+1] = (F_k - F0_k)/m for contacts k < w (q[0] = 0: the free top).

    A branch-free series pass over all contacts (it vectorizes), then a fix-up of the
    few contacts strained beyond the series radius, typically near the top.
    """
    far = 0
    for k in range(w):
        r = (u[k] - u[k + 1]) * invd[k]
        q[k + 1] = load[k] * series(r, coef)
        far += abs(r) >= radius
    if far:
        for k in range(w):
            r = (u[k] - u[k + 1]) * invd[k]
            if abs(r) >= radius:
                q[k + 1] = load[k] * relative_force_far(r, kind, p)


@njit(cache=True)
def accelerations(u, w, a, q, kind, p, load, invd, coef, radius):
    """a_i = q_i - q_{i+1} for grains i < w: d^2u/dt^2 of [HJK eq. 1]."""
    contact_forces(u, w, q, kind, p, load, invd, coef, radius)
    for i in range(w):
        a[i] = q[i] - q[i + 1]


@njit(cache=True)
def relative_potential(r, kind, p, pcoef, radius):
    """g(r) = integral_0^r f(s) ds, the contact energy above its tangent per n m g delta0.

    Inside ``radius`` the series sum_j binom(p, j) r^(j+1)/(j+1) (pcoef holds the
    coefficients binom(p, j)/(j+1)); outside, the closed form; ABSOLUTE (g = 0):
    max(r, 0)^(p+1)/(p+1).
    """
    if kind == ABSOLUTE:
        return r ** (p + 1.0) / (p + 1.0) if r > 0.0 else 0.0
    if abs(r) < radius:
        return r * series(r, pcoef)
    if r > -1.0:
        return math.expm1((p + 1.0) * math.log1p(r)) / (p + 1.0) - r
    return -1.0 / (p + 1.0) - r


@njit(cache=True)
def energy(u, v, vscale, w, m, kind, p, load, delta0, invd, pcoef, radius):
    """Energy above the static equilibrium over the active window (chain.energy's twin).

    The velocities are ``v * vscale`` (Gear stores dt v).
    """
    kin = 0.0
    pot = 0.0
    for i in range(w):
        kin += (v[i] * vscale) ** 2
        r = (u[i] - u[i + 1]) * invd[i]
        pot += load[i] * delta0[i] * relative_potential(r, kind, p, pcoef, radius)
    return m * (0.5 * kin + pot)


@njit(cache=True)
def window(u, v, w, stages):
    """Active width for the next step: last grain with nonzero u or v, plus ``stages``.

    A force evaluation sets in motion at most one more grain, so the grains from the
    returned index on stay exactly at rest during a step of ``stages`` evaluations.
    """
    i = w - 1
    while i >= 0 and u[i] == 0.0 and v[i] == 0.0:
        i -= 1
    return min(i + 1 + stages, u.shape[0] - 1)


@njit(cache=True)
def sample(u, v, vscale, row, rec, out_u, out_v, out_a, kind, p, load, invd, coef, radius):
    """Store u, v * vscale and d^2u/dt^2 of the recorded grains (rec: 0-based indices)."""
    for j in range(rec.shape[0]):
        i = rec[j]
        out_u[row, j] = u[i]
        out_v[row, j] = v[i] * vscale
        below = load[i] * relative_force((u[i] - u[i + 1]) * invd[i], kind, p, coef, radius)
        above = 0.0
        if i > 0:
            r = (u[i - 1] - u[i]) * invd[i - 1]
            above = load[i - 1] * relative_force(r, kind, p, coef, radius)
        out_a[row, j] = above - below


@njit(cache=True)
def record_row(u, v, vscale, w, row, rec, out_u, out_v, out_a, out_e, e_every, kind, p, m,
               load, delta0, invd, coef, pcoef, radius):
    """One recorded row: the recorded grains, and the energy on every e_every-th row."""
    sample(u, v, vscale, row, rec, out_u, out_v, out_a, kind, p, load, invd, coef, radius)
    if row % e_every == 0:
        out_e[row // e_every] = energy(u, v, vscale, w, m, kind, p, load, delta0, invd, pcoef,
                                       radius)


@njit(cache=True)
def advance_splitting(u, v, w, dt, drift, kick, track, every, rows, row0, rec,
                      out_u, out_v, out_a, out_e, e_every, kind, p, m, load, delta0, invd, coef,
                      pcoef, radius):
    """Drift-kick composition steps (Verlet, Forest-Ruth, PEFRL) with sampling.

    Each step: for j < s: u += drift[j] dt v; v += kick[j] dt a(u); then u += drift[s] dt v.
    Runs ``rows * every`` steps, sampling after every ``every`` steps into rows row0...
    (the energy at every ``e_every``-th row).
    ``track`` False integrates all N grains (the reference for the window).
    Returns (window, grain-updates done) for the cost accounting.
    """
    n = u.shape[0] - 1
    stages = kick.shape[0]
    a = np.zeros(n + 1)
    q = np.zeros(n + 1)
    work = 0
    if not track:
        w = n
    for row in range(row0, row0 + rows):
        for _ in range(every):
            for j in range(stages):
                cd = drift[j] * dt
                if cd != 0.0:
                    for i in range(w):
                        u[i] += cd * v[i]
                accelerations(u, w, a, q, kind, p, load, invd, coef, radius)
                ck = kick[j] * dt
                for i in range(w):
                    v[i] += ck * a[i]
                work += w
            cd = drift[stages] * dt
            if cd != 0.0:
                for i in range(w):
                    u[i] += cd * v[i]
            if track:
                w = window(u, v, w, stages)
        record_row(u, v, 1.0, w, row, rec, out_u, out_v, out_a, out_e, e_every, kind, p, m,
                   load, delta0, invd, coef, pcoef, radius)
    return w, work


@njit(cache=True)
def advance_gear(u, r1, r2, r3, w, dt, corr, track, every, rows, row0, rec,
                 out_u, out_v, out_a, out_e, e_every, kind, p, m, load, delta0, invd, coef,
                 pcoef, radius):
    """Gear predictor-corrector, 4 values (u, dt v, dt^2 a/2, dt^3 b/6), Nordsieck form.

    Predict by the Pascal matrix, evaluate a(u_pred) once, correct each value by
    corr[i] * (dt^2 a/2 - r2_pred) [Allen & Tildesley 1987, sect. 3.2.2, app. E].
    """
    n = u.shape[0] - 1
    a = np.zeros(n + 1)
    q = np.zeros(n + 1)
    half_dt2 = 0.5 * dt * dt
    work = 0
    if not track:
        w = n
    for row in range(row0, row0 + rows):
        for _ in range(every):
            for i in range(w):
                u[i] += r1[i] + r2[i] + r3[i]
                r1[i] += 2.0 * r2[i] + 3.0 * r3[i]
                r2[i] += 3.0 * r3[i]
            accelerations(u, w, a, q, kind, p, load, invd, coef, radius)
            for i in range(w):
                d = half_dt2 * a[i] - r2[i]
                u[i] += corr[0] * d
                r1[i] += corr[1] * d
                r2[i] += corr[2] * d
                r3[i] += corr[3] * d
            work += w
            if track:  # last grain with any of the four values nonzero, plus one
                i = w - 1
                while i >= 0 and u[i] == 0.0 and r1[i] == 0.0 and r2[i] == 0.0 and r3[i] == 0.0:
                    i -= 1
                w = min(i + 2, n)
        record_row(u, r1, 1.0 / dt, w, row, rec, out_u, out_v, out_a, out_e, e_every, kind, p,
                   m, load, delta0, invd, coef, pcoef, radius)
    return w, work


@njit(cache=True)
def forces_from(u, lo, w, q, kind, p, load, invd, coef, radius):
    """contact_forces for contacts lo-1 .. w-1 only: those acting on grains lo..w-1."""
    k0 = max(lo - 1, 0)
    far = 0
    for k in range(k0, w):
        r = (u[k] - u[k + 1]) * invd[k]
        q[k + 1] = load[k] * series(r, coef)
        far += abs(r) >= radius
    if far:
        for k in range(k0, w):
            r = (u[k] - u[k + 1]) * invd[k]
            if abs(r) >= radius:
                q[k + 1] = load[k] * relative_force_far(r, kind, p)


@njit(cache=True)
def front_edge(u, v, w, stages, tol_u, tol_v):
    """``window`` with tolerances: the last grain with |u| > tol_u or |v| > tol_v, plus
    ``stages`` (tolerances 0: exactly ``window``)."""
    i = w - 1
    while i >= 0 and abs(u[i]) <= tol_u and abs(v[i]) <= tol_v:
        i -= 1
    return min(i + 1 + stages, u.shape[0] - 1)


@njit(cache=True)
def trailing_edge(t, lo, w, t1, expo, w0, w_exp, w_min):
    """First integrated grain index at time t: W(n_f) grains behind the front estimate
    n_f = (t/t1)^(1/expo), W(n) = max(w_min, w0 n^w_exp); never moves back."""
    if w0 <= 0.0:
        return lo
    nf = (t / t1) ** (1.0 / expo)
    cut = int(nf - max(w_min, w0 * nf ** w_exp)) - 1
    return min(max(lo, cut), w)


@njit(cache=True)
def advance_following(u, v, w, lo, dt, drift, kick, step0, steps, tol_u, tol_v, front,
                      rec, rec_start, rec_every, rec_row, out_u, out_v, out_a,
                      e_every, out_e, kind, p, m, load, delta0, invd, coef, pcoef, radius):
    """Drift-kick composition steps over the window that follows the front at both ends.

    Grains below ``lo`` are frozen (no longer integrated), grains from ``w`` on are at
    rest (or below tol_u, tol_v); ``front`` = (t1, expo, w0, w_exp, w_min) moves ``lo``
    (trailing_edge).  Recorded grain j is sampled every rec_every[j] steps from step
    rec_start[j] into its column, rows rec_row[j] = 0, 1, ... up to out_u.shape[0]; the
    energy over grains 0..w-1 at every e_every-th step.  Steps step0+1 .. step0+steps.
    Returns (w, lo, grain updates done).
    """
    n = u.shape[0] - 1
    stages = kick.shape[0]
    a = np.zeros(n + 1)
    q = np.zeros(n + 1)
    rows = out_u.shape[0]
    work = 0
    t1, expo, w0, w_exp, w_min = front
    for step in range(step0 + 1, step0 + steps + 1):
        for j in range(stages):
            cd = drift[j] * dt
            if cd != 0.0:
                for i in range(lo, w):
                    u[i] += cd * v[i]
            forces_from(u, lo, w, q, kind, p, load, invd, coef, radius)
            for i in range(lo, w):
                a[i] = q[i] - q[i + 1]
            ck = kick[j] * dt
            for i in range(lo, w):
                v[i] += ck * a[i]
            work += w - lo
        cd = drift[stages] * dt
        if cd != 0.0:
            for i in range(lo, w):
                u[i] += cd * v[i]
        w = front_edge(u, v, w, stages, tol_u, tol_v)
        lo = trailing_edge(step * dt, lo, w, t1, expo, w0, w_exp, w_min)
        for g in range(rec.shape[0]):
            if step == rec_start[g] + rec_every[g] * rec_row[g] and rec_row[g] < rows and \
                    rec[g] >= lo:
                i = rec[g]
                out_u[rec_row[g], g] = u[i]
                out_v[rec_row[g], g] = v[i]
                below = load[i] * relative_force((u[i] - u[i + 1]) * invd[i], kind, p, coef,
                                                 radius)
                above = 0.0
                if i > 0:
                    above = load[i - 1] * relative_force((u[i - 1] - u[i]) * invd[i - 1],
                                                         kind, p, coef, radius)
                out_a[rec_row[g], g] = above - below
                rec_row[g] += 1
        if step % e_every == 0:
            out_e[step // e_every] = energy(u, v, 1.0, w, m, kind, p, load, delta0, invd,
                                            pcoef, radius)
    return w, lo, work
