// `nusselt report SCENE...` and `--suite`: one report per scene in its own folder, then the
// suite's page and results.json over all of them.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "common/array_io.h"
#include "render/scene_gen.h"
#include "report/findings.h"
#include "report/phases.h"
#include "report/python_tools.h"

#ifndef NUSSELT_SOURCE_SCENES_DIR
#define NUSSELT_SOURCE_SCENES_DIR ""
#endif
#ifndef NUSSELT_INSTALLED_SCENES_DIR
#define NUSSELT_INSTALLED_SCENES_DIR ""
#endif

namespace nusselt::report {
namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

std::string unique_name(const std::string& wanted, std::set<std::string>* taken) {
  std::string name;
  for (char c : wanted)
    name.push_back(std::isalnum(static_cast<unsigned char>(c)) || c == '-' ? c : '_');
  if (name.empty()) name = "scene";
  std::string n = name;
  for (int k = 2; taken->count(n); ++k) n = name + "_" + std::to_string(k);
  taken->insert(n);
  return n;
}

void make_dir(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (!fs::is_directory(p)) throw std::runtime_error("cannot create folder '" + p.string() + "'");
}

} // namespace

std::string scenes_folder() {
  if (const char* env = std::getenv("NUSSELT_SCENES_DIR"); env && *env) return env;
  for (const char* dir : {NUSSELT_SOURCE_SCENES_DIR, NUSSELT_INSTALLED_SCENES_DIR})
    if (*dir && fs::is_directory(fs::path(dir) / "suite")) return dir;
  throw std::runtime_error("cannot find the suite's scenes (scenes/suite): set NUSSELT_SCENES_DIR "
                           "to the folder that holds suite/");
}

// The built-in suite: (name, source) and its sizes, chosen so that `--suite` stays within
// 25 minutes on 2 cores (docs/report.md). A generated scene is one line with a generator;
// with many lights, `all` (one shadow ray per light) is left out of the entries and of the
// reference, e.g.
//   {"many_lights", "", [] { return render::many_lights_scene_xml(1000, 1, false); }, 160,
//    {1, 4, 16}, 1024, "cone:uniform,cone:power,radial:irradiance,hybrid:irradiance",
//    "radial:irradiance"},
std::vector<SuiteScene> builtin_suite() {
  const std::string dir = scenes_folder() + "/suite/";
  std::vector<SuiteScene> s = {
      // Reference 1536 spp: at 1024 mis_plates' and studio's were 5.4 % and 5.1 % of the
      // smallest compared MSE (the default's 4.6 %, low_sun's 4.8 %).
      {"default", "", {}, 256, {1, 4, 16, 64}, 1536, "", ""},
      {"mis_plates", dir + "mis_plates.xml", {}, 256, {1, 4, 16, 64}, 1536, "", ""},
      {"studio", dir + "studio.xml", {}, 240, {1, 4, 16, 64}, 1536, "", ""},
      {"low_sun", dir + "low_sun.xml", {}, 256, {1, 4, 16, 64}, 1536, "", ""},
      // 1,000 sphere lights (nusselt make-scene many-lights --count 1000 --seed 1): the
      // light trees against power and uniform selection; `all` (a shadow ray per light) and
      // its reference would cost ~1000x, so the reference is radial / tree.
      {"many_lights",
       "",
       [] { return rd::many_lights_scene_xml(1000, 1, false); },
       160,
       {1, 4, 16},
       1024,
       "cone:uniform,cone:power,cone:bvh,cone:tree,radial:bvh,radial:tree,hybrid:tree,"
       "radial:irradiance",
       "radial:tree"},
  };
  return s;
}

std::string run_suite(const ReportOptions& base, const std::vector<SuiteScene>& scenes,
                      bool explicit_sizes) {
  if (scenes.empty()) throw std::invalid_argument("no scenes");
  const auto t0 = std::chrono::steady_clock::now();
  if (base.plots) check_plotting();
  const fs::path out = base.output_dir.empty() ? fs::path("report") : fs::path(base.output_dir);
  make_dir(out / "plots");
  make_dir(out / "data");
  std::vector<SceneReport> reports;
  reports.reserve(scenes.size());
  std::vector<SuiteMember> members;
  std::set<std::string> taken;
  for (const SuiteScene& sc : scenes) {
    ReportOptions o = base;
    const std::string name = unique_name(sc.name, &taken);
    o.output_dir = (out / name).string();
    o.scene_path = sc.path;
    if (sc.generate) {
      o.scene_xml = sc.generate();
      o.scene_name = name;
      o.scene_path.clear();
    }
    if (!sc.entries.empty() && base.entries.empty()) o.entries = sc.entries;
    if (!sc.reference.empty()) o.reference = sc.reference;
    if (!explicit_sizes) {
      if (sc.width > 0) o.width = sc.width, o.height = 0;
      if (!sc.spp_list.empty()) o.spp_list = sc.spp_list;
      if (sc.reference_spp > 0) o.reference_spp = sc.reference_spp;
      o.antialiased = false; // the suite's pages keep the primary comparison only
    }
    o.command_line = base.command_line + "  [scene " + name + "]";
    reports.push_back(report_scene(o));
    members.push_back({name, name, nullptr});
  }
  for (size_t k = 0; k < members.size(); ++k) members[k].report = &reports[k];

  std::vector<Overlay> overlays;
  for (const SuiteMember& m : members)
    overlays.push_back({m.name, m.report->result.alpha_beta.counts});
  write_text((out / "data" / "cone_variance.json").string(),
             variance_figure_data(overlays, "one cone sample's relative variance at an "
                                            "unoccluded diffuse point, and each scene's set-ups")
                 .dump());
  if (base.plots)
    run_plot_script({"variance", "data/cone_variance.json", "plots/cone_variance.png"},
                    out.string());
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const ojson json = suite_json(members, base.command_line, total);
  write_text((out / "results.json").string(),
             json.dump(1, ' ', false, ojson::error_handler_t::replace) + "\n");
  const fs::path index = out / "index.html";
  write_text(index.string(), build_suite_html(members, json, base.plots));
  return index.string();
}

ojson suite_json(const std::vector<SuiteMember>& scenes, const std::string& command,
                 double total_seconds) {
  ojson summary = ojson::array(), list = ojson::array();
  for (const SuiteMember& m : scenes) {
    const ReportResult& res = m.report->result;
    for (const Verdict& v : res.verdicts)
      summary.push_back({{"scene", m.name},
                         {"sampler", rd::sampler_name(v.sampler)},
                         {"best_projected", v.best_key},
                         {"best_projected_rmse", v.best_rmse},
                         {"best_cone", v.cone_key},
                         {"best_cone_rmse", v.cone_rmse},
                         {"rmse_ratio", v.ratio},
                         {"projected_wins", v.holds}});
    list.push_back({{"name", m.name},
                    {"folder", m.folder},
                    {"index", m.folder + "/index.html"},
                    {"total_seconds", res.total_seconds},
                    {"results", m.report->json}});
  }
  return {{"generator", scenes.front().report->result.generator},
          {"command", command},
          {"summary", summary},
          {"summary_definition", "per scene and sampler at equal time: the best projected entry "
                                 "against the best cone entry of any light selection"},
          {"cone_variance_png", "plots/cone_variance.png"},
          {"scenes", list},
          {"total_seconds", total_seconds}};
}

} // namespace nusselt::report
