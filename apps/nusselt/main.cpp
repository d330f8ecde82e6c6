// `nusselt <command> ...`: dispatch to one command per file.
#include <cstdio>
#include <cstring>

#include <nusselt/config.h>

#include "commands.h"

namespace {

struct Command {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

constexpr Command kCommands[] = {
    {"report", cmd_report, "render the comparison report (the main job)"},
    {"render", cmd_render, "render a scene (Mitsuba 3 XML subset) with a light-sampling strategy"},
    {"sample", cmd_sample, "dump samples of a projected cap (CSV or .npy)"},
    {"cap", cmd_cap, "print the geometry of a projected cap as JSON"},
    {"plot-map", cmd_plot_map, "draw the parallel or radial map of a configuration"},
    {"selftest", cmd_selftest, "adversarial sweep of every configuration boundary"},
};

void usage(std::FILE* f) {
  std::fprintf(f,
               "nusselt %d.%d.%d - sampling spherical lights by projected solid angle\n\n"
               "usage: nusselt <command> [options]   (nusselt <command> --help for details)\n\n"
               "commands:\n",
               NUSSELT_VERSION_MAJOR, NUSSELT_VERSION_MINOR, NUSSELT_VERSION_PATCH);
  for (const Command& c : kCommands) std::fprintf(f, "  %-10s %s\n", c.name, c.summary);
}

} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(stderr);
    return 2;
  }
  if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    usage(stdout);
    return 0;
  }
  if (!std::strcmp(argv[1], "--version")) {
    std::printf("nusselt %d.%d.%d\n", NUSSELT_VERSION_MAJOR, NUSSELT_VERSION_MINOR,
                NUSSELT_VERSION_PATCH);
    return 0;
  }
  for (const Command& c : kCommands)
    if (!std::strcmp(argv[1], c.name)) return c.run(argc - 1, argv + 1);
  std::fprintf(stderr, "nusselt: error: unknown command '%s' (try nusselt --help)\n", argv[1]);
  return 2;
}
