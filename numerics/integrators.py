"""The registry of time integrators for [HJK eq. 1].

Every entry is checked by tests/numerics/test_integrators.py against the exact solution of the
harmonic chain (p = 1) with its order asserted from a fitted error slope, so a scheme
added here is tested with no new test.

This is the one table of each integrator's steps: ``steps`` maps a purpose of the plan
(numerics/purpose.py) to its step, ``dt omega_max`` (numerics/planner.py divides by omega_max),
and ``ladders`` holds the steps the work-precision studies run (verification/
integrator_study.py; dop853: relative tolerances), whose measured errors are
numerics/frontier.json.  A step chosen for an accuracy comes from that measurement.
"""

from __future__ import annotations

from collections.abc import Mapping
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
    steps: Mapping[str, float]  # purpose name -> dt omega_max; "run" is the registered one
    ladders: Mapping[str, tuple[float, ...]]  # "full", "quick" (and "hard") study ladders
    knob: str = "dt_omega"  # what a ladder step means: dt omega_max, or dop853's "rtol"
    rtol: float | None = None  # dop853's adaptive tolerance where no dt is asked
    drift: tuple[float, ...] = ()
    kick: tuple[float, ...] = ()
    corrector: tuple[float, ...] = ()

    @property
    def dt_factor(self) -> float:
        """The registered step dt omega_max (the purpose "run")."""
        return self.steps["run"]

    def ladder(self, which: str) -> tuple[float, ...]:
        """The work-precision ladder ``which`` (coarse to fine); "hard" falls back to "full"."""
        return self.ladders.get(which, self.ladders["full"])


INTEGRATORS: dict[str, Integrator] = {
    "verlet": Integrator(
        "verlet", "splitting", 2, 1,
        "Stormer-Verlet, drift-kick-drift form; Hairer, Lubich & Wanner, "
        "Geometric Numerical Integration (2006), eq. (I.1.17)",
        steps={"run": 0.05},
        ladders={"full": (0.5, 0.25, 0.125, 0.05), "quick": (0.25, 0.125, 0.0625)},
        drift=(0.5, 0.5), kick=(1.0,)),
    "forest_ruth": Integrator(
        "forest_ruth", "splitting", 4, 3,
        "Forest & Ruth, Physica D 43, 105 (1990); Yoshida, Phys. Lett. A 150, 262 (1990)",
        steps={"run": 0.2},
        ladders={"full": (0.75, 0.5, 0.25, 0.125), "quick": (0.5, 0.25)},
        drift=(_FR / 2, (1 - _FR) / 2, (1 - _FR) / 2, _FR / 2), kick=(_FR, 1 - 2 * _FR, _FR)),
    "pefrl": Integrator(
        "pefrl", "splitting", 4, 4,
        "position-extended Forest-Ruth-like; Omelyan, Mryglod & Folk, "
        "Comput. Phys. Commun. 146, 188 (2002), eq. (20)",
        # "depth fit" 0.6: trajectory error <= 2e-8 (p = 1.5, 6), <= 3e-4 where contacts
        # open at p = 1 (against dt omega_max = 0.15, measured); a sys variation of the fit.
        # "reference" 0.05 = 0.25/5: 2.5x below the finest ladder step, ~39x smaller error;
        # "linear reference" 0.15: 256x below the depth-fit step's error.  "depth study"
        # 1.2: at depth the pulse is slow against omega_max and a 4th-order scheme's own
        # dispersion is O(k^4), below the lattice's k^2; halving it moves the deepest local
        # slopes of A_max, v_max by < 1e-8 (tests/numerics/test_depth_plan.py); 1.5 is stable on
        # every studied scene (numerics/frontier.json)
        steps={"run": 0.3, "depth fit": 0.6, "depth study": 1.2, "reference": 0.05,
               "linear reference": 0.15},
        ladders={"full": (1.5, 0.75, 0.5, 0.25, 0.125), "quick": (0.5, 0.25, 0.125)},
        drift=(_XI, _CHI, 1 - 2 * (_CHI + _XI), _CHI, _XI),
        kick=((1 - 2 * _LAMBDA) / 2, _LAMBDA, _LAMBDA, (1 - 2 * _LAMBDA) / 2)),
    "gear": Integrator(
        "gear", "gear", 4, 1,
        "Gear predictor-corrector with 4 values (position to third derivative), the "
        "'third-order' Gear of the paper; coefficients for second-order equations "
        "1/6, 5/6, 1, 1/3 from Allen & Tildesley, Computer Simulation of Liquids (1987), "
        "sect. 3.2.2 and app. E; positions converge at order 4 on smooth problems",
        steps={"run": 0.02},
        ladders={"full": (0.5, 0.25, 0.125, 0.0625, 0.02), "quick": (0.25, 0.0625)},
        corrector=(1 / 6, 5 / 6, 1.0, 1 / 3)),
    "dop853": Integrator(
        "dop853", "dop853", 8, 12,
        "Dormand-Prince 8(5,3), scipy.integrate.DOP853; adaptive at rtol 1e-12 by "
        "default, fixed steps when dt is given (Hairer, Norsett & Wanner, vol. I, II.10)",
        # "run" 0.5 sets the sampling; the step itself is adaptive at rtol.  The hard
        # scenes run one tolerance: dop853 (scipy, whole chain) is ~10x dearer there
        steps={"run": 0.5}, knob="rtol", rtol=1e-12,
        ladders={"full": (1e-6, 1e-10), "hard": (1e-6,), "quick": (1e-8,)}),
}
