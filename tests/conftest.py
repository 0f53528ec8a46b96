"""Test configuration: hypothesis profiles (design.md).

``ci`` is derandomized so CI is reproducible; ``thorough`` is for local hunting.
The profile comes from HYPOTHESIS_PROFILE, else ``ci`` when CI is set, else ``default``.
"""

import os

from hypothesis import HealthCheck, settings

import granaudit  # noqa: F401  (before numpy: one BLAS thread per process, granaudit/__init__.py)

settings.register_profile(
    "ci", derandomize=True, max_examples=25, deadline=None, print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("default", max_examples=25, deadline=None)
settings.register_profile("thorough", max_examples=500, deadline=None)
_DEFAULT = "ci" if os.environ.get("CI") else "default"
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", _DEFAULT))
