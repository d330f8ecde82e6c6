"""nusselt.render (issue 32) equals `nusselt render` bit for bit for the same options (the CLI
writes float32 EXR, read back with nusselt.read_image); scenes as paths and as XML text;
the passes; rmse equals the CLI's --reference numbers."""
import json
import os
import subprocess

import numpy as np
import pytest

import nusselt

pytestmark = pytest.mark.skipif(not hasattr(nusselt, "render"),
                                reason="module built without the renderer")

SIZE = ["--width", "48", "--height", "32"]


def cli_render(cli, tmp_path, args, name="cli.exr"):
    out = tmp_path / name
    r = subprocess.run([cli, "render", *args, "-q", "-o", str(out)], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True)
    assert r.returncode == 0, r.stderr
    return nusselt.read_image(str(out)), r.stdout


def same_bits(a, b):
    assert a.dtype == np.float32 and b.dtype == np.float32 and a.shape == b.shape
    differ = a.view(np.uint32) != b.view(np.uint32)
    assert not differ.any(), f"{differ.sum()} values differ, first at {np.argwhere(differ)[0]}"


# (keyword arguments, the CLI's options): every option of the binding at least once
CASES = [
    ({}, []),
    ({"light_sampling": "cone", "seed": 3}, ["--light-sampling", "cone", "--seed", "3"]),
    ({"light_sampling": "radial", "sampler": "sobol", "pixel_center": True},
     ["--light-sampling", "radial", "--sampler", "sobol", "--pixel-center"]),
    ({"light_sampling": "parallel", "light_selection": "all", "sampler": "stratified",
      "threads": 1},
     ["--light-sampling", "parallel", "--light-selection", "all", "--sampler", "stratified",
      "--threads", "1"]),
    ({"light_sampling": "hybrid", "light_selection": "uniform", "seed": 11, "threads": 2},
     ["--light-sampling", "hybrid", "--light-selection", "uniform", "--seed", "11",
      "--threads", "2"]),
    ({"defines": {"sun_angle": 2.0, "bsdf_samples": 0}, "light_selection": "power"},
     ["-D", "sun_angle=2.0", "-D", "bsdf_samples=0", "--light-selection", "power"]),
]


@pytest.mark.parametrize("kw,args", CASES)
def test_equals_cli_bit_for_bit(cli, tmp_path, kw, args):
    img = nusselt.render(None, spp=4, width=48, height=32, **kw)
    ref, _ = cli_render(cli, tmp_path, ["--spp", "4", *SIZE, *args])
    assert img.shape == (32, 48, 3) and img.flags.c_contiguous
    assert img.max() > 0
    same_bits(img, ref)


def test_equals_cli_past_the_stop_checks(cli, tmp_path):
    # the binding's renders poll a stop flag every 64 samples; the CLI's have none
    img = nusselt.render(None, spp=130, width=16, height=8, seed=2)
    ref, _ = cli_render(cli, tmp_path, ["--spp", "130", "--width", "16", "--height", "8",
                                        "--seed", "2"])
    same_bits(img, ref)


def test_scene_file_and_xml_text(cli, tmp_path):
    xml = nusselt.default_scene_xml()
    path = tmp_path / "scene.xml"
    path.write_text(xml)
    defines = {"width": 40, "height": 24, "spp": 2}  # the scene's own parameters
    from_path = nusselt.render(str(path), defines=defines, seed=5)
    assert from_path.shape == (24, 40, 3)
    same_bits(nusselt.render(path, defines=defines, seed=5), from_path)  # os.PathLike
    same_bits(nusselt.render(os.fsencode(path), defines=defines, seed=5), from_path)  # bytes
    same_bits(nusselt.render("\n  " + xml, defines=defines, seed=5), from_path)  # XML text
    ref, _ = cli_render(cli, tmp_path, [str(path), "-D", "width=40", "-D", "height=24",
                                        "-D", "spp=2", "--seed", "5"])
    same_bits(from_path, ref)


def test_passes(cli, tmp_path):
    r = nusselt.render(None, spp=2, width=48, height=32, passes=True, pixel_center=True)
    img = r["image"]
    same_bits(img, nusselt.render(None, spp=2, width=48, height=32, pixel_center=True))
    cls = r["pixel_class"]
    assert cls.shape == (32, 48) and cls.dtype == np.uint8
    assert cls.max() < len(nusselt.PIXEL_CLASSES)
    seen = {nusselt.PIXEL_CLASSES[c] for c in np.unique(cls)}
    assert {"emitter", "diffuse", "penumbra", "shadow", "glossy"} <= seen, seen  # no sky
    mask = r["emitter_mask"]
    assert mask.shape == (32, 48) and mask.dtype == bool
    emitter = cls == nusselt.PIXEL_CLASSES.index("emitter")
    assert r["filter_radius"] == 0 and np.array_equal(mask, emitter)  # pixel centres
    configs = r["configurations"]
    assert tuple(configs) == nusselt.CONFIGURATIONS
    assert configs["ellipse"] > 0 and configs["lune"] > 0 and configs["invalid"] == 0
    assert r["samples"] == 48 * 32 * 2 and r["seconds"] > 0
    assert (r["light_sampling"], r["light_selection"]) == ("radial", "irradiance")


def test_rmse_equals_the_cli(cli, tmp_path):
    ref = nusselt.render(None, spp=16, width=48, height=32, seed=9)
    ref_path = tmp_path / "ref.exr"
    nusselt.write_image(str(ref_path), ref)
    same_bits(nusselt.read_image(str(ref_path)), ref)
    img, out = cli_render(cli, tmp_path, ["--spp", "4", *SIZE, "--reference", str(ref_path)])
    numbers = json.loads(out)
    assert nusselt.rmse(img, ref) == numbers["rmse"]
    mask = nusselt.render(None, spp=4, width=48, height=32, passes=True)["emitter_mask"]
    assert mask.any() and not mask.all()
    assert nusselt.rmse(img, ref, mask=mask) == numbers["rmse_masked"]
    # the definition, independently: float32 pixels, differences and mean in float64
    d = img.astype(np.float64) - ref.astype(np.float64)
    assert nusselt.rmse(img, ref) == pytest.approx(np.sqrt((d ** 2).mean()), rel=1e-12)
    kept = d[~mask]
    assert nusselt.rmse(img, ref, mask) == pytest.approx(np.sqrt((kept ** 2).mean()), rel=1e-12)
    assert nusselt.rmse(ref, ref) == 0
    assert nusselt.rmse(img, ref, np.ones(mask.shape, bool)) == 0  # nothing left


@pytest.mark.parametrize("call,error,message", [
    (lambda: nusselt.render(None, light_sampling="polar"), ValueError,
     "light_sampling must be one of cone|parallel|radial|hybrid, got 'polar'"),
    (lambda: nusselt.render(None, light_selection="best"), ValueError,
     "light_selection must be one of all|uniform|power|irradiance"),
    (lambda: nusselt.render(None, sampler="ldsampler"), ValueError,
     "sampler must be one of independent|stratified|sobol"),
    (lambda: nusselt.render(None, spp=0), ValueError, r"spp must be in \[1, 16777216\]"),
    (lambda: nusselt.render(None, width=0), ValueError, r"width must be in \[1, 65536\]"),
    (lambda: nusselt.render(None, threads=-1), ValueError, "threads must be in"),
    (lambda: nusselt.rmse(np.zeros((4, 4, 3)), np.zeros((4, 5, 3))), ValueError,
     "differ in size"),
    (lambda: nusselt.rmse(np.zeros((4, 4)), np.zeros((4, 4, 3))), ValueError,
     r"image must have shape \(H, W, 3\), got \(4, 4\)"),
    (lambda: nusselt.rmse(np.full((2, 2, 3), np.nan), np.zeros((2, 2, 3))), ValueError,
     "image contains NaN"),
    (lambda: nusselt.rmse(np.zeros((2, 2, 3)), np.zeros((2, 2, 3)), np.zeros((2, 3))),
     ValueError, r"mask must have shape \(H, W\) = \(2, 2\)"),
    (lambda: nusselt.read_image("/nonexistent/x.exr"), OSError, "/nonexistent/x.exr"),
    (lambda: nusselt.write_image("/nonexistent/x.exr", np.zeros((2, 2, 3))), OSError,
     "/nonexistent"),
])
def test_option_errors(call, error, message):
    with pytest.raises(error, match=message):
        call()
