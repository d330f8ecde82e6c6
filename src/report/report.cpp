// run_report: the phases over one ReportResult, then results.json and index.html from it.
#include "report/report.h"

#include <chrono>
#include <filesystem>

#include "common/array_io.h"
#include "report/phases.h"
#include "report/python_tools.h"

namespace nusselt::report {

const MapConfig kReportMapConfigs[3] = {
    {"ellipse", "ellipse (light fully above the horizon)", 0.45, 0.9},
    {"ellipse_lune", "ellipse + lune (light straddles the horizon, centre above)", 0.8, 0.25},
    {"lune", "lune (light straddles the horizon, centre below)", 0.8, -0.25},
};

namespace {

namespace fs = std::filesystem;

void make_dirs(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (!fs::is_directory(p))
    throw std::runtime_error("cannot create folder '" + p.string() + "'" +
                             (ec ? ": " + ec.message() : ": it exists and is not a folder"));
}

std::string list_text(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ",") + std::to_string(x);
  return s;
}

} // namespace

namespace {

// The images and per-pixel errors are needed only until the files are written.
void drop_working_data(ReportResult& res) {
  auto drop = [](Run& r) { r.image = {}, r.errors = {}; };
  for (Entry& e : res.entries) {
    for (Run& r : e.runs) drop(r);
    drop(e.equal_time);
    if (e.antialiased) drop(*e.antialiased);
  }
  res.reference.image = {}, res.reference.floor = {};
  if (res.aa_reference) res.aa_reference->image = {}, res.aa_reference->floor = {};
}

} // namespace

void write_text(const std::string& path, const std::string& text) {
  write_file_atomic(path, text);
}

namespace {

std::string dump_json(const nlohmann::ordered_json& j, int indent) {
  return j.dump(indent, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

void make_report_dirs(const fs::path& out) {
  for (const char* sub : {"images", "errors", "crops", "plots", "data", "exr"})
    make_dirs(out / sub);
}

} // namespace

SceneReport report_scene(const ReportOptions& o) {
  const auto t_start = std::chrono::steady_clock::now();
  SceneReport rep;
  ReportResult& res = rep.result;
  const std::shared_ptr<const rd::Scene> scene = plan(o, res);
  if (o.plots) check_plotting(); // fail before rendering, not after

  const fs::path out = o.output_dir.empty() ? fs::path("report") : fs::path(o.output_dir);
  make_report_dirs(out);

  Progress progress(o.progress);
  progress.message("nusselt report: " + res.scene + " at " + std::to_string(res.width) + "x" +
                   std::to_string(res.height) + ", reference " + std::to_string(res.reference.spp) +
                   " spp (" + map_name(res.reference.strategy.map) + " / " +
                   rd::light_selection_name(res.reference.strategy.selection) +
                   " / sobol, pixel centres), spp list " + list_text(res.spp_list) + ", " +
                   std::to_string(res.entries.size()) + " strategy x sampler entries -> " +
                   out.string());
  render_set(o, *scene, res, progress);
  measure(o, res);
  write_files(o, res, out, progress);
  drop_working_data(res);

  res.total_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  rep.json = to_json(res);
  write_file_atomic((out / "results.json").string(), dump_json(rep.json, 1) + "\n");
  const fs::path index = out / "index.html";
  write_file_atomic(index.string(), build_html(res, rep.json));
  progress.end();
  rep.index = index.string();
  return rep;
}

std::string run_report(const ReportOptions& o) {
  return report_scene(o).index;
}

} // namespace nusselt::report
