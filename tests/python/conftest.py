"""Shared fixtures: the module under test and the C++ CLI (NUSSELT_CLI) to compare with."""
import os
import shutil

import pytest

nusselt = pytest.importorskip(
    "nusselt", reason="nusselt module not built (set PYTHONPATH=<build>/python)")


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("NUSSELT_CLI") or shutil.which("nusselt")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("nusselt CLI not available (set NUSSELT_CLI to the binary)")
    return path
