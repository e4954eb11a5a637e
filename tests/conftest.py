"""Shared pytest configuration: hypothesis profiles and the golden-update switch.

``--update-golden`` regenerates the committed golden packages (``generated/<robot>``) and the C
sources and headers of the cooperating systems' packages (``tests/data/golden/<system>``) in
place instead of comparing them with a fresh generation (tests/codegen/test_pipeline.py);
review and commit the result.

The session fixture ``generated_package`` generates each package the tests share once
(tests/packages.py).

Profiles (select with the environment variable ``HYPOTHESIS_PROFILE``; default ``"ci"`` when
``CI`` is set, as in the CI job, else ``"default"``):

- ``default``: 25 examples per property, no deadline (sympy-built examples vary in time).
- ``ci``: same example count, no deadline, derandomized so CI runs are reproducible.
- ``thorough``: 300 examples, for occasional long local runs.
"""

import os

import pytest
from hypothesis import HealthCheck, settings

from tests.packages import PackageCache

settings.register_profile("default", max_examples=25, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("ci", max_examples=25, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("thorough", max_examples=300, deadline=None,
                          suppress_health_check=[HealthCheck.too_slow])
_DEFAULT_PROFILE = "ci" if os.environ.get("CI") else "default"
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", _DEFAULT_PROFILE))


def pytest_addoption(parser):
    parser.addoption("--update-golden", action="store_true", default=False,
                     help="regenerate the committed generated/<robot> packages and "
                          "tests/data/golden/<system> C sources instead of comparing them "
                          "with a fresh generation")


@pytest.fixture(scope="session")
def generated_package(tmp_path_factory):
    """``generated_package(name, compile_check=True) -> Path``: a package generated once per
    session and shared (tests/packages.py); copy it before changing its files."""
    return PackageCache(tmp_path_factory.mktemp("packages"))
