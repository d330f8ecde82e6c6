// index.html: assembled from the ReportResult (every number on the page is one of
// results.json, which is embedded for the viewer). Plain HTML/CSS/JS, no network resources.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "report/html_parts.h"
#include "report/phases.h"

namespace nusselt::report {

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
    case '&':
      o += "&amp;";
      break;
    case '<':
      o += "&lt;";
      break;
    case '>':
      o += "&gt;";
      break;
    case '"':
      o += "&quot;";
      break;
    default:
      o.push_back(c);
    }
  }
  return o;
}

std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return "n/a";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string fixed(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string img(const std::string& src, const std::string& alt, const std::string& cls,
                const std::string& extra) {
  return "<img src=\"" + html_escape(src) + "\" alt=\"" + html_escape(alt) + "\"" +
         (cls.empty() ? "" : " class=\"" + cls + "\"") + (extra.empty() ? "" : " " + extra) + ">";
}

namespace {

const char* kStyle = R"CSS(
body { font: 14px/1.45 system-ui, sans-serif; margin: 0 auto; max-width: 1280px; padding: 0 18px 60px; color: #1b1b1b; background: #fafafa; }
h1 { font-size: 1.6em; margin: 22px 0 4px; } h2 { margin-top: 36px; border-bottom: 1px solid #ccc; padding-bottom: 4px; }
h3 { margin: 20px 0 6px; } code { background: #eee; padding: 1px 4px; border-radius: 3px; }
.meta { color: #444; } .meta td { padding: 1px 10px 1px 0; vertical-align: top; }
table.results { border-collapse: collapse; margin: 8px 0 16px; font-variant-numeric: tabular-nums; }
table.results th, table.results td { border: 1px solid #ccc; padding: 3px 8px; }
table.results th { background: #eee; } td.num { text-align: right; }
td.good { background: #dff3df; } td.bad { background: #f8dede; }
img.px { image-rendering: pixelated; } figure { margin: 0; display: inline-block; vertical-align: top; }
figcaption { font-size: 12px; color: #333; }
.grid { display: grid; gap: 10px; } .grid img { width: 100%; }
.grid3 { grid-template-columns: repeat(3, 1fr); } .grid2 { grid-template-columns: repeat(2, 1fr); }
.viewer { display: flex; flex-wrap: wrap; gap: 16px; align-items: flex-start; }
.compare { position: relative; display: inline-block; line-height: 0; border: 1px solid #999; }
.compare img { display: block; width: 100%; }
.compare img.top { position: absolute; left: 0; top: 0; }
.compare .label { position: absolute; top: 4px; font: 12px/1.2 sans-serif; color: #fff; background: rgba(0,0,0,.55); padding: 2px 5px; }
.controls { margin: 8px 0; } .controls select, .controls button { margin-right: 8px; }
.crops td { padding: 2px; text-align: center; font-size: 11px; } .crops img { width: 96px; }
.legend { max-width: 520px; width: 100%; } .small { font-size: 12px; color: #555; }
.plots img { max-width: 100%; } .maps img { max-width: 100%; margin-bottom: 14px; }
ul.verdict li { margin: 4px 0; padding: 4px 8px; } li.good { background: #dff3df; } li.bad { background: #f8dede; }
img.regions { width: 384px; max-width: 100%; }
)CSS";

// Check hooks first in <head>: failed loads, script errors and console.error are recorded
// and, on load, written into #nusselt-check (used by the browser test).
const char* kCheckScript = R"JS(
(function () {
  var errors = [];
  window.addEventListener('error', function (e) {
    var t = e.target;
    if (t && t !== window && (t.src || t.href)) errors.push('failed to load ' + (t.src || t.href));
    else errors.push('script error: ' + e.message);
  }, true);
  var original = console.error;
  console.error = function () {
    errors.push('console.error: ' + Array.prototype.join.call(arguments, ' '));
    return original.apply(console, arguments);
  };
  window.addEventListener('load', function () {
    var broken = [];
    for (var i = 0; i < document.images.length; ++i) {
      var im = document.images[i];
      if (!(im.complete && im.naturalWidth > 0)) broken.push(im.getAttribute('src'));
    }
    var d = document.getElementById('nusselt-check');
    d.setAttribute('data-status', broken.length || errors.length ? 'fail' : 'ok');
    d.setAttribute('data-images', String(document.images.length));
    d.textContent = JSON.stringify({images: document.images.length, broken: broken, errors: errors});
  });
})();
)JS";

// The comparison viewer: pick strategy / sampler / sample count, drag the slider (or press
// the toggle) to compare against the reference.
const char* kViewerScript = R"JS(
(function () {
  var data = JSON.parse(document.getElementById('nusselt-data').textContent);
  var sel = {s: document.getElementById('v-strategy'), m: document.getElementById('v-sampler'),
             n: document.getElementById('v-mode')};
  var top = document.getElementById('v-top'), err = document.getElementById('v-error');
  var slider = document.getElementById('v-slider'), info = document.getElementById('v-info');
  var toggle = document.getElementById('v-toggle'), label = document.getElementById('v-label');
  var showing = true;
  function find() {
    for (var i = 0; i < data.results.length; ++i) {
      var r = data.results[i];
      if (r.strategy + '_' + r.selection === sel.s.value && r.sampler === sel.m.value) return r;
    }
    return null;
  }
  function run(r) {
    if (sel.n.value === 'time') return r.equal_time;
    var spp = Number(sel.n.value);
    for (var i = 0; i < r.convergence.length; ++i) if (r.convergence[i].spp === spp) return r.convergence[i];
    return r.equal_spp;
  }
  function clip() {
    top.style.clipPath = 'inset(0 ' + (100 - Number(slider.value)) + '% 0 0)';
    top.style.visibility = showing ? 'visible' : 'hidden';
  }
  function update() {
    var r = find();
    if (!r) return;
    var x = run(r);
    top.src = x.png;
    err.src = x.error_png;
    var name = r.strategy + ' / ' + r.selection + ' / ' + r.sampler;
    label.textContent = name + ', ' + x.spp + ' spp';
    info.textContent = name + ': ' + x.spp + ' spp, ' +
        x.seconds.toPrecision(3) + ' s ' + data.timing + ', RMSE ' + x.rmse.toPrecision(4) + ', relMSE ' +
        x.relmse.toPrecision(4) + ', efficiency ' + x.efficiency.toPrecision(4) +
        ' (' + x.efficiency_vs_cone.toPrecision(3) + 'x cone)';
    clip();
  }
  [sel.s, sel.m, sel.n].forEach(function (e) { e.addEventListener('change', update); });
  slider.addEventListener('input', clip);
  toggle.addEventListener('click', function () { showing = !showing; clip(); });
  document.addEventListener('keydown', function (e) {
    if (e.key === 't' && e.target.tagName !== 'SELECT') { showing = !showing; clip(); }
  });
  update();
})();
)JS";

} // namespace

std::string page_style() {
  return kStyle;
}
std::string page_check_script() {
  return kCheckScript;
}

namespace {

std::string reference_text(const ReportResult& res, const Reference& ref, const std::string& exr) {
  return std::string(map_name(ref.strategy.map)) + " / " +
         rd::light_selection_name(ref.strategy.selection) + " / " + rd::sampler_name(ref.sampler) +
         (ref.pixel_centers ? ", pixel centres" : ", filter-jittered") + ", " +
         std::to_string(ref.spp) + " spp, " + fixed(ref.seconds, 2) + " s " +
         (res.cpu_timing ? "cpu" : "wall") + " (" + fixed(ref.wall_seconds, 2) +
         " s wall); its own estimated MSE " + fmt(ref.estimated_mse, 3) +
         " (MSE between two independent halves / 4) = " +
         fmt(100 * (ref.smallest_compared_mse > 0 ? ref.estimated_mse / ref.smallest_compared_mse
                                                  : 0),
             3) +
         "% of the smallest compared MSE &middot; <a href=\"" + exr + "\">" + exr + "</a>";
}

std::string viewer(const ReportResult& res) {
  const int W = res.width, max_spp = res.max_spp;
  std::string h = "<h2>Compare with the reference</h2>\n<div class=\"controls\"><select "
                  "id=\"v-strategy\">";
  for (const Strategy& s : res.strategies()) {
    const std::string k = strategy_key(s);
    h +=
        "<option value=\"" + k + "\"" +
        (s.map == Map::radial && s.selection == rd::LightSelection::irradiance ? " selected" : "") +
        ">" + map_name(s.map) + " / " + rd::light_selection_name(s.selection) + "</option>";
  }
  h += "</select><select id=\"v-sampler\"><option>independent</option><option "
       "selected>stratified</option><option>sobol</option></select><select id=\"v-mode\">";
  for (int v : res.spp_list)
    h += "<option value=\"" + std::to_string(v) + "\"" + (v == max_spp ? " selected" : "") + ">" +
         std::to_string(v) + " spp</option>";
  const std::string width = std::to_string(std::max(2 * W, 480));
  const Entry& first = res.entries.front();
  h += "<option value=\"time\">equal time</option></select>"
       "<button id=\"v-toggle\" type=\"button\">toggle image / reference (t)</button>"
       "slider: <input id=\"v-slider\" type=\"range\" min=\"0\" max=\"100\" value=\"50\"></div>\n"
       "<p id=\"v-info\" class=\"small\"></p>\n<div class=\"viewer\">"
       "<div class=\"compare\" style=\"width:" +
       width + "px;max-width:100%\">" + img("images/reference.png", "reference", "px") +
       img("images/reference.png", "compared image", "px top", "id=\"v-top\"") +
       "<span class=\"label\" style=\"left:4px\" id=\"v-label\"></span>"
       "<span class=\"label\" style=\"right:4px\">reference</span></div>"
       "<figure style=\"width:" +
       width + "px;max-width:100%\">" +
       img("errors/" + first.key + "_" + first.equal_spp().tag + ".png", "error map", "px",
           "id=\"v-error\" style=\"width:100%\"") +
       "<figcaption>relative squared error" +
       (res.plots ? "<br>" + img("errors/legend.png", "error legend", "legend") : "") +
       "</figcaption></figure></div>\n"
       "<p class=\"small\">Left of the slider: the chosen image; right: the reference (both "
       "rendered through the pixel centres). Images are shown with an sRGB transfer and clamped "
       "to [0, 1]; linear EXRs are linked.</p>\n";
  return h;
}

} // namespace

std::string build_html(const ReportResult& res, const nlohmann::ordered_json& json) {
  const std::string timing = res.cpu_timing ? "cpu" : "wall";
  const std::string budget = fixed(res.time_budget, 3) + " s " + timing;
  std::string list;
  for (int v : res.spp_list) list += (list.empty() ? "" : ", ") + std::to_string(v);
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       "<title>Nusselt report: projected-solid-angle sampling of spherical lights</title>\n"
       "<link rel=\"icon\" href=\"data:,\">\n<style>" +
       std::string(kStyle) + "</style>\n<script>" + kCheckScript + "</script>\n</head><body>\n";
  h += "<div id=\"nusselt-check\" hidden data-status=\"pending\"></div>\n";
  h += "<h1>Sampling spherical lights by projected solid angle</h1>\n"
       "<p>Cone sampling (uniform in solid angle) with every light selection a renderer would "
       "use against the parallel, radial and hybrid maps of Ure&ntilde;a &amp; Georgiev (EGSR "
       "2018), which sample the light's projected solid angle; each entry is (map, light "
       "selection, sampler), with independent, stratified and Sobol&ndash;Owen samples.</p>\n" +
       baseline_sentence(res) +
       "\n"
       "<p><b>What is measured:</b> light transport only. Every camera ray of the reference and "
       "of every compared image goes through its pixel centre (no filter jitter), so two images "
       "differ only by how the light is estimated; that error (RMSE over pixels and RGB, radiance "
       "clamped to [0, " +
       fmt(res.error_clamp, 3) +
       "]) is the primary error of every table and of results.json. The anti-aliased comparison "
       "(filter-jittered rays, whose pixel-coverage noise is the same for every strategy) is the "
       "secondary table further down.</p>\n";
  h += "<table class=\"meta\"><tr><td>scene</td><td>" + html_escape(res.scene) + " (" +
       html_escape(res.integrator) + " integrator)</td></tr><tr><td>resolution</td><td>" +
       std::to_string(res.width) + " &times; " + std::to_string(res.height) +
       "</td></tr><tr><td>reference</td><td>" +
       reference_text(res, res.reference, "reference.exr") + "</td></tr>";
  if (res.aa_reference)
    h += "<tr><td>anti-aliased reference</td><td>" +
         reference_text(res, *res.aa_reference, "exr/reference_aa.exr") + "</td></tr>";
  h += "<tr><td>equal spp</td><td>" + std::to_string(res.max_spp) + " spp (convergence: spp list " +
       list + ")</td></tr><tr><td>equal time</td><td>" + budget + " per image (" +
       html_escape(res.time_budget_source) + ")</td></tr><tr><td>threads</td><td>" +
       (res.threads > 0 ? std::to_string(res.threads) : std::string("all")) + " (" +
       std::to_string(res.hardware_threads) +
       " hardware threads)</td></tr><tr><td>report time</td><td>" + fixed(res.total_seconds, 1) +
       " s</td></tr><tr><td>generated by</td><td>" + html_escape(res.generator) + ": <code>" +
       html_escape(res.command) +
       "</code></td></tr><tr><td>data</td><td><a href=\"results.json\">results.json</a> (every "
       "number on this page) &middot; <a href=\"data/\">data/</a> (plot inputs and "
       "<code>nusselt_plots.py</code>)</td></tr></table>\n";

  h += "<h2>Results at equal sample count (" + std::to_string(res.max_spp) + " spp)</h2>\n" +
       results_table(res, false);
  h += "<h2>Results at equal time (" + budget + ")</h2>\n" + results_table(res, true);
  h += "<h3>At equal time, per sampler: the best projected entry against the best cone "
       "entry</h3>\n" +
       verdict_section(res);
  h += "<h3>At equal time: each projected entry against cone with the same light selection "
       "(the map's own effect)</h3>\n" +
       same_selection_table(res);
  const auto& defs = json["definitions"];
  auto def = [&](const char* k) { return html_escape(defs[k].get<std::string>()); };
  h += "<p class=\"small\">MSE: " + def("mse") + ". relMSE: " + def("relmse") +
       ". Seconds: " + def("seconds") + ". Cost per sample: " + def("seconds_per_sample") +
       ". Efficiency: " + def("efficiency") + ". Ratios: " + def("rmse_vs_cone") + "; " +
       def("efficiency_vs_cone") + ".</p>\n";

  h += "<h2>Where the method pays</h2>\n" + pays_section(res, "");
  h += "<h2>Where it does not</h2>\n" + does_not_section(res);
  h += "<h2>Where the gain is</h2>\n" + regions_section(res);
  if (res.aa_reference) {
    h += "<h2>Secondary: anti-aliased comparison (" + std::to_string(res.max_spp) +
         " spp)</h2>\n<p class=\"small\">Every ray jittered over the pixel filter, against a "
         "filter-jittered reference (above). Pixels that see an emitter are noisy here for "
         "every strategy alike (pixel coverage), so the whole-image ratios are closer to 1; the "
         "last column leaves out the emitters' filter footprint.</p>\n" +
         antialiased_table(res);
  }
  h += viewer(res);
  h += "<h2>All images at equal sample count (" + std::to_string(res.max_spp) + " spp)</h2>\n";
  h += "<p>Each image with its per-pixel relative squared error. " +
       (res.plots ? img("errors/legend.png", "error legend", "legend") : std::string()) + "</p>\n" +
       image_grid(res, false);
  h += "<h2>All images at equal time (" + budget + ")</h2>\n" + image_grid(res, true);
  h += "<h2>Crops</h2>\n<p class=\"small\">Regions chosen from the measured errors (each "
       "criterion takes the best window not overlapping the earlier ones). Top row: equal "
       "sample count; bottom row: equal time; below each crop its error map.</p>\n" +
       crops_section(res);
  h += "<h2>Convergence</h2>\n<p>Log-log MSE against samples per pixel and against render time; "
       "the slope is the fitted convergence rate (MSE &prop; N<sup>rate</sup>; Monte Carlo "
       "without stratification gives &minus;1, stratified projected sampling of smooth "
       "unoccluded regions better than &minus;1.5). The dashed horizontal line is the "
       "reference's own estimated MSE: curves that reach it flatten because the reference, not "
       "the image, is then the limit.</p>\n" +
       rates_table(res);
  if (res.plots) {
    h += "<div class=\"grid grid2 plots\">";
    for (const std::string& p : res.convergence_plots) h += img(p, "convergence plot " + p);
    h += "</div>\n";
  } else {
    h += "<p>(plots not drawn: the report ran with --no-plots)</p>\n";
  }
  h += "<h2>The maps</h2>\n<p>For each configuration: the unit square of (s, t) with a jittered "
       "16&times;16 grid of strata; iso-s / iso-t curves of the map over the outline of the "
       "projected region; the strata warped by the map, coloured by stratum. Every stratum stays "
       "a connected cell of equal area, so stratification of (s, t) carries over to the "
       "projected solid angle.</p>\n<div class=\"maps\">";
  for (const MapFigureInfo& m : res.map_figures) {
    h += "<h3>" + html_escape(m.label) + ": &alpha; = " + fmt(m.alpha) +
         ", &beta; = " + fmt(m.beta) + " (F = " + fmt(m.projected_solid_angle, 5) + ")</h3>\n";
    if (res.plots) h += img(m.png, "map figure " + m.name) + "\n";
  }
  h += "</div>\n";
  // The viewer's data: results.json's content; "</" escaped so no string ends the script.
  std::string data = json.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  for (size_t at = data.find("</"); at != std::string::npos; at = data.find("</", at + 3))
    data.replace(at, 2, "<\\/");
  h += "<script type=\"application/json\" id=\"nusselt-data\">" + data + "</script>\n";
  h += "<script>" + std::string(kViewerScript) + "</script>\n</body></html>\n";
  return h;
}

} // namespace nusselt::report
