"""Joins theory and numerics: observables, fits, sweeps, verdicts, precision studies."""
