"""Shared fixtures: the module under test and the C++ CLI (NUSSELT_CLI) to compare with.
Without the module (not built, or PYTHONPATH not set) nothing is collected: pytest exits
with code 5, which ctest reports as skipped (CI's installed-package step fails on it)."""
import os
import shutil
import site
import sys

import pytest

try:
    import nusselt  # noqa: F401
    _MISSING = None
except ImportError as e:  # module not built
    _MISSING = str(e)

collect_ignore_glob = ["test_*.py"] if _MISSING else []

# CI's check of the installed package (.ci/run): NUSSELT_EXPECT_INSTALLED=1 makes sure the
# module under test is the one pip installed into this interpreter's environment, not a
# build folder's or a source tree's that a path setting let in.
if not _MISSING and os.environ.get("NUSSELT_EXPECT_INSTALLED") == "1":
    _where = os.path.realpath(nusselt.__file__)
    _prefix = os.path.realpath(sys.prefix) + os.sep
    _own = [p for p in map(os.path.realpath, site.getsitepackages()) if p.startswith(_prefix)]
    if not any(_where.startswith(p + os.sep) for p in _own):
        raise RuntimeError(f"NUSSELT_EXPECT_INSTALLED=1 but nusselt comes from {_where}, "
                           f"not from this environment's site-packages {_own}")


def pytest_report_header(config):
    if _MISSING:
        return f"nusselt module not importable ({_MISSING}): tests skipped " \
               "(build target nusselt_py, set PYTHONPATH=<build>/python)"
    return f"nusselt {nusselt.__version__} from {nusselt.__file__}"


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("NUSSELT_CLI") or shutil.which("nusselt")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("nusselt CLI not available (set NUSSELT_CLI to the binary)")
    return path
