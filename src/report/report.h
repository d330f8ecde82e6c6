// `nusselt report`: renders a scene with every light-sampling strategy (cone with power
// light selection; parallel and radial with irradiance selection and with every light) and
// sampler (independent, stratified, sobol) at equal sample count and at equal time, every
// camera ray through its pixel centre so that images differ only by light transport,
// measures the error against a high-sample reference (whole image, crops, regions of the
// reference's pixel-class pass), and writes a self-contained folder: index.html,
// results.json, images, error maps, crops, convergence plots, maps. A filter-jittered
// (anti-aliased) comparison at the largest spp is the secondary table.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace nusselt::report {

struct CropRequest {
  std::string name;
  double x = 0, y = 0, w = 0, h = 0; // fractions of the image
};

struct ReportOptions {
  std::string scene_path;            // empty: the built-in default scene
  std::string scene_xml, scene_name; // a generated scene (replaces scene_path)
  std::string scene_dir = ".";       // its base folder (relative file names)
  std::string entries;               // "map:selection,..." (parse_entries); empty: kDefaultEntries
  std::string reference = "radial:all";       // the reference's map:selection (sampler: sobol)
  std::map<std::string, std::string> defines; // scene $parameters
  std::string output_dir = "report";
  std::vector<int> spp_list{1, 4, 16, 64};
  std::optional<double> time_budget; // seconds per equal-time image; default: cone/independent
                                     // at the largest spp of the list
  int reference_spp = 0;             // 0: 16 x the largest spp, at least 1024
  bool antialiased = true;           // also the filter-jittered comparison (secondary)
  std::vector<std::string> aa_samplers{"sobol"}; // its entries: those with these samplers
  int aa_reference_spp = 0;                      // its reference; 0: as reference_spp
  int width = 0, height = 0; // 0: the scene's film, longer side at most kDefaultSize
  int threads = 0;           // 0: all cores
  uint64_t seed = 1;
  bool plots = true;      // matplotlib plots (convergence, error maps, map figures)
  bool keep_data = false; // keep the per-pixel error arrays (.npy) in data/
  bool progress = true;
  double error_clamp = 1.0; // errors on radiance clamped to [0, error_clamp]; <= 0: none
  bool cpu_timing = true;   // time = CPU seconds of the render (all threads); false: wall clock
  int crop_count = 4;
  std::vector<CropRequest> crops; // replaces the automatic choice when given
  std::string command_line;       // recorded in results.json
  // Passed to every render (render::RenderOptions::cancel): once true, the running or next
  // render throws render::RenderStopped out of run_report (the Python module's Ctrl-C).
  const std::atomic<bool>* cancel = nullptr;
};

constexpr int kDefaultSize = 256;

// Runs the whole report; throws std::runtime_error (or render::SceneError) on failure.
// Returns the path of index.html.
std::string run_report(const ReportOptions& options);

// A scene of a suite: a file (path; relative ones against the scenes folder when it is a
// built-in suite's) or a generator of its XML; empty path and no generator: the built-in
// scene. The sizes override ReportOptions' where set (0 / empty: the options').
struct SuiteScene {
  std::string name;
  std::string path;
  std::function<std::string()> generate;
  int width = 0;
  std::vector<int> spp_list;
  int reference_spp = 0;
  std::string entries;   // empty: the options' (scenes with many lights leave out `all`)
  std::string reference; // empty: the options'
};

// The built-in suite (`nusselt report --suite`), its files resolved in scenes_folder().
std::vector<SuiteScene> builtin_suite();
// $NUSSELT_SCENES_DIR, else the source tree's scenes/ (a build), else the installed copy.
std::string scenes_folder();

// Several scenes: each its own report in OUTPUT/<name>/, and OUTPUT/index.html with the
// summary (scene x sampler: best projected against best cone at equal time) and a section
// per scene; OUTPUT/results.json holds every scene's results. `explicit_sizes`: the
// options' width / spp list / reference spp were given and win over the suite's.
std::string run_suite(const ReportOptions& base, const std::vector<SuiteScene>& scenes,
                      bool explicit_sizes);

// Map-figure configurations of the report (name, alpha, beta).
struct MapConfig {
  const char* name;
  const char* label;
  double alpha, beta;
};
extern const MapConfig kReportMapConfigs[3];

} // namespace nusselt::report
