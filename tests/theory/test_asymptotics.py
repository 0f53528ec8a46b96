"""Hankel asymptotics [HJK eq. 8] [HJK eq. 9] [HJK eq. 10] and phase/group velocity [HJK eq. 11]."""

import sympy as sp

from theory import model as M
from theory.asymptotics import group_velocity, hankel_rule_error
from theory.mode_chain import mode_chain


def test_dlmf_rule_error_scales_as_one_over_z():
    nus = [sp.Rational(2, 5), sp.Rational(1, 7)]
    e1, e2 = hankel_rule_error(nus, 200.0), hankel_rule_error(nus, 800.0)
    assert 3.5 < e1 / e2 < 4.5  # first correction ~ 1/z: a factor 4 between z = 200 and 800


def test_phase_velocity_is_local_sound_speed():
    v = mode_chain().phase.v_ph
    c1 = M.a * sp.sqrt(M.mu_1 / M.m)
    local = M.a * sp.sqrt(M.mu_1 * (M.h / M.a) ** (1 - 1 / M.p) / M.m)
    assert sp.simplify(sp.expand_power_base(v.subs(M.c_1, c1) / local, force=True)
                       .powsimp(force=True)) == 1


def test_group_equals_phase_in_continuum():
    g = group_velocity(mode_chain().mode.phase)
    assert g.ratio == 1 and g.curvature == 0
