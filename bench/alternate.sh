#!/usr/bin/env bash
# Compares two builds of nusselt_bench's Sample/ suite on this noisy VM: for each class and
# type, one call runs the cone and the four maps of that class with one build, then the same
# with the other, ROUNDS times, pinned to one core; it prints the median over the rounds of
# each map's ratio to the cone of the same call. The VM changes speed for minutes at a time,
# and not every code path by the same factor: alternating whole suites (~10 s a build) moved
# the ratios of unchanged code by up to 25 %; within one call the two builds are a second
# apart (docs/performance.md, round 12).
#
#   bench/alternate.sh OLD/nusselt_bench NEW/nusselt_bench [ROUNDS=5]
set -euo pipefail
old=$1 new=$2 rounds=${3:-5}
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for r in $(seq "$rounds"); do
  for c in ellipse ellipse_lune lune sun_full sun_horizon large mix; do
    for ty in float double; do
      for b in old new; do
        bin=$old
        [ "$b" = new ] && bin=$new
        taskset -c 0 "$bin" --benchmark_filter="^Sample/[a-z]+/$c/$ty\$" \
          --benchmark_min_time=0.05 --benchmark_format=csv 2> /dev/null |
          awk -F, -v b="$b" -v r="$r" '/^"/ { gsub("\"", "", $1); print b, r, $1, $3 }' >> "$out"
      done
    done
  done
done
/usr/bin/python3 - "$out" << 'EOF'
import collections, statistics, sys
runs = collections.defaultdict(dict)
for line in open(sys.argv[1]):
    build, rnd, name, ns = line.split()
    runs[(build, rnd, name.split('/', 2)[2])][name.split('/')[1]] = float(ns)
ratios = collections.defaultdict(list)
for (build, _, case), maps in runs.items():
    for m, ns in maps.items():
        if m != 'cone' and 'cone' in maps:
            ratios[(case, m, build)].append(ns / maps['cone'])
print(f"{'class/type':20s} {'map':9s} {'old':>8s} {'new':>8s} {'change':>8s}")
for case, m in sorted({(c, m) for c, m, _ in ratios}):
    a = statistics.median(ratios[(case, m, 'old')])
    b = statistics.median(ratios[(case, m, 'new')])
    print(f"{case:20s} {m:9s} {a:7.2f}x {b:7.2f}x {100 * (b / a - 1):+7.1f}%")
EOF
