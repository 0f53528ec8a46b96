"""The scene as a LAMMPS deck: data file, input script and (for p != 3/2) a force table.

The chain of [HJK eq. 1] in LAMMPS, units lj (m = g = 1 as the paper's program units):

* grains 1..N are atoms 1..N from the top (numerics/scene.py's indexing), a frozen support
  atom N+1 stands for the wall; all sit on the z axis, gravity along -z;
* exact equilibrium placement: the gap between grain n and the atom below is
  ``diameter - delta_n``, ``delta_n = (n m g/eta)^(1/p)`` [HJK eq. 19], so contact n carries
  n m g at t = 0; positions are centred on z = 0 (|z| <= N diameter/2 halves their rounding);
* the impulse: grain 1 starts with vz = -v_i (down; granaudit's v is along +depth, so
  v_granaudit = -vz and a_granaudit = -fz/m);
* p = 3/2: ``pair_style gran/hertz/history`` with no damping and no friction.  It applies
  F = kn sqrt(R_eff delta) delta, R_eff = R_i R_j/(R_i + R_j) (LAMMPS
  src/GRANULAR/pair_gran_hertz_history.cpp), so kn = eta/sqrt(R_eff) with R_eff = diameter/4
  gives eta delta^(3/2) [HJK eq. 1], the support being a grain of the same diameter;
* other p: ``pair_style table linear`` on a grid in r^2 (LAMMPS interpolates F/r linearly
  in r^2) with as many points as keep the relative force error under TABLE_FORCE_ERROR
  over the overlaps the scene reaches; the error actually attained is computed and stated.

Known traps the deck avoids: vz[ID]-style references need ``atom_modify map array``; lj
units normalize thermo extensive values by the atom count unless ``thermo_modify norm no``;
granular pair styles tally no pair energy (pe = 0), so nothing here reads pe.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

import numpy as np

from numerics import budget
from numerics.chain import ContactLaw, static_overlap
from numerics.plan import Plan, top_compression
from numerics.planner import make_plan
from numerics.scene import Scene
from store.atomic_file import write_text

HERTZ_P = 1.5
TABLE_FORCE_ERROR = 1e-7  # relative: at the ~1e-7 rounding floor of absolute positions
TABLE_INNER_FACTOR = 3.0  # table starts at overlap 3 x the largest expected: LAMMPS stops below
TABLE_POINTS_MAX = 2_000_000  # ~130 MB of table file; beyond it the attained error is stated
TABLE_POINTS_COARSE = 4096  # first grid, whose error predicts the one needed
DATA_FILE, INPUT_FILE, TABLE_FILE, DUMP_FILE = "chain.data", "in.chain", "contact.table", "v.dump"
TABLE_KEYWORD = "CONTACT"


@dataclass(frozen=True)
class ForceTable:
    """The tabulated contact: points on an r^2 grid from r_inner to the diameter."""

    points: int
    r_inner: float
    overlap_min: float  # smallest overlap the stated error covers
    error_rel: float  # max relative force error over [overlap_min, diameter - r_inner]


@dataclass(frozen=True)
class Deck:
    """Everything a LAMMPS run of ``scene`` needs, and how it maps onto granaudit's run."""

    scene: Scene
    plan: Plan
    style: str  # "gran/hertz/history" or "table"
    kn: float | None  # the Hertz style's stiffness (None for the table)
    table: ForceTable | None
    z: np.ndarray  # equilibrium heights of atoms 1..N+1 (N+1: the support)

    @property
    def rounding_floor(self) -> float:
        """Half an ulp of the largest |z|: the absolute position resolution of the run."""
        return 0.5 * math.ulp(float(np.max(np.abs(self.z))))

    def to_dict(self) -> dict:
        return {"pair_style": self.style, "kn": self.kn,
                "table": None if self.table is None else vars(self.table),
                "dt": self.plan.dt, "steps": self.plan.steps,
                "dump_every": self.plan.sample_every, "record": list(self.plan.record),
                "z_max_abs": float(np.max(np.abs(self.z))),
                "position_rounding": self.rounding_floor}


def hertz_kn(scene: Scene) -> float:
    """kn with kn sqrt(R_eff) delta^(3/2) = eta delta^(3/2) [HJK eq. 1]: R_eff = diameter/4."""
    return scene.eta / math.sqrt(scene.diameter / 4.0)


def equilibrium_heights(scene: Scene) -> np.ndarray:
    """z of atoms 1..N+1 at rest: gap diameter - delta_n below grain n [HJK eq. 19].

    Summed from the support up, so each realized gap is off by one rounding only.
    """
    gaps = scene.diameter - static_overlap(scene)
    bottom = -0.5 * float(np.sum(gaps))
    return np.cumsum(np.concatenate(([bottom], gaps[::-1])))[::-1].copy()


def _table_force(r: np.ndarray, scene: Scene) -> np.ndarray:
    """F(r) = eta (diameter - r)^p for r < diameter [HJK eq. 1]."""
    return scene.eta * np.maximum(scene.diameter - r, 0.0) ** scene.p


def table_error(points: int, r_inner: float, overlap_min: float, scene: Scene) -> float:
    """Largest relative error of LAMMPS's linear-in-r^2 interpolation of F/r, over overlaps
    >= overlap_min (checked at the midpoints and quarter points of every interval)."""
    d = scene.diameter
    s = np.linspace(r_inner**2, d**2, points)
    g = _table_force(np.sqrt(s), scene) / np.sqrt(s)
    worst = 0.0
    for frac in (0.25, 0.5, 0.75):
        sm = s[:-1] + frac * (s[1:] - s[:-1])
        rm = np.sqrt(sm)
        keep = d - rm >= overlap_min
        exact = _table_force(rm[keep], scene)
        approx = rm[keep] * (g[:-1][keep] + frac * (g[1:][keep] - g[:-1][keep]))
        worst = max(worst, float(np.max(np.abs(approx / exact - 1.0), initial=0.0)))
    return worst


def force_table(scene: Scene) -> ForceTable:
    """Grid for ``scene``: overlaps from delta_1/2 to TABLE_INNER_FACTOR x the largest reached.

    Linear interpolation errs as the square of the spacing: from the error of a coarse
    grid, predict the points that meet TABLE_FORCE_ERROR, then grow by 10% until the
    computed error meets it (or TABLE_POINTS_MAX, whose error is then what is stated).
    """
    law = ContactLaw.of(scene)
    d0 = law.delta0
    reach = max(float(d0[-1]), float(d0[0]) * (1.0 + top_compression(scene, law)))
    r_inner = scene.diameter - TABLE_INNER_FACTOR * reach
    overlap_min = 0.5 * float(d0[0])
    coarse = TABLE_POINTS_COARSE
    err = table_error(coarse, r_inner, overlap_min, scene)
    points = coarse
    if err > TABLE_FORCE_ERROR:
        points = min(TABLE_POINTS_MAX,
                     int(math.ceil(coarse * math.sqrt(err / TABLE_FORCE_ERROR))) + 1)
        err = table_error(points, r_inner, overlap_min, scene)
    while err > TABLE_FORCE_ERROR and points < TABLE_POINTS_MAX:
        points = min(TABLE_POINTS_MAX, int(1.1 * points) + 1)
        err = table_error(points, r_inner, overlap_min, scene)
    return ForceTable(points, r_inner, overlap_min, err)


def make_deck(scene: Scene) -> Deck:
    """The deck for ``scene`` with granaudit's own plan (same dt, steps and sampling);
    a chain beyond this machine's memory is refused first (numerics/budget.py)."""
    budget.check_size(scene)
    plan = make_plan(scene)
    if scene.p == HERTZ_P:
        return Deck(scene, plan, "gran/hertz/history", hertz_kn(scene), None,
                    equilibrium_heights(scene))
    return Deck(scene, plan, "table", None, force_table(scene), equilibrium_heights(scene))


def data_text(deck: Deck) -> str:
    """The data file, atom_style sphere: id type diameter density x y z; unit masses."""
    s = deck.scene
    n = s.N
    density = s.m / (math.pi / 6.0 * s.diameter**3)
    half = 0.5 * (n * s.diameter + 2 * s.diameter)
    lines = [f"granaudit chain p = {s.p!r}, v_i = {s.v_i!r}, N = {n}", "",
             f"{n + 1} atoms", "2 atom types", "",
             f"{-s.diameter!r} {s.diameter!r} xlo xhi", f"{-s.diameter!r} {s.diameter!r} ylo yhi",
             f"{-half!r} {half!r} zlo zhi", "", "Atoms # sphere", ""]
    lines += [f"{i + 1} {1 if i < n else 2} {s.diameter!r} {density!r} 0 0 {float(z)!r}"
              for i, z in enumerate(deck.z)]
    lines += ["", "Velocities", ""]
    lines += [f"{i + 1} 0 0 {(-s.v_i if i == 0 else 0.0)!r} 0 0 0" for i in range(n + 1)]
    return "\n".join(lines) + "\n"


def table_text(deck: Deck) -> str:
    """The force table: N points on the r^2 grid (LAMMPS uses them as given: no spline)."""
    t, s = deck.table, deck.scene
    rsq = np.linspace(t.r_inner**2, s.diameter**2, t.points)
    r = np.sqrt(rsq)
    f = _table_force(r, s)
    e = s.eta * np.maximum(s.diameter - r, 0.0) ** (s.p + 1) / (s.p + 1)
    head = [f"# F = eta (d - r)^p, p = {s.p!r}, eta = {s.eta!r}, d = {s.diameter!r}",
            f"# relative force error <= {t.error_rel:.3g} for overlaps >= {t.overlap_min:.6g}",
            "", TABLE_KEYWORD, f"N {t.points} RSQ {t.r_inner!r} {s.diameter!r}", ""]
    body = [f"{i + 1} {float(r[i])!r} {float(e[i])!r} {float(f[i])!r}" for i in range(t.points)]
    return "\n".join(head + body) + "\n"


def _file(folder: str, name: str) -> str:
    """A file of the deck as a LAMMPS argument: bare in the deck itself, quoted under a
    folder (an in-process run reads the files from there, whatever its working directory)."""
    return name if not folder else '"' + os.path.join(os.path.abspath(folder), name) + '"'


def setup_lines(deck: Deck, folder: str = "") -> list[str]:
    """The commands before the sampling and the run: system, contacts, fixes, time step."""
    s, plan = deck.scene, deck.plan
    rec = " ".join(str(n) for n in plan.record)
    if deck.style == "table":
        pair = [f"pair_style table linear {deck.table.points}",
                f"pair_coeff * * {_file(folder, TABLE_FILE)} {TABLE_KEYWORD} {s.diameter!r}"]
    else:
        pair = [f"pair_style gran/hertz/history {deck.kn!r} 0.0 0.0 0.0 0.0 0",
                "pair_coeff * *"]
    return [
        f"# granaudit scene p = {s.p!r}, v_i = {s.v_i!r}, N = {s.N} [HJK eq. 1]",
        "units lj", "atom_style sphere", "dimension 3", "boundary f f f",
        "atom_modify map array  # vz[ID] references and dump sorting need the atom map",
        "processors 1 1 *", "comm_modify vel yes",
        f"read_data {_file(folder, DATA_FILE)}",
        *pair,
        "neighbor 1.0 bin", "neigh_modify every 1 delay 0 check yes",
        f"group grains id 1:{s.N}", f"group support id {s.N + 1}", f"group recorded id {rec}",
        "fix move grains nve", f"fix g grains gravity {s.g!r} vector 0 0 -1",
        "fix line grains setforce 0.0 0.0 NULL", "fix wall support freeze",
        f"timestep {plan.dt!r}",
        "thermo_style custom step ke pe etotal",
        "thermo_modify norm no  # lj units would divide ke by the atom count",
        f"thermo {max(1, plan.steps // 10)}"]


def input_text(deck: Deck) -> str:
    """The input script: runs unchanged under ``mpirun -np K lmp -in in.chain``."""
    plan = deck.plan
    return "\n".join([
        *setup_lines(deck),
        f"dump vel recorded custom {plan.sample_every} {DUMP_FILE} id z vz fz",
        "dump_modify vel sort id format float %.17g",
        f"run {plan.steps}", ""])


def write_deck(deck: Deck, folder: str) -> list[str]:
    """Write data, input (and table) into ``folder``; returns the paths written."""
    os.makedirs(folder, exist_ok=True)
    files = {DATA_FILE: data_text(deck), INPUT_FILE: input_text(deck)}
    if deck.table is not None:
        files[TABLE_FILE] = table_text(deck)
    return [str(write_text(os.path.join(folder, name), text)) for name, text in files.items()]
