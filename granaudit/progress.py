"""The progress reporter of every long subcommand: one rich bar on stderr, a task per stage.

Transient (it disappears when done) and interruptible: Ctrl-C leaves through ``__exit__``.
``stage(name)`` gives the ``(done, total)`` callback of numerics and the sweep; ``tick``
is the ``(stage, done, total)`` callback of the report; ``note`` prints a line above it.
"""

from __future__ import annotations

from collections.abc import Callable


class ProgressBar:
    """``with ProgressBar() as bar: run(progress=bar.stage("integrating"))``."""

    def __init__(self) -> None:
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TimeElapsedColumn

        self._bar = Progress("[progress.description]{task.description}", BarColumn(),
                             MofNCompleteColumn(), TimeElapsedColumn(),
                             console=Console(stderr=True), transient=True)
        self._tasks: dict[str, int] = {}

    def __enter__(self) -> ProgressBar:
        self._bar.__enter__()
        return self

    def __exit__(self, *exc) -> None:
        self._bar.__exit__(*exc)

    def tick(self, stage: str, done: int, total: int | None) -> None:
        """Stage ``stage`` has ``done`` of ``total`` units (None: unknown yet)."""
        if stage not in self._tasks:
            self._tasks[stage] = self._bar.add_task(stage, total=total)
        self._bar.update(self._tasks[stage], completed=done, total=total)

    def stage(self, name: str) -> Callable[[int, int], None]:
        """The ``(done, total)`` callback of one stage."""
        self.tick(name, 0, None)
        return lambda done, total: self.tick(name, done, total)

    def note(self, text: str) -> None:
        """A line on stderr above the bar (what a long study is doing now)."""
        self._bar.console.print(f"  {text}", highlight=False)
