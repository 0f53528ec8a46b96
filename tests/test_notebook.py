"""examples/audit.ipynb, the notebook a physicist opens first: stored without outputs, and
run as Jupyter runs it (nbclient, an IPython kernel) with every cell free of errors and
every plot drawn."""

import pathlib
import time

import nbformat
import pytest

NOTEBOOK = pathlib.Path(__file__).resolve().parents[1] / "examples" / "audit.ipynb"


def code_cells(nb) -> list:
    return [c for c in nb.cells if c.cell_type == "code"]


def test_notebook_is_stored_without_outputs():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    nbformat.validate(nb)
    for cell in code_cells(nb):
        assert cell.outputs == [] and cell.execution_count is None, cell.source[:60]


def test_notebook_uses_granaudit_as_ga_only():
    sources = [c.source for c in code_cells(nbformat.read(NOTEBOOK, as_version=4))]
    assert sources[0].startswith("import granaudit as ga")
    imports = [ln.split()[1] for s in sources for ln in s.splitlines()
               if ln.startswith(("import ", "from "))]
    assert set(imports) <= {"granaudit", "tempfile"}, imports  # no project module behind ga


@pytest.mark.slow
def test_notebook_runs_without_error_and_draws_its_plots(tmp_path, monkeypatch):
    from nbclient import NotebookClient

    monkeypatch.setenv("GRANAUDIT_CACHE", str(tmp_path / "cache"))  # cold: the user's first run
    monkeypatch.setenv("JUPYTER_PLATFORM_DIRS", "1")  # jupyter_core's future paths: no warning
    nb = nbformat.read(NOTEBOOK, as_version=4)
    start = time.perf_counter()
    # CellExecutionError on any cell's error; 600 s: a cold run takes about 15 s here
    NotebookClient(nb, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(tmp_path)}}).execute()
    wall = time.perf_counter() - start
    print(f"examples/audit.ipynb ran in {wall:.1f} s")
    cells = code_cells(nb)
    assert all(o.output_type != "error" for c in cells for o in c.outputs)
    plots = [c for c in cells if "ga.plot_" in c.source]
    assert len(plots) == 3
    for cell in plots:
        assert any("image/png" in o.get("data", {}) for o in cell.outputs), cell.source[:60]
    text = "".join(o.get("text", "") for c in cells for o in c.outputs)
    assert "h -> oo" in text and "A_max" in text and "LAMMPS" in text
