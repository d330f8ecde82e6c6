#!/usr/bin/env python3
"""How far the first Newton step of every 1-D solve goes, and how much error it leaves
(docs/performance.md, round 14).

A solve (detail::solve_increasing_curved) stops when a step is below 8 ulps or when the
steps so far predict less than 1/16 ulp left; from a guess a few per cent off, that takes
two evaluations of the area. A solve of one evaluation needs a first step small enough that
the error after it is already at rounding level. This measures both on the benchmark's
workloads: it copies include/ to a temporary folder, makes the copy's solve record the first
step |x1 - x0| / |x1| and the error |x1 - x| / |x| of its result x1 against the converged x,
builds bench/profile.cpp against the copy and runs its Sample loop. The tree is not changed.

    tools/newton_step_probe.py [MAP CLASS TYPE [N]]     # default: parallel lune double 20000

Prints, per power of two of the first step: how many solves, and the largest error left
after that one step. Needs the configured build (build/src/common/libnusselt_common.a).
"""
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# Line edits inside solve_increasing_curved: each line must occur there exactly once.
EDITS = [
    ("  for (int i = 1; i <= kMaxSolveIterations; ++i) {",
     "  double x1 = 0, h1 = 0;\n"
     "  bool first = false;\n"
     "  auto done = [&](double xf, int i) {\n"
     "    if (first) probe::record(h1 / ::fabs(x1), ::fabs(x1 - xf) / ::fabs(xf));\n"
     "    return Solve{xf, i};\n"
     "  };\n"
     "  for (int i = 1; i <= kMaxSolveIterations; ++i) {"),
    ("    if (r == 0) return {x, i};", "    if (r == 0) return done(x, i);"),
    ("    const double xn = x + taylor_step(r, d1, d2, d3);",
     "    const double xn = x + taylor_step(r, d1, d2, d3);\n"
     "    if (i == 1) x1 = xn, h1 = ::fabs(xn - x), first = xn > b.lo && xn < b.hi && xn != 0;"),
    ("    if (e.done) return {e.x, i};", "    if (e.done) return done(e.x, i);"),
    ("  return {x, kMaxSolveIterations};", "  return done(x, kMaxSolveIterations);"),
]

SOLVE = "template <class Fn>\nNUSSELT_HOST_DEVICE inline Solve solve_increasing_curved("

RECORDER = """namespace probe {
struct Histogram {
  long count[80] = {};
  double worst[80] = {};
  static std::string error(double e) {
    char b[32];
    std::snprintf(b, sizeof b, "2^%.1f", std::log2(e));
    return e > 0 ? b : "0";
  }
  ~Histogram() {
    long total = 0;
    for (long c : count) total += c;
    std::printf("first step / x    solves  fraction  largest error after it / x\\n");
    for (int k = 0; k < 80; ++k)
      if (count[k])
        std::printf("2^-%-2d .. 2^-%-2d %9ld %9.4f  %s\\n", k + 1, k, count[k],
                    double(count[k]) / total, error(worst[k]).c_str());
  }
};
inline Histogram histogram;
inline void record(double step, double error) {
  int k = step > 0 ? int(-std::log2(step)) : 79;
  k = k < 0 ? 0 : k > 79 ? 79 : k;
  histogram.count[k]++;
  if (error > histogram.worst[k]) histogram.worst[k] = error;
}
} // namespace probe
"""


def main():
    args = sys.argv[1:]
    if len(args) not in (0, 3, 4):
        sys.exit(__doc__)
    map_, cls, typ = args[:3] if args else ("parallel", "lune", "double")
    n = args[3] if len(args) == 4 else "20000"
    lib = os.path.join(ROOT, "build/src/common/libnusselt_common.a")
    if not os.path.exists(lib):
        sys.exit(f"newton_step_probe: {lib} not found (configure and build first)")
    with tempfile.TemporaryDirectory() as tmp:
        inc = os.path.join(tmp, "include")
        shutil.copytree(os.path.join(ROOT, "include"), inc)
        path = os.path.join(inc, "nusselt/detail/stable_math.h")
        text = open(path).read()
        start = text.find(SOLVE)
        end = text.find("\n}\n", start)
        body = text[start:end]
        for old, new in EDITS:
            if start < 0 or body.count(old) != 1:
                sys.exit("newton_step_probe: solve_increasing_curved has changed: "
                         f"{old.strip()!r}")
            body = body.replace(old, new)
        text = text[:start] + RECORDER + body + text[end:]
        includes = "#pragma once\n#include <cmath>\n#include <cstdio>\n#include <string>"
        text = text.replace("#pragma once", includes, 1)
        open(path, "w").write(text)
        exe = os.path.join(tmp, "probe")
        subprocess.run(["c++", "-std=c++17", "-O2", "-DNDEBUG", "-fno-tree-slp-vectorize",
                        "-I" + inc, "-I" + os.path.join(ROOT, "src"),
                        os.path.join(ROOT, "bench/profile.cpp"),
                        os.path.join(ROOT, "bench/profile_setup.cpp"), lib, "-o", exe],
                       check=True)
        subprocess.run([exe, "run", map_, cls, typ, n], check=True)


if __name__ == "__main__":
    main()
