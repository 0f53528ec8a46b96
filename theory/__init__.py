"""sympy only: the model of [HJK eq. 1] and each claim of the paper, re-derived for symbolic p."""
