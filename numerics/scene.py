"""What a run is asked for: the paper's chain, its impulse and what to record.

Indexing, used the same way everywhere in granaudit (theory and numerics):

* grains ``n = 1 .. N`` counted from the top; grain 1 is the free top grain that
  receives the impulse ``v_i``, grain N rests on a fixed wall;
* contact ``n`` lies *below* grain ``n``: between grains n and n+1, and for n = N
  between grain N and the wall.  It carries the weight of grains 1..n, so its static
  load is ``n m g`` and its static overlap is ``delta_n = (n m g / eta)^(1/p)``
  [HJK eq. 19, "mgn = eta delta_n^p"];
* arrays are 0-based: grain n is index ``n - 1``, contact n is index ``n - 1``.

At g = 0 (the horizontal chain) there is no precompression: every contact starts just
touching, ``delta_n = 0``, and the state is the displacement from that touching position
(numerics/chain.py, the absolute-overlap model).

This is the paper's contact numbering of the text after [HJK eq. 1]
("delta_n = Delta0 - (z_{n+1} - z_n)").  [HJK eq. 3] instead attaches mu_n to the
bond *above* grain n; theory/ states and checks that shift.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

P_RANGE = (0.5, 1e6)  # contact exponents supported (the paper's are 1 <= p <= 6)
V_I_MAX = 1e3  # |v_i|: 1 already opens contacts; beyond 1e3 the chain flies apart


def _finite_positive(name: str, value: float) -> None:
    if not isinstance(value, (int, float)) or isinstance(value, bool):
        raise ValueError(f"{name} must be a number, got {value!r}")
    if not math.isfinite(value) or value <= 0:
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")


@dataclass(frozen=True)
class Scene:
    """One chain run in the paper's program units (g = 1, m = 1, diameter 100, b = 5657).

    ``eta = (1 + p) b`` as in the text before [HJK eq. 19]; ``record`` are grain numbers
    (1-based, see the module docstring); ``snapshots`` are times.  ``None`` leaves the
    choice to the Plan.  ``dt = None`` lets the plan choose the step.
    """

    p: float = 1.5
    b: float = 5657.0
    m: float = 1.0
    g: float = 1.0
    diameter: float = 100.0
    N: int = 2000
    v_i: float = 0.1
    record: tuple[int, ...] | None = None
    snapshots: tuple[float, ...] | None = None
    integrator: str = "verlet"
    dt: float | None = None
    t_end: float | None = None
    bottom: str = field(default="wall")
    window: bool = True  # integrate only the grains the front has reached (exact)
    energy_tol: float = 1e-2  # relative energy drift beyond which the run has failed
    # relative trajectory error to meet (numerics/frontier.py); None: the integrator's own
    # registered step.  With integrator "auto" the plan also picks the integrator.
    accuracy: float | None = None

    def __post_init__(self) -> None:
        for name in ("p", "b", "m", "diameter"):
            _finite_positive(name, getattr(self, name))
        if not P_RANGE[0] <= self.p <= P_RANGE[1]:
            raise ValueError(f"p must be in [{P_RANGE[0]:g}, {P_RANGE[1]:g}], got {self.p!r}")
        self._check_gravity()
        if not isinstance(self.N, int) or isinstance(self.N, bool) or self.N < 2:
            raise ValueError(f"N must be an integer >= 2, got {self.N!r}")
        if not isinstance(self.v_i, (int, float)) or not abs(self.v_i) <= V_I_MAX:
            raise ValueError(f"v_i must be a number with |v_i| <= {V_I_MAX:g}, got {self.v_i!r}")
        if self.dt is not None:
            _finite_positive("dt", self.dt)
        if self.t_end is not None:
            _finite_positive("t_end", self.t_end)
        _finite_positive("energy_tol", self.energy_tol)
        if self.bottom != "wall":
            raise ValueError(f"bottom must be 'wall' (the last grain rests on a fixed wall), "
                             f"got {self.bottom!r}")
        self._check_record()
        self._check_snapshots()
        from numerics.integrators import INTEGRATORS

        if self.accuracy is not None:
            _finite_positive("accuracy", self.accuracy)
            if not self.accuracy < 1:
                raise ValueError(f"accuracy must be < 1 (a relative error), got {self.accuracy!r}")
        if self.integrator not in INTEGRATORS and not (self.integrator == "auto"
                                                       and self.accuracy is not None):
            raise ValueError(f"integrator must be one of {', '.join(INTEGRATORS)} "
                             f"(or 'auto' with an accuracy), got {self.integrator!r}")

    def _check_gravity(self) -> None:
        """g >= 0; g = 0 (no precompression) needs p >= 1 and a pushing impulse v_i > 0."""
        g = self.g
        if not isinstance(g, (int, float)) or isinstance(g, bool) or not math.isfinite(g) \
                or g < 0:
            raise ValueError(f"g must be a finite number >= 0, got {g!r}")
        if g == 0 and self.p < 1:
            raise ValueError(f"g = 0 needs p >= 1: at p = {self.p:g} < 1 the contact stiffness "
                             "p eta delta^(p-1) is infinite at touching, no step resolves it")
        if g == 0 and isinstance(self.v_i, (int, float)) and not self.v_i > 0:
            raise ValueError(f"g = 0 needs v_i > 0: with v_i = {self.v_i!r} the top contact "
                             "opens (or nothing moves) and no wave is launched")

    def _check_record(self) -> None:
        if self.record is None:
            return
        grains = tuple(self.record)
        if not grains:
            raise ValueError("record must name at least one grain")
        for n in grains:
            if not isinstance(n, int) or isinstance(n, bool) or not 1 <= n <= self.N:
                raise ValueError(f"record grains must be integers in 1..N={self.N}, got {n!r}")
        if list(grains) != sorted(set(grains)):
            raise ValueError("record grains must be strictly increasing, without repeats")
        object.__setattr__(self, "record", grains)

    def _check_snapshots(self) -> None:
        if self.snapshots is None:
            return
        times = tuple(float(t) for t in self.snapshots)
        for t in times:
            if not math.isfinite(t) or t < 0:
                raise ValueError(f"snapshots must be finite times >= 0, got {t!r}")
        object.__setattr__(self, "snapshots", times)

    def to_dict(self) -> dict:
        """The scene as the JSON documents give it: every field, and eta."""
        return asdict(self) | {"eta": self.eta}

    @property
    def eta(self) -> float:
        """Elastic constant of [HJK eq. 1], eta = (1 + p) b (text before [HJK eq. 19])."""
        return (1.0 + self.p) * self.b
