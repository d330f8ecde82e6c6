#!/usr/bin/env bash
# CI: build the libFuzzer targets with clang (separate build dir) and run each for
# ${FUZZ_SECONDS:-60} seconds. Fails on any crash, sanitizer report, timeout or OOM; prints
# executions per second per target and one line per distinct finding.
#
#   ci/fuzz.sh                       FUZZ_SECONDS=600 ci/fuzz.sh   (longer)
# Environment: NUSSELT_FUZZ_BUILD (default build-fuzz), JOBS (default 2),
# NUSSELT_FUZZ_IGNORE (fuzz_core checks not to assert, e.g. "pdf_mismatch,inverse").
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
command -v clang++ > /dev/null || { echo "ci/fuzz.sh: clang++ not found (apt-get install clang libclang-rt-14-dev)"; exit 2; }
start=$(date +%s)
"$root/fuzz/run.sh" "${FUZZ_SECONDS:-60}"
rc=$?
echo "ci/fuzz.sh: $(( $(date +%s) - start )) s"
exit $rc
