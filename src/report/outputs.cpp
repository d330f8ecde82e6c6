// Phase 3: the report's files — images, EXRs, crops, the inputs of the error maps and
// convergence plots, map-figure data — and the plots (one matplotlib run for all).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>

#include "common/array_io.h"
#include "report/findings.h"
#include "report/map_figure.h"
#include "report/phases.h"
#include "report/python_tools.h"

namespace nusselt::report {
namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

rd::Image crop(const rd::Image& im, const Rect& r) {
  rd::Image out;
  out.width = r.w;
  out.height = r.h;
  out.rgb.resize(size_t(r.w) * size_t(r.h) * 3);
  for (int y = 0; y < r.h; ++y)
    std::memcpy(&out.rgb[size_t(y) * size_t(r.w) * 3],
                &im.rgb[(size_t(r.y + y) * size_t(im.width) + size_t(r.x)) * 3],
                size_t(r.w) * 3 * sizeof(float));
  return out;
}

// .npy, float32, shape (height, width).
std::string npy_f32(int width, int height, const std::vector<double>& v) {
  std::string out = npy_preamble("<f4", size_t(height), size_t(width));
  const size_t at = out.size();
  out.resize(at + v.size() * 4);
  for (size_t i = 0; i < v.size(); ++i) {
    const float f = float(v[i]);
    std::memcpy(&out[at + 4 * i], &f, 4);
  }
  return out;
}

// The pixel-class pass as an image: one flat colour per class.
rd::Image class_image(const std::vector<rd::PixelClass>& cls, int W, int H) {
  static const float colours[rd::kPixelClasses][3] = {
      {0.02f, 0.02f, 0.02f}, // background
      {1.0f, 1.0f, 1.0f},    // emitter
      {0.9f, 0.6f, 0.1f},    // diffuse
      {0.2f, 0.5f, 0.9f},    // penumbra
      {0.1f, 0.1f, 0.35f},   // shadow
      {0.2f, 0.8f, 0.3f},    // glossy
  };
  rd::Image im;
  im.width = W;
  im.height = H;
  im.rgb.resize(cls.size() * 3);
  for (size_t i = 0; i < cls.size(); ++i)
    for (int c = 0; c < 3; ++c) im.rgb[3 * i + size_t(c)] = colours[int(cls[i])][c];
  return im;
}

ojson convergence_plots(const ReportResult& res) {
  // Colour: strategy (map and selection); line style and marker: sampler.
  const char* colours[] = {"tab:red",  "tab:orange", "tab:brown",  "tab:olive", "tab:green",
                           "tab:cyan", "tab:blue",   "tab:purple", "tab:pink",  "tab:gray",
                           "black",    "gold",       "navy"};
  const char* styles[] = {"-", "--", ":"};
  const char* markers[] = {"o", "s", "^"};
  const int spp0 = res.spp_list.front(), spp1 = res.max_spp;
  auto fit_json = [](const Fit& f) {
    return f.ok ? ojson{{"rate", f.rate}, {"log10_c", f.log10_c}} : ojson(nullptr);
  };
  auto series = [&](const std::function<double(const Run&)>& x,
                    const std::function<double(const Run&)>& y,
                    const std::function<Fit(const Entry&)>& fit) {
    ojson list = ojson::array();
    const size_t samplers = std::size(kSamplers);
    for (size_t k = 0; k < res.entries.size(); ++k) {
      const Entry& e = res.entries[k];
      ojson s = {{"label", std::string(map_name(e.strategy.map)) + " / " +
                               rd::light_selection_name(e.strategy.selection) + " / " +
                               rd::sampler_name(e.sampler)}};
      std::vector<double> xv, yv;
      for (const Run& r : e.runs) xv.push_back(x(r)), yv.push_back(y(r));
      s["x"] = xv;
      s["y"] = yv;
      const Fit f = fit(e);
      s["rate"] = f.ok ? ojson(f.rate) : ojson(nullptr);
      s["fit"] = fit_json(f);
      s["style"] = {{"color", colours[(k / samplers) % std::size(colours)]},
                    {"ls", styles[k % samplers]},
                    {"marker", markers[k % samplers]}};
      list.push_back(s);
    }
    return list;
  };
  auto guides = [&](double y0, double floor) {
    ojson g = ojson::array();
    if (floor > 0)
      g.push_back({{"label", "reference noise floor"},
                   {"x", {double(spp0), double(spp1)}},
                   {"y", {floor, floor}}});
    for (double rate : {-1.0, -1.5, -2.0}) {
      char lab[32];
      std::snprintf(lab, sizeof lab, "N^%.1f", rate);
      g.push_back({{"label", lab},
                   {"x", {double(spp0), double(spp1)}},
                   {"y", {y0, y0 * std::pow(double(spp1) / spp0, rate)}}});
    }
    return g;
  };
  auto by_spp = [](const Run& r) { return double(r.spp); };
  double y0 = 0;
  for (const Entry& e : res.entries) y0 = std::max(y0, e.runs.front().stats.mse);
  ojson plots = ojson::array();
  plots.push_back({{"file", "plots/convergence_spp.png"},
                   {"title", "MSE vs samples per pixel (whole image, pixel centres); dotted: "
                             "fitted power law"},
                   {"x", "spp"},
                   {"xlabel", "samples per pixel"},
                   {"series", series(
                                  by_spp, [](const Run& r) { return r.stats.mse; },
                                  [](const Entry& e) { return e.spp_fit; })},
                   {"guides", guides(y0, res.reference.estimated_mse)}});
  plots.push_back(
      {{"file", "plots/convergence_time.png"},
       {"title", "MSE vs render time (whole image, pixel centres); dotted: fitted power law"},
       {"x", "seconds"},
       {"xlabel", res.cpu_timing ? "render CPU time, all threads (s)" : "render wall time (s)"},
       {"series",
        series([](const Run& r) { return r.seconds; }, [](const Run& r) { return r.stats.mse; },
               [](const Entry& e) { return e.time_fit; })}});
  for (size_t k = 0; k < res.crops.size(); ++k) {
    const Crop& c = res.crops[k];
    double cy0 = 0;
    for (const Entry& e : res.entries) cy0 = std::max(cy0, e.runs.front().crop_stats[k].mse);
    plots.push_back({{"file", "plots/convergence_" + c.name + ".png"},
                     {"title", "MSE vs spp in crop '" + c.name + "': " + c.label},
                     {"x", "spp"},
                     {"xlabel", "samples per pixel"},
                     {"series", series(
                                    by_spp, [k](const Run& r) { return r.crop_stats[k].mse; },
                                    [k](const Entry& e) { return e.crop_fits[k]; })},
                     {"guides", guides(cy0, c.reference_estimated_mse)}});
  }
  return plots;
}

} // namespace

void write_files(const ReportOptions& o, ReportResult& res, const fs::path& out,
                 Progress& progress) {
  auto image = [&](const std::string& rel, const rd::Image& im) {
    rd::write_image((out / rel).string(), im);
  };
  auto file = [&](const std::string& rel, const std::string& bytes) {
    write_file_atomic((out / rel).string(), bytes);
  };
  const int ind = 1;
  progress.begin("writing images");
  image("reference.exr", res.reference.image);
  image("images/reference.png", res.reference.image);
  if (res.aa_reference) {
    image("exr/reference_aa.exr", res.aa_reference->image);
    image("images/reference_aa.png", res.aa_reference->image);
  }
  if (!res.pixel_class.empty())
    image("images/regions.png", class_image(res.pixel_class, res.width, res.height));
  for (const Crop& c : res.crops)
    image("crops/" + c.name + "_reference.png", crop(res.reference.image, c.rect));

  // Every run's image and the input of its error map (the .npy of relative squared error).
  ojson maps = ojson::array();
  std::vector<fs::path> npy_files;
  auto emit = [&](const Entry& e, const Run& r) {
    const std::string base = e.key + "_" + r.tag;
    image("images/" + base + ".png", r.image);
    if (r.files) image("exr/" + base + ".exr", r.image);
    const std::string npy = "data/rse_" + base + ".npy";
    file(npy, npy_f32(r.errors.width, r.errors.height, r.errors.rse));
    npy_files.push_back(out / npy);
    ojson crops = ojson::array();
    if (r.files) {
      for (const Crop& c : res.crops) {
        image("crops/" + c.name + "_" + base + ".png", crop(r.image, c.rect));
        crops.push_back({{"x", c.rect.x},
                         {"y", c.rect.y},
                         {"w", c.rect.w},
                         {"h", c.rect.h},
                         {"png", "crops/" + c.name + "_err_" + base + ".png"}});
      }
    }
    maps.push_back({{"npy", npy}, {"png", "errors/" + base + ".png"}, {"crops", crops}});
  };
  for (const Entry& e : res.entries) {
    for (const Run& r : e.runs) emit(e, r);
    emit(e, e.equal_time);
    if (e.antialiased) emit(e, *e.antialiased);
  }
  const ojson errormaps = {
      {"vmin", res.vmin},
      {"vmax", res.vmax},
      {"colormap", "inferno"},
      {"legend",
       {{"file", "errors/legend.png"},
        {"label", "per-pixel relative squared error (img - ref)^2 / (ref^2 + 0.01), log scale"}}},
      {"maps", maps}};
  file("data/errormaps.json", errormaps.dump(ind));

  const ojson plots = convergence_plots(res);
  res.convergence_plots.clear();
  for (const ojson& p : plots) res.convergence_plots.push_back(p["file"].get<std::string>());
  file("data/convergence.json", ojson{{"plots", plots}}.dump(ind));

  res.map_figures.clear();
  for (const MapConfig& mc : kReportMapConfigs) {
    MapFigureOptions mo;
    mo.alpha = mc.alpha;
    mo.beta = mc.beta;
    mo.title = mc.label;
    mo.seed = o.seed;
    const ojson data = map_figure_data(mo);
    MapFigureInfo m;
    m.name = mc.name;
    m.label = mc.label;
    m.alpha = mc.alpha;
    m.beta = mc.beta;
    m.configuration = data["configuration"].get<std::string>();
    m.projected_solid_angle = data["projected_solid_angle"].get<double>();
    m.png = std::string("plots/map_") + mc.name + ".png";
    m.data = std::string("data/map_") + mc.name + ".json";
    file(m.data, data.dump());
    res.map_figures.push_back(m);
  }
  const std::string title = "one cone sample's relative variance at an unoccluded diffuse point "
                            "(projected: 0) and this scene's set-ups";
  file("data/cone_variance.json",
       variance_figure_data({{res.scene, res.alpha_beta.counts}}, title).dump());
  res.variance_png = o.plots ? "plots/cone_variance.png" : "";
  file("data/nusselt_plots.py", plot_script_source());
  progress.finish(0, 0);

  if (o.plots) {
    progress.begin("plots (matplotlib)");
    const double t0 = progress.elapsed();
    // One Python start-up for all plots; the job list (paths relative to the report
    // folder) is kept in data/ for re-plotting.
    ojson jobs = ojson::array();
    jobs.push_back({"errormaps", "data/errormaps.json", "."});
    jobs.push_back({"convergence", "data/convergence.json", "."});
    for (const MapFigureInfo& m : res.map_figures) jobs.push_back({"map", m.data, m.png});
    jobs.push_back({"variance", "data/cone_variance.json", res.variance_png});
    file("data/plot_jobs.json", jobs.dump(ind));
    run_plot_script({"batch", "data/plot_jobs.json"}, out.string());
    progress.finish(0, progress.elapsed() - t0);
  }
  if (!o.keep_data)
    for (const fs::path& f : npy_files) fs::remove(f);
}

} // namespace nusselt::report
