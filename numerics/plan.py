"""The plan: the smallest run that answers a scene, and why (design.md, "Model only what
a scene needs").

Time scales come from the linearized chain [HJK eq. 3] with the stiffness of contact n,
mu_n = p eta^(1/p) (n m g)^(1-1/p): the front reaches grain n at
t_front(n) = integral_0^n dn' / sqrt(mu(n')/m) (a planning estimate, not a claim under
audit), and the fastest mode is omega_max = 2 sqrt(mu_max/m).

At g = 0 (the horizontal chain) there is no precompression and no static stiffness: the
plan takes the absolute-overlap model (numerics/chain.py), omega_max from the impulse's own
compression, and the front from the solitary wave's speed V(v_i) of theory/solitary_wave.py.

The plan is made for a purpose (numerics/purpose.py: a plain run, a depth fit, a
work-precision point, a depth study in numerics/depth_plan.py); the steps come from the
integrator registry (numerics/integrators.py).  A Plan carries its scene and contact law
and is what numerics/trajectory.simulate runs.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, fields

import numpy as np

from numerics.chain import ABSOLUTE, ContactLaw, contact_stiffness, relative_potential
from numerics.front_window import FrontWindow, GrainWindows
from numerics.integrators import INTEGRATORS, Integrator
from numerics.purpose import RUN, DepthFit, DepthStudy, Purpose, WorkPrecisionPoint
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


def frontier_choice(scene: Scene):
    """The frontier's (integrator, step) for ``scene.accuracy`` (numerics/frontier.py);
    None without an accuracy, or when integrator and dt are both given (they win)."""
    if scene.accuracy is None or (scene.integrator != "auto" and scene.dt is not None):
        return None
    if scene.g == 0:
        raise ValueError("accuracy at g = 0 is refused: the frontier (numerics/frontier.json) "
                         "was measured on the precompressed chain, and at g = 0 the force is "
                         "only C^1 at touching (the schemes' orders drop): give dt instead")
    from numerics.frontier import choose

    return choose(scene.accuracy, None if scene.integrator == "auto" else scene.integrator)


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


def choose_record(scene: Scene, purpose: Purpose) -> tuple[int, ...]:
    """The scene's grains, else geometric in depth (down to ``deepest`` N for a depth fit)."""
    if scene.record is not None:
        return scene.record
    if isinstance(purpose, DepthFit):
        return tuple(n for n in default_record(scene.N) if n <= purpose.deepest * scene.N)
    return default_record(scene.N)


def choose_snapshots(scene: Scene, purpose: Purpose, t_end: float) -> tuple[float, ...]:
    """The scene's times, else geometric between the front's arrivals (depth fit), else
    SNAPSHOTS evenly spaced up to the front's arrival at the wall (or t_end)."""
    if scene.snapshots is not None:
        return scene.snapshots
    if isinstance(purpose, DepthFit):
        t0 = front_time(scene, max(2.0, scene.N * purpose.shallowest_fraction))
        t1 = front_time(scene, purpose.deepest * scene.N)
        return tuple(float(t) for t in np.geomspace(t0, t1, purpose.snapshots))
    last = min(front_time(scene, scene.N), t_end)
    return tuple(last * k / SNAPSHOTS for k in range(1, SNAPSHOTS + 1))


def choose_step(scene: Scene, purpose: Purpose, scheme: Integrator, choice, w_max: float,
                t_end: float) -> tuple[float, list[str]]:
    """dt and why: as asked, the frontier's, the purpose's registered step, or the
    work-precision knob shrunk onto the common grid."""
    if scene.dt is not None:
        return scene.dt, [f"dt = {scene.dt:g} as asked"]
    if choice is not None and choice.knob == "dt_omega":
        return choice.value / w_max, [f"dt = {choice.value:.4g}/omega_max, omega_max = "
                                      f"{w_max:.4g} (from the frontier)"]
    if isinstance(purpose, WorkPrecisionPoint) and scheme.family != "dop853":
        dt = commensurate_step(purpose.knob / w_max, w_max, t_end, purpose.K)
        return dt, [f"dt = {dt:g}: dt omega_max = {purpose.knob:g} shrunk onto "
                    f"{purpose.K} common intervals ({purpose.name})"]
    which = purpose.name if choice is None and purpose.name in scheme.steps else "run"
    factor = scheme.steps[which]
    label = "default" if which == "run" else f"{which!r} step"
    return factor / w_max, [f"dt = {factor:g}/omega_max, omega_max = 2 sqrt(mu_max/m) = "
                            f"{w_max:.4g} ({scheme.name} {label})"]


def choose_rtol(scene: Scene, purpose: Purpose, scheme: Integrator, choice) -> float | None:
    """dop853's adaptive tolerance (None: fixed steps, or not dop853)."""
    if scheme.family != "dop853" or scene.dt is not None:
        return None
    if choice is not None and choice.knob == "rtol":
        return choice.value
    return purpose.knob if isinstance(purpose, WorkPrecisionPoint) else scheme.rtol


def make_plan(scene: Scene, purpose: Purpose = RUN) -> Plan:
    """Choose dt, end time, sampling, recorded grains and window for ``scene`` used for
    ``purpose`` (numerics/purpose.py); what the scene gives explicitly wins."""
    if isinstance(purpose, DepthStudy):
        from numerics.depth_plan import depth_study_plan

        return depth_study_plan(scene, purpose)
    law = ContactLaw.of(scene)
    choice = frontier_choice(scene)
    scheme = INTEGRATORS[choice.method if choice else scene.integrator]
    record = choose_record(scene, purpose)
    w_max = omega_max(scene, law)
    reasons = [choice.reason] if choice else []
    if law.kind == ABSOLUTE:
        reasons.append(absolute_reason(scene, law, w_max))
    if purpose.name != RUN.name:
        reasons.append(f"purpose: {purpose.name}")
    t_front = front_time(scene, record[-1])
    if isinstance(purpose, WorkPrecisionPoint) and scene.t_end is None:
        raise ValueError("a work-precision point needs the scene's t_end (its common grid)")
    t_end = scene.t_end if scene.t_end is not None else (1 + PASS_FACTOR) * t_front
    dt, why = choose_step(scene, purpose, scheme, choice, w_max, t_end)
    reasons += why
    if scene.dt is not None and dt * w_max >= 2.0 and scheme.family != "dop853":
        reasons.append(f"warning: dt omega_max = {dt * w_max:.3g} >= 2, beyond the linear "
                       "stability limit of explicit schemes")
    if scene.t_end is not None:
        reasons.append(f"t_end = {t_end:g} as asked")
    else:
        reasons.append(f"t_end = {1 + PASS_FACTOR:g} t_front(grain {record[-1]}) = {t_end:.4g}: "
                       "the leading pulse has passed the deepest recorded grain")
    every, samples = sampling(dt, w_max, t_end)
    steps = samples * every
    if scene.t_end is not None:  # end exactly at the asked time: shrink dt by < 1 sample
        dt = t_end / steps
        reasons.append(f"dt adjusted to {dt:.6g} so that {steps} steps end at t_end exactly")
    reasons.append(f"{steps} steps, a sample every {every} steps "
                   f"({SAMPLES_PER_FAST_PERIOD} per fastest period)")
    snaps = choose_snapshots(scene, purpose, t_end)
    rows = tuple(sorted({min(samples, int(round(t / (dt * every)))) for t in snaps}))
    window = scene.window and scheme.family != "dop853"
    reasons.append("active window: only grains the front has reached are integrated"
                   if window else "all grains integrated at every step")
    return Plan(
        integrator=scheme.name, dt=dt, steps=steps, sample_every=every, samples=samples,
        energy_every=ENERGY_EVERY, t_end=steps * dt, record=tuple(record), snapshots=snaps,
        snapshot_rows=rows, window=window, omega_max=w_max, t_front_deepest=t_front,
        rtol=choose_rtol(scene, purpose, scheme, choice), purpose=purpose.name,
        reasons=tuple(reasons), scene=scene, law=law,
    )
