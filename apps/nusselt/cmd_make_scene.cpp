// nusselt make-scene: write a generated scene (Mitsuba 3 XML) for tests and benchmarks.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include <scene_gen.h>

#include "cli_util.h"
#include "commands.h"

int cmd_make_scene(int argc, char** argv) {
  CLI::App app("Write a generated scene as Mitsuba 3 XML. many-lights: a floor, four boxes and "
               "COUNT sphere lights of random radius (0.05-0.3), height and colour, optionally "
               "a sun (docs/renderer.md, Many lights).",
               "make-scene");
  std::string kind, out;
  int count = 1000;
  uint64_t seed = 1;
  bool sun = false;
  app.add_option("kind", kind, "the scene: many-lights")
      ->required()
      ->check(CLI::IsMember({"many-lights"}));
  app.add_option("--count", count, "number of sphere lights")->check(CLI::Range(0, 10000000));
  app.add_option("--seed", seed, "random seed (same seed, same scene)");
  app.add_flag("--sun", sun, "add a sun (0.53 degrees)");
  app.add_option("-o,--output", out, "the XML file to write")->required();
  return nusselt::cli::run(app, argc, argv, [&] {
    const std::string xml = nusselt::render::many_lights_scene_xml(count, seed, sun);
    std::ofstream f(out, std::ios::binary);
    if (!f) throw nusselt::cli::UsageError("cannot write '" + out + "'");
    f << xml;
    f.close();
    if (!f) throw nusselt::cli::UsageError("cannot write '" + out + "'");
    return 0;
  });
}
