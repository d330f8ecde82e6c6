#!/usr/bin/env bash
# Configures and builds Nusselt in ./build (Release, Debian's python3 for the module).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${NUSSELT_BUILD:-$root/build}
gen=()
[ -f "$build/CMakeCache.txt" ] || { command -v ninja > /dev/null && gen=(-G Ninja); }
cmake -S "$root" -B "$build" "${gen[@]}" -DCMAKE_BUILD_TYPE=Release -DPython_EXECUTABLE=/usr/bin/python3 "$@"
cmake --build "$build" -j "${JOBS:-$(nproc)}"
