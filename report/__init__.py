"""Reads verification results and writes the LaTeX/PDF audit report; computes nothing new."""
