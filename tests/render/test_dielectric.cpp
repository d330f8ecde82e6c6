// dielectric, thindielectric and roughdielectric against Mitsuba 3's definitions: the
// sampling density against bsdf_pdf by a chi-square test over the whole sphere (as Mitsuba's
// own BSDF tests), energy and reciprocity, the smooth lobes against Fresnel's equations
// written out here, and a glass slab's transmittance, (1 - R)^2 / (1 - R^2) at normal
// incidence, from a random walk through two interfaces and from a path-traced render.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <boost/math/special_functions/gamma.hpp>
#include <gtest/gtest.h>

#include <bsdf.h>
#include <render.h>
#include <scene.h>

#include "test_scenes.h"

namespace nr = nusselt::render;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Rng {
  uint64_t state;
  double operator()() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return double(state >> 11) * 0x1p-53;
  }
};

double fresnel(double c, double n1, double n2) { // unpolarized, c = cos on the n1 side
  const double s2 = (n1 / n2) * (n1 / n2) * (1 - c * c);
  if (s2 >= 1) return 1;
  const double t = std::sqrt(1 - s2);
  const double rs = (n1 * c - n2 * t) / (n1 * c + n2 * t);
  const double rp = (n1 * t - n2 * c) / (n1 * t + n2 * c);
  return 0.5 * (rs * rs + rp * rp);
}

nr::Bsdf glass(nr::Bsdf::Kind kind, double ior = 1.5046 / 1.000277, bool ggx = false,
               double alpha = 0.1, bool visible = true) {
  nr::Bsdf b;
  b.kind = kind, b.ior = ior, b.ggx = ggx, b.alpha = alpha, b.sample_visible = visible;
  b.finalize();
  return b;
}

nr::V3 incident(double mu) { // mu < 0: from inside
  return {std::sqrt(1 - mu * mu), 0, mu};
}

// ---- chi-square: bsdf_sample's density against bsdf_pdf over the sphere ----------------

struct ChiSquare {
  int nt = 24, np = 48; // bins in cos(theta) over [-1, 1] and in phi
  double p_value = 0;
  double missing = 0; // |sampled fraction - integral of the pdf|
};

ChiSquare chi_square(const nr::Bsdf& b, nr::V3 wi, int n, uint64_t seed) {
  ChiSquare r;
  const int bins = r.nt * r.np;
  std::vector<double> observed(size_t(bins), 0), expected(size_t(bins), 0);
  Rng u{seed};
  int sampled = 0;
  for (int i = 0; i < n; ++i) {
    nr::BsdfSample s;
    if (!nr::bsdf_sample(b, wi, u(), u(), u(), &s)) continue;
    ++sampled;
    const double ct = std::clamp(s.wo.z, -1.0, 1.0);
    double phi = std::atan2(s.wo.y, s.wo.x);
    if (phi < 0) phi += 2 * kPi;
    const int it = std::min(r.nt - 1, int((ct + 1) / 2 * r.nt));
    const int ip = std::min(r.np - 1, int(phi / (2 * kPi) * r.np));
    observed[size_t(it * r.np + ip)] += 1;
  }
  // the pdf integrated over each bin: a 6 x 6 midpoint rule in (cos theta, phi)
  constexpr int q = 6;
  double total = 0;
  for (int it = 0; it < r.nt; ++it)
    for (int ip = 0; ip < r.np; ++ip) {
      double acc = 0;
      for (int a = 0; a < q; ++a)
        for (int c = 0; c < q; ++c) {
          const double ct = -1 + 2 * (it + (a + 0.5) / q) / r.nt;
          const double phi = 2 * kPi * (ip + (c + 0.5) / q) / r.np;
          const double st = std::sqrt(std::max(0.0, 1 - ct * ct));
          acc += nr::bsdf_pdf(b, wi, {st * std::cos(phi), st * std::sin(phi), ct});
        }
      const double e = acc / (q * q) * (2.0 / r.nt) * (2 * kPi / r.np);
      expected[size_t(it * r.np + ip)] = e * n;
      total += e;
    }
  r.missing = std::abs(double(sampled) / n - total);
  // bins with fewer than 5 expected samples pooled into one, as Mitsuba's test does
  double chi2 = 0, pool_o = 0, pool_e = 0;
  int dof = -1;
  for (int k = 0; k < bins; ++k) {
    if (expected[size_t(k)] < 5) {
      pool_o += observed[size_t(k)], pool_e += expected[size_t(k)];
      continue;
    }
    const double d = observed[size_t(k)] - expected[size_t(k)];
    chi2 += d * d / expected[size_t(k)], ++dof;
  }
  if (pool_e > 5) {
    chi2 += (pool_o - pool_e) * (pool_o - pool_e) / pool_e, ++dof;
  }
  r.p_value = boost::math::gamma_q(0.5 * dof, 0.5 * chi2);
  return r;
}

struct RoughCase {
  bool ggx, visible;
  double alpha, mu;
};

class RoughDielectricChi2 : public ::testing::TestWithParam<RoughCase> {};

// The sampled directions follow bsdf_pdf (p-value above 1e-3 for each fixed-seed case:
// a wrong Jacobian or facet density fails by many orders of magnitude).
TEST_P(RoughDielectricChi2, SamplingMatchesPdf) {
  const RoughCase c = GetParam();
  const nr::Bsdf b = glass(nr::Bsdf::Kind::roughdielectric, 1.5, c.ggx, c.alpha, c.visible);
  const ChiSquare r = chi_square(b, incident(c.mu), 400000, 7);
  EXPECT_GT(r.p_value, 1e-3);
  // the sampler loses only what the pdf does not cover (the quadrature's error)
  EXPECT_LT(r.missing, 2e-3);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RoughDielectricChi2,
    ::testing::Values(RoughCase{true, true, 0.3, 0.8}, RoughCase{true, true, 0.5, -0.5},
                      RoughCase{false, true, 0.3, 0.6}, RoughCase{false, true, 0.4, -0.9},
                      RoughCase{false, true, 0.3, 0.15}, RoughCase{true, false, 0.4, 0.7},
                      RoughCase{false, false, 0.3, -0.6}));

// ---- the smooth interfaces against Fresnel ------------------------------------------------

TEST(Dielectric, SmoothLobesAreFresnel) {
  const double n = 1.5046 / 1.000277;
  const nr::Bsdf b = glass(nr::Bsdf::Kind::dielectric, n);
  for (double mu : {1.0, 0.7, 0.2, -1.0, -0.9, -0.75, -0.6}) {
    const nr::V3 wi = incident(mu);
    const bool outside = mu > 0;
    const double R = outside ? fresnel(mu, 1, n) : fresnel(-mu, n, 1);
    nr::BsdfSample r, t;
    ASSERT_TRUE(nr::bsdf_sample(b, wi, 0.0, 0.5, 0.5, &r));
    EXPECT_TRUE(r.delta);
    EXPECT_NEAR(r.pdf, R, 1e-12);
    EXPECT_NEAR(r.weight[0], 1, 1e-12);
    EXPECT_NEAR(r.wo.z, mu, 1e-12);
    if (R >= 1) {
      EXPECT_TRUE(nr::bsdf_sample(b, wi, 0.999, 0.5, 0.5, &t));
      EXPECT_NEAR(t.wo.z, mu, 1e-12); // total internal reflection
      continue;
    }
    ASSERT_TRUE(nr::bsdf_sample(b, wi, 0.999999, 0.5, 0.5, &t));
    EXPECT_NEAR(t.pdf, 1 - R, 1e-12);
    // Snell: eta_i sin_i = eta_t sin_t; radiance scaled by (eta_i / eta_t)^2
    const double ni = outside ? 1 : n, nt = outside ? n : 1;
    EXPECT_NEAR(ni * wi.x, -nt * t.wo.x, 1e-12);
    EXPECT_LT(t.wo.z * mu, 0);
    EXPECT_NEAR(t.weight[1], (ni / nt) * (ni / nt), 1e-12);
    // energy: R + T = 1 (T the transmitted flux, the radiance factor undone)
    EXPECT_NEAR(r.pdf * r.weight[1] + t.pdf * t.weight[1] * (nt / ni) * (nt / ni), 1, 1e-12);
  }
}

// The thin slab at normal incidence: R = r + t^2 r / (1 - r^2), so T = (1 - r)^2 / (1 - r^2).
TEST(ThinDielectric, SlabTransmittanceIsFresnelSeries) {
  const double n = 1.5046 / 1.000277, r = fresnel(1, 1, n);
  const nr::Bsdf b = glass(nr::Bsdf::Kind::thindielectric, n);
  for (double mu : {1.0, -1.0}) {
    nr::BsdfSample t;
    ASSERT_TRUE(nr::bsdf_sample(b, incident(mu), 0.999999, 0.5, 0.5, &t));
    EXPECT_NEAR(t.pdf, (1 - r) * (1 - r) / (1 - r * r), 1e-12);
    EXPECT_NEAR(t.wo.z, -mu, 1e-12); // straight through
    EXPECT_NEAR(t.weight[2], 1, 1e-12);
  }
}

// A slab of two smooth dielectric interfaces, light entering at normal incidence: a random
// walk of bsdf_sample between them transmits (1 - r)^2 / (1 - r^2) of it.
TEST(Dielectric, TwoInterfacesTransmitTheSlabSeries) {
  const double n = 1.5046 / 1.000277, r = fresnel(1, 1, n);
  const nr::Bsdf b = glass(nr::Bsdf::Kind::dielectric, n);
  Rng u{99};
  const int walks = 400000;
  double through = 0;
  for (int i = 0; i < walks; ++i) {
    // state: inside (between the faces) or not; each face's normal points outward, so the
    // walker always meets a face from outside (z > 0) or inside (z < 0) along the normal
    double w = 1, z = 1; // arrives at the top face from above
    bool inside = false;
    for (int bounce = 0; bounce < 200; ++bounce) {
      nr::BsdfSample s;
      if (!nr::bsdf_sample(b, {0, 0, z}, u(), u(), u(), &s)) break;
      w *= s.weight[0];
      const bool crossed = s.wo.z * z < 0;
      if (!inside && !crossed) break; // reflected away from the slab (top, or bottom: never)
      if (inside && crossed) {        // left the slab; through the bottom face if going down
        if (bounce % 2 == 1) through += w;
        break;
      }
      inside = true;
      z = -1; // meets the other face from inside
    }
  }
  // radiance in = radiance out (n^-2 in, n^2 out), so the weights average to T
  const double expect = (1 - r) * (1 - r) / (1 - r * r);
  EXPECT_NEAR(through / walks, expect, 4 * std::sqrt(expect * (1 - expect) / walks));
}

// ---- rough interface: energy and reciprocity ----------------------------------------------

// Mean of the sampled energy (transmitted samples carry (eta_t / eta_i)^2 to undo the
// radiance scaling), and the same by quadrature of bsdf_eval over the sphere.
TEST(RoughDielectric, EnergyAtMostOneAndSamplingAgreesWithEval) {
  const double n = 1.5;
  for (bool ggx : {true, false})
    for (double mu : {0.9, 0.4, -0.95, -0.5}) {
      const nr::Bsdf b = glass(nr::Bsdf::Kind::roughdielectric, n, ggx, 0.3);
      const nr::V3 wi = incident(mu);
      const double eta_t_over_i = mu > 0 ? n : 1 / n;
      Rng u{uint64_t(1000 * mu + (ggx ? 7 : 3))};
      const int count = 200000;
      double sum = 0, sum2 = 0;
      for (int i = 0; i < count; ++i) {
        nr::BsdfSample s;
        double e = 0;
        if (nr::bsdf_sample(b, wi, u(), u(), u(), &s)) {
          e = s.weight[0] * (s.wo.z * mu < 0 ? eta_t_over_i * eta_t_over_i : 1);
          EXPECT_NEAR(s.pdf, nr::bsdf_pdf(b, wi, s.wo), 1e-9 * s.pdf);
        }
        sum += e, sum2 += e * e;
      }
      const double mean = sum / count, se = std::sqrt((sum2 / count - mean * mean) / count);
      // quadrature over the sphere, (cos theta, phi), fine in cos theta
      double quad = 0;
      const int nt = 800, np = 400;
      for (int it = 0; it < nt; ++it)
        for (int ip = 0; ip < np; ++ip) {
          const double ct = -1 + 2 * (it + 0.5) / nt, phi = 2 * kPi * (ip + 0.5) / np;
          const double st = std::sqrt(1 - ct * ct);
          const nr::V3 wo{st * std::cos(phi), st * std::sin(phi), ct};
          const double f = nr::bsdf_eval(b, wi, wo)[0];
          quad += f * (ct * mu < 0 ? eta_t_over_i * eta_t_over_i : 1);
        }
      quad *= (2.0 / nt) * (2 * kPi / np);
      EXPECT_NEAR(mean, quad, 5 * se + 2e-3) << "mu " << mu << " ggx " << ggx;
      EXPECT_LE(mean, 1 + 5 * se) << "mu " << mu;
    }
}

// Nearly smooth, the interface loses (almost) nothing: R + T = 1 as for `dielectric`.
TEST(RoughDielectric, NearlySmoothConservesEnergy) {
  const double n = 1.5;
  for (bool ggx : {true, false})
    for (double mu : {0.9, 0.3, -0.95, -0.7, -0.5}) {
      const nr::Bsdf b = glass(nr::Bsdf::Kind::roughdielectric, n, ggx, 0.01);
      const nr::V3 wi = incident(mu);
      const double eta_t_over_i = mu > 0 ? n : 1 / n;
      Rng u{42};
      const int count = 20000;
      double sum = 0;
      for (int i = 0; i < count; ++i) {
        nr::BsdfSample s;
        if (nr::bsdf_sample(b, wi, u(), u(), u(), &s))
          sum += s.weight[0] * (s.wo.z * mu < 0 ? eta_t_over_i * eta_t_over_i : 1);
      }
      // masking at alpha 0.01 costs < 0.1 %; the weights vary by little more
      EXPECT_NEAR(sum / count, 1, 3e-3) << "mu " << mu << " ggx " << ggx;
    }
}

// f(wi, wo) / eta_i^2 = f(wo, wi) / eta_o^2 (f without the cosine).
TEST(RoughDielectric, ReciprocityWithEtaSquared) {
  const double n = 1.5;
  const nr::Bsdf b = glass(nr::Bsdf::Kind::roughdielectric, n, true, 0.4);
  Rng u{5};
  int tested = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto dir = [&] {
      const double ct = 2 * u() - 1, phi = 2 * kPi * u(), st = std::sqrt(1 - ct * ct);
      return nr::V3{st * std::cos(phi), st * std::sin(phi), ct};
    };
    const nr::V3 a = dir(), c = dir();
    const double fa = nr::bsdf_eval(b, a, c)[0] / std::abs(c.z);
    const double fc = nr::bsdf_eval(b, c, a)[0] / std::abs(a.z);
    const double na = a.z > 0 ? 1 : n, nc = c.z > 0 ? 1 : n;
    EXPECT_NEAR(fa / (na * na), fc / (nc * nc), 1e-9 * (fa + fc) + 1e-300);
    tested += fa > 0;
  }
  EXPECT_GT(tested, 500);
}

// ---- parsing: Mitsuba's defaults, names and errors ------------------------------------

std::shared_ptr<const nr::Scene> scene_with(const std::string& bsdfs) {
  return nr::load_scene_string("<scene version=\"3.0.0\">" + bsdfs + "</scene>", "d.xml");
}

std::string error_of(const std::string& bsdfs) {
  try {
    scene_with(bsdfs);
  } catch (const nr::SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(DielectricParser, MitsubaDefaultsAndNames) {
  const auto s = scene_with(R"(<bsdf type="dielectric"/>
    <bsdf type="roughdielectric"><string name="int_ior" value="Water"/>
      <float name="ext_ior" value="1.1"/><boolean name="sample_visible" value="false"/></bsdf>
    <bsdf type="thindielectric"><rgb name="specular_transmittance" value="0.5"/></bsdf>)");
  ASSERT_EQ(s->bsdfs.size(), 3u);
  EXPECT_EQ(s->bsdfs[0].kind, nr::Bsdf::Kind::dielectric);
  EXPECT_DOUBLE_EQ(s->bsdfs[0].ior, 1.5046 / 1.000277);
  EXPECT_EQ(s->bsdfs[1].kind, nr::Bsdf::Kind::roughdielectric);
  EXPECT_DOUBLE_EQ(s->bsdfs[1].ior, 1.333 / 1.1);
  EXPECT_FALSE(s->bsdfs[1].ggx); // beckmann
  EXPECT_DOUBLE_EQ(s->bsdfs[1].alpha, 0.1);
  EXPECT_FALSE(s->bsdfs[1].sample_visible);
  EXPECT_DOUBLE_EQ(s->bsdfs[2].specular_transmittance[1], 0.5);
}

TEST(DielectricParser, ErrorsNameTheProblem) {
  EXPECT_NE(error_of(R"(<bsdf type="twosided">
    <bsdf type="dielectric"/></bsdf>)")
                .find("d.xml:2: <bsdf type=\"twosided\"> cannot wrap a transmissive BSDF"),
            std::string::npos);
  EXPECT_NE(error_of(R"(<bsdf type="dielectric"><string name="int_ior" value="unobtainium"/>
    </bsdf>)")
                .find("unknown index of refraction 'unobtainium'"),
            std::string::npos);
  EXPECT_NE(error_of(R"(<bsdf type="dielectric"><texture type="checkerboard" name="int_ior"/>
    </bsdf>)")
                .find("parameter 'int_ior' of <bsdf type=\"dielectric\"> cannot be a texture"),
            std::string::npos);
}

// ---- a rendered slab ----------------------------------------------------------------------

// `front` between the camera (8 x 8 pixels, 1024 spp, fov 10, looking down -z from z = 10)
// and a black emitter of radiance (1, 2, 4) facing it at z = -5, nothing else; the image's
// mean per channel over Le, which must be the fraction T of paths that get through, within
// the binomial error of 64 x 1024 paths each carrying Le or nothing.
void expect_transmitted(const std::string& front, int max_depth, double T, double tol,
                        nr::Bsdf* front_bsdf = nullptr) {
  const std::string xml =
      R"(<scene version="3.0.0"><integrator type="path"><integer name="max_depth" value=")" +
      std::to_string(max_depth) + R"("/><integer name="rr_depth" value="100"/></integrator>)" +
      nusselt_test::sensor_xml("0, 0, 10", "0, 1, 0", 10, 1024, 8, 8) + front + R"(
  <shape type="rectangle">
    <transform name="to_world"><scale value="20"/><translate value="0, 0, -5"/></transform>
    <bsdf type="diffuse"><rgb name="reflectance" value="0"/></bsdf>
    <emitter type="area"><rgb name="radiance" value="1, 2, 4"/></emitter>
  </shape></scene>)";
  const auto scene = nr::load_scene_string(xml, "front.xml");
  if (front_bsdf) *front_bsdf = scene->bsdfs[1];
  nr::RenderOptions o;
  o.seed = 3;
  const nr::Image im = nr::render(*scene, o).image;
  const double sigma = std::sqrt(T * (1 - T) / (64 * 1024));
  const double Le[3] = {1, 2, 4};
  for (int c = 0; c < 3; ++c) {
    double mean = 0;
    for (int i = 0; i < 64; ++i) mean += im.rgb[size_t(i) * 3 + size_t(c)] / 64;
    EXPECT_NEAR(mean, Le[c] * T, Le[c] * (4.5 * sigma + tol)) << "channel " << c;
  }
}

// A glass slab (a flattened cube): (1 - r)^2 / (1 - r^2) of the light passes. Near-normal
// rays (fov 10): cos >= 0.996, where R moves by < 1e-4.
TEST(Dielectric, RenderedSlabTransmitsFresnelSeries) {
  const double r = fresnel(1, 1.000277, 1.5046), T = (1 - r) * (1 - r) / (1 - r * r);
  expect_transmitted(R"(<shape type="cube">
    <transform name="to_world"><scale value="3, 3, 0.2"/></transform>
    <bsdf type="dielectric"/></shape>)",
                     40, T, 2e-4);
}

// ---- mask -----------------------------------------------------------------------------

// A masked plane (opacity 0.3, diffuse 0.5 under it): 70 % of the light passes (the plane's
// front sees no light); eval and pdf carry the opacity.
TEST(Mask, PassesOneMinusOpacity) {
  nr::Bsdf b;
  expect_transmitted(R"(<shape type="rectangle"><transform name="to_world"><scale value="3"/>
    </transform><bsdf type="mask"><float name="opacity" value="0.3"/><bsdf type="diffuse"/>
    </bsdf></shape>)",
                     8, 0.7, 0, &b);
  ASSERT_TRUE(b.masked);
  const nr::V3 wi = incident(0.6), wo{0, 0.6, 0.8};
  EXPECT_NEAR(nr::bsdf_eval(b, wi, wo)[0], 0.3 * 0.5 / kPi * 0.8, 1e-12);
  EXPECT_NEAR(nr::bsdf_pdf(b, wi, wo), 0.3 * 0.8 / kPi, 1e-12);
  nr::BsdfSample s;
  ASSERT_TRUE(nr::bsdf_sample(b, wi, 0.5, 0.3, 0.3, &s)); // u1 < 0.7: through
  EXPECT_TRUE(s.delta);
  EXPECT_NEAR(s.wo.z, -0.6, 1e-12);
  EXPECT_NEAR(s.pdf, 0.7, 1e-12);
}

} // namespace
