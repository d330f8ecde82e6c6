// nusselt selftest: the adversarial sweep of the core (src/selftest: lights densely around
// every configuration boundary, random world-space lights, (s, t) on the edges of the
// square, in float and double, for every map; each sample through the checks of
// selftest_checks.h). Prints the table of counts; exit 1 on any failure.
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <string>

#include <nusselt/nusselt.h>

#include "cli_util.h"
#include "commands.h"
#include "common/progress.h"
#include "selftest_sweep.h"

namespace {

using namespace nusselt;
using namespace nusselt::selftest;

void print_row(const char* type, const char* map, const char* space, const Row& r) {
  std::printf("%-6s %-8s %-5s %11" PRIu64 " %5" PRIu64 " %5" PRIu64 " %7" PRIu64 " %6" PRIu64
              " %8" PRIu64 " %8" PRIu64 " %9" PRIu64 " %8" PRIu64 " | %9" PRIu64 " %9" PRIu64
              " %10.2e %10.2e\n",
              type, map, space, r.samples, r.flags[0], r.flags[1], r.flags[2], r.flags[3],
              r.flags[4], r.flags[5], r.flags[6], r.flags[7], r.flags[8], r.flags[9],
              r.area_measured ? r.worst_area : 0.0, r.worst_inverse_ratio);
}

int run_selftest(const SweepOptions& opt) {
  ProgressBar bar("selftest", double(sweep_light_count(opt)));
  const SweepResult sh = run_sweep(opt, [&](uint64_t n) { bar.advance(double(n)); });
  bar.finish();
  const Row total = sh.total();
  std::printf("nusselt selftest: %" PRIu64 " lights (%" PRIu64 " float, %" PRIu64
              " double; %" PRIu64 " empty, %" PRIu64
              " rejected by the core as out of range), %" PRIu64 " samples, %u threads, %.1f s\n\n",
              sh.float_lights + sh.double_lights, sh.float_lights, sh.double_lights, sh.empty_caps,
              sh.rejected, total.samples, sh.threads, sh.seconds);
  std::printf("%-6s %-8s %-5s %11s %5s %5s %7s %6s %8s %8s %9s %8s | %9s %9s %10s %10s\n", "type",
              "map", "space", "samples", "nan", "inf", "outside", "below", "not_unit", "pdf_zero",
              "pdf_mism", "inverse", "hor_pdf0", "cone_blw", "worst_area", "inv/tol");
  for (int i = 0; i < kRows; ++i)
    print_row(row_type(i), map_name(row_map(i)), row_space(i), sh.rows[i]);
  print_row("all", "", "", total);
  std::printf("\ncolumns left of | fail the test; hor_pdf0 = pdf 0 exactly on the horizon (z = 0), "
              "cone_blw = cone samples below the horizon (expected), worst_area = max "
              "| |dw/ds x dw/dt| pdf - 1 | (double, interior u, alpha >= 1e-4, %" PRIu64
              " points), inv/tol = worst passing inverse error over its tolerance\n",
              total.area_measured);
  for (int i = 0; i < kRows; ++i)
    if (!sh.rows[i].worst_area_at.empty())
      std::printf("  worst_area %.3g: %s\n", sh.rows[i].worst_area,
                  sh.rows[i].worst_area_at.c_str());
  const uint64_t failures = sh.failures();
  if (sh.rejected_bad)
    std::printf("invalid set-ups not rejected cleanly: %" PRIu64 "\n", sh.rejected_bad);
  for (int f = 0; f < kFlagCount * kRows; ++f)
    for (const std::string& e : sh.examples[f])
      std::printf("  %s: %s\n", flag_name(f / kRows), e.c_str());
  std::printf("%s: %" PRIu64 " failures\n", failures ? "FAIL" : "PASS", failures);
  return failures ? 1 : 0;
}

} // namespace

int cmd_selftest(int argc, char** argv) {
  CLI::App app("Adversarial sweep of the core: every configuration boundary, float and double, "
               "every map (cone, parallel, radial, hybrid); counts NaN, inf, outside-cap, "
               "below-horizon, pdf and inverse "
               "failures; exit 1 on any.",
               "selftest");
  SweepOptions opt;
  double samples = 1e7;
  app.add_option("--samples", samples, "total number of samples, e.g. 1e9 (default 1e7)");
  app.add_option("--threads", opt.threads, "worker threads (default: all cores)");
  app.add_option("--seed", opt.seed, "seed of the random parts of the walk (default 1)");
  app.add_option("--world", opt.world, "random world-space lights per type (default 2000)");
  app.add_option("--examples", opt.examples, "failures printed per kind and table row (default 1)");
  return nusselt::cli::run(app, argc, argv, [&] {
    if (!(samples >= 1 && samples <= 1e15) || samples != std::floor(samples))
      throw nusselt::cli::UsageError("--samples must be a whole number in [1, 1e15]");
    opt.samples = uint64_t(samples);
    if (opt.threads > 1024) throw nusselt::cli::UsageError("--threads must be at most 1024");
    if (opt.world < 0) throw nusselt::cli::UsageError("--world must be >= 0");
    return run_selftest(opt);
  });
}
