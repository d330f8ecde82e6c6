#!/usr/bin/env bash
# CI: the Python package as a user installs it (docs/python.md). A clean copy of the checkout
# (its tracked and unignored files, no build folders), a fresh venv that sees Debian's numpy
# and pytest (--system-site-packages), `pip install --no-build-isolation .` from the copy with
# no index, an sdist and a wheel with `python3 -m build --no-isolation`, then the Python tests
# against the installed copy from a folder outside the source tree, and the issue's check.
#
# pip takes the module from the main build ($NUSSELT_BUILD, default ./build) when that is
# configured (NUSSELT_CMAKE_BUILD_DIR: setup.py only builds the target nusselt_py there, no
# second full build); `python3 -m build` builds the wheel from the sdist from scratch, as on
# a fresh clone, which also checks that the sdist holds everything CMake reads (about 1.5
# CPU-minutes). NUSSELT_PIP_FRESH=1 makes the pip install build from scratch too.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${NUSSELT_BUILD:-$root/build}
python=/usr/bin/python3
work=$(mktemp -d "${TMPDIR:-/tmp}/nusselt-pip.XXXXXX")
trap 'rm -rf "$work"' EXIT

mkdir -p "$work/src" "$work/run"
if git -C "$root" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  (cd "$root" && git ls-files -z --cached --others --exclude-standard |
    tar --null -T - --ignore-failed-read -cf - 2> /dev/null) | tar -xf - -C "$work/src"
else
  tar -C "$root" --exclude='./build*' --exclude=./.git -cf - . | tar -xf - -C "$work/src"
fi

unset NUSSELT_CMAKE_BUILD_DIR
reuse=()
if [ "${NUSSELT_PIP_FRESH:-0}" != 1 ] && [ -f "$build/CMakeCache.txt" ]; then
  reuse=(NUSSELT_CMAKE_BUILD_DIR="$build")
fi
export CMAKE_BUILD_PARALLEL_LEVEL=${JOBS:-$(nproc)}

"$python" -m venv --system-site-packages "$work/venv"
venv_python=$work/venv/bin/python
echo "ci/python-package.sh: pip install (${reuse[*]:-a CMake build of its own})"
(cd "$work/src" && env "${reuse[@]}" "$venv_python" -m pip install --no-build-isolation \
  --no-index --no-cache-dir -q .)
echo "ci/python-package.sh: python3 -m build --no-isolation (the wheel built from the sdist)"
(cd "$work/src" && "$venv_python" -m build --no-isolation --outdir "$work/dist" . > "$work/build.log" 2>&1) ||
  { tail -40 "$work/build.log"; exit 1; }
ls "$work/dist"/nusselt-*.tar.gz "$work/dist"/nusselt-*-linux_*.whl
"$venv_python" - "$work/dist" << 'EOF'
import glob, sys, zipfile
names = zipfile.ZipFile(glob.glob(sys.argv[1] + "/nusselt-*.whl")[0]).namelist()
assert any(n.startswith("nusselt.cpython-") and n.endswith(".so") for n in names), names
EOF

# The tests, copied out of the tree and run against the installed module (conftest.py checks
# that it is the venv's copy); the CLI they compare with is the main build's.
cp -r "$root/tests/python" "$work/run/tests"
cd "$work/run"
"$venv_python" -c "import nusselt; print(nusselt.render(None, spp=4).shape)"
rc=0
env -u PYTHONPATH NUSSELT_EXPECT_INSTALLED=1 NUSSELT_CLI="$build/apps/nusselt/nusselt" \
  PYTHONDONTWRITEBYTECODE=1 "$venv_python" -m pytest -q -p no:cacheprovider tests || rc=$?
case $rc in
  0) ;;
  5) echo "ci/python-package.sh: pytest collected no tests (the installed module did not import)"
     exit 1 ;;
  *) echo "ci/python-package.sh: pytest failed (exit $rc)"; exit "$rc" ;;
esac
