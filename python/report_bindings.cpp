// nusselt.report (issue 32): report::run_report with `nusselt report`'s options as keyword
// arguments; writes the same folder as the CLI and returns the path of its index.html. The
// GIL is released while it runs, and Ctrl-C stops it at its next render sample.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cctype>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <render.h>
#include <report/report.h>

#include "bindings.h"
#include "interruptible.h"

namespace nusselt::python {
namespace {

namespace py = pybind11;
namespace rp = nusselt::report;

void require(bool ok, const std::string& message) {
  if (!ok) throw py::value_error(message);
}

using Crop = std::tuple<std::string, double, double, double, double>;

// (name, x, y, w, h) in fractions of the image, as --crop NAME:X,Y,W,H.
rp::CropRequest crop_arg(const Crop& c) {
  const auto& [name, x, y, w, h] = c;
  require(!name.empty(), "crops: a crop name is empty");
  for (char ch : name)
    require(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-',
            "crops: name '" + name + "': letters, digits, _ and - only");
  require(x >= 0 && y >= 0 && w > 0 && h > 0 && x + w <= 1 + 1e-9 && y + h <= 1 + 1e-9,
          "crops: '" + name + "': x, y, w, h must be fractions with x + w, y + h <= 1");
  return {name, x, y, w, h};
}

// The call as results.json records it (the CLI records its command line).
std::string call_text(const rp::ReportOptions& o) {
  std::string spp;
  for (int s : o.spp_list) spp += (spp.empty() ? "" : ", ") + std::to_string(s);
  return "nusselt.report(" + (o.scene_path.empty() ? "None" : "'" + o.scene_path + "'") +
         ", output_dir='" + o.output_dir + "', spp_list=[" + spp + "]) (Python)";
}

std::string report_py(const py::object& scene, const std::string& output_dir,
                      const std::vector<int>& spp_list, std::optional<double> time_budget,
                      int reference_spp, bool antialiased, int aa_reference_spp, int width,
                      int height, int threads, uint64_t seed, bool plots, bool keep_data,
                      bool progress, double error_clamp, const std::string& timing, int crop_count,
                      const std::vector<Crop>& crops,
                      const std::map<std::string, py::object>& defines) {
  rp::ReportOptions o;
  if (!scene.is_none()) {
    o.scene_path = py::module_::import("os").attr("fsdecode")(scene).cast<std::string>();
    require(!is_xml_text(o.scene_path),
            "report: scene must be None or a path (write XML text to a file first)");
  }
  o.output_dir = output_dir;
  require(!spp_list.empty(), "spp_list is empty");
  for (int s : spp_list)
    require(s >= 1 && s <= 1 << 20,
            "spp_list: " + std::to_string(s) + " is not a sample count in [1, 1048576]");
  o.spp_list = spp_list;
  require(!time_budget || *time_budget > 0, "time_budget must be positive");
  o.time_budget = time_budget;
  require(reference_spp >= 0 && aa_reference_spp >= 0, "reference sample counts must be >= 0");
  o.reference_spp = reference_spp;
  o.aa_reference_spp = aa_reference_spp;
  o.antialiased = antialiased;
  require(width >= 0 && height >= 0 && width <= 16384 && height <= 16384,
          "width/height must be in [1, 16384] (0: the default)");
  o.width = width, o.height = height;
  require(threads >= 0, "threads must be >= 0");
  o.threads = threads;
  o.seed = seed;
  o.plots = plots;
  o.keep_data = keep_data;
  o.progress = progress;
  require(error_clamp >= 0, "error_clamp must be >= 0");
  o.error_clamp = error_clamp;
  require(timing == "cpu" || timing == "wall", "timing must be 'cpu' or 'wall'");
  o.cpu_timing = timing == "cpu";
  require(crop_count >= 0 && crop_count <= 4, "crop_count must be in [0, 4]");
  o.crop_count = crop_count;
  for (const Crop& c : crops) o.crops.push_back(crop_arg(c));
  for (const auto& [name, value] : defines) {
    require(!name.empty(), "defines: a parameter name is empty");
    o.defines[name] = py::str(value);
  }
  o.command_line = call_text(o);
  return run_interruptible([&](const std::atomic<bool>& cancel) {
    rp::ReportOptions with_cancel = o;
    with_cancel.cancel = &cancel;
    return rp::run_report(with_cancel);
  });
}

} // namespace

void bind_report(py::module_& m) {
  using namespace pybind11::literals;
  const rp::ReportOptions d; // the CLI's defaults
  m.def("report", &report_py, "scene"_a = py::none(), py::kw_only(), "output_dir"_a = d.output_dir,
        "spp_list"_a = d.spp_list, "time_budget"_a = py::none(),
        "reference_spp"_a = d.reference_spp, "antialiased"_a = d.antialiased,
        "aa_reference_spp"_a = d.aa_reference_spp, "width"_a = d.width, "height"_a = d.height,
        "threads"_a = d.threads, "seed"_a = d.seed, "plots"_a = d.plots,
        "keep_data"_a = d.keep_data, "progress"_a = d.progress, "error_clamp"_a = d.error_clamp,
        "timing"_a = "cpu", "crop_count"_a = d.crop_count, "crops"_a = std::vector<Crop>{},
        "defines"_a = std::map<std::string, py::object>{},
        "The comparison report of `nusselt report` (docs/report.md): writes output_dir "
        "(index.html, results.json, images, error maps, crops, plots) as the CLI does with "
        "the same options, and returns the path of index.html. scene: None (the built-in "
        "scene) or a path. crops: [(name, x, y, w, h)] in fractions of the image. Raises "
        "SceneError for a bad scene, ValueError for bad options; Ctrl-C stops it "
        "(KeyboardInterrupt).");
}

} // namespace nusselt::python
