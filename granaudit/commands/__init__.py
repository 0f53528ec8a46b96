"""The subcommands of ``granaudit``, one module each (granaudit/cli.py dispatches): every
module has ``add_arguments(parser)`` and ``run(args) -> int``."""
