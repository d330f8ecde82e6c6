// libFuzzer target: the image readers behind bitmap textures and envmaps (stb_image for
// PNG, JPEG, HDR; OpenEXR; PFM) fed arbitrary bytes. The first byte picks the file type.
// Invariant: the image loads or SceneError is thrown with a non-empty message; anything
// else (a crash, a sanitizer report, another exception, a hang) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "render.h"
#include "textures/texture.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 256 * 1024) return 0;
  static const char* kExt[] = {".png", ".jpg", ".hdr", ".exr", ".pfm"};
  const std::string path =
      "/tmp/nusselt_fuzz_image_" + std::to_string(getpid()) + kExt[data[0] % 5];
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return 0;
  std::fwrite(data + 1, 1, size - 1, f);
  std::fclose(f);
  try {
    nusselt::render::Texture t;
    nusselt::render::load_bitmap(&t, path, data[0] & 8, "fuzz.xml:1");
    if (t.rgb.size() != size_t(t.width) * size_t(t.height) * 3) {
      std::fprintf(stderr, "fuzz_image: texel count does not match the size\n");
      std::abort();
    }
  } catch (const nusselt::render::SceneError& e) {
    if (!*e.what()) {
      std::fprintf(stderr, "fuzz_image: SceneError with an empty message\n");
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_image: unclean error: %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  std::remove(path.c_str());
  return 0;
}
