"""granaudit/progress.py: the one progress reporter takes every callback shape in use."""

from granaudit.progress import ProgressBar


def test_stages_ticks_and_notes(capsys):
    with ProgressBar() as bar:
        tick = bar.stage("integrating")  # numerics and the sweep: (done, total)
        tick(0, 10)
        tick(10, 10)
        bar.tick("figures", 1, 3)  # the report: (stage, done, total)
        bar.tick("figures", 3, 3)
        bar.note("p4_weak: pefrl 0.25")  # a long study: a line on stderr
    err = capsys.readouterr().err
    assert "p4_weak: pefrl 0.25" in err
    tasks = {t.description: t for t in bar._bar.tasks}
    assert tasks["integrating"].completed == 10 and tasks["figures"].completed == 3
