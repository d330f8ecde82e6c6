#!/usr/bin/env bash
# Build (if needed) and run every libFuzzer target for SECONDS each; print executions per
# second and the findings. Exit 1 if any target crashed, timed out or ran out of memory.
#
#   fuzz/run.sh SECONDS [TARGET...]  (default: 60 s, all targets: fuzz_core fuzz_scene fuzz_mesh)
#
# Environment: NUSSELT_FUZZ_BUILD (build dir, default build-fuzz), JOBS (build/fuzz jobs, 2),
# NUSSELT_FUZZ_IGNORE (fuzz_core: comma-separated selftest check names not to assert, e.g.
# "pdf_mismatch,inverse"). The corpus grows in $NUSSELT_FUZZ_BUILD/fuzz-work/<target>/corpus
# (seeded from fuzz/corpus/<target>) and findings go to .../artifacts.
set -euo pipefail
secs=${1:-60}
shift || true
root=$(cd "$(dirname "$0")/.." && pwd)
build=${NUSSELT_FUZZ_BUILD:-$root/build-fuzz}
jobs=${JOBS:-2}

if [ ! -f "$build/CMakeCache.txt" ]; then
  gen=()
  command -v ninja > /dev/null && gen=(-G Ninja)
  CC=clang CXX=clang++ cmake -S "$root" -B "$build" "${gen[@]}" -DNUSSELT_FUZZ=ON \
    -DNUSSELT_BUILD_TESTS=OFF -DNUSSELT_BUILD_BENCH=OFF -DNUSSELT_BUILD_PYTHON=OFF \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer" > "$build.configure.log" 2>&1 ||
    { cat "$build.configure.log"; exit 2; }
fi

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_core)
  # fuzz_scene and fuzz_mesh exist only when the renderer (src/render) is configured.
  [ -d "$build/fuzz/CMakeFiles/fuzz_scene.dir" ] && targets+=(fuzz_scene)
  [ -d "$build/fuzz/CMakeFiles/fuzz_mesh.dir" ] && targets+=(fuzz_mesh)
fi
cmake --build "$build" -j "$jobs" --target "${targets[@]}" > "$build/fuzz-build.log" 2>&1 ||
  { tail -40 "$build/fuzz-build.log"; exit 2; }

status=0
printf '%-12s %8s %12s %10s %8s\n' target seconds executions exec/s findings
for t in "${targets[@]}"; do
  bin="$build/fuzz/$t"
  work="$build/fuzz-work/$t"
  mkdir -p "$work/corpus" "$work/artifacts"
  seeds=()
  [ -d "$root/fuzz/corpus/$t" ] && seeds=("$root/fuzz/corpus/$t")
  maxlen=65536
  [ "$t" = fuzz_core ] && maxlen=256
  dict=()
  [ -f "$root/fuzz/$t.dict" ] && dict=("-dict=$root/fuzz/$t.dict")
  touch "$work/start"
  # -fork keeps fuzzing after a finding, so one run reports every distinct class.
  "$bin" -fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 -timeout=10 \
    -rss_limit_mb=2048 -max_len="$maxlen" -max_total_time="$secs" "${dict[@]}" \
    -artifact_prefix="$work/artifacts/" "$work/corpus" "${seeds[@]}" > "$work/log.txt" 2>&1 || true
  # Fork mode status lines: "#N: cov: .. exec/s: E oom/timeout/crash: a/b/c time: Ts ..."
  last=$(grep -E '^#[0-9]+: ' "$work/log.txt" | tail -1 || true)
  execs=$(sed -nE 's/^#([0-9]+):.*/\1/p' <<< "$last")
  el=$(sed -nE 's/.* time: ([0-9]+)s.*/\1/p' <<< "$last")
  eps='?'
  [ -n "$execs" ] && [ -n "$el" ] && [ "$el" -gt 0 ] && eps=$((execs / el))
  found=$(find "$work/artifacts" -type f \( -name 'crash-*' -o -name 'timeout-*' -o -name 'oom-*' -o -name 'leak-*' \) -newer "$work/start" 2> /dev/null | wc -l || true)
  printf '%-12s %8s %12s %10s %8s\n' "$t" "${el:-?}" "${execs:-?}" "${eps:-?}" "$found"
  if [ "$found" != 0 ]; then
    status=1
    # One line per distinct finding: the target's own message or the sanitizer summary.
    find "$work/artifacts" -type f -newer "$work/start" | head -100 | while read -r a; do
      msg=$(timeout 30 "$bin" "$a" 2>&1 | grep -E '^(fuzz_core|fuzz_scene|fuzz_mesh): |SUMMARY: ' | head -1 || true)
      echo "${msg:-(no message: timeout or oom) $(basename "$a")}"
    done | sed -E 's/0x[0-9a-f]+/ADDR/g' | sort | uniq -c | sed 's/^/    /'
    echo "    reproduce: $bin $work/artifacts/<file>"
  fi
done
exit $status
