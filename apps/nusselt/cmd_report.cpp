// nusselt report: the comparison a user opens in a browser. Renders a scene (or several:
// a suite) with every entry (map, light selection) x independent, stratified and Sobol
// samplers, at equal sample count and at equal time, through the pixel centres, against a
// high-sample reference, and writes a self-contained folder (index.html, results.json,
// images, error maps, crops, plots).
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.h"
#include "commands.h"

#ifdef NUSSELT_HAVE_RENDER
#include "render/render.h"
#include "report/report.h"
#include "report/report_data.h"
#endif

namespace {

std::vector<int> parse_spp_list(const std::string& text) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    size_t used = 0;
    long v = 0;
    try {
      v = std::stol(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    while (used < item.size() && item[used] == ' ') ++used;
    if (item.empty() || used != item.size() || v < 1 || v > 1 << 20)
      throw nusselt::cli::UsageError("--spp-list: '" + item +
                                     "' is not a sample count in [1, 1048576]");
    out.push_back(int(v));
  }
  if (out.empty()) throw nusselt::cli::UsageError("--spp-list is empty");
  return out;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

} // namespace

int cmd_report(int argc, char** argv) {
  CLI::App app("Render the comparison report: cone sampling with every light selection vs the "
               "parallel, radial and hybrid maps (entries map:selection, see --entries), each "
               "with independent, stratified and Sobol samplers, at equal sample count and at "
               "equal time, against a high-sample reference, every camera ray through its pixel "
               "centre (light transport only; an anti-aliased comparison is the secondary "
               "table). The verdicts: per sampler, the best projected entry against the best "
               "cone entry, and each projected entry against cone with the same selection. "
               "Several scenes (or --suite): a report per scene and a summary page. Writes "
               "OUT/index.html (opens offline), results.json, EXR/PNG images, error maps, "
               "crops, per-region errors, convergence plots and figures. Plots need "
               "/usr/bin/python3 with matplotlib.",
               "report");
  std::vector<std::string> scenes;
  std::string output = "report", spp_list = "1,4,16,64", timing = "cpu", entries;
  std::string aa_samplers = "sobol", reference = "radial:all";
  bool suite = false;
  std::vector<std::string> defines, crops;
  double time_budget = 0;
  double error_clamp = 1.0;
  int ref_spp = 0, aa_ref_spp = 0, width = 0, height = 0, threads = 0, crop_count = 4;
  uint64_t seed = 1;
  bool no_plots = false, keep_data = false, quiet = false, no_aa = false;
  app.add_option("scenes", scenes,
                 "scene files (Mitsuba 3 XML subset); default: the built-in scene. Several: a "
                 "report per scene in OUT/<name>/ and the summary in OUT/index.html");
  app.add_flag("--suite", suite,
               "the built-in suite of scenes (scenes/suite; docs/report.md), each with its own "
               "size and spp list");
  app.add_option("--entries", entries,
                 "comma-separated MAP:SELECTION entries, e.g. cone:all,radial:irradiance (maps "
                 "cone|parallel|radial|hybrid; selections as `nusselt render "
                 "--light-selection`); at least one cone entry. Default: cone with "
                 "all/uniform/power/bvh, parallel/radial/hybrid with all/irradiance");
  app.add_option("--reference", reference,
                 "the reference's MAP:SELECTION (Sobol sampler, pixel centres; default "
                 "radial:all; with many lights e.g. radial:irradiance)");
  app.add_option("--aa-samplers", aa_samplers,
                 "samplers whose entries the anti-aliased (secondary) table renders, comma-"
                 "separated (default sobol)");
  app.add_option("-o,--output", output, "output folder (created; files in it are replaced)");
  app.add_option("--spp-list", spp_list,
                 "comma-separated sample counts for the convergence study; the largest is the "
                 "equal-sample-count comparison");
  auto* tb = app.add_option("--time-budget", time_budget,
                            "seconds per equal-time image (default: the time cone / independent "
                            "took at the largest spp)");
  app.add_option("--ref-spp", ref_spp,
                 "reference samples per pixel (default: 16 x the largest spp, at least 1024)");
  app.add_option("--aa-ref-spp", aa_ref_spp,
                 "samples per pixel of the anti-aliased (secondary) reference (default: as "
                 "--ref-spp)");
  app.add_flag("--no-antialiased", no_aa,
               "skip the secondary, anti-aliased (filter-jittered) comparison");
  app.add_option("--width", width,
                 "image width (default: the scene's film, longer side at most 256)");
  app.add_option("--height", height, "image height (default: keeps the scene's aspect ratio)");
  app.add_option("--threads", threads, "render threads (default: all cores)");
  app.add_option("--seed", seed, "base seed of every render");
  app.add_option("-D,--define", defines, "scene parameter NAME=VALUE (repeatable)");
  app.add_option("--crop", crops,
                 "NAME:X,Y,W,H crop in fractions of the image (repeatable; replaces the "
                 "automatic crops)");
  app.add_option("--crops", crop_count, "number of automatic crops (0-4, default 4)");
  app.add_option("--error-clamp", error_clamp,
                 "measure errors on radiance clamped to [0, C] so that directly visible "
                 "emitters do not dominate (default 1, the displayed range; 0: no clamping)");
  app.add_option("--timing", timing,
                 "cpu: time is the render's CPU seconds, all threads (robust to other load; "
                 "default) | wall: wall-clock seconds")
      ->check(CLI::IsMember({"cpu", "wall"}));
  app.add_flag("--no-plots", no_plots, "skip the matplotlib plots (no Python needed)");
  app.add_flag("--keep-data", keep_data, "keep per-pixel error arrays (.npy) in OUT/data");
  app.add_flag("-q,--quiet", quiet, "no progress bar");
  return nusselt::cli::run(app, argc, argv, [&]() -> int {
#ifndef NUSSELT_HAVE_RENDER
    (void)tb;
    throw std::runtime_error("this nusselt was built without the renderer (src/render)");
#else
    using namespace nusselt;
    report::ReportOptions o;
    if (suite && !scenes.empty())
      throw cli::UsageError("give scene files or --suite, not both");
    o.output_dir = output;
    o.entries = entries;
    try { // exit 2 before rendering
      if (!entries.empty()) (void)report::parse_entries(entries);
      (void)report::parse_strategy(reference, "--reference");
    } catch (const std::invalid_argument& e) {
      throw cli::UsageError(e.what());
    }
    o.reference = reference;
    o.aa_samplers.clear();
    for (const std::string& name : split_list(aa_samplers)) {
      render::SamplerKind k;
      if (!render::parse_sampler(name, &k))
        throw cli::UsageError("--aa-samplers: '" + name +
                              "' is not a sampler (independent|stratified|sobol)");
      o.aa_samplers.push_back(name);
    }
    o.spp_list = parse_spp_list(spp_list);
    if (tb->count()) {
      if (!(time_budget > 0)) throw cli::UsageError("--time-budget must be positive");
      o.time_budget = time_budget;
    }
    if (ref_spp < 0) throw cli::UsageError("--ref-spp must be positive");
    if (aa_ref_spp < 0) throw cli::UsageError("--aa-ref-spp must be positive");
    if (width < 0 || height < 0 || width > 16384 || height > 16384)
      throw cli::UsageError("--width/--height must be in [1, 16384]");
    if (threads < 0) throw cli::UsageError("--threads must be >= 0");
    if (crop_count < 0 || crop_count > 4) throw cli::UsageError("--crops must be in [0, 4]");
    if (!(error_clamp >= 0)) throw cli::UsageError("--error-clamp must be >= 0");
    o.error_clamp = error_clamp;
    o.reference_spp = ref_spp;
    o.aa_reference_spp = aa_ref_spp;
    o.antialiased = !no_aa;
    o.width = width;
    o.height = height;
    o.threads = threads;
    o.seed = seed;
    o.plots = !no_plots;
    o.keep_data = keep_data;
    o.progress = !quiet;
    o.crop_count = crop_count;
    o.cpu_timing = timing == "cpu";
    for (const std::string& d : defines) {
      const size_t eq = d.find('=');
      if (eq == std::string::npos || eq == 0)
        throw cli::UsageError("--define '" + d + "': use NAME=VALUE");
      o.defines[d.substr(0, eq)] = d.substr(eq + 1);
    }
    for (const std::string& c : crops) {
      const size_t colon = c.find(':');
      if (colon == std::string::npos || colon == 0)
        throw cli::UsageError("--crop '" + c + "': use NAME:X,Y,W,H (fractions of the image)");
      const std::string name = c.substr(0, colon);
      for (char ch : name)
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-'))
          throw cli::UsageError("--crop name '" + name + "': letters, digits, _ and - only");
      const auto q = cli::parse_quad(c.substr(colon + 1), "--crop");
      if (!(q[0] >= 0 && q[1] >= 0 && q[2] > 0 && q[3] > 0 && q[0] + q[2] <= 1 + 1e-9 &&
            q[1] + q[3] <= 1 + 1e-9))
        throw cli::UsageError("--crop '" + c + "': X,Y,W,H must be fractions with X+W, Y+H <= 1");
      o.crops.push_back({name, q[0], q[1], q[2], q[3]});
    }
    std::string cmd = "nusselt";
    for (int i = 0; i < argc; ++i) cmd += std::string(" ") + argv[i];
    o.command_line = cmd;
    try {
      std::string index;
      if (suite || scenes.size() > 1) {
        std::vector<report::SuiteScene> list;
        if (suite) list = report::builtin_suite();
        for (const std::string& path : scenes) {
          report::SuiteScene sc;
          sc.name = std::filesystem::path(path).stem().string();
          sc.path = path;
          list.push_back(sc);
        }
        const bool explicit_sizes = !suite || app.count("--width") || app.count("--height") ||
                                    app.count("--spp-list") || app.count("--ref-spp");
        index = report::run_suite(o, list, explicit_sizes);
      } else {
        o.scene_path = scenes.empty() ? std::string() : scenes.front();
        index = report::run_report(o);
      }
      std::printf("wrote %s\n", index.c_str());
    } catch (const render::SceneError& e) {
      throw cli::UsageError(e.what());
    } catch (const std::invalid_argument& e) {
      throw cli::UsageError(e.what());
    }
    return 0;
#endif
  });
}
