"""The ``granaudit`` command: one module per subcommand, dispatched from here.

Each subcommand module ``granaudit/commands/<name>.py`` has ``add_arguments(parser)`` and
``run(args) -> int``.  Exit codes (design.md): 0 success, 1 a check that ran failed,
2 bad input (one line on stderr, never a traceback).
"""

from __future__ import annotations

import argparse
import importlib
import signal
import sys

SUBCOMMANDS = {
    "audit": "every claim of the paper with its computed verdict",
    "simulate": "one scene of the discrete chain [HJK eq. 1]",
    "spectrum": "discrete against continuum normal modes [HJK eq. 3] [HJK eq. 5]",
    "exponents": "fitted depth exponents of one scene, with errors, against theory",
    "sweep": "exponents over ranges of p and v_i",
    "depth": "running exponents against depth and the exponents as h -> infinity",
    "pulse": "the leading pulse in closed form against the deep propagator",
    "check-formula": "a candidate exponent formula in p against simulations",
    "precision": "speed against error of every numerical method",
    "report": "the whole audit as LaTeX (and PDF where TeX is installed)",
    "lammps": "the scene as a LAMMPS deck; --run cross-checks the peaks against LAMMPS",
}


class _Parser(argparse.ArgumentParser):
    """argparse with the contract's one-line error and exit code 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The parser; only ``command``'s module is imported (start-up stays fast)."""
    parser = _Parser(prog="granaudit", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    for name, help_text in SUBCOMMANDS.items():
        cmd = sub.add_parser(name, help=help_text, description=help_text)
        if name == command:
            module = importlib.import_module(f"granaudit.commands.{name.replace('-', '_')}")
            cmd.add_argument("--json", action="store_true", help="print one JSON document")
            module.add_arguments(cmd)
            cmd.set_defaults(_run=module.run)
    return parser


def _terminate(signum, frame):
    """SIGTERM takes the same clean path as Ctrl-C: caches and outputs stay consistent."""
    raise KeyboardInterrupt


def main(argv: list[str] | None = None) -> int:
    from concurrent.futures import BrokenExecutor  # a worker process or dask worker lost

    from numerics.trajectory import NumericalFailure

    argv = sys.argv[1:] if argv is None else list(argv)
    command = next((a for a in argv if a in SUBCOMMANDS), None)
    parser = build_parser(command)
    args, extra = parser.parse_known_args(argv)
    if extra and not getattr(args, "_takes_extra", False):
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    args._extra = extra  # check-formula: a formula starting with '-' looks like an option
    previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        return args._run(args)
    except (ValueError, TypeError) as exc:
        print(f"granaudit {args.command}: error: {_one_line(exc)}", file=sys.stderr)
        return 2
    except (NumericalFailure, BrokenExecutor) as exc:
        print(f"granaudit {args.command}: failed: {_one_line(exc)}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"granaudit {args.command}: interrupted", file=sys.stderr)
        return 130
    finally:
        signal.signal(signal.SIGTERM, previous)


def _one_line(exc: Exception) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__
