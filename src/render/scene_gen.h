// Generated scenes (`nusselt make-scene`): Mitsuba 3 XML text the renderer loads.
#pragma once
#include <cstdint>
#include <string>

namespace nusselt::render {

// Many lights: a diffuse floor of about one square unit per light (at least 10 x 10), four
// box occluders near its centre, `count` sphere lights of random radius (0.05 - 0.3),
// height (0.5 - 3 above the floor) and colour spread over the floor, and, with `sun`, a sun
// of half a degree. The camera looks at the middle 10 x 8 units from above, whatever the
// count; film 160 x 120, 4 spp, `direct` (parameters width, height, spp; -D overrides).
// Same (count, seed, sun), same text.
std::string many_lights_scene_xml(int count, uint64_t seed, bool sun);

} // namespace nusselt::render
