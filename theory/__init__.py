"""sympy only: the model of [HJK eq. 1] and each claim of the paper, re-derived for symbolic p.

One module per concept of the paper: ``model`` (symbols, indexing, contact law), ``claims``
(the paper's statements as data), ``derivation`` (steps and named rules), ``dimensions``,
``linearization`` (eqs. 2 to 4), ``continuum`` (eqs. 5, 6), ``bessel`` [HJK eq. 7],
``asymptotics`` (eqs. 8 to 11), ``grain_velocity`` (eqs. 12 to 18), ``lattice_dispersion``
(the auditor's alternative), ``exponents`` (the bridge to numbers), ``units`` and
``simulation`` (text around [HJK eq. 19]), ``latex`` (sympy to LaTeX), ``request`` (what the
harness must answer), ``checks`` (one comparison per claim, a package by the paper's
sections), ``verdict`` (and the shared verdict vocabulary) and ``audit``.  Each module cites
its equations one by one.  theory never imports numpy.
"""
