#include "report/map_figure.h"

#include <cmath>
#include <stdexcept>

#include "common/rng.h"

namespace nusselt::report {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The point of the tangent plane (x, y) that the map sends (s, t) to.
Vec2<double> map_point(const ProjectedCap<double>& cap, Map map, double s, double t) {
  const CapGeometry& g = cap.geometry();
  if (map == Map::cone) {
    const Vec3<double> w = cap.sample(Map::cone, {s, t}).local;
    return {w.x, w.y}; // orthographic projection: may fall outside the region
  }
  const PlanePoint p = map == Map::parallel ? parallel_map(g, s, t) : radial_map(g, s, t);
  return {g.xe + p.dx, p.y};
}

Json point(Vec2<double> p) {
  Json a = Json::array();
  a.push(p.x);
  a.push(p.y);
  return a;
}

// Boundary of the visible region, counter-clockwise, closed.
Json outline(const CapGeometry& g, int n) {
  Json pts = Json::array();
  auto ellipse = [&](double phi) {
    return Vec2<double>{g.xe + g.ax * std::cos(phi), g.ay * std::sin(phi)};
  };
  if (g.config == Configuration::ellipse) {
    for (int i = 0; i <= n; ++i) pts.push(point(ellipse(2 * kPi * i / n)));
    return pts;
  }
  if (g.config == Configuration::inside) {
    for (int i = 0; i <= n; ++i)
      pts.push(point({std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n)}));
    return pts;
  }
  // Tangency points (xl, +-yl): parametric ellipse angle phi_t, circle angle psi_l.
  const double phi_t = std::asin(std::fmin(1.0, g.yl / g.ay));
  const double psi = g.psi_l;
  // Unit circle arc from -psi to +psi through (1, 0).
  for (int i = 0; i <= n; ++i) {
    const double a = -psi + 2 * psi * i / n;
    pts.push(point({std::cos(a), std::sin(a)}));
  }
  if (g.config == Configuration::ellipse_lune) {
    // Back along the ellipse's far side: phi_t .. 2 pi - phi_t.
    for (int i = 0; i <= n; ++i) pts.push(point(ellipse(phi_t + (2 * kPi - 2 * phi_t) * i / n)));
  } else {
    // Lune: back along the ellipse's near arc: phi_t .. -phi_t.
    for (int i = 0; i <= n; ++i) pts.push(point(ellipse(phi_t - 2 * phi_t * i / n)));
  }
  return pts;
}

Json curve(const ProjectedCap<double>& cap, Map map, bool vary_t, double fixed, int n) {
  Json pts = Json::array();
  for (int i = 0; i < n; ++i) {
    const double v = double(i) / (n - 1);
    pts.push(point(vary_t ? map_point(cap, map, fixed, v) : map_point(cap, map, v, fixed)));
  }
  return pts;
}

} // namespace

bool parse_map_name(const std::string& name, Map* out) {
  if (name == "parallel")
    *out = Map::parallel;
  else if (name == "radial")
    *out = Map::radial;
  else if (name == "cone")
    *out = Map::cone;
  else
    return false;
  return true;
}

Json map_figure_data(const MapFigureOptions& o) {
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
  j.set("title", o.title);
  j.set("alpha", o.alpha);
  j.set("beta", o.beta);
  j.set("configuration", configuration_name(g.config));
  j.set("projected_solid_angle", g.projected_solid_angle);
  j.set("solid_angle", g.solid_angle);
  Json ell = Json::object();
  ell.set("xe", g.xe);
  ell.set("ax", g.ax);
  ell.set("ay", g.ay);
  j.set("ellipse", ell);
  if (g.config == Configuration::ellipse_lune || g.config == Configuration::lune) {
    j.set("tangent", point({g.xl, g.yl}));
  }
  j.set("outline", outline(g, 180));
  j.set("grid", o.grid);

  const int n = o.curve_points;
  const int cell_edge = 9; // points per cell edge
  Pcg32 rng(o.seed, 7);
  std::vector<Vec2<double>> jitter(size_t(o.grid) * size_t(o.grid));
  for (auto& u : jitter) u = {rng.next_double(), rng.next_double()};
  Json domain = Json::array();
  for (int k = 0; k < o.grid * o.grid; ++k) {
    const int i = k % o.grid, jj = k / o.grid;
    Json p = Json::array();
    p.push((i + jitter[size_t(k)].x) / o.grid);
    p.push((jj + jitter[size_t(k)].y) / o.grid);
    domain.push(p);
  }
  j.set("domain_points", domain);

  Json maps = Json::array();
  const std::vector<Map> which =
      o.maps.empty() ? std::vector<Map>{Map::parallel, Map::radial} : o.maps;
  for (Map m : which) {
    Json mj = Json::object();
    mj.set("name", map_name(m));
    Json iso_s = Json::array(), iso_t = Json::array();
    for (int k = 0; k <= o.iso_lines + 1; ++k) {
      const double v = double(k) / (o.iso_lines + 1);
      Json cs = Json::object();
      cs.set("value", v);
      cs.set("points", curve(cap, m, true, v, n));
      iso_s.push(cs);
      Json ct = Json::object();
      ct.set("value", v);
      ct.set("points", curve(cap, m, false, v, n));
      iso_t.push(ct);
    }
    mj.set("iso_s", iso_s);
    mj.set("iso_t", iso_t);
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
          poly.push(point(map_point(cap, m, s, t)));
        }
      }
      Json cell = Json::object();
      cell.set("i", i);
      cell.set("j", jj);
      cell.set("polygon", poly);
      cells.push(cell);
      const Vec2<double> u{(i + jitter[size_t(k)].x) / o.grid, (jj + jitter[size_t(k)].y) / o.grid};
      Json p = point(map_point(cap, m, u.x, u.y));
      p.push(i);
      p.push(jj);
      points.push(p);
    }
    mj.set("cells", cells);
    mj.set("points", points);
    maps.push(mj);
  }
  j.set("maps", maps);
  return j;
}

} // namespace nusselt::report
