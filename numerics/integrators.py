"""The registry of time integrators for [HJK eq. 1].

Every entry is checked by tests/test_integrators.py against the exact solution of the
harmonic chain (p = 1) with its order asserted from a fitted error slope, so a scheme
added here is tested with no new test.  ``dt_factor`` sets the default step,
``dt = dt_factor / omega_max`` (numerics/plan.py).
"""

from __future__ import annotations

from dataclasses import dataclass

_FR = 1.0 / (2.0 - 2.0 ** (1.0 / 3.0))  # Forest-Ruth / Yoshida triple-jump weight
# PEFRL coefficients, Omelyan, Mryglod & Folk, Comput. Phys. Commun. 146, 188 (2002), eq. (20)
_XI, _LAMBDA, _CHI = 0.1786178958448091, -0.2123418310626054, -0.06626458266981849


@dataclass(frozen=True)
class Integrator:
    """A scheme: its family, nominal order, force evaluations per step, coefficients."""

    name: str
    family: str  # "splitting" (drift-kick composition), "gear", or "dop853"
    order: int
    stages: int  # force evaluations per step
    reference: str
    dt_factor: float
    drift: tuple[float, ...] = ()
    kick: tuple[float, ...] = ()
    corrector: tuple[float, ...] = ()


INTEGRATORS: dict[str, Integrator] = {
    "verlet": Integrator(
        "verlet", "splitting", 2, 1,
        "Stormer-Verlet, drift-kick-drift form; Hairer, Lubich & Wanner, "
        "Geometric Numerical Integration (2006), eq. (I.1.17)",
        dt_factor=0.05, drift=(0.5, 0.5), kick=(1.0,)),
    "forest_ruth": Integrator(
        "forest_ruth", "splitting", 4, 3,
        "Forest & Ruth, Physica D 43, 105 (1990); Yoshida, Phys. Lett. A 150, 262 (1990)",
        dt_factor=0.2,
        drift=(_FR / 2, (1 - _FR) / 2, (1 - _FR) / 2, _FR / 2), kick=(_FR, 1 - 2 * _FR, _FR)),
    "pefrl": Integrator(
        "pefrl", "splitting", 4, 4,
        "position-extended Forest-Ruth-like; Omelyan, Mryglod & Folk, "
        "Comput. Phys. Commun. 146, 188 (2002), eq. (20)",
        dt_factor=0.3,
        drift=(_XI, _CHI, 1 - 2 * (_CHI + _XI), _CHI, _XI),
        kick=((1 - 2 * _LAMBDA) / 2, _LAMBDA, _LAMBDA, (1 - 2 * _LAMBDA) / 2)),
    "gear": Integrator(
        "gear", "gear", 4, 1,
        "Gear predictor-corrector with 4 values (position to third derivative), the "
        "'third-order' Gear of the paper; coefficients for second-order equations "
        "1/6, 5/6, 1, 1/3 from Allen & Tildesley, Computer Simulation of Liquids (1987), "
        "sect. 3.2.2 and app. E; positions converge at order 4 on smooth problems",
        dt_factor=0.02, corrector=(1 / 6, 5 / 6, 1.0, 1 / 3)),
    "dop853": Integrator(
        "dop853", "dop853", 8, 12,
        "Dormand-Prince 8(5,3), scipy.integrate.DOP853; adaptive at rtol 1e-12 by "
        "default, fixed steps when dt is given (Hairer, Norsett & Wanner, vol. I, II.10)",
        dt_factor=0.5),
}
