#include "report/map_figure.h"

#include <cmath>
#include <stdexcept>

#include "common/rng.h"

namespace nusselt::report {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kPi = 3.14159265358979323846;

// The point of the tangent plane (x, y) that the map sends (s, t) to.
Vec2<double> map_point(const ProjectedCap<double>& cap, Map map, double s, double t) {
  const CapGeometry& g = cap.geometry();
  if (map == Map::cone) {
    const Vec3<double> w = cap.sample(Map::cone, {s, t}).local;
    return {w.x, w.y}; // orthographic projection: may fall outside the region
  }
  const PlanePoint p = map == Map::parallel ? parallel_map(g, s, t)
                       : map == Map::hybrid ? hybrid_map(g, s, t)
                                            : radial_map(g, s, t);
  return {g.xe + p.dx, p.y};
}

Json point(Vec2<double> p) {
  return Json::array({p.x, p.y});
}

// Boundary of the visible region, counter-clockwise, closed.
Json outline(const CapGeometry& g, int n) {
  Json pts = Json::array();
  auto ellipse = [&](double phi) {
    return Vec2<double>{g.xe + g.ax * std::cos(phi), g.ay * std::sin(phi)};
  };
  if (g.config == Configuration::ellipse) {
    for (int i = 0; i <= n; ++i) pts.push_back(point(ellipse(2 * kPi * i / n)));
    return pts;
  }
  if (g.config == Configuration::inside) {
    for (int i = 0; i <= n; ++i)
      pts.push_back(point({std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n)}));
    return pts;
  }
  // Tangency points (xl, +-yl): parametric ellipse angle phi_t, circle angle psi_l.
  const double phi_t = std::asin(std::fmin(1.0, g.yl / g.ay));
  const double psi = std::atan2(g.yl, g.xl);
  // Unit circle arc from -psi to +psi through (1, 0).
  for (int i = 0; i <= n; ++i) {
    const double a = -psi + 2 * psi * i / n;
    pts.push_back(point({std::cos(a), std::sin(a)}));
  }
  if (g.config == Configuration::ellipse_lune) {
    // Back along the ellipse's far side: phi_t .. 2 pi - phi_t.
    for (int i = 0; i <= n; ++i)
      pts.push_back(point(ellipse(phi_t + (2 * kPi - 2 * phi_t) * i / n)));
  } else {
    // Lune: back along the ellipse's near arc: phi_t .. -phi_t.
    for (int i = 0; i <= n; ++i) pts.push_back(point(ellipse(phi_t - 2 * phi_t * i / n)));
  }
  return pts;
}

Json curve(const ProjectedCap<double>& cap, Map map, bool vary_t, double fixed, int n) {
  Json pts = Json::array();
  for (int i = 0; i < n; ++i) {
    const double v = double(i) / (n - 1);
    pts.push_back(point(vary_t ? map_point(cap, map, fixed, v) : map_point(cap, map, v, fixed)));
  }
  return pts;
}

} // namespace

nlohmann::ordered_json map_figure_data(const MapFigureOptions& o) {
  if (!(o.grid >= 1 && o.grid <= 256)) throw std::invalid_argument("grid must be in [1, 256]");
  if (!(o.iso_lines >= 0 && o.iso_lines <= 256))
    throw std::invalid_argument("iso-line count must be in [0, 256]");
  const auto cap = ProjectedCap<double>::local(o.alpha, o.beta);
  if (!cap.valid()) throw std::invalid_argument(status_message(cap.status()));
  if (cap.empty())
    throw std::invalid_argument("the cap is entirely below the horizon (beta <= -alpha): "
                                "nothing to draw");
  const CapGeometry& g = cap.geometry();
  Json j = Json::object();
  j["title"] = o.title;
  j["alpha"] = o.alpha;
  j["beta"] = o.beta;
  j["configuration"] = configuration_name(g.config);
  j["projected_solid_angle"] = g.projected_solid_angle;
  j["solid_angle"] = g.solid_angle;
  Json ell = Json::object();
  ell["xe"] = g.xe;
  ell["ax"] = g.ax;
  ell["ay"] = g.ay;
  j["ellipse"] = ell;
  if (g.config == Configuration::ellipse_lune || g.config == Configuration::lune) {
    j["tangent"] = point({g.xl, g.yl});
  }
  j["outline"] = outline(g, 180);
  j["grid"] = o.grid;

  const int n = o.curve_points;
  const int cell_edge = 9; // points per cell edge
  Pcg32 rng(o.seed, 7);
  std::vector<Vec2<double>> jitter(size_t(o.grid) * size_t(o.grid));
  for (auto& u : jitter) u = {rng.next_double(), rng.next_double()};
  Json domain = Json::array();
  for (int k = 0; k < o.grid * o.grid; ++k) {
    const int i = k % o.grid, jj = k / o.grid;
    Json p = Json::array();
    p.push_back((i + jitter[size_t(k)].x) / o.grid);
    p.push_back((jj + jitter[size_t(k)].y) / o.grid);
    domain.push_back(p);
  }
  j["domain_points"] = domain;

  Json maps = Json::array();
  const std::vector<Map> which =
      o.maps.empty() ? std::vector<Map>{Map::parallel, Map::radial} : o.maps;
  for (Map m : which) {
    Json mj = Json::object();
    mj["name"] = map_name(m);
    Json iso_s = Json::array(), iso_t = Json::array();
    for (int k = 0; k <= o.iso_lines + 1; ++k) {
      const double v = double(k) / (o.iso_lines + 1);
      Json cs = Json::object();
      cs["value"] = v;
      cs["points"] = curve(cap, m, true, v, n);
      iso_s.push_back(cs);
      Json ct = Json::object();
      ct["value"] = v;
      ct["points"] = curve(cap, m, false, v, n);
      iso_t.push_back(ct);
    }
    mj["iso_s"] = iso_s;
    mj["iso_t"] = iso_t;
    // Each stratum's boundary (counter-clockwise in (s, t)) and its jittered point.
    Json cells = Json::array(), points = Json::array();
    for (int k = 0; k < o.grid * o.grid; ++k) {
      const int i = k % o.grid, jj = k / o.grid;
      const double s0 = double(i) / o.grid, s1 = double(i + 1) / o.grid;
      const double t0 = double(jj) / o.grid, t1 = double(jj + 1) / o.grid;
      Json poly = Json::array();
      for (int e = 0; e < 4; ++e) {
        for (int q = 0; q < cell_edge; ++q) {
          const double f = double(q) / cell_edge;
          double s = 0, t = 0;
          if (e == 0)
            s = s0 + (s1 - s0) * f, t = t0;
          else if (e == 1)
            s = s1, t = t0 + (t1 - t0) * f;
          else if (e == 2)
            s = s1 - (s1 - s0) * f, t = t1;
          else
            s = s0, t = t1 - (t1 - t0) * f;
          poly.push_back(point(map_point(cap, m, s, t)));
        }
      }
      Json cell = Json::object();
      cell["i"] = i;
      cell["j"] = jj;
      cell["polygon"] = poly;
      cells.push_back(cell);
      const Vec2<double> u{(i + jitter[size_t(k)].x) / o.grid, (jj + jitter[size_t(k)].y) / o.grid};
      Json p = point(map_point(cap, m, u.x, u.y));
      p.push_back(i);
      p.push_back(jj);
      points.push_back(p);
    }
    mj["cells"] = cells;
    mj["points"] = points;
    maps.push_back(mj);
  }
  j["maps"] = maps;
  return j;
}

} // namespace nusselt::report
