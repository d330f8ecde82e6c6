"""Shared fixtures: the module under test and the C++ CLI (NUSSELT_CLI) to compare with.
Without the module (not built, or PYTHONPATH not set) nothing is collected: pytest exits
with code 5, which ctest reports as skipped."""
import os
import shutil

import pytest

try:
    import nusselt  # noqa: F401
    _MISSING = None
except ImportError as e:  # module not built
    _MISSING = str(e)

collect_ignore_glob = ["test_*.py"] if _MISSING else []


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
