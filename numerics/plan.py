"""The Plan and the time scales it is made from (the planner, numerics/planner.py, makes
it: design.md, "Model only what a scene needs").

Time scales come from the linearized chain [HJK eq. 3] with the stiffness of contact n,
mu_n = p eta^(1/p) (n m g)^(1-1/p): the front reaches grain n at
t_front(n) = integral_0^n dn' / sqrt(mu(n')/m) (a planning estimate, not a claim under
audit), and the fastest mode is omega_max = 2 sqrt(mu_max/m).

At g = 0 (the horizontal chain) there is no precompression and no static stiffness: the
plan takes the absolute-overlap model (numerics/chain.py), omega_max from the impulse's own
compression, and the front from the solitary wave's speed V(v_i) of theory/solitary_wave.py.

A Plan carries its scene and contact law and is what numerics/trajectory.simulate runs.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields

import numpy as np

from numerics.chain import ABSOLUTE, ContactLaw, contact_stiffness, relative_potential
from numerics.front_window import FrontWindow, GrainWindows
from numerics.scene import Scene

PASS_FACTOR = 0.2  # the leading peak reaches grain n by ~1.01 t_front(n) (measured, p = 1..6)
SAMPLES_PER_FAST_PERIOD = 25  # recording resolution, per period 2 pi/omega_max
RECORD_PER_DECADE = 16  # default recorded grains: geometric in depth
ENERGY_EVERY = 8  # energy every 8th sample: ~3 checks per fastest period, ~3% of the cost
SNAPSHOTS = 5  # default snapshots, evenly spaced up to the deepest front time
# g = 0: the solitary wave launched by v_i travels at V(v_m), v_m < v_i; measured
# V/V(v_i) = 0.84-0.99 (p = 1..10, N = 300; the same at every v_i: the chain has no length
# scale), so the front estimate is V(v_i) times SOLITARY_SLOWER below the slowest measured
SOLITARY_SLOWER = 0.8


@dataclass(frozen=True)
class Plan:
    """What will be integrated: step, end time, samples, recorded grains, window, and the
    scene and contact law it was made for (built once, handed to the kernels)."""

    integrator: str
    dt: float
    steps: int
    sample_every: int
    samples: int  # recorded rows after t = 0
    energy_every: int  # energy at every energy_every-th recorded row
    t_end: float
    record: tuple[int, ...]  # grain numbers 1..N
    snapshots: tuple[float, ...]  # the snapshot times asked or chosen
    snapshot_rows: tuple[int, ...]  # ... and the recorded rows nearest them
    window: bool
    omega_max: float
    t_front_deepest: float
    rtol: float | None
    purpose: str
    reasons: tuple[str, ...]
    scene: Scene = field(repr=False, compare=False)
    law: ContactLaw = field(repr=False, compare=False)
    # a depth study (numerics/depth_plan.py): the window that follows the front, the
    # grains' own recording windows (rows are then steps), the force law integrated
    front: FrontWindow | None = None
    recording: GrainWindows | None = None
    model: str = "nonlinear"

    @property
    def sample_dt(self) -> float:
        return self.dt * self.sample_every

    @property
    def energy_dt(self) -> float:
        return self.sample_dt * self.energy_every

    def to_dict(self) -> dict:
        d = {f.name: getattr(self, f.name) for f in fields(self) if f.name not in ("scene", "law")}
        for key in ("front", "recording"):
            d[key] = asdict(d[key]) if d[key] is not None else None
        d["sample_dt"] = self.sample_dt
        d["energy_dt"] = self.energy_dt
        return d


def solitary_speed(scene: Scene) -> float:
    """g = 0: the long-wave solitary wave's speed at v_m = v_i, grains per time
    (theory/solitary_wave.py through its lambdify bridge)."""
    from theory.solitary_wave import numeric_speed

    return float(numeric_speed()(scene.p, scene.eta / scene.m, scene.v_i))


def front_time(scene: Scene, n: float) -> float:
    """t_front(n) = integral_0^n dn'/c(n'), c(n) = sqrt(mu(n)/m), mu(n) = C n^(1-1/p);
    at g = 0 n/(SOLITARY_SLOWER V(v_i)), the solitary wave's."""
    if scene.g == 0:
        return n / (SOLITARY_SLOWER * solitary_speed(scene))
    c_coef = scene.p * scene.eta ** (1 / scene.p) * (scene.m * scene.g) ** (1 - 1 / scene.p)
    expo = (1 + 1 / scene.p) / 2
    return math.sqrt(scene.m / c_coef) * n ** expo / expo


def top_compression(scene: Scene, law: ContactLaw) -> float:
    """Relative compression r of contact 1 if all of m v_i^2/2 went into it (bisection)."""
    target = 0.5 * scene.v_i ** 2 / (law.load[0] * law.delta0[0])
    lo, hi = 0.0, 1.0
    while float(relative_potential(np.array(hi), law)) < target:
        hi *= 2.0
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if float(relative_potential(np.array(mid), law)) < target:
            lo = mid
        else:
            hi = mid
    return hi


def omega_max(scene: Scene, law: ContactLaw) -> float:
    """2 sqrt(mu_max/m): the static stiffest contact, or the top one under the impulse
    (g = 0: the top contact holding all of m v_i^2/2, p eta delta_top^(p-1); no static one)."""
    r = top_compression(scene, law)
    if law.kind == ABSOLUTE:
        return 2.0 * math.sqrt(scene.p * scene.eta * r ** (scene.p - 1) / scene.m)
    mu = float(contact_stiffness(scene).max())
    mu_top = scene.p * scene.eta * (law.delta0[0] * (1 + r)) ** (scene.p - 1)
    return 2.0 * math.sqrt(max(mu, mu_top) / scene.m)


def absolute_reason(scene: Scene, law: ContactLaw, w_max: float) -> str:
    """Why g = 0 is integrated on absolute overlaps, and where its time scales come from."""
    return (f"g = 0: absolute-overlap model, F = eta max(delta, 0)^p with delta the absolute "
            "overlap, every contact initially just touching (no precompression: relative "
            f"strains delta/delta0 degenerate); omega_max = {w_max:.4g} from the impulse's own "
            f"compression delta_top = {top_compression(scene, law):.4g} (no static stiffness "
            f"exists); front at {SOLITARY_SLOWER:g} V(v_i) = "
            f"{SOLITARY_SLOWER * solitary_speed(scene):.4g} grains per time, the solitary "
            "wave's speed [theory/solitary_wave.py]")


def default_record(N: int) -> tuple[int, ...]:
    """Grains 1..N geometrically spaced, RECORD_PER_DECADE per decade, always N."""
    count = int(math.ceil(RECORD_PER_DECADE * math.log10(N))) + 1
    grains = np.unique(np.round(np.geomspace(1, N, count)).astype(int))
    return tuple(int(n) for n in grains)


def sampling(dt: float, w_max: float, t_end: float) -> tuple[int, int]:
    """(steps per sample, samples) for step ``dt`` up to ``t_end``: SAMPLES_PER_FAST_PERIOD
    samples per fastest period, the last sample at or just past t_end."""
    every = max(1, int(round(2 * math.pi / w_max / SAMPLES_PER_FAST_PERIOD / dt)))
    return every, max(1, int(math.ceil(t_end / (dt * every) - 1e-9)))


def commensurate_step(dt: float, w_max: float, t_end: float, K: int) -> float:
    """The largest step <= dt that ends at t_end after a multiple of K samples."""
    for _ in range(8):
        every, samples = sampling(dt, w_max, t_end)
        if samples % K == 0:
            return t_end / (samples * every)
        dt = t_end / (K * math.ceil(samples / K) * every)
    raise ValueError(f"no step commensurate with {K} common intervals near dt = {dt:g}")


def front_snapshots(scene: Scene, shallowest: float, deepest: float,
                    count: int) -> tuple[float, ...]:
    """``count`` snapshot times geometric between the front's arrivals at grain
    ``shallowest`` (at least grain 2) and grain ``deepest`` (the depth fit's and the depth
    study's schedule)."""
    t0 = front_time(scene, max(2.0, shallowest))
    t1 = front_time(scene, deepest)
    return tuple(float(t) for t in np.geomspace(t0, t1, count))
