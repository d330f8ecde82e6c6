// libFuzzer target: the core API fed raw bytes.
//
// Byte 0 picks the API type (float/double), the set-up (local / sphere / distant) and the
// map; the rest is read as raw T values (so NaN, inf, denormals and out-of-range values all
// occur): local (alpha, beta, s, t), sphere (centre, radius, point, normal, s, t), distant
// (direction, angular radius, normal, s, t). Missing bytes read as 0.
//
// Invariants: invalid input is rejected exactly when the documented ranges say so, and an
// invalid or empty cap samples the normal with pdf 0; for a valid, non-empty cap every check
// of src/selftest/selftest_checks.h holds (finite, inside the cap, above the horizon for the
// projected maps, unit, pdf > 0 and equal to pdf(direction), inverse round trip within the
// conditioning-scaled bound). NUSSELT_FUZZ_IGNORE="pdf_mismatch,inverse,..." turns
// individual checks off (names as in `nusselt selftest`).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <nusselt/nusselt.h>

#include "selftest_checks.h"

namespace {

using namespace nusselt;
using namespace nusselt::selftest;

unsigned ignored_flags() {
  static const unsigned mask = [] {
    unsigned m = 0;
    const char* env = std::getenv("NUSSELT_FUZZ_IGNORE");
    if (!env) return m;
    const std::string s = std::string(",") + env + ",";
    for (int f = 0; f < kFlagCount; ++f)
      if (s.find(std::string(",") + flag_name(f) + ",") != std::string::npos) m |= 1u << f;
    return m;
  }();
  return mask;
}

struct Reader {
  const uint8_t* p;
  size_t n;
  template <class T>
  T get() {
    T v{};
    unsigned char buf[sizeof(T)] = {};
    const size_t k = n < sizeof(T) ? n : sizeof(T);
    std::memcpy(buf, p, k);
    p += k;
    n -= k;
    std::memcpy(&v, buf, sizeof(T));
    return v;
  }
  template <class T>
  Vec3<T> vec() {
    const T x = get<T>(), y = get<T>();
    return {x, y, get<T>()};
  }
};

[[noreturn]] void fail(const char* what, const char* map, unsigned flags) {
  std::fprintf(stderr, "fuzz_core: invariant violated: %s (map %s, flags", what, map);
  for (int f = 0; f < kFlagCount; ++f)
    if (flags & (1u << f)) std::fprintf(stderr, " %s", flag_name(f));
  std::fprintf(stderr, ")\n");
  std::abort();
}

// u in [0, 1]: raw values outside are folded in (the API's domain is the unit square).
template <class T>
T unit(T v) {
  if (!std::isfinite(v)) return T(0.5);
  v = std::fabs(v);
  if (v > 1) v = v - std::floor(v);
  return v;
}

template <class T>
void run(Reader& r, int kind, Map map) {
  ProjectedCap<T> cap, lean, hyb; // lean: set up for the parallel map (no radial fields),
                                  // hyb: for the hybrid map (no lune radial fields)
  ProjectedCap<double> twin;
  Reference ref;
  bool expect_valid = true;
  if (kind == 0) {
    const T alpha = r.get<T>(), beta = r.get<T>();
    cap = ProjectedCap<T>::local(alpha, beta);
    lean = ProjectedCap<T>::local(alpha, beta, Map::parallel);
    hyb = ProjectedCap<T>::local(alpha, beta, Map::hybrid);
    twin = ProjectedCap<double>::local(double(alpha), double(beta));
    ref = local_reference(alpha, beta);
    // the documented range, with its 1e-7 allowance for pi/2 rounded to T (float's nearest
    // pi/2 is 4.4e-8 above it)
    const double limit = kHalfPi + 1e-7;
    expect_valid = std::isfinite(alpha) && std::isfinite(beta) && alpha >= 0 &&
                   double(alpha) <= limit && std::fabs(double(beta)) <= limit;
  } else if (kind == 1) {
    const Vec3<T> c = r.vec<T>();
    const T rad = r.get<T>();
    const Vec3<T> p = r.vec<T>(), n = r.vec<T>();
    cap = ProjectedCap<T>::sphere(c, rad, p, n);
    lean = ProjectedCap<T>::sphere(c, rad, p, n, Map::parallel);
    hyb = ProjectedCap<T>::sphere(c, rad, p, n, Map::hybrid);
    twin = ProjectedCap<double>::sphere(vec_cast<double>(c), double(rad), vec_cast<double>(p),
                                        vec_cast<double>(n));
    if (!cap.valid()) return;
    ref = sphere_reference(c, rad, p, n, cap.configuration() == Configuration::inside);
    if (!(rad > 0)) fail("sphere with radius <= 0 accepted", map_name(map), 0);
  } else {
    const Vec3<T> d = r.vec<T>();
    const T a = r.get<T>();
    const Vec3<T> n = r.vec<T>();
    cap = ProjectedCap<T>::distant(d, a, n);
    lean = ProjectedCap<T>::distant(d, a, n, Map::parallel);
    hyb = ProjectedCap<T>::distant(d, a, n, Map::hybrid);
    twin = ProjectedCap<double>::distant(vec_cast<double>(d), double(a), vec_cast<double>(n));
    if (!cap.valid()) return;
    ref = distant_reference(d, a, n);
    if (!(a > 0 && double(a) <= kHalfPi))
      fail("distant light out of range accepted", map_name(map), 0);
  }
  const Vec2<T> u{unit(r.get<T>()), unit(r.get<T>())};
  if (kind == 0 && cap.valid() != expect_valid) fail("local(): validity", map_name(map), 0);
  // the set-up for one map samples and inverts as the set-up for any, bit for bit
  const DirectionSample<T> a = cap.sample(map, u), b = lean.sample(map, u);
  const Vec2<T> ia = cap.invert(map, a.direction), ib = lean.invert(map, a.direction);
  if (std::memcmp(&a, &b, sizeof a) != 0 || std::memcmp(&ia, &ib, sizeof ia) != 0 ||
      lean.configuration() != cap.configuration() || lean.status() != cap.status())
    fail("set-up for the parallel map differs", map_name(map), 0);
  // the hybrid map is the radial or the parallel map, bit for bit, on its own set-up too
  const Map part = cap.sampling_map(Map::hybrid);
  const DirectionSample<T> h = hyb.sample(Map::hybrid, u), q = cap.sample(part, u);
  const Vec2<T> ih = hyb.invert(Map::hybrid, q.direction), iq = cap.invert(part, q.direction);
  if (std::memcmp(&h, &q, sizeof h) != 0 || std::memcmp(&ih, &iq, sizeof ih) != 0 ||
      hyb.configuration() != cap.configuration())
    fail("hybrid map differs from the map it takes", map_name(part), 0);
  if (!cap.valid() || cap.empty()) {
    const DirectionSample<T> d = cap.sample(map, u);
    if (d.pdf != 0 || !is_finite(vec_cast<double>(d.direction)))
      fail("invalid/empty cap sampled", map_name(map), 0);
    const Vec2<T> v = cap.invert(map, d.direction);
    if (!std::isfinite(v.x) || !std::isfinite(v.y))
      fail("invalid/empty cap inverted", map_name(map), 0);
    return;
  }
  // The references need finite, non-degenerate inputs, which valid() guarantees except for
  // normals/directions whose length over- or underflows in long double: none for float/double.
  const CheckResult res = check_sample(cap, twin, ref, map, u);
  const unsigned bad = res.flags & kFailureFlags & ~ignored_flags();
  if (bad) fail("sample check", map_name(map), bad);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const uint8_t mode = data[0];
  Reader r{data + 1, size - 1};
  const int kind = (mode >> 1) % 3;
  const Map map = Map((mode >> 3) % 3);
  if (mode & 1)
    run<double>(r, kind, map);
  else
    run<float>(r, kind, map);
  return 0;
}
