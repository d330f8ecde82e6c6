// nusselt.render and the image helpers (issue 32): the renderer behind `nusselt render`, with
// the CLI's options as keyword arguments, returning numpy arrays. Scene errors raise
// nusselt.SceneError with the CLI's one-line message (file:line); the GIL is released while
// the scene loads and renders, and Ctrl-C stops a render (interruptible.h).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <nusselt/nusselt.h>
#include <render.h>

#include "bindings.h"
#include "image_arrays.h"
#include "interruptible.h"

namespace nusselt::python {
namespace {

namespace rd = nusselt::render;

constexpr const char* kSelections = "all|uniform|power|irradiance";
constexpr const char* kSamplers = "independent|stratified|sobol";

[[noreturn]] void bad_choice(const char* what, const char* choices, const std::string& got) {
  throw py::value_error(std::string(what) + " must be one of " + choices + ", got '" + got + "'");
}

// An optional integer keyword in [lo, hi] (None: 0, "the scene's").
int int_in(const std::optional<long long>& v, const char* what, long long lo, long long hi) {
  if (!v) return 0;
  if (*v < lo || *v > hi)
    throw py::value_error(std::string(what) + " must be in [" + std::to_string(lo) + ", " +
                          std::to_string(hi) + "], got " + std::to_string(*v));
  return int(*v);
}

// {name: value}: values may be any object (str() of it), as -D name=value on the CLI.
std::map<std::string, std::string> defines_arg(const std::optional<py::dict>& defines) {
  std::map<std::string, std::string> out;
  if (!defines) return out;
  for (const auto& kv : *defines) {
    const std::string name = py::str(kv.first);
    if (name.empty()) throw py::value_error("defines: a parameter name is empty");
    out[name] = py::str(kv.second).cast<std::string>();
  }
  return out;
}

// None: the built-in scene; a str starting with '<' (after blanks): XML text, whose relative
// file references resolve against the current directory; else a path (str, bytes, PathLike).
std::shared_ptr<const rd::Scene> load_scene(const py::object& scene,
                                            const std::map<std::string, std::string>& defines) {
  std::string xml, path;
  bool inline_xml = false;
  if (scene.is_none()) {
    xml = rd::default_scene_xml();
    inline_xml = true;
  } else if (py::isinstance<py::str>(scene)) {
    const std::string s = scene.cast<std::string>();
    inline_xml = is_xml_text(s);
    (inline_xml ? xml : path) = s;
  } else {
    path = py::module_::import("os").attr("fsdecode")(scene).cast<std::string>();
  }
  const char* name = scene.is_none() ? "<default scene>" : "<string>";
  py::gil_scoped_release nogil;
  return inline_xml ? rd::load_scene_string(xml, name, defines)
                    : rd::load_scene_file(path, defines);
}

// The scene's warnings (unsupported plugins ...) as Python RuntimeWarnings.
void warn(const rd::SceneInfo& info) {
  for (const std::string& w : info.warnings)
    if (PyErr_WarnEx(PyExc_RuntimeWarning, w.c_str(), 1) != 0) throw py::error_already_set();
}

// Options as the CLI decides them (cmd_render.cpp): the strategy from the argument, else the
// scene's integrator, else radial; the selection from the argument, else the scene's, else
// the strategy's default.
rd::RenderOptions options(const rd::SceneInfo& info, const std::optional<std::string>& light,
                          const std::optional<std::string>& selection,
                          const std::optional<std::string>& sampler) {
  rd::RenderOptions opt;
  if (light) {
    if (!parse_map(light->c_str(), &opt.light_sampling))
      bad_choice("light_sampling", kMapChoices, *light);
  } else if (info.light_sampling) {
    opt.light_sampling = *info.light_sampling;
  }
  rd::LightSelection sel = rd::default_light_selection(opt.light_sampling);
  if (selection) {
    if (!rd::parse_light_selection(*selection, &sel))
      bad_choice("light_selection", kSelections, *selection);
  } else if (info.light_selection) {
    sel = *info.light_selection;
  }
  opt.light_selection = sel;
  if (sampler) {
    // the CLI's three names (the parser also takes Mitsuba's aliases from scene files)
    const bool listed =
        *sampler == "independent" || *sampler == "stratified" || *sampler == "sobol";
    rd::SamplerKind k;
    if (!listed || !rd::parse_sampler(*sampler, &k)) bad_choice("sampler", kSamplers, *sampler);
    opt.sampler = k;
  }
  return opt;
}

template <class T>
py::array_t<T> plane(int width, int height) {
  return py::array_t<T>({py::ssize_t(height), py::ssize_t(width)});
}

// render(..., passes=True): the image and what the renderer measured besides.
py::dict passes_dict(rd::RenderResult&& r) {
  const int w = r.image.width, h = r.image.height;
  py::dict d;
  py::array_t<uint8_t> cls = plane<uint8_t>(w, h);
  static_assert(sizeof(rd::PixelClass) == 1, "pixel classes are bytes");
  if (!r.pixel_class.empty())
    std::memcpy(cls.mutable_data(), r.pixel_class.data(), r.pixel_class.size());
  const std::vector<bool> mask = rd::emitter_mask(r.pixel_class, w, h, r.filter_radius);
  py::array_t<bool> m = plane<bool>(w, h);
  for (size_t i = 0; i < mask.size(); ++i) m.mutable_data()[i] = mask[i];
  py::dict configs;
  for (size_t i = 0; i < r.configurations.size(); ++i)
    configs[configuration_name(Configuration(i))] = r.configurations[i];
  d["image"] = image_to_array(std::move(r.image));
  d["pixel_class"] = cls;
  d["emitter_mask"] = m;
  d["configurations"] = configs;
  d["seconds"] = r.seconds;
  d["samples"] = r.samples;
  d["light_sampling"] = map_name(r.light_sampling);
  d["light_selection"] = rd::light_selection_name(r.light_selection);
  d["filter_radius"] = r.filter_radius;
  return d;
}

py::object render_py(const py::object& scene, std::optional<long long> spp,
                     const std::optional<std::string>& light_sampling,
                     const std::optional<std::string>& light_selection,
                     const std::optional<std::string>& sampler, uint64_t seed, long long threads,
                     const std::optional<py::dict>& defines, bool pixel_center,
                     std::optional<long long> width, std::optional<long long> height, bool passes,
                     bool progress) {
  const int n_spp = int_in(spp, "spp", 1, 1 << 24);
  const int n_threads = int_in(threads, "threads", 0, 4096);
  const int w = int_in(width, "width", 1, 65536), h = int_in(height, "height", 1, 65536);
  const std::shared_ptr<const rd::Scene> s = load_scene(scene, defines_arg(defines));
  const rd::SceneInfo info = rd::scene_info(*s);
  warn(info);
  rd::RenderOptions opt = options(info, light_sampling, light_selection, sampler);
  opt.spp = n_spp;
  opt.seed = seed;
  opt.threads = n_threads;
  opt.width = w, opt.height = h;
  opt.pixel_centers = pixel_center;
  opt.passes = passes;
  opt.progress = progress;
  rd::RenderResult r = run_interruptible([&](const std::atomic<bool>& cancel) {
    rd::RenderOptions o = opt;
    o.cancel = &cancel;
    return rd::render(*s, o);
  });
  if (passes) return passes_dict(std::move(r));
  return image_to_array(std::move(r.image));
}

// Image files fail as OSError, like Python's own file functions.
template <class F>
auto os_errors(F f) -> decltype(f()) {
  try {
    return f();
  } catch (const std::runtime_error& e) {
    PyErr_SetString(PyExc_OSError, e.what());
    throw py::error_already_set();
  }
}

py::tuple names(const char* (*name)(int), int n) {
  py::tuple t(n);
  for (int i = 0; i < n; ++i) t[i] = name(i);
  return t;
}

} // namespace

void bind_render(py::module_& m) {
  using namespace pybind11::literals;
  py::register_exception<rd::SceneError>(m, "SceneError", PyExc_ValueError);
  m.attr("PIXEL_CLASSES") =
      names([](int i) { return rd::pixel_class_name(rd::PixelClass(i)); }, rd::kPixelClasses);
  m.attr("CONFIGURATIONS") = names([](int i) { return configuration_name(Configuration(i)); }, 6);
  m.attr("LIGHT_SELECTIONS") = py::make_tuple("all", "uniform", "power", "irradiance");
  m.attr("SAMPLERS") = py::make_tuple("independent", "stratified", "sobol");

  m.def("render", &render_py, "scene"_a = py::none(), py::kw_only(), "spp"_a = py::none(),
        "light_sampling"_a = py::none(), "light_selection"_a = py::none(), "sampler"_a = py::none(),
        "seed"_a = 0, "threads"_a = 0, "defines"_a = py::none(), "pixel_center"_a = false,
        "width"_a = py::none(), "height"_a = py::none(), "passes"_a = false, "progress"_a = false,
        "Render a scene (None: the built-in default scene; a path; or XML text, starting "
        "with '<') as `nusselt render` does, with its options: a float32 array (H, W, 3) of "
        "linear RGB, top row first, equal bit for bit to the CLI's image for the same "
        "options. None means the scene's (or the CLI's) default. passes=True returns a "
        "dict: image, pixel_class (H, W) uint8 (indices into PIXEL_CLASSES), emitter_mask "
        "(H, W) bool, configurations {name: count}, seconds, samples, light_sampling, "
        "light_selection, filter_radius. Raises SceneError (file:line) for a bad scene, "
        "ValueError for bad options; Ctrl-C stops the render (KeyboardInterrupt).");
  m.def(
      "read_image",
      [](const std::string& path) {
        return image_to_array(os_errors([&] { return rd::read_image(path); }));
      },
      "path"_a, "Read an .exr or .pfm image as a float32 array (H, W, 3); OSError if it fails.");
  m.def(
      "write_image",
      [](const std::string& path, const py::object& image) {
        const rd::Image im = array_to_image(image, "image");
        os_errors([&] { rd::write_image(path, im); });
      },
      "path"_a, "image"_a,
      "Write an (H, W, 3) image as .exr (float32), .pfm or .png (sRGB), as the CLI does.");
  m.def(
      "rmse",
      [](const py::object& image, const py::object& reference, const py::object& mask) {
        const rd::Image a = array_to_image(image, "image");
        const rd::Image b = array_to_image(reference, "reference");
        if (a.width != b.width || a.height != b.height)
          throw py::value_error("image and reference differ in size");
        if (mask.is_none()) return rd::rmse(a, b);
        return rd::rmse_unmasked(a, b, array_to_mask(mask, b.width, b.height));
      },
      "image"_a, "reference"_a, "mask"_a = py::none(),
      "Root-mean-square difference over all pixels and channels, the renderer's rmse (images "
      "rounded to float32). With mask ((H, W) bool): over the pixels where it is False "
      "(rmse_unmasked; e.g. render(..., passes=True)['emitter_mask']); 0 if none are left.");
  m.def(
      "default_scene_xml", [] { return rd::default_scene_xml(); },
      "The built-in default scene's XML (scenes/default.xml).");
}

} // namespace nusselt::python
