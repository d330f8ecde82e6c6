"""The issue's check: from any folder, `import nusselt; print(nusselt.render(None, spp=4).shape)`
prints the built-in scene's image shape (320 x 240 film). In CI this runs against the copy pip
installed into a fresh venv (conftest.py checks that it is that copy)."""
import os
import subprocess
import sys

import pytest

import nusselt

pytestmark = pytest.mark.skipif(not hasattr(nusselt, "render"),
                                reason="module built without the renderer")


def test_render_from_any_folder(tmp_path):
    code = "import nusselt; print(nusselt.render(None, spp=4).shape); print(nusselt.__file__)"
    env = dict(os.environ)
    if "PYTHONPATH" in env:  # a build folder's module (ctest): relative entries made absolute
        env["PYTHONPATH"] = os.pathsep.join(map(os.path.abspath,
                                                env["PYTHONPATH"].split(os.pathsep)))
    r = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    shape, where = r.stdout.splitlines()
    assert shape == "(240, 320, 3)"
    assert where == nusselt.__file__  # the same module as the tests' own
