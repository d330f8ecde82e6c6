// The light interface (internal). Each kind of emitter is one class in its own file; a new
// light is a new file plus a line in make_lights(). A light is asked, at a shading point,
// for a set-up (built once, then reused by every light sample and every MIS pdf there),
// then to sample a direction with its radiance, pdf and distance, for the pdf of a
// direction, and for the radiance seen along a ray.
#pragma once
#include <limits>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#include <nusselt/projected_cap.h>

#include "../accel.h"

namespace nusselt::render {

// Where a light is seen from. `o` is the ray origin (the surface point offset along n):
// set-ups, samples, pdfs and shadow rays all start there, so a BSDF ray from o hits the
// light exactly for the directions the light's pdf covers (docs/renderer.md, offsets).
struct ShadingPoint {
  V3 o;
  V3 n;           // unit normal on the side the rays leave
  int shape = -1; // the shape shaded (a convex light does not light itself)
};

// The hot lights (sphere, sun) write every field of *out in place: a finished local copied
// out moved in 16-byte halves that the processor cannot forward from the 8-byte stores that
// had just written it (docs/renderer.md, round 13).
struct LightSample {
  V3 w;   // unit direction from o towards the light
  Rgb Le; // radiance arriving along -w (delta lights: irradiance-like, see delta)
  double pdf = 0;
  double dist = std::numeric_limits<double>::infinity();
  bool delta = false; // pdf is a Dirac mass: Le already includes everything
};

// Uniform cone about a unit axis: what a renderer without projected maps sets up (axis,
// 1 - cos(alpha) without cancellation, a frame).
struct ConeSetup {
  Basis frame{V3(0, 0, 1)}; // n = the axis
  double one_minus_cos = 0; // 2 sin^2(alpha/2)
  Vec3<double> sample(Vec2<double> u) const;
  double pdf(V3 w) const; // 1 / solid angle inside the cone, else 0
};

// One (shading point, light) set-up. Light::prepare fills it; the integrator caches it.
struct LightSetup {
  bool ready = false;
  bool usable = false;    // false: the light cannot reach this point (below the horizon, ...)
  double weight = 0;      // irradiance-selection weight: mean(Le) F (an estimate for some)
  int configuration = -1; // nusselt::Configuration of a sphere/sun set-up, else -1
  bool cone = false;      // uses `cone` (else `cap`)
  bool inside = false;    // o inside a sphere light
  // The weight is known but the set-up is not finished: `cap` is not built yet (a fully
  // visible cap under irradiance selection), or (cap_for_weight) built for its F without the
  // sampling map's own fields. Light::complete() finishes it before it is sampled or asked a
  // pdf.
  bool deferred = false;
  bool cap_for_weight = false;
  ConeSetup cone_setup;
  ProjectedCap<double> cap;
  // Builds the cap in place from make() (a prvalue ProjectedCap): initialising from a prvalue
  // elides the copy, where `cap = make()` copied all 360 bytes of it for every set-up. The
  // cap is trivially destructible, so the old one needs no destructor call. Out of line: the
  // core's set-up inlined into a light's prepare() had cost the cone strategy's own path
  // there ~28 instructions per set-up (spills around code it never runs).
  template <class Make>
  [[gnu::noinline]] void build_cap(const Make& make) {
    static_assert(std::is_trivially_destructible<ProjectedCap<double>>::value);
    ::new (&cap) ProjectedCap<double>(make());
  }
  // Starts a set-up: clears the flags (the cap and cone are written where they are used).
  void begin() {
    ready = true, usable = false, weight = 0, configuration = -1, cone = false, inside = false;
    deferred = false, cap_for_weight = false;
  }
  // Set by the integrator's cache: the normal the set-up was built for.
  bool built = false;
  V3 built_for;
};

// What a light tree (light_tree.h) knows of a bounded light. The first fields are pbrt-v4's
// LightBounds (Pharr, Jakob and Humphreys, pbrt-v4, lights.h): a box, the power phi, a cone
// of emission normals (axis w, half-angle theta_o) and of emission about each normal
// (theta_e), two-sidedness. The last two are ours, for `tree`'s bound on the irradiance
// weight (LightSetup::weight) of the light at any point x of normal n:
//   weight <= emission * min(1, 2 cos_max) / d_min^2, with d_min the distance from x to the
//   box and cos_max the largest cos(n, w) over any sphere holding the box (docs/renderer.md);
//   weight <= radiance * F(S) for any sphere S holding the box (inf where this does not hold);
//   weight <= radiance_sum * pi (inf for point lights; a node's is the sum of its lights').
struct LightBounds {
  V3 lo, hi;
  V3 w{0, 0, 1};
  double phi = 0;
  double cos_o = 1, cos_e = 0;
  bool two_sided = false;
  double emission = 0;
  double radiance = std::numeric_limits<double>::infinity();
  double radiance_sum = std::numeric_limits<double>::infinity();
};

// A cone of directions (pbrt-v4's DirectionCone): unit axis w, cos of its half-angle;
// empty: cos_theta = inf.
struct DirectionCone {
  V3 w{0, 0, 1};
  double cos_theta = std::numeric_limits<double>::infinity();
};
DirectionCone cone_union(const DirectionCone& a, const DirectionCone& b);
// pbrt-v4's union of two LightBounds (a light of phi 0 adds nothing), and the sums and
// maxima of ours.
LightBounds bounds_union(const LightBounds& a, const LightBounds& b);

class Light {
public:
  virtual ~Light() = default;
  // Fills *s for shading point sp. `need_weight`: also the irradiance weight; then the light
  // may leave the set-up deferred (LightSetup::deferred), its weight known.
  virtual void prepare(const ShadingPoint& sp, bool need_weight, LightSetup* s) const = 0;
  // Finishes a deferred set-up (the same shading point), so that sample() and pdf() can use it.
  virtual void complete(const ShadingPoint&, LightSetup*) const {}
  // Draws a direction; false if nothing (then the sample contributes 0).
  virtual bool sample(const ShadingPoint& sp, const LightSetup& s, Vec2<double> u,
                      LightSample* out) const = 0;
  // Solid-angle pdf of sample() producing w; `hit` is where w meets an area light.
  virtual double pdf(const ShadingPoint& sp, const LightSetup& s, const V3& w,
                     const Hit* hit) const = 0;
  // Radiance seen along a ray: at a hit on this light's shape, towards -w ...
  virtual Rgb radiance_at(const Hit&, const V3&) const { return Rgb(0); }
  // ... or escaping the scene along w (the environment, sun disks).
  virtual Rgb radiance_escaped(const V3&) const { return Rgb(0); }
  // Emitted power (for power selection), in mean-RGB units.
  virtual double power() const = 0;
  virtual bool is_delta() const { return false; }
  virtual bool is_infinite() const { return false; }
  // The set-up depends on the shading normal only (distant lights): shading points with
  // the same normal (a floor, a wall) share it.
  virtual bool normal_only() const { return false; }
  // The light's bounds for the light trees; false for the infinite lights (sampled apart).
  // A light of phi 0 is left out of the trees (it is never picked).
  virtual bool bounds(LightBounds*) const { return false; }
};

std::vector<std::unique_ptr<Light>> make_lights(const Scene& scene, Map map);

// Shadow-ray length to a light point at distance dist: short of the light's own surface by
// its rounding error (relative to the magnitude of the point's coordinates).
double shadow_tmax(double dist, const V3& light_point);

// Factories, one per file.
std::unique_ptr<Light> make_sphere_light(const Scene&, const Emitter&, Map);
std::unique_ptr<Light> make_sun_light(const Scene&, const Emitter&, Map); // directional
std::unique_ptr<Light> make_mesh_area_light(const Scene&, const Emitter&);
std::unique_ptr<Light> make_point_light(const Scene&, const Emitter&);
std::unique_ptr<Light> make_constant_light(const Scene&, const Emitter&);
std::unique_ptr<Light> make_spot_light(const Scene&, const Emitter&);
std::unique_ptr<Light> make_envmap_light(const Scene&, const Emitter&);

} // namespace nusselt::render
