"""No RuntimeWarning reaches a user (issue 14): an overflowing contact law is inf, silently,
and the commands that meet it still keep the exit-code contract."""

import warnings

import numpy as np

from granaudit.cli import main
from numerics.chain import ContactLaw, relative_force, relative_potential
from numerics.scene import Scene


def test_overflowing_contact_law_is_inf_without_a_warning():
    law = ContactLaw.of(Scene(p=1e6, N=10))
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert relative_force(np.array(1.0), law) == np.inf  # (1 + 1)^1e6 - 1
        assert relative_potential(np.array(1.0), law) == np.inf


def test_the_largest_p_plans_and_runs_without_a_warning(capsys):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert main(["simulate", "--p", "1e6", "--N", "20", "--json"]) in (0, 1)
    assert "Warning" not in capsys.readouterr().err
