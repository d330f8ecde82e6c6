// Scene snippets shared by the renderer's tests: a perspective sensor looking at the origin.
#pragma once
#include <string>

namespace nusselt_test {

// A pinhole `fov`-degree sensor at `origin` looking at (0, 0, 0), box filter, independent
// sampler.
inline std::string sensor_xml(const std::string& origin, const std::string& up, double fov, int spp,
                              int width, int height) {
  return R"(<sensor type="perspective"><float name="fov" value=")" + std::to_string(fov) +
         R"("/><transform name="to_world"><lookat origin=")" + origin +
         R"(" target="0, 0, 0" up=")" + up +
         R"("/></transform><sampler type="independent"><integer name="sample_count" value=")" +
         std::to_string(spp) +
         R"("/></sampler><film type="hdrfilm"><integer name="width" value=")" +
         std::to_string(width) + R"("/><integer name="height" value=")" + std::to_string(height) +
         R"("/><rfilter type="box"/></film></sensor>)";
}

} // namespace nusselt_test
