"""pytest set-up: the core is importable from src/ without a catkin build; hypothesis profiles."""

import os
import sys

from hypothesis import HealthCheck, settings

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SRC = os.path.join(ROOT, "src")
try:                        # in the catkin environment: the devel space's package (with .msg)
    import hrc_tree  # noqa: F401
except ImportError:         # a plain checkout: the core from src/
    sys.path.insert(0, SRC)

# `make test` selects "ci" (HYPOTHESIS_PROFILE=ci): at least 2000 examples per property.
settings.register_profile("ci", max_examples=2000, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("dev", max_examples=100, deadline=None)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "dev"))


def config_path(*parts: str) -> str:
    """A file under the repository's config/."""
    return os.path.join(ROOT, "config", *parts)
