// The tables and figure grids of index.html, from the ReportResult.
#include <cmath>
#include <cstdio>
#include <iterator>

#include <nusselt/cap_geometry.h>

#include "report/html_parts.h"

namespace nusselt::report {
namespace {

// A ratio cell: green when better than cone, red when worse. data-key ties the cell to
// its results.json field (checked by the browser test).
std::string ratio_cell(double v, bool higher_is_better, const std::string& key = "") {
  const bool better = higher_is_better ? v > 1.0001 : v < 0.9999;
  const bool worse = higher_is_better ? v < 0.9999 : v > 1.0001;
  return "<td class=\"num " +
         std::string(better  ? "good"
                     : worse ? "bad"
                             : "") +
         "\"" + (key.empty() ? "" : " data-key=\"" + key + "\"") + ">" + fmt(v, 3) + "&times;</td>";
}

std::string td(const std::string& s) {
  return "<td>" + s + "</td>";
}
std::string tdn(const std::string& s) {
  return "<td class=\"num\">" + s + "</td>";
}

std::string entry_cells(const Entry& e) {
  return td(map_name(e.strategy.map)) + td(rd::light_selection_name(e.strategy.selection)) +
         td(rd::sampler_name(e.sampler));
}

const char* kEntryHead = "<th>strategy</th><th>light selection</th><th>sampler</th>";

} // namespace

std::string entry_label(const Entry& e) {
  return std::string(map_name(e.strategy.map)) + " / " +
         rd::light_selection_name(e.strategy.selection) + " / " + rd::sampler_name(e.sampler);
}

std::string results_table(const ReportResult& res, bool equal_time) {
  std::string h = "<table class=\"results\" data-mode=\"" +
                  std::string(equal_time ? "equal_time" : "equal_spp") + "\"><tr>" + kEntryHead +
                  "<th>spp</th><th>CPU (s)</th><th>wall (s)</th><th>cost per "
                  "sample<br>(&micro;s)</th><th>cost<br>vs cone</th><th>RMSE</th><th>relMSE</th>"
                  "<th>efficiency<br>1/(MSE&middot;s)</th><th>RMSE<br>vs cone</th>"
                  "<th>efficiency<br>vs cone</th></tr>\n";
  for (const Entry& e : res.entries) {
    const Run& x = equal_time ? e.equal_time : e.equal_spp();
    const double per_sample = x.samples > 0 ? x.seconds / double(x.samples) : 0;
    h += "<tr data-key=\"" + e.key + "\">" + entry_cells(e) + tdn(std::to_string(x.spp)) +
         tdn(fixed(x.cpu_seconds, 3)) + tdn(fixed(x.wall_seconds, 3)) +
         tdn(fmt(1e6 * per_sample, 3)) + ratio_cell(e.cost_vs_cone, false) +
         tdn(fmt(x.stats.rmse)) + tdn(fmt(x.stats.relmse)) + tdn(fmt(x.efficiency)) +
         ratio_cell(x.rmse_vs_cone, false, "rmse_vs_cone") +
         ratio_cell(x.efficiency_vs_cone, true, "efficiency_vs_cone") + "</tr>\n";
  }
  return h + "</table>\n";
}

std::string baseline_sentence(const ReportResult& res) {
  std::string list;
  for (size_t k = 0; k < res.baseline_keys.size() && k < std::size(kSamplers); ++k) {
    const Entry& b = res.baseline_of(kSamplers[k]);
    list += (list.empty() ? "" : ", ") + std::string(map_name(b.strategy.map)) + " / " +
            rd::light_selection_name(b.strategy.selection) + " for " +
            rd::sampler_name(kSamplers[k]);
  }
  return "<p class=\"baseline\"><b>The baseline</b> of every &ldquo;vs cone&rdquo; ratio is, per "
         "sampler, the cone entry of any light selection with the lowest RMSE at equal time "
         "here (" +
         list +
         "): the best a renderer could do with cone sampling on this scene, so that no ratio "
         "flatters the projected maps with a weak baseline.</p>";
}

std::string same_selection_table(const ReportResult& res) {
  if (res.same_selection.empty())
    return "<p class=\"small\">(no projected entry has a cone entry with the same "
           "selection)</p>\n";
  std::string h = "<table class=\"results\" data-mode=\"same_selection\"><tr>" +
                  std::string(kEntryHead) +
                  "<th>RMSE</th><th>cone, same selection</th><th>RMSE</th><th>RMSE<br>ratio</th>"
                  "<th>efficiency<br>ratio</th></tr>\n";
  for (const SameSelection& q : res.same_selection) {
    const Entry* e = nullptr;
    for (const Entry& x : res.entries)
      if (x.key == q.key) e = &x;
    if (!e) continue;
    h += "<tr data-key=\"" + q.key + "\">" + entry_cells(*e) + tdn(fmt(q.rmse)) + td(q.cone_key) +
         tdn(fmt(q.cone_rmse)) + ratio_cell(q.ratio, false, "same_selection_ratio") +
         ratio_cell(q.efficiency_ratio, true) + "</tr>\n";
  }
  return h + "</table>\n";
}

std::string pays_section(const ReportResult& res, const std::string& prefix) {
  std::string h =
      "<p>One cone sample (uniform in the cap's solid angle) estimates an unoccluded diffuse "
      "point's irradiance from a cap of angular radius &alpha; at elevation &beta; with the "
      "relative variance drawn below (computed by quadrature, not rendered); projected "
      "sampling's is exactly 0 there. The contours are this scene's (shading point, light) "
      "set-ups from the reference's pass: where they sit on the map is what the method can "
      "gain here.</p>\n";
  if (!res.variance_png.empty())
    h += "<figure>" +
         img(prefix + res.variance_png, "cone relative variance over alpha, beta", "",
             "style=\"max-width:640px;width:100%\"") +
         "</figure>\n";
  for (const Finding& f : res.findings)
    if (f.name == "pays")
      h += "<p data-finding=\"" + f.name + "\">" + html_escape(f.text) + "</p>\n";
  return h;
}

std::string does_not_section(const ReportResult& res) {
  std::string h = "<ul class=\"findings\">\n";
  int n = 0;
  for (const Finding& f : res.findings)
    if (f.name != "pays")
      h += "<li data-finding=\"" + f.name + "\">" + html_escape(f.text) + "</li>\n", ++n;
  if (!n) h += "<li>(no pixel-class pass: no per-region numbers)</li>\n";
  return h + "</ul>\n";
}

std::string verdict_section(const ReportResult& res) {
  std::string h = "<ul class=\"verdict\">\n";
  for (const Verdict& v : res.verdicts)
    h += "<li class=\"" + std::string(v.holds ? "good" : "bad") + "\" data-sampler=\"" +
         rd::sampler_name(v.sampler) + "\"><b>" + rd::sampler_name(v.sampler) + ": " +
         (v.holds ? "projected sampling wins" : "projected sampling does not win") + "</b> (" +
         fmt(v.ratio, 3) + "&times; the cone's RMSE; best projected " + v.best_key +
         " against best cone " + v.cone_key + "). " + html_escape(v.why) + "</li>\n";
  return h + "</ul>\n";
}

std::string regions_section(const ReportResult& res) {
  std::string h;
  if (res.regions.empty()) {
    h += "<p class=\"small\">The renderer gave no pixel-class pass, so per-region errors and "
         "configuration counts are not available in this build.</p>\n";
  } else {
    h += "<p>Regions from the reference's pixel-class pass at the pixel centres (every light "
         "sample of the reference's first chunk tested for visibility): ";
    for (size_t k = 0; k < res.regions.size(); ++k)
      h += (k ? "; " : "") + html_escape(res.regions[k].label) + ": " +
           fmt(100 * res.regions[k].fraction, 3) + "% of the pixels (" +
           std::to_string(res.regions[k].pixels) + ")";
    h += ". The rest is background or emitters seen directly.</p>\n<figure>" +
         img("images/regions.png", "pixel classes of the reference", "px regions") +
         "<figcaption>orange: unoccluded diffuse; blue: penumbra; dark blue: shadow; green: "
         "glossy; white: emitter; black: background</figcaption></figure>\n";
    for (bool equal_time : {true, false}) {
      h += "<h3>RMSE per region at " +
           std::string(equal_time ? "equal time" : "equal sample count") +
           " (ratio to the cone baseline of the same sampler)</h3>\n<table class=\"results\"><tr>" +
           kEntryHead;
      for (const Region& g : res.regions) h += "<th colspan=\"2\">" + g.name + "</th>";
      h += "</tr>\n";
      for (const Entry& e : res.entries) {
        const Run& x = equal_time ? e.equal_time : e.equal_spp();
        h += "<tr>" + entry_cells(e);
        for (size_t k = 0; k < res.regions.size(); ++k)
          h += tdn(fmt(x.region_stats[k].rmse)) +
               ratio_cell(k < x.region_rmse_vs_cone.size() ? x.region_rmse_vs_cone[k] : 0, false);
        h += "</tr>\n";
      }
      h += "</table>\n";
    }
  }
  uint64_t total = 0;
  for (uint64_t c : res.configurations) total += c;
  if (total > 0) {
    h += "<h3>(Shading point, light) set-ups by configuration</h3>\n<p class=\"small\">Over the "
         "reference's pass: every (shading point, sphere or sun light) pair, classified by the "
         "projected cap. The projected maps gain most on ellipses; lunes are lights crossing "
         "the horizon; inside: the point is inside the light.</p>\n<table "
         "class=\"results\"><tr><th>configuration</th><th>set-ups</th><th>fraction</th></tr>\n";
    for (size_t k = 0; k < res.configurations.size(); ++k)
      h += "<tr><td>" + std::string(configuration_name(Configuration(k))) + "</td>" +
           tdn(std::to_string(res.configurations[k])) +
           tdn(fixed(100 * double(res.configurations[k]) / double(total), 2) + "%") + "</tr>\n";
    h += "</table>\n";
  }
  return h;
}

std::string antialiased_table(const ReportResult& res) {
  std::string h = "<table class=\"results\" data-mode=\"antialiased\"><tr>" +
                  std::string(kEntryHead) +
                  "<th>spp</th><th>CPU (s)</th><th>RMSE</th><th>relMSE</th><th>RMSE<br>vs "
                  "cone</th><th>RMSE away from<br>emitters</th></tr>\n";
  for (const Entry& e : res.entries) {
    if (!e.antialiased) continue;
    const Run& x = *e.antialiased;
    h += "<tr>" + entry_cells(e) + tdn(std::to_string(x.spp)) + tdn(fixed(x.cpu_seconds, 3)) +
         tdn(fmt(x.stats.rmse)) + tdn(fmt(x.stats.relmse)) + ratio_cell(x.rmse_vs_cone, false) +
         tdn(x.unmasked ? fmt(x.unmasked->rmse) : std::string("n/a")) + "</tr>\n";
  }
  return h + "</table>\n";
}

std::string image_grid(const ReportResult& res, bool equal_time) {
  std::string h = "<div class=\"grid grid3\">\n";
  for (const Entry& e : res.entries) {
    const Run& x = equal_time ? e.equal_time : e.equal_spp();
    const std::string name = entry_label(e);
    const std::string base = e.key + "_" + x.tag;
    h += "<figure>" + img("images/" + base + ".png", name, "px") +
         img("errors/" + base + ".png", name + " error", "px") + "<figcaption><b>" + name +
         "</b>: " + std::to_string(x.spp) + " spp, " + fixed(x.seconds, 3) + " s " +
         (res.cpu_timing ? "cpu" : "wall") + ", RMSE " + fmt(x.stats.rmse) + ", relMSE " +
         fmt(x.stats.relmse) + " &middot; <a href=\"exr/" + base +
         ".exr\">EXR</a></figcaption></figure>\n";
  }
  return h + "</div>\n";
}

std::string crops_section(const ReportResult& res) {
  std::string h;
  for (size_t k = 0; k < res.crops.size(); ++k) {
    const Crop& c = res.crops[k];
    const Rect& r = c.rect;
    h += "<h3>" + html_escape(c.name) + ": " + html_escape(c.label) +
         "</h3>\n<p class=\"small\">Pixels x " + std::to_string(r.x) + "&ndash;" +
         std::to_string(r.x + r.w) + ", y " + std::to_string(r.y) + "&ndash;" +
         std::to_string(r.y + r.h) + "; chosen by: " + html_escape(c.criterion) +
         "; the reference's own estimated MSE here: " + fmt(c.reference_estimated_mse, 3) +
         ".</p>\n<table class=\"crops\"><tr><td>" +
         img("crops/" + c.name + "_reference.png", c.name + " reference", "px") +
         "<br>reference</td>";
    for (bool equal_time : {false, true}) {
      for (const Entry& e : res.entries) {
        const Run& x = equal_time ? e.equal_time : e.equal_spp();
        const std::string base = e.key + "_" + x.tag;
        h += "<td>" + img("crops/" + c.name + "_" + base + ".png", c.name + " " + e.key, "px") +
             "<br>" +
             img("crops/" + c.name + "_err_" + base + ".png", c.name + " error " + e.key, "px") +
             "<br>" + html_escape(entry_label(e)) + "<br>" +
             (equal_time ? "equal time" : "equal spp") + ", RMSE " + fmt(x.crop_stats[k].rmse, 3) +
             "</td>";
      }
      if (!equal_time) h += "</tr><tr><td></td>";
    }
    h += "</tr></table>\n";
  }
  return h;
}

std::string rates_table(const ReportResult& res) {
  std::string h = "<table class=\"results\"><tr>" + std::string(kEntryHead) +
                  "<th>MSE vs spp<br>(whole image)</th><th>MSE vs time<br>(whole image)</th>";
  for (const Crop& c : res.crops) h += "<th>MSE vs spp<br>crop " + html_escape(c.name) + "</th>";
  h += "</tr>\n";
  auto rate = [](const Fit& f) {
    return f.ok ? "N<sup>" + fixed(f.rate, 2) + "</sup>" : std::string("n/a");
  };
  for (const Entry& e : res.entries) {
    h += "<tr>" + entry_cells(e) + tdn(rate(e.spp_fit)) + tdn(rate(e.time_fit));
    for (size_t k = 0; k < res.crops.size(); ++k)
      h += tdn(k < e.crop_fits.size() ? rate(e.crop_fits[k]) : "n/a");
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

} // namespace nusselt::report
