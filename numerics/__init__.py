"""numpy/scipy/mpmath/numba: the discrete chain of [HJK eq. 1] and the exact solutions."""
