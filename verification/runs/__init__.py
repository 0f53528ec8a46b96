"""Many points through one cached-grid runner (verification/runs/grid.py): sweeps of the
depth fit, grids of depth studies, and the dask cluster that can run either."""
