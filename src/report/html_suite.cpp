// The suite's index.html: the summary (scene x sampler) and a section per scene with its
// tables; each scene's full page (viewer, images, crops, plots) is in its folder.
#include "report/html_parts.h"
#include "report/phases.h"

namespace nusselt::report {

std::string build_suite_html(const std::vector<SuiteMember>& scenes,
                             const nlohmann::ordered_json& json, bool plots) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
                  "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
                  "<title>Nusselt report: a suite of scenes</title>\n<link rel=\"icon\" "
                  "href=\"data:,\">\n<style>" +
                  page_style() + "</style>\n<script>" + page_check_script() +
                  "</script>\n</head><body>\n"
                  "<div id=\"nusselt-check\" hidden data-status=\"pending\"></div>\n"
                  "<h1>Projected-solid-angle sampling on a suite of scenes</h1>\n"
                  "<p>Each scene's report is in its own folder (linked below, with the viewer, "
                  "images, crops and plots); this page has the summary and every scene's "
                  "tables. What is measured: light transport only (every camera ray through its "
                  "pixel centre), RMSE against each scene's reference at equal render time "
                  "(CPU seconds). <a href=\"results.json\">results.json</a> holds every number "
                  "on this page.</p>\n";
  h += "<h2>Summary: best projected against best cone at equal time</h2>\n<table "
       "class=\"results\" data-mode=\"suite\"><tr><th>scene</th><th>sampler</th><th>best "
       "projected</th><th>RMSE</th><th>best cone</th><th>RMSE</th><th>ratio</th></tr>\n";
  for (const auto& row : json["summary"]) {
    const double ratio = row["rmse_ratio"].get<double>();
    h += "<tr><td>" + html_escape(row["scene"].get<std::string>()) + "</td><td>" +
         row["sampler"].get<std::string>() + "</td><td>" +
         row["best_projected"].get<std::string>() + "</td><td class=\"num\">" +
         fmt(row["best_projected_rmse"].get<double>()) + "</td><td>" +
         row["best_cone"].get<std::string>() + "</td><td class=\"num\">" +
         fmt(row["best_cone_rmse"].get<double>()) + "</td><td class=\"num " +
         (ratio < 0.9999   ? "good"
          : ratio > 1.0001 ? "bad"
                           : "") +
         "\" data-key=\"suite_ratio\">" + fmt(ratio, 3) + "&times;</td></tr>\n";
  }
  h += "</table>\n";
  h += "<h2>Where the method pays: every scene's set-ups</h2>\n<p>The relative variance of one "
       "cone sample's estimate of an unoccluded diffuse point's irradiance over the cap's "
       "angular radius &alpha; and elevation &beta; (computed, not rendered; projected "
       "sampling's is 0), with each scene's (shading point, light) set-ups as contours.</p>\n";
  if (plots)
    h += "<figure>" +
         img("plots/cone_variance.png", "cone relative variance with every scene's set-ups", "",
             "style=\"max-width:720px;width:100%\"") +
         "</figure>\n";
  for (const SuiteMember& m : scenes) {
    const ReportResult& res = m.report->result;
    h += "<h2 id=\"scene-" + m.name + "\">Scene " + html_escape(m.name) + "</h2>\n<p>" +
         html_escape(res.scene) + ", " + std::to_string(res.width) + " &times; " +
         std::to_string(res.height) + ", " + std::to_string(res.max_spp) +
         " spp at equal sample count, equal time " + fixed(res.time_budget, 3) +
         " s per image, reference " + std::to_string(res.reference.spp) +
         " spp (its estimated MSE " +
         fmt(100 * (res.reference.smallest_compared_mse > 0
                        ? res.reference.estimated_mse / res.reference.smallest_compared_mse
                        : 0),
             3) +
         "% of the smallest compared MSE); report time " + fixed(res.total_seconds, 1) +
         " s &middot; <a href=\"" + m.folder + "/index.html\">full page</a></p>\n" +
         baseline_sentence(res) + "\n<h3>Results at equal time</h3>\n" + results_table(res, true) +
         "<h3>Best projected against best cone</h3>\n" + verdict_section(res) +
         "<h3>Each projected entry against cone with the same "
         "selection</h3>\n" +
         same_selection_table(res) + "<h3>Where the method pays</h3>\n" +
         pays_section(res, m.folder + "/") + "<h3>Where it does not</h3>\n" + does_not_section(res);
  }
  h += "</body></html>\n";
  return h;
}

} // namespace nusselt::report
