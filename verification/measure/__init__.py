"""From a Trajectory to observables and exponents: readings, fits, the depth fit at one N,
the depth study of one scene, the solitary wave, the LAMMPS cross-check."""
