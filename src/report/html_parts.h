// Pieces of index.html (html.cpp assembles the page; html_tables.cpp the tables).
#pragma once
#include <string>

#include "report/report_data.h"

namespace nusselt::report {

std::string html_escape(const std::string& s);
std::string fmt(double v, int digits = 4); // %.*g, "n/a" when not finite
std::string fixed(double v, int decimals);
std::string img(const std::string& src, const std::string& alt, const std::string& cls = "",
                const std::string& extra = "");
// The page's CSS and its check hooks (failed loads, script errors; the browser test).
std::string page_style();
std::string page_check_script();
// "radial / irradiance / sobol"
std::string entry_label(const Entry& e);

// Primary tables (pixel centres): mode "equal_spp" | "equal_time".
std::string results_table(const ReportResult& res, bool equal_time);
std::string verdict_section(const ReportResult& res);
// Which cone entry is every ratio's baseline, and why (one sentence).
std::string baseline_sentence(const ReportResult& res);
std::string same_selection_table(const ReportResult& res);
// The cone's exact relative variance over (alpha, beta) with the scene's set-ups, and the
// finding where projected sampling pays; prefix: the path of the scene's folder ("" or
// "name/").
std::string pays_section(const ReportResult& res, const std::string& prefix);
// The computed sentences on small lights, glossy lobes with MIS and shadowed pixels.
std::string does_not_section(const ReportResult& res);
// Where the gain is: per-region errors, configurations, cost per sample.
std::string regions_section(const ReportResult& res);
// The filter-jittered comparison at the largest spp.
std::string antialiased_table(const ReportResult& res);
std::string image_grid(const ReportResult& res, bool equal_time);
std::string crops_section(const ReportResult& res);
std::string rates_table(const ReportResult& res);

} // namespace nusselt::report
