// libFuzzer target: the scene parser (nusselt::render::load_scene_string) fed arbitrary XML.
// Invariant: it returns a scene or throws SceneError with a non-empty message; anything else
// (a crash, a sanitizer report, another exception type, a hang) is a finding. Mesh files are
// resolved against an empty directory, so the fuzzer never reads the machine's files.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <string>
#include <typeinfo>

#include "render.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0; // scene files are small; keep the executions fast
  const std::string xml(reinterpret_cast<const char*>(data), size);
  // Keep the film tiny so that a valid scene costs little (the parser, not the renderer, is
  // the target); the fuzzer can still override these names in its input.
  const std::map<std::string, std::string> defines = {
      {"spp", "1"}, {"width", "4"}, {"height", "4"}};
  try {
    auto scene =
        nusselt::render::load_scene_string(xml, "fuzz.xml", defines, "/nonexistent-fuzz-dir");
    if (!scene) {
      std::fprintf(stderr, "fuzz_scene: load_scene_string returned null without throwing\n");
      std::abort();
    }
    (void)nusselt::render::scene_info(*scene);
  } catch (const nusselt::render::SceneError& e) {
    if (!*e.what()) {
      std::fprintf(stderr, "fuzz_scene: SceneError with an empty message\n");
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_scene: unclean error: %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}
