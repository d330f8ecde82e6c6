#!/usr/bin/python3
"""`nusselt plot-map`: PNG and SVG for each configuration, and usage errors exit 2 with one
line on stderr. Exit 0 pass, 1 fail, 77 skip (no matplotlib)."""
import argparse
import os
import shutil
import subprocess
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--nusselt", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    if subprocess.call(["/usr/bin/python3", "-c", "import matplotlib, numpy"]) != 0:
        print("SKIP: /usr/bin/python3 lacks matplotlib")
        return 77
    shutil.rmtree(a.out, ignore_errors=True)
    os.makedirs(a.out)
    cases = [("0.45", "0.9", "radial", "ellipse.png"), ("0.8", "0.25", "parallel", "el.svg"),
             ("0.8", "-0.25", "both", "lune.png")]
    for alpha, beta, m, name in cases:
        path = os.path.join(a.out, name)
        r = subprocess.run([a.nusselt, "plot-map", "--alpha", alpha, "--beta", beta, "--map", m,
                            "-o", path], capture_output=True, text=True)
        if r.returncode != 0 or not os.path.getsize(path):
            print("FAIL: plot-map %s %s %s: %s" % (alpha, beta, m, r.stderr))
            return 1
        with open(path, "rb") as f:
            head = f.read(200)
        if not (head.startswith(b"\x89PNG") if name.endswith(".png") else b"<svg" in head or b"<?xml" in head):
            print("FAIL: %s is not a %s" % (path, name[-3:]))
            return 1
    for bad in (["--alpha", "0.5", "--beta", "-0.6", "-o", "x.png"],
                ["--alpha", "0.5", "--beta", "0.2", "-o", "x.gif"],
                ["--alpha", "2", "--beta", "0.2", "-o", "x.png"],
                ["--alpha", "0.5", "--beta", "0.2", "--map", "spiral", "-o", "x.png"]):
        r = subprocess.run([a.nusselt, "plot-map"] + bad, capture_output=True, text=True,
                           cwd=a.out)
        lines = r.stderr.strip().splitlines()
        if r.returncode != 2 or len(lines) != 1 or "error" not in lines[0]:
            print("FAIL: plot-map %s: exit %d, stderr %r" % (bad, r.returncode, r.stderr))
            return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
