#include "report/html.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace nusselt::report {
namespace {

const Json& get(const Json& j, const std::string& key) {
  static const Json null;
  const Json* p = j.find(key);
  return p ? *p : null;
}
double num(const Json& j, const std::string& key) {
  return get(j, key).number();
}
std::string str(const Json& j, const std::string& key) {
  return get(j, key).string();
}

std::string fmt(double v, int digits = 4) {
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

// A ratio cell: green when better than cone, red when worse.
std::string ratio_cell(double v, bool higher_is_better, const std::string& key) {
  const bool better = higher_is_better ? v > 1.0001 : v < 0.9999;
  const bool worse = higher_is_better ? v < 0.9999 : v > 1.0001;
  return "<td class=\"num " +
         std::string(better  ? "good"
                     : worse ? "bad"
                             : "") +
         "\" data-key=\"" + key + "\">" + fmt(v, 3) + "&times;</td>";
}

std::string img(const std::string& src, const std::string& alt, const std::string& cls = "",
                const std::string& extra = "") {
  return "<img src=\"" + html_escape(src) + "\" alt=\"" + html_escape(alt) + "\"" +
         (cls.empty() ? "" : " class=\"" + cls + "\"") + (extra.empty() ? "" : " " + extra) + ">";
}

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
      if (r.strategy === sel.s.value && r.sampler === sel.m.value) return r;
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
    label.textContent = r.strategy + ' / ' + r.sampler + ', ' + x.spp + ' spp';
    info.textContent = r.strategy + ' / ' + r.sampler + ': ' + x.spp + ' spp, ' +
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

std::string results_table(const Json& res, const char* mode) {
  std::string h =
      "<table class=\"results\" data-mode=\"" + std::string(mode) +
      "\"><tr>"
      "<th>strategy</th><th>sampler</th><th>spp</th><th>CPU (s)</th><th>wall (s)</th><th>RMSE</th>"
      "<th>relMSE</th><th>efficiency<br>1/(MSE&middot;s)</th><th>RMSE<br>vs cone</th>"
      "<th>efficiency<br>vs cone</th></tr>\n";
  const Json& rs = get(res, "results");
  for (size_t i = 0; i < rs.size(); ++i) {
    const Json& r = rs.at(i);
    const Json& x = get(r, mode);
    const std::string key = str(r, "key");
    h += "<tr data-key=\"" + key + "\"><td>" + str(r, "strategy") + "</td><td>" +
         str(r, "sampler") + "</td><td class=\"num\">" + fmt(num(x, "spp"), 10) +
         "</td><td class=\"num\">" + fixed(num(x, "cpu_seconds"), 3) + "</td><td class=\"num\">" +
         fixed(num(x, "wall_seconds"), 3) + "</td><td class=\"num\">" + fmt(num(x, "rmse")) +
         "</td><td class=\"num\">" + fmt(num(x, "relmse")) + "</td><td class=\"num\">" +
         fmt(num(x, "efficiency")) + "</td>" +
         ratio_cell(num(x, "rmse_vs_cone"), false, "rmse_vs_cone") +
         ratio_cell(num(x, "efficiency_vs_cone"), true, "efficiency_vs_cone") + "</tr>\n";
  }
  return h + "</table>\n";
}

std::string image_grid(const Json& res, const char* mode) {
  std::string h = "<div class=\"grid grid3\">\n";
  const Json& rs = get(res, "results");
  for (size_t i = 0; i < rs.size(); ++i) {
    const Json& r = rs.at(i);
    const Json& x = get(r, mode);
    const std::string name = str(r, "strategy") + " / " + str(r, "sampler");
    h += "<figure>" + img(str(x, "png"), name, "px") +
         img(str(x, "error_png"), name + " error", "px") + "<figcaption><b>" + name +
         "</b>: " + fmt(num(x, "spp"), 10) + " spp, " + fixed(num(x, "seconds"), 3) + " s " +
         str(res, "timing") + ", RMSE " + fmt(num(x, "rmse")) + ", relMSE " +
         fmt(num(x, "relmse")) + " &middot; <a href=\"" + str(x, "exr") +
         "\">EXR</a></figcaption></figure>\n";
  }
  return h + "</div>\n";
}

std::string crops_section(const Json& res) {
  std::string h;
  const Json& crops = get(res, "crops");
  const Json& rs = get(res, "results");
  for (size_t k = 0; k < crops.size(); ++k) {
    const Json& c = crops.at(k);
    const std::string name = str(c, "name");
    h += "<h3>" + html_escape(name) + ": " + html_escape(str(c, "label")) +
         "</h3>\n<p class=\"small\">"
         "Pixels x " +
         fmt(num(c, "x"), 6) + "&ndash;" + fmt(num(c, "x") + num(c, "w"), 6) + ", y " +
         fmt(num(c, "y"), 6) + "&ndash;" + fmt(num(c, "y") + num(c, "h"), 6) +
         "; chosen by: " + html_escape(str(c, "criterion")) +
         "; the reference's own estimated MSE here: " + fmt(num(c, "reference_estimated_mse"), 3) +
         ".</p>\n";
    h += "<table class=\"crops\"><tr><td>" +
         img(str(c, "reference_png"), name + " reference", "px") + "<br>reference</td>";
    for (const char* mode : {"equal_spp", "equal_time"}) {
      for (size_t i = 0; i < rs.size(); ++i) {
        const Json& r = rs.at(i);
        const Json& x = get(get(get(r, mode), "crops"), name);
        h += "<td>" + img(str(x, "png"), name + " " + str(r, "key"), "px") + "<br>" +
             img(str(x, "error_png"), name + " error " + str(r, "key"), "px") + "<br>" +
             str(r, "strategy") + "/" + str(r, "sampler") + "<br>" +
             (std::string(mode) == "equal_spp" ? "equal spp" : "equal time") + ", RMSE " +
             fmt(num(x, "rmse"), 3) + "</td>";
      }
      h += mode == std::string("equal_spp") ? "</tr><tr><td></td>" : "";
    }
    h += "</tr></table>\n";
  }
  return h;
}

std::string rates_table(const Json& res) {
  const Json& crops = get(res, "crops");
  std::string h = "<table class=\"results\"><tr><th>strategy</th><th>sampler</th>"
                  "<th>MSE vs spp<br>(whole image)</th><th>MSE vs time<br>(whole image)</th>";
  for (size_t k = 0; k < crops.size(); ++k)
    h += "<th>MSE vs spp<br>crop " + html_escape(str(crops.at(k), "name")) + "</th>";
  h += "</tr>\n";
  const Json& rs = get(res, "results");
  auto rate = [](const Json& f) {
    const Json* r = f.find("rate");
    return r ? "N<sup>" + fixed(r->number(), 2) + "</sup>" : std::string("n/a");
  };
  for (size_t i = 0; i < rs.size(); ++i) {
    const Json& r = rs.at(i);
    h += "<tr><td>" + str(r, "strategy") + "</td><td>" + str(r, "sampler") +
         "</td><td class=\"num\">" + rate(get(r, "mse_vs_spp_fit")) + "</td><td class=\"num\">" +
         rate(get(r, "mse_vs_time_fit")) + "</td>";
    for (size_t k = 0; k < crops.size(); ++k)
      h += "<td class=\"num\">" +
           rate(get(get(r, "crop_mse_vs_spp_fit"), str(crops.at(k), "name"))) + "</td>";
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

} // namespace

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

std::string build_html(const Json& res) {
  const Json& ref = get(res, "reference");
  const int W = int(num(res, "width"));
  const int max_spp = int(num(res, "max_spp"));
  const bool plots = get(res, "plots").boolean();
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
       "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
       "<title>Nusselt report: projected-solid-angle sampling of spherical lights</title>\n"
       "<link rel=\"icon\" href=\"data:,\">\n<style>" +
       std::string(kStyle) + "</style>\n<script>" + kCheckScript + "</script>\n</head><body>\n";
  h += "<div id=\"nusselt-check\" hidden data-status=\"pending\"></div>\n";
  h += "<h1>Sampling spherical lights by projected solid angle</h1>\n"
       "<p>Cone sampling (uniform in solid angle) against the parallel and radial maps of "
       "Ure&ntilde;a &amp; Georgiev (EGSR 2018), which sample the light's projected solid angle, "
       "each with "
       "independent, stratified and Sobol&ndash;Owen samples. Errors are measured against the "
       "reference below.</p>\n";
  h += "<table class=\"meta\">"
       "<tr><td>scene</td><td>" +
       html_escape(str(res, "scene")) + " (" + html_escape(str(res, "integrator")) +
       " integrator)</td></tr>"
       "<tr><td>resolution</td><td>" +
       fmt(num(res, "width"), 10) + " &times; " + fmt(num(res, "height"), 10) +
       "</td></tr>"
       "<tr><td>reference</td><td>" +
       str(ref, "strategy") + " / " + str(ref, "sampler") + ", " + fmt(num(ref, "spp"), 10) +
       " spp, " + fixed(num(ref, "seconds"), 2) + " s " + str(res, "timing") + " (" +
       fixed(num(ref, "wall_seconds"), 2) + " s wall); its own estimated MSE " +
       fmt(num(ref, "estimated_mse"), 3) + " (" + html_escape(str(ref, "estimated_mse_method")) +
       ") = " + fmt(100 * num(ref, "mse_fraction_of_smallest"), 3) +
       "% of the smallest compared MSE &middot; <a href=\"" + str(ref, "exr") +
       "\">reference.exr</a></td></tr>"
       "<tr><td>equal spp</td><td>" +
       fmt(max_spp, 10) + " spp (convergence: spp list ";
  const Json& list = get(res, "spp_list");
  for (size_t i = 0; i < list.size(); ++i) h += (i ? ", " : "") + fmt(list.at(i).number(), 10);
  h += ")</td></tr><tr><td>equal time</td><td>" + fixed(num(res, "time_budget_seconds"), 3) +
       " s " + str(res, "timing") + " per image (" + html_escape(str(res, "time_budget_source")) +
       ")</td></tr>"
       "<tr><td>threads</td><td>" +
       (num(res, "threads") > 0 ? fmt(num(res, "threads"), 10) : std::string("all")) + " (" +
       fmt(num(res, "hardware_threads"), 10) +
       " hardware threads)</td></tr>"
       "<tr><td>report time</td><td>" +
       fixed(num(res, "total_seconds"), 1) +
       " s</td></tr>"
       "<tr><td>generated by</td><td>" +
       html_escape(str(res, "generator")) + ": <code>" + html_escape(str(res, "command")) +
       "</code></td></tr>"
       "<tr><td>data</td><td><a href=\"results.json\">results.json</a> (every number on this page) "
       "&middot; "
       "<a href=\"data/\">data/</a> (plot inputs and "
       "<code>nusselt_plots.py</code>)</td></tr></table>\n";

  h += "<h2>Results at equal sample count (" + fmt(max_spp, 10) + " spp)</h2>\n" +
       results_table(res, "equal_spp");
  h += "<h2>Results at equal time (" + fixed(num(res, "time_budget_seconds"), 3) + " s " +
       str(res, "timing") + ")</h2>\n" + results_table(res, "equal_time");
  const Json& defs = get(res, "definitions");
  h += "<p class=\"small\">MSE: " + html_escape(str(defs, "mse")) +
       ". relMSE: " + html_escape(str(defs, "relmse")) +
       ". Seconds: " + html_escape(str(defs, "seconds")) +
       ". Efficiency: " + html_escape(str(defs, "efficiency")) +
       ". Ratios: " + html_escape(str(defs, "rmse_vs_cone")) + "; " +
       html_escape(str(defs, "efficiency_vs_cone")) + ".</p>\n";

  // Viewer.
  h += "<h2>Compare with the reference</h2>\n<div class=\"controls\">"
       "<select id=\"v-strategy\"><option>cone</option><option>parallel</option><option "
       "selected>radial</option></select>"
       "<select id=\"v-sampler\"><option>independent</option><option "
       "selected>stratified</option><option>sobol</option></select>"
       "<select id=\"v-mode\">";
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string v = fmt(list.at(i).number(), 10);
    h += "<option value=\"" + v + "\"" + (int(list.at(i).number()) == max_spp ? " selected" : "") +
         ">" + v + " spp</option>";
  }
  h += "<option value=\"time\">equal time</option></select>"
       "<button id=\"v-toggle\" type=\"button\">toggle image / reference (t)</button>"
       "slider: <input id=\"v-slider\" type=\"range\" min=\"0\" max=\"100\" value=\"50\"></div>\n"
       "<p id=\"v-info\" class=\"small\"></p>\n<div class=\"viewer\">"
       "<div class=\"compare\" style=\"width:" +
       std::to_string(std::max(2 * W, 480)) + "px;max-width:100%\">" +
       img(str(ref, "png"), "reference", "px") +
       img(str(ref, "png"), "compared image", "px top", "id=\"v-top\"") +
       "<span class=\"label\" style=\"left:4px\" id=\"v-label\"></span>"
       "<span class=\"label\" style=\"right:4px\">reference</span></div>"
       "<figure style=\"width:" +
       std::to_string(std::max(2 * W, 480)) + "px;max-width:100%\">" +
       img(str(get(get(res, "results").at(0), "equal_spp"), "error_png"), "error map", "px",
           "id=\"v-error\" style=\"width:100%\"") +
       "<figcaption>relative squared error" +
       (plots ? "<br>" + img("errors/legend.png", "error legend", "legend") : "") +
       "</figcaption></figure></div>\n"
       "<p class=\"small\">Left of the slider: the chosen image; right: the reference. Images are "
       "shown with an sRGB transfer and clamped to [0, 1]; linear EXRs are linked.</p>\n";

  h += "<h2>All images at equal sample count (" + fmt(max_spp, 10) + " spp)</h2>\n";
  h += "<p>Each image with its per-pixel relative squared error. " +
       (plots ? img("errors/legend.png", "error legend", "legend") : std::string()) + "</p>\n" +
       image_grid(res, "equal_spp");
  h += "<h2>All images at equal time (" + fixed(num(res, "time_budget_seconds"), 3) + " s " +
       str(res, "timing") + ")</h2>\n" + image_grid(res, "equal_time");

  h += "<h2>Crops</h2>\n<p class=\"small\">Regions chosen from the measured errors (each criterion "
       "takes the "
       "best window not overlapping the earlier ones). Top row: equal sample count; bottom row: "
       "equal time; "
       "below each crop its error map.</p>\n" +
       crops_section(res);

  h += "<h2>Convergence</h2>\n<p>Log-log MSE against samples per pixel and against render time; "
       "the slope "
       "is the fitted convergence rate (MSE &prop; N<sup>rate</sup>; Monte Carlo without "
       "stratification gives "
       "&minus;1, stratified projected sampling of smooth unoccluded regions better than "
       "&minus;1.5). The dashed horizontal line is the reference's own estimated MSE: curves "
       "that reach it flatten because the reference, not the image, is then the limit.</p>\n";
  h += rates_table(res);
  if (plots) {
    h += "<div class=\"grid grid2 plots\">";
    const Json& pl = get(res, "convergence_plots");
    for (size_t i = 0; i < pl.size(); ++i)
      h += img(pl.at(i).string(), "convergence plot " + pl.at(i).string());
    h += "</div>\n";
  } else {
    h += "<p>(plots not drawn: the report ran with --no-plots)</p>\n";
  }

  h += "<h2>The maps</h2>\n<p>For each configuration: the unit square of (s, t) with a jittered "
       "16&times;16 grid of strata; iso-s / iso-t curves of the map over the outline of the "
       "projected region; "
       "the strata warped by the map, coloured by stratum. Every stratum stays a connected cell of "
       "equal area, "
       "so stratification of (s, t) carries over to the projected solid angle.</p>\n<div "
       "class=\"maps\">";
  const Json& maps = get(res, "map_figures");
  for (size_t i = 0; i < maps.size(); ++i) {
    const Json& m = maps.at(i);
    h += "<h3>" + html_escape(str(m, "label")) + ": &alpha; = " + fmt(num(m, "alpha")) +
         ", &beta; = " + fmt(num(m, "beta")) + " (F = " + fmt(num(m, "projected_solid_angle"), 5) +
         ")</h3>\n";
    if (plots) h += img(str(m, "png"), "map figure " + str(m, "name")) + "\n";
  }
  h += "</div>\n";

  // All data for the viewer (the same content as results.json).
  h += "<script type=\"application/json\" id=\"nusselt-data\">" + res.dump() + "</script>\n";
  h += "<script>" + std::string(kViewerScript) + "</script>\n</body></html>\n";
  return h;
}

} // namespace nusselt::report
