"""sympy only: the model of [HJK eq. 1] and each claim of the paper, re-derived for symbolic p.

One module per concept of the paper: ``model`` (symbols, indexing, contact law), ``claims``
(the paper's statements as data), ``derivation`` (steps and named rules), ``dimensions``,
``linearization`` [HJK eqs. 2-4], ``continuum`` [HJK eqs. 5-6], ``bessel`` [HJK eq. 7],
``asymptotics`` [HJK eqs. 8-11], ``grain_velocity`` [HJK eqs. 12-18], ``lattice_dispersion``
(the auditor's alternative), ``exponents`` (the bridge to numbers), ``units`` and
``simulation`` (text around [HJK eq. 19]), ``checks`` (one comparison per claim), ``verdict``
and ``audit``.  theory never imports numpy.
"""
