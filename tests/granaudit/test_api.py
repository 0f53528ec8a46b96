"""The Python API (granaudit/__init__.py): each name is the object where it lives, imported
on first use; results' to_dict() is the command line's JSON; README's examples run."""

import importlib
import json
import pathlib
import re
import subprocess
import sys

import pytest

import granaudit as ga
from granaudit.cli import main
from store.cache import json_safe

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"


def test_every_name_is_the_object_where_it_lives():
    for command in ("simulate", "sweep"):  # subcommands named like API functions
        importlib.import_module(f"granaudit.commands.{command}")
    for name, home in ga.API.items():
        assert getattr(ga, name) is getattr(importlib.import_module(home), name), name
    assert set(ga.API) <= set(dir(ga)) and ga.__all__ == sorted(ga.API)


def test_an_unknown_name_is_an_attribute_error():
    with pytest.raises(AttributeError, match="no attribute 'Sceen'"):
        ga.Sceen  # noqa: B018


def test_import_and_help_load_no_numpy():
    code = ("import sys, granaudit, granaudit.cli; granaudit.cli.build_parser(); "
            "print(sorted(m for m in ('numpy', 'sympy', 'scipy') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout
    assert out.strip() == "[]"


def without(doc, keys=("wall_s", "ns_per_contact_step", "seconds")):
    """A document less its timings (they differ between two runs)."""
    if isinstance(doc, dict):
        return {k: without(v, keys) for k, v in doc.items() if k not in keys}
    if isinstance(doc, list):
        return [without(v, keys) for v in doc]
    return doc


def cli_json(capsys, *argv) -> dict:
    assert main([*argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_trajectory_to_dict_is_simulate_json(capsys):
    traj = ga.simulate(ga.Scene(N=60, t_end=2.0))
    doc = json_safe(traj.to_dict() | {"peaks": ga.leading_peaks(traj)})
    assert without(doc) == without(cli_json(capsys, "simulate", "--N", "60", "--t-end", "2"))
    assert doc["steps"] == traj.plan.steps and doc["scene"]["eta"] == traj.scene.eta


def test_audit_to_dict_is_audit_json_and_holds_each_verdicts(capsys):
    audit = ga.run_audit()
    doc = json_safe(audit.to_dict())
    assert without(doc) == without(cli_json(capsys, "audit"))
    for row, verdict in zip(doc["claims"], audit.verdicts, strict=True):
        assert row.items() >= json_safe(verdict.to_dict()).items()


def test_observables_to_dict_holds_every_series():
    traj = ga.simulate(ga.Scene(N=60, t_end=2.0))
    obs = ga.measure(traj, ga.reflection_times(traj))
    doc = json.loads(json.dumps(obs.to_dict()))  # JSON-able as it is
    for (name, reading), h in obs.depth.items():
        assert doc[name][reading]["h"] == h.tolist()
        assert doc[name][reading]["value"] == obs.value[(name, reading)].tolist()


def readme_python(block: int) -> str:
    """The ``block``-th python example of README's "From Python" section."""
    text = README.read_text()
    section = text.split("## From Python", 1)[1].split("\n## ", 1)[0]
    return re.findall(r"```python\n(.*?)```", section, flags=re.S)[block]


def test_readme_example_runs_as_written(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    exec(compile(readme_python(0), "README.md", "exec"), {"__name__": "__main__"})
    out = capsys.readouterr().out
    assert "v_max" in out and "holds" in out


@pytest.mark.slow
def test_readme_report_example_runs_as_written(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    exec(compile(readme_python(1), "README.md", "exec"), {"__name__": "__main__"})
    assert (tmp_path / "audit-report" / "audit.tex").stat().st_size > 0
    assert "audit.tex" in capsys.readouterr().out
