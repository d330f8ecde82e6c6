// The renderer's internal scene description (what the XML parser builds).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "bsdf.h"
#include "geom.h"
#include "render.h"

namespace nusselt::render {

struct Shape {
  enum class Kind { sphere, mesh } kind = Kind::mesh;
  // sphere
  V3 center;
  double radius = 1;
  // mesh: world-space triangles with one geometric normal each
  std::vector<V3> positions;
  std::vector<unsigned> indices; // 3 per triangle
  std::vector<V3> face_normals;
  std::vector<V3> normals;      // per position (world space, unit; 0 = flat there), or empty
  std::vector<double> area_cdf; // cumulative triangle areas (for area lights)
  double area = 0;
  bool flip_normals = false;
  int bsdf = -1;     // index into Scene::bsdfs; -1 = null (invisible unless emitting)
  int emitter = -1;  // index into Scene::emitters
  std::string where; // "file:line" for messages
};

struct Emitter {
  enum class Kind { sphere_area, mesh_area, point, directional, constant } kind = Kind::point;
  Rgb radiance;          // area, constant; and the sun's disk radiance (from irradiance)
  Rgb intensity;         // point
  Rgb irradiance;        // directional
  V3 position;           // point
  V3 to_light;           // directional: unit direction towards the light
  double half_angle = 0; // directional: angular radius in radians (0 = delta)
  int shape = -1;
  bool is_delta() const {
    return kind == Kind::point || (kind == Kind::directional && half_angle == 0);
  }
};

enum class FilterKind { box, tent, gaussian };
enum class SensorKind { perspective, orthographic };

struct Scene {
  std::vector<Shape> shapes;
  std::vector<Bsdf> bsdfs;
  std::vector<Emitter> emitters;
  int environment = -1;  // constant emitter index
  std::vector<int> suns; // directional emitters with angle > 0

  // sensor
  SensorKind sensor = SensorKind::perspective;
  Mat4 camera_to_world;
  double fov = 46.7930; // degrees along fov_axis; Mitsuba's default: 50 mm on 35 mm film
  std::string fov_axis = "diagonal";
  double near_clip = 1e-2, far_clip = 1e4; // Mitsuba's defaults
  // camera_to_world's origin and unit +z, for the far clip
  V3 camera_origin, camera_forward{0, 0, 1};
  int width = 768, height = 576; // the film
  // the image: a window of the film
  int crop_x = 0, crop_y = 0, crop_width = 768, crop_height = 576;
  FilterKind filter = FilterKind::gaussian;
  SamplerKind sampler = SamplerKind::independent;
  int spp = 4;
  uint64_t sampler_seed = 0;

  // integrator
  std::string integrator = "path"; // Mitsuba's default when the scene names none
  int emitter_samples = 1, bsdf_samples = 1;
  int max_depth = -1, rr_depth = 5;
  bool hide_emitters = false;
  std::optional<Map> light_sampling;
  std::optional<LightSelection> light_selection; // integrator string 'light_selection'

  std::vector<std::string> warnings;
  double scene_scale = 1; // max |coordinate|, for ray offsets

  // Embree
  RTCDevice device = nullptr;
  RTCScene rtc = nullptr;
  std::vector<int> geom_to_shape; // Embree geomID -> shape (meshes); spheres: user geometry
  unsigned sphere_geom = RTC_INVALID_GEOMETRY_ID;
  std::vector<int> sphere_shapes; // primID -> shape
  void* sphere_store = nullptr;

  Scene() = default;
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  ~Scene();
  void build_accel(); // throws SceneError
};

} // namespace nusselt::render
