"""Joins theory and numerics, in rooms by what the files are:

``measure``   a Trajectory to observables and exponents (one N, one depth study);
``runs``      many points through one cached-grid runner (sweeps, depth-study grids, clusters);
``precision`` speed against error of every numerical method;
``decide``    numbers to verdicts (the audit's numeric answers, regimes, users' formulas);
``collect``   the report's data (the bundle, its jobs and stages, provenance).

Arrows point one way inside too: measure <- runs <- decide <- collect; precision reads measure.
Storage (the atomic writer, the result cache) is the ground-floor package ``store``.
"""
