"""A bad scene raises nusselt.SceneError (a ValueError) with the CLI's one-line message,
naming the file and the line; the CLI prints that message after "nusselt render: error: "
and exits with code 2."""
import re
import subprocess

import pytest

import nusselt

pytestmark = pytest.mark.skipif(not hasattr(nusselt, "render"),
                                reason="module built without the renderer")

# (scene text, line of the error, what the message says)
BAD = {
    "malformed_xml": ("""<scene version="3.0.0">
  <shape type="sphere">
    <float name="radius" value="1"
  </shape>
</scene>
""", 4, "malformed XML"),
    "bad_number": ("""<scene version="3.0.0">
  <sensor type="perspective">

    <float name="fov" value="fifty"/>
  </sensor>
</scene>
""", 4, "fifty"),
    "unknown_parameter": ("""<scene version="3.0.0">
  <default name="spp" value="4"/>
  <sensor type="perspective">
    <sampler type="independent">
      <integer name="sample_count" value="$sp"/>
    </sampler>
  </sensor>
</scene>
""", 5, "sp"),
}


def cli_error(cli, path):
    r = subprocess.run([cli, "render", str(path), "-q", "-o", str(path.with_suffix(".exr"))],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert r.returncode == 2, r.stderr
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    prefix = "nusselt render: error: "
    assert lines[0].startswith(prefix)
    return lines[0][len(prefix):]


@pytest.mark.parametrize("case", sorted(BAD))
def test_file_and_line(cli, tmp_path, case):
    text, line, what = BAD[case]
    path = tmp_path / f"{case}.xml"
    path.write_text(text)
    with pytest.raises(nusselt.SceneError) as info:
        nusselt.render(str(path), spp=1)
    message = str(info.value)
    assert message.startswith(f"{path}:{line}: "), message
    assert what in message and "\n" not in message
    assert message == cli_error(cli, path)


@pytest.mark.parametrize("case", sorted(BAD))
def test_xml_text_names_the_line(case):
    text, line, what = BAD[case]
    with pytest.raises(nusselt.SceneError, match="^" + re.escape(f"<string>:{line}: ")):
        nusselt.render(text, spp=1)


def test_scene_error_is_a_value_error(tmp_path):
    assert issubclass(nusselt.SceneError, ValueError)
    missing = tmp_path / "missing.xml"
    with pytest.raises(ValueError, match=re.escape(f"{missing}: cannot open scene file")):
        nusselt.render(str(missing))
    with pytest.raises(nusselt.SceneError, match="not-a-parameter"):
        nusselt.render(None, spp=1, defines={"not-a-parameter": 1})
