"""The report's data: the bundle of every result, its jobs, its stages, its provenance."""
