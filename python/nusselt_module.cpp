// The `nusselt` Python module (issue 6): numpy-vectorised projected-solid-angle sampling of
// spherical lights on top of the header-only core. Every function broadcasts its array
// arguments like numpy, computes with nusselt::ProjectedCap<T> for T = dtype (float32 or
// float64: the C++ API type, so results equal the C++ library and CLI bit for bit; by
// default taken from the array arguments, as numpy does) and
// releases the GIL while it loops. Bad shapes, NaN and invalid configurations raise
// ValueError. With the renderer built, also render, rmse and report (render_bindings.cpp,
// report_bindings.cpp; issue 32). See docs/python.md.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <string>
#include <vector>

#include <nusselt/nusselt.h>

#include "array_args.h"
#ifdef NUSSELT_PY_HAVE_RENDER
#include "bindings.h"
#endif

namespace py = pybind11;
using namespace pybind11::literals;
using namespace nusselt;
using namespace nusselt::python;

namespace {

// The three kinds of light, as (arguments forming the set-up key, builder).
enum class Kind { local, sphere, sun };

std::vector<Arg> light_args(Kind k) {
  switch (k) {
  case Kind::local:
    return {{"alpha", 0}, {"beta", 0}};
  case Kind::sphere:
    return {{"center", 3}, {"radius", 0}, {"points", 3}, {"normals", 3}};
  case Kind::sun:
    return {{"direction", 3}, {"angular_radius", 0}, {"normals", 3}};
  }
  return {};
}

std::vector<int> widths(const std::vector<Arg>& a) {
  std::vector<int> w;
  for (const Arg& x : a) w.push_back(x.trailing > 0 ? x.trailing : 1);
  return w;
}

// The set-up for the map that will use it (Map::cone: F alone).
template <class T>
ProjectedCap<T> build_cap(Kind k, const double* v, Map map) {
  switch (k) {
  case Kind::local:
    return ProjectedCap<T>::local(T(v[0]), T(v[1]), map);
  case Kind::sphere:
    return ProjectedCap<T>::sphere({T(v[0]), T(v[1]), T(v[2])}, T(v[3]),
                                   {T(v[4]), T(v[5]), T(v[6])}, {T(v[7]), T(v[8]), T(v[9])}, map);
  case Kind::sun:
    return ProjectedCap<T>::distant({T(v[0]), T(v[1]), T(v[2])}, T(v[3]),
                                    {T(v[4]), T(v[5]), T(v[6])}, map);
  }
  return ProjectedCap<T>{};
}

// ---- operations --------------------------------------------------------------------------

template <class T>
py::tuple sample_impl(Kind kind, const std::vector<py::object>& objs, Map map) {
  std::vector<Arg> args = light_args(kind);
  const size_t nk = args.size();
  args.push_back({"u", 2});
  const Prepared p = prepare(args, objs);
  check_unit_square(p, nk);
  py::array_t<T> dirs = make_out<T>(p.shape, 3), pdf = make_out<T>(p.shape, 0);
  T* d = dirs.mutable_data();
  T* q = pdf.mutable_data();
  const size_t ku = nk;
  const bool world = kind != Kind::local;
  Failure f;
  {
    py::gil_scoped_release nogil;
    f = loop<T>(
        p, nk, widths(args), [kind, map](const double* v) { return build_cap<T>(kind, v, map); },
        [&](const ProjectedCap<T>& cap, size_t i) {
          const double* u = p.at(ku, i);
          const DirectionSample<T> s = cap.sample(map, {T(u[0]), T(u[1])});
          const Vec3<T> w = world ? s.direction : s.local;
          d[3 * i] = w.x;
          d[3 * i + 1] = w.y;
          d[3 * i + 2] = w.z;
          q[i] = s.pdf;
        });
  }
  raise_failure(f, "invalid light");
  return py::make_tuple(dirs, pdf);
}

template <class T>
py::array pdf_impl(Kind kind, const std::vector<py::object>& objs, Map map, bool inverse) {
  std::vector<Arg> args = light_args(kind);
  const size_t nk = args.size();
  args.push_back({"directions", 3});
  const Prepared p = prepare(args, objs);
  py::array_t<T> out = make_out<T>(p.shape, inverse ? 2 : 0);
  T* o = out.mutable_data();
  const size_t kw = nk;
  Failure f;
  {
    py::gil_scoped_release nogil;
    f = loop<T>(
        p, nk, widths(args), [kind, map](const double* v) { return build_cap<T>(kind, v, map); },
        [&](const ProjectedCap<T>& cap, size_t i) {
          const double* w = p.at(kw, i);
          const Vec3<T> dir{T(w[0]), T(w[1]), T(w[2])};
          if (inverse) {
            const Vec2<T> uv = cap.invert(map, dir);
            o[2 * i] = uv.x;
            o[2 * i + 1] = uv.y;
          } else {
            o[i] = cap.pdf(map, dir);
          }
        });
  }
  raise_failure(f, "invalid light");
  return out;
}

template <class T>
py::array psa_impl(Kind kind, const std::vector<py::object>& objs) {
  const std::vector<Arg> args = light_args(kind);
  const Prepared p = prepare(args, objs);
  py::array_t<T> out = make_out<T>(p.shape, 0);
  T* o = out.mutable_data();
  Failure f;
  {
    py::gil_scoped_release nogil;
    f = loop<T>(
        p, args.size(), widths(args),
        [kind](const double* v) { return build_cap<T>(kind, v, Map::cone); },
        [&](const ProjectedCap<T>& cap, size_t i) { o[i] = cap.projected_solid_angle(); });
  }
  raise_failure(f, "invalid light");
  return out;
}

py::tuple sample_any(Kind kind, const std::vector<py::object>& objs, const std::string& map,
                     const py::object& dtype) {
  const Map m = map_arg(map);
  return use_float32(dtype, objs) ? sample_impl<float>(kind, objs, m)
                                  : sample_impl<double>(kind, objs, m);
}
py::array pdf_any(Kind kind, const std::vector<py::object>& objs, const std::string& map,
                  const py::object& dtype, bool inverse) {
  const Map m = map_arg(map);
  return use_float32(dtype, objs) ? pdf_impl<float>(kind, objs, m, inverse)
                                  : pdf_impl<double>(kind, objs, m, inverse);
}
py::array psa_any(Kind kind, const std::vector<py::object>& objs, const py::object& dtype) {
  return use_float32(dtype, objs) ? psa_impl<float>(kind, objs) : psa_impl<double>(kind, objs);
}

} // namespace

PYBIND11_MODULE(nusselt, m) {
  using namespace pybind11::literals;
  m.doc() = "Exact projected-solid-angle sampling of spherical lights (Urena & Georgiev 2018), "
            "vectorised over numpy arrays. All array arguments broadcast like numpy; dtype "
            "(float32 or float64) is the C++ API type, so results equal the C++ library bit "
            "for bit; dtype=None (the default) takes it from the array arguments like numpy "
            "(float32 stays float32, anything else is float64). Directions of the local functions "
            "are in the frame z = normal, x towards "
            "the cap centre.";
  m.attr("__version__") = std::to_string(NUSSELT_VERSION_MAJOR) + "." +
                          std::to_string(NUSSELT_VERSION_MINOR) + "." +
                          std::to_string(NUSSELT_VERSION_PATCH);
  py::tuple maps(std::size(kMaps));
  for (size_t i = 0; i < std::size(kMaps); ++i) maps[i] = map_name(kMaps[i]);
  m.attr("MAPS") = maps; // the core's list: ("cone", "parallel", "radial", "hybrid")
  const py::object from_args = py::none(); // dtype=None: from the array arguments

  // Local frame: alpha = cap half-angle, beta = elevation of the cap centre.
  m.def(
      "projected_solid_angle",
      [](py::object alpha, py::object beta, py::object dtype) {
        return psa_any(Kind::local, {alpha, beta}, dtype);
      },
      "alpha"_a, "beta"_a, "dtype"_a = from_args,
      "Projected solid angle F (the cosine-weighted solid angle) of the cap (alpha, beta).");
  m.def(
      "sample",
      [](py::object alpha, py::object beta, py::object u, const std::string& map,
         py::object dtype) {
        return sample_any(Kind::local, {alpha, beta, u}, map, dtype);
      },
      "alpha"_a, "beta"_a, "u"_a, "map"_a = "radial", "dtype"_a = from_args,
      "u (..., 2) in [0,1]^2 -> (directions (..., 3), pdf (...)) in the local frame; pdf is "
      "with respect to solid angle (cos(theta)/F for the projected maps). A cap entirely "
      "below the horizon gives the normal with pdf 0.");
  m.def(
      "pdf",
      [](py::object alpha, py::object beta, py::object dirs, const std::string& map,
         py::object dtype) {
        return pdf_any(Kind::local, {alpha, beta, dirs}, map, dtype, false);
      },
      "alpha"_a, "beta"_a, "directions"_a, "map"_a = "radial", "dtype"_a = from_args,
      "Solid-angle pdf of unit local directions (..., 3): 0 outside the (visible) cap.");
  m.def(
      "invert",
      [](py::object alpha, py::object beta, py::object dirs, const std::string& map,
         py::object dtype) {
        return pdf_any(Kind::local, {alpha, beta, dirs}, map, dtype, true);
      },
      "alpha"_a, "beta"_a, "directions"_a, "map"_a = "radial", "dtype"_a = from_args,
      "Inverse of sample(): unit local directions (..., 3) inside the visible cap -> u (..., 2).");

  // World space, sphere light.
  m.def(
      "projected_solid_angle_sphere",
      [](py::object c, py::object r, py::object p, py::object n, py::object dtype) {
        return psa_any(Kind::sphere, {c, r, p, n}, dtype);
      },
      "center"_a, "radius"_a, "points"_a, "normals"_a, "dtype"_a = from_args,
      "Projected solid angle of a sphere light seen from shading points with normals.");
  m.def(
      "sample_sphere",
      [](py::object c, py::object r, py::object p, py::object n, py::object u,
         const std::string& map, py::object dtype) {
        return sample_any(Kind::sphere, {c, r, p, n, u}, map, dtype);
      },
      "center"_a, "radius"_a, "points"_a, "normals"_a, "u"_a, "map"_a = "radial",
      "dtype"_a = from_args,
      "World-space sampling of a sphere light (center (..., 3), radius (...)) from shading "
      "points (..., 3) with normals (..., 3, need not be unit): (directions, pdf). A point "
      "inside the sphere samples the cosine-weighted hemisphere.");
  m.def(
      "pdf_sphere",
      [](py::object c, py::object r, py::object p, py::object n, py::object dirs,
         const std::string& map, py::object dtype) {
        return pdf_any(Kind::sphere, {c, r, p, n, dirs}, map, dtype, false);
      },
      "center"_a, "radius"_a, "points"_a, "normals"_a, "directions"_a, "map"_a = "radial",
      "dtype"_a = from_args, "Solid-angle pdf of unit world directions for a sphere light.");
  m.def(
      "invert_sphere",
      [](py::object c, py::object r, py::object p, py::object n, py::object dirs,
         const std::string& map, py::object dtype) {
        return pdf_any(Kind::sphere, {c, r, p, n, dirs}, map, dtype, true);
      },
      "center"_a, "radius"_a, "points"_a, "normals"_a, "directions"_a, "map"_a = "radial",
      "dtype"_a = from_args, "Inverse of sample_sphere(): world directions -> u (..., 2).");

  // World space, distant light (sun).
  m.def(
      "projected_solid_angle_sun",
      [](py::object d, py::object a, py::object n, py::object dtype) {
        return psa_any(Kind::sun, {d, a, n}, dtype);
      },
      "direction"_a, "angular_radius"_a, "normals"_a, "dtype"_a = from_args,
      "Projected solid angle of a distant light (direction (..., 3), angular radius in "
      "(0, pi/2]) for normals (..., 3).");
  m.def(
      "sample_sun",
      [](py::object d, py::object a, py::object n, py::object u, const std::string& map,
         py::object dtype) {
        return sample_any(Kind::sun, {d, a, n, u}, map, dtype);
      },
      "direction"_a, "angular_radius"_a, "normals"_a, "u"_a, "map"_a = "radial",
      "dtype"_a = from_args, "World-space sampling of a distant light: (directions, pdf).");
  m.def(
      "pdf_sun",
      [](py::object d, py::object a, py::object n, py::object dirs, const std::string& map,
         py::object dtype) {
        return pdf_any(Kind::sun, {d, a, n, dirs}, map, dtype, false);
      },
      "direction"_a, "angular_radius"_a, "normals"_a, "directions"_a, "map"_a = "radial",
      "dtype"_a = from_args, "Solid-angle pdf of unit world directions for a distant light.");
  m.def(
      "invert_sun",
      [](py::object d, py::object a, py::object n, py::object dirs, const std::string& map,
         py::object dtype) {
        return pdf_any(Kind::sun, {d, a, n, dirs}, map, dtype, true);
      },
      "direction"_a, "angular_radius"_a, "normals"_a, "directions"_a, "map"_a = "radial",
      "dtype"_a = from_args, "Inverse of sample_sun(): world directions -> u (..., 2).");

#ifdef NUSSELT_PY_HAVE_RENDER
  // The renderer and the report (issue 32).
  bind_render(m);
  bind_report(m);
#endif
}
