#include "accel.h"

#include <cmath>
#include <limits>

namespace nusselt::render {
namespace {

struct SphereData {
  V3 c;
  double r;
};

// Both roots of |o + t d - c| = r, d unit; false if no real roots.
bool sphere_roots(V3 c, double r, V3 o, V3 d, double* t0, double* t1) {
  const V3 oc = c - o;
  const double b = dot(oc, d);
  const V3 perp = oc - b * d;
  const double disc = r * r - dot(perp, perp);
  if (disc < 0) return false;
  const double q = std::sqrt(disc);
  *t0 = b - q, *t1 = b + q;
  return true;
}

void sphere_bounds(const RTCBoundsFunctionArguments* args) {
  const auto* sp = static_cast<const std::vector<SphereData>*>(args->geometryUserPtr);
  const SphereData& s = (*sp)[args->primID];
  const double pad = 1e-6 * (s.r + std::abs(s.c.x) + std::abs(s.c.y) + std::abs(s.c.z));
  args->bounds_o->lower_x = float(s.c.x - s.r - pad);
  args->bounds_o->lower_y = float(s.c.y - s.r - pad);
  args->bounds_o->lower_z = float(s.c.z - s.r - pad);
  args->bounds_o->upper_x = float(s.c.x + s.r + pad);
  args->bounds_o->upper_y = float(s.c.y + s.r + pad);
  args->bounds_o->upper_z = float(s.c.z + s.r + pad);
}

bool sphere_hit_t(const SphereData& s, const RTCRay& ray, double* t) {
  V3 o{ray.org_x, ray.org_y, ray.org_z}, d{ray.dir_x, ray.dir_y, ray.dir_z};
  const double dl = length(d);
  d = d / dl;
  double t0, t1;
  if (!sphere_roots(s.c, s.r, o, d, &t0, &t1)) return false;
  t0 /= dl, t1 /= dl;
  const double lo = ray.tnear, hi = ray.tfar;
  if (t0 > lo && t0 < hi) return *t = t0, true;
  if (t1 > lo && t1 < hi) return *t = t1, true;
  return false;
}

void sphere_intersect(const RTCIntersectFunctionNArguments* args) {
  if (!args->valid[0]) return;
  const auto* sp = static_cast<const std::vector<SphereData>*>(args->geometryUserPtr);
  const SphereData& s = (*sp)[args->primID];
  auto* rh = reinterpret_cast<RTCRayHit*>(args->rayhit);
  double t;
  if (!sphere_hit_t(s, rh->ray, &t)) return;
  rh->ray.tfar = float(t);
  const V3 p = V3(rh->ray.org_x, rh->ray.org_y, rh->ray.org_z) +
               t * V3(rh->ray.dir_x, rh->ray.dir_y, rh->ray.dir_z);
  const V3 n = (p - s.c) / s.r;
  rh->hit.Ng_x = float(n.x), rh->hit.Ng_y = float(n.y), rh->hit.Ng_z = float(n.z);
  rh->hit.u = 0, rh->hit.v = 0;
  rh->hit.primID = args->primID;
  rh->hit.geomID = args->geomID;
  rh->hit.instID[0] = args->context->instID[0];
}

void sphere_occluded(const RTCOccludedFunctionNArguments* args) {
  if (!args->valid[0]) return;
  const auto* sp = static_cast<const std::vector<SphereData>*>(args->geometryUserPtr);
  const SphereData& s = (*sp)[args->primID];
  auto* ray = reinterpret_cast<RTCRay*>(args->ray);
  double t;
  if (sphere_hit_t(s, *ray, &t)) ray->tfar = -std::numeric_limits<float>::infinity();
}

// Sphere data lives in a static-lifetime holder owned by the scene through this map.
struct SphereStore {
  std::vector<SphereData> spheres;
};

void error_callback(void*, RTCError, const char*) {}

RTCRay make_ray(V3 o, V3 d, double tmax) {
  RTCRay r;
  r.org_x = float(o.x), r.org_y = float(o.y), r.org_z = float(o.z);
  r.dir_x = float(d.x), r.dir_y = float(d.y), r.dir_z = float(d.z);
  r.tnear = 0;
  r.tfar = tmax >= double(std::numeric_limits<float>::max())
               ? std::numeric_limits<float>::infinity()
               : float(tmax);
  r.time = 0;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  return r;
}

// The vertex normals at barycentrics (u, v) (Embree's: p = (1-u-v) p0 + u p1 + v p2),
// normalised; the geometric normal where they vanish.
V3 shading_normal(const Shape& sh, unsigned prim, float u, float v, V3 n) {
  const unsigned* ix = &sh.indices[3 * size_t(prim)];
  const V3 s = (1.0 - u - v) * sh.normals[ix[0]] + double(u) * sh.normals[ix[1]] +
               double(v) * sh.normals[ix[2]];
  const double l = length(s);
  return l > 0 ? s / l : n;
}

} // namespace

double sphere_distance(const V3& c, double r, const V3& o, const V3& d) {
  double t0, t1;
  if (sphere_roots(c, r, o, d, &t0, &t1)) return t0 > 0 ? t0 : t1;
  return dot(c - o, d);
}

Scene::~Scene() {
  if (rtc) rtcReleaseScene(rtc);
  if (device) rtcReleaseDevice(device);
  delete static_cast<SphereStore*>(sphere_store);
}

void Scene::build_accel() {
  device = rtcNewDevice("verbose=0");
  if (!device) throw SceneError("cannot create the Embree device");
  rtcSetDeviceErrorFunction(device, error_callback, nullptr);
  rtc = rtcNewScene(device);
  rtcSetSceneFlags(rtc, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(rtc, RTC_BUILD_QUALITY_HIGH);
  auto* store = new SphereStore;
  sphere_store = store;
  for (size_t i = 0; i < shapes.size(); ++i) {
    const Shape& s = shapes[i];
    if (s.bsdf < 0 && s.emitter < 0) continue; // null BSDF: invisible
    if (s.kind == Shape::Kind::sphere) {
      store->spheres.push_back({s.center, s.radius});
      sphere_shapes.push_back(int(i));
      continue;
    }
    if (s.indices.empty()) continue;
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), s.positions.size()));
    for (size_t k = 0; k < s.positions.size(); ++k) {
      v[3 * k] = float(s.positions[k].x), v[3 * k + 1] = float(s.positions[k].y),
            v[3 * k + 2] = float(s.positions[k].z);
    }
    auto* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), s.indices.size() / 3));
    std::copy(s.indices.begin(), s.indices.end(), ix);
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(rtc, g);
    rtcReleaseGeometry(g);
    if (geom_to_shape.size() <= id) geom_to_shape.resize(id + 1, -1);
    geom_to_shape[id] = int(i);
  }
  if (!store->spheres.empty()) {
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(g, unsigned(store->spheres.size()));
    rtcSetGeometryUserData(g, &store->spheres);
    rtcSetGeometryBoundsFunction(g, sphere_bounds, nullptr);
    rtcSetGeometryIntersectFunction(g, sphere_intersect);
    rtcSetGeometryOccludedFunction(g, sphere_occluded);
    rtcCommitGeometry(g);
    sphere_geom = rtcAttachGeometry(rtc, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(rtc);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE)
    throw SceneError("Embree failed to build the scene");
}

bool intersect(const Scene& s, const V3& o, const V3& d, Hit* hit) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  rh.ray = make_ray(o, d, std::numeric_limits<double>::infinity());
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(s.rtc, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  const double tf = rh.ray.tfar;
  if (rh.hit.geomID == s.sphere_geom) {
    const int si = s.sphere_shapes[rh.hit.primID];
    const Shape& sh = s.shapes[size_t(si)];
    double t0, t1, t = tf;
    if (sphere_roots(sh.center, sh.radius, o, d, &t0, &t1))
      t = std::abs(t0 - tf) <= std::abs(t1 - tf) ? t0 : t1;
    hit->shape = si;
    hit->t = t;
    hit->p = o + t * d;
    hit->n = normalize(hit->p - sh.center);
    if (sh.flip_normals) hit->n = -hit->n;
    hit->ns = hit->n;
    hit->prim = 0;
    return true;
  }
  const int si = s.geom_to_shape[rh.hit.geomID];
  const Shape& sh = s.shapes[size_t(si)];
  const unsigned prim = rh.hit.primID;
  const V3 n = sh.face_normals[prim];
  const V3 a = sh.positions[sh.indices[3 * prim]];
  const double dn = dot(d, n);
  double t = tf;
  if (dn != 0) {
    const double tr = dot(a - o, n) / dn;
    if (std::abs(tr - tf) <= 1e-3 * (std::abs(tf) + s.scene_scale * 1e-3)) t = tr;
  }
  hit->shape = si;
  hit->t = t;
  hit->p = o + t * d;
  hit->n = n;
  hit->ns = sh.normals.empty() ? n : shading_normal(sh, prim, rh.hit.u, rh.hit.v, n);
  hit->prim = int(prim);
  return true;
}

bool occluded(const Scene& s, const V3& o, const V3& d, double tmax) {
  if (!(tmax > 0)) return false;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r = make_ray(o, d, tmax);
  rtcOccluded1(s.rtc, &ctx, &r);
  return r.tfar < 0;
}

} // namespace nusselt::render
