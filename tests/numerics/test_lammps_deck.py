"""numerics/lammps_deck.py: the stiffness mapping, the equilibrium placement, the force table
and the deck's guards against LAMMPS's known traps (no lmp needed here)."""

import math

import numpy as np
import pytest

from numerics.chain import ContactLaw, relative_force, static_overlap
from numerics.lammps_deck import (
    TABLE_FORCE_ERROR,
    _table_force,
    data_text,
    equilibrium_heights,
    force_table,
    hertz_kn,
    input_text,
    make_deck,
    table_error,
    table_text,
)
from numerics.scene import Scene


def lammps_hertz_force(kn: float, radius_i: float, radius_j: float, r: float) -> float:
    """|F| of src/GRANULAR/pair_gran_hertz_history.cpp without damping or friction:
    ccel = kn (radsum - r)/r sqrt((radsum - r) R_i R_j/radsum), |F| = ccel r."""
    radsum = radius_i + radius_j
    ccel = kn * (radsum - r) / r * math.sqrt((radsum - r) * radius_i * radius_j / radsum)
    return ccel * r


@pytest.mark.parametrize("n", [1, 7, 200, 2000])
def test_hertz_kn_gives_granaudits_contact_force(n):
    scene = Scene(p=1.5, N=2000)
    law = ContactLaw.of(scene)
    radius = scene.diameter / 2
    for strain in (-0.3, 0.0, 1e-6, 0.5):  # opening, static, tiny, strong compression
        delta = law.delta0[n - 1] * (1 + strain)
        ours = n * scene.m * scene.g * (1 + float(relative_force(np.array(strain), law)))
        theirs = lammps_hertz_force(hertz_kn(scene), radius, radius, scene.diameter - delta)
        # 1e-9: r = diameter - delta loses log10(100/delta) ~ 5 of 16 digits in delta
        assert theirs == pytest.approx(ours, rel=1e-9)


def test_equilibrium_gaps_are_the_static_overlaps_to_one_rounding():
    scene = Scene(p=1.5, N=2000)
    z = equilibrium_heights(scene)
    realized = scene.diameter - (z[:-1] - z[1:])
    ulp = math.ulp(float(np.max(np.abs(z))))
    # each z is the z below plus its gap, rounded once (half an ulp of the largest |z|);
    # diameter - delta and back round twice more at the diameter's ulp
    bound = 0.5 * ulp + math.ulp(scene.diameter)
    assert np.max(np.abs(realized - static_overlap(scene))) <= bound
    assert abs(z.max() + z.min()) < scene.diameter  # centred: |z| <= N diameter/2


@pytest.mark.parametrize("p", [1.2, 2.0, 3.0, 6.0])
def test_table_meets_its_stated_force_error_between_grid_points(p):
    scene = Scene(p=p, N=500)
    table = force_table(scene)
    assert table.error_rel <= TABLE_FORCE_ERROR
    # an independent reading: LAMMPS's linear interpolation of F/r in r^2 at random points
    rng = np.random.default_rng(1)
    s = np.linspace(table.r_inner**2, scene.diameter**2, table.points)
    g = _table_force(np.sqrt(s), scene) / np.sqrt(s)
    probe = rng.uniform(s[0], s[-1], 20000)
    k = np.minimum(((probe - s[0]) / (s[1] - s[0])).astype(int), table.points - 2)
    frac = (probe - s[k]) / (s[1] - s[0])
    r = np.sqrt(probe)
    keep = scene.diameter - r >= table.overlap_min
    approx = r * (g[k] + frac * (g[k + 1] - g[k]))
    err = np.abs(approx[keep] / _table_force(r[keep], scene) - 1)
    # 1.01: the quarter/mid/three-quarter points bracket each interval's maximum to ~1%
    assert err.max() <= 1.01 * table.error_rel
    # the table reaches three times the deepest static overlap: LAMMPS stops below it
    reach = scene.diameter - table.r_inner
    assert reach >= 3 * static_overlap(scene)[-1] * (1 - 1e-12)  # 1e-12: the subtraction


def test_coarser_table_is_worse_as_the_error_formula_says():
    scene = Scene(p=2.0, N=500)
    t = force_table(scene)
    coarse = table_error(t.points // 4, t.r_inner, t.overlap_min, scene)
    # quadratic in the spacing: 4x coarser, ~16x the error (within the grid's end effects)
    assert 12 * t.error_rel < coarse < 20 * t.error_rel


def test_deck_guards_against_the_known_traps():
    text = input_text(make_deck(Scene(p=1.5, N=20, record=(2, 5))))
    lines = [ln.split("#")[0].strip() for ln in text.splitlines()]
    # vz[ID] and dump sorting need the atom map, declared before the atoms exist
    assert lines.index("atom_modify map array") < next(
        i for i, ln in enumerate(lines) if ln.startswith("read_data"))
    assert "thermo_modify norm no" in lines  # lj units normalize by the atom count otherwise
    assert "comm_modify vel yes" in lines  # granular styles need ghost velocities
    assert "pair_style gran/hertz/history 2828.5 0.0 0.0 0.0 0.0 0" in lines
    assert "fix wall support freeze" in lines


def test_data_file_places_the_impulse_and_unit_masses():
    scene = Scene(p=2.0, N=10, v_i=0.25)
    deck = make_deck(scene)
    text = data_text(deck)
    atoms = text.split("Atoms # sphere\n\n")[1].split("\n\nVelocities")[0].splitlines()
    assert len(atoms) == scene.N + 1
    cols = np.array([ln.split() for ln in atoms], dtype=float)
    mass = cols[:, 3] * math.pi / 6 * cols[:, 2] ** 3
    assert np.allclose(mass, scene.m, rtol=4 * np.finfo(float).eps, atol=0)  # a few roundings
    assert np.array_equal(cols[:, 6], deck.z)  # repr round-trips: positions exact
    vel = text.split("Velocities\n\n")[1].splitlines()
    assert vel[0].split()[3] == "-0.25" and all(v.split()[3] == "0.0" for v in vel[1:])


def test_table_file_header_matches_the_lammps_grid():
    deck = make_deck(Scene(p=2.0, N=30))
    head = table_text(deck).splitlines()[:8]
    assert head[3] == "CONTACT"
    n, lo, hi = head[4].split()[1], head[4].split()[3], head[4].split()[4]
    assert int(n) == deck.table.points and float(lo) == deck.table.r_inner and float(hi) == 100
    assert "np.float64" not in "".join(head)  # numbers written as plain decimals
