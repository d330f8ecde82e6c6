"""nusselt.report (issue 32) writes the folder `nusselt report` writes for the same options:
the same files, the same results.json fields, and the same equal-sample-count images bit
for bit (the equal-time images depend on measured times, so only their names are checked)."""
import json
import subprocess
from pathlib import Path

import pytest

import nusselt

pytestmark = pytest.mark.skipif(not hasattr(nusselt, "report"),
                                reason="module built without the report")

# small and quick: 32 x 24 pixels, spp 1 and 2 against an 8-spp reference, no plots
KW = dict(spp_list=[1, 2], reference_spp=8, width=32, height=24, plots=False,
          antialiased=False, progress=False, threads=2)
ARGS = ["--spp-list", "1,2", "--ref-spp", "8", "--width", "32", "--height", "24",
        "--no-plots", "--no-antialiased", "-q", "--threads", "2"]


def files(folder):
    return sorted(str(p.relative_to(folder)) for p in Path(folder).rglob("*") if p.is_file())


def test_same_folder_as_the_cli(cli, tmp_path):
    index = nusselt.report(None, output_dir=str(tmp_path / "py"), **KW)
    assert index == str(tmp_path / "py" / "index.html") and Path(index).is_file()
    r = subprocess.run([cli, "report", "-o", str(tmp_path / "cli"), *ARGS],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert r.returncode == 0, r.stderr
    assert files(tmp_path / "py") == files(tmp_path / "cli")
    exr = [f for f in files(tmp_path / "cli") if f.endswith(".exr")]
    assert any(f.endswith("_spp2.exr") for f in exr)
    for f in exr:
        if f.endswith("_time.exr"):
            continue
        a = nusselt.read_image(str(tmp_path / "py" / f))
        b = nusselt.read_image(str(tmp_path / "cli" / f))
        assert (a.view("u4") == b.view("u4")).all(), f
    py = json.loads((tmp_path / "py" / "results.json").read_text())
    ref = json.loads((tmp_path / "cli" / "results.json").read_text())
    assert list(py) == list(ref)
    for key in ("width", "height", "seed", "spp_list", "scene", "configurations"):
        assert py[key] == ref[key], key
    untimed = lambda d: {k: v for k, v in d.items() if "seconds" not in k}  # noqa: E731
    assert untimed(py["reference"]) == untimed(ref["reference"])
    assert py["command"].startswith("nusselt.report(")


@pytest.mark.parametrize("kw,error,message", [
    (dict(spp_list=[]), ValueError, "spp_list is empty"),
    (dict(spp_list=[0]), ValueError, r"spp_list: 0 is not a sample count"),
    (dict(time_budget=0.0), ValueError, "time_budget must be positive"),
    (dict(timing="gpu"), ValueError, "timing must be 'cpu' or 'wall'"),
    (dict(crops=[("a b", 0, 0, 0.5, 0.5)]), ValueError, "letters, digits"),
    (dict(crops=[("a", 0.8, 0, 0.5, 0.5)]), ValueError, "x \\+ w, y \\+ h <= 1"),
])
def test_option_errors(tmp_path, kw, error, message):
    with pytest.raises(error, match=message):
        nusselt.report(None, output_dir=str(tmp_path / "r"), **kw)


def test_scene_errors(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text('<scene version="3.0.0">\n  <shape type="sphere">\n</scene>\n')
    with pytest.raises(nusselt.SceneError, match=r"bad\.xml:\d+: malformed XML"):
        nusselt.report(str(bad), output_dir=str(tmp_path / "r"), **KW)
    with pytest.raises(ValueError, match="scene must be None or a path"):
        nusselt.report("<scene/>", output_dir=str(tmp_path / "r"))
