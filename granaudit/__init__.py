"""granaudit command line: thin presentation over theory, numerics, verification, report."""
