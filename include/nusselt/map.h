// The sampling strategies, by one vocabulary: every tool (renderer, CLI, report, Python)
// parses and names them here.
#pragma once
#include "config.h"

namespace nusselt {

enum class Map : unsigned char {
  cone,     // uniform in solid angle (the baseline)
  parallel, // projected solid angle, parallel map
  radial,   // projected solid angle, radial map
  // projected solid angle, per configuration the cheaper of the two exact maps: the radial
  // map where the region holds the ellipse's centre (ellipse, ellipse+lune, the inside
  // disk), the parallel map on a lune (sampling_map in cap_setup.h; docs/performance.md)
  hybrid,
};

// Every strategy, the baseline first.
constexpr Map kMaps[] = {Map::cone, Map::parallel, Map::radial, Map::hybrid};
// The projected-solid-angle maps.
constexpr Map kProjectedMaps[] = {Map::parallel, Map::radial, Map::hybrid};

NUSSELT_HOST_DEVICE inline const char* map_name(Map m) {
  return m == Map::cone       ? "cone"
         : m == Map::parallel ? "parallel"
         : m == Map::radial   ? "radial"
                              : "hybrid";
}

// "cone" | "parallel" | "radial" | "hybrid" -> *out; false (and *out untouched) otherwise.
NUSSELT_HOST_DEVICE inline bool parse_map(const char* name, Map* out) {
  for (Map m : kMaps) {
    const char *a = name, *b = map_name(m);
    while (*a && *a == *b) ++a, ++b;
    if (*a == 0 && *b == 0) return *out = m, true;
  }
  return false;
}

// "cone|parallel|radial|hybrid", for help texts and error messages.
constexpr const char* kMapChoices = "cone|parallel|radial|hybrid";

} // namespace nusselt
