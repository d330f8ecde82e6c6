// The phases of `nusselt report`, in order, over one ReportResult: render the set, measure
// it, write the files and plots; then results.json and index.html from the same result.
#pragma once
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "report/progress.h"
#include "report/report.h"
#include "report/report_data.h"

namespace nusselt::report {

// Fixes what the options leave open (size, sorted spp list, reference spp, budget source)
// and loads the scene. Throws std::invalid_argument for bad options.
std::shared_ptr<const rd::Scene> plan(const ReportOptions& o, ReportResult& res);

// Renders the references (two independent halves each, for their own error), every entry
// at every spp of the list, at equal time, and (unless disabled) the anti-aliased set.
void render_set(const ReportOptions& o, const rd::Scene& scene, ReportResult& res,
                Progress& progress);

// Errors of every run against its reference, per crop and per region; fits, ratios to
// the cone baseline, cost per sample and the verdict per sampler.
void measure(const ReportOptions& o, ReportResult& res);

// Images, EXRs, crops, error-map and plot inputs, map-figure data, and the plots.
void write_files(const ReportOptions& o, ReportResult& res, const std::filesystem::path& out,
                 Progress& progress);

// results.json's content.
nlohmann::ordered_json to_json(const ReportResult& res);

// index.html, from the result and its JSON (embedded for the viewer).
std::string build_html(const ReportResult& res, const nlohmann::ordered_json& json);

// One scene's whole report into o.output_dir: its result (the working images dropped),
// results.json's content and the path of its index.html.
struct SceneReport {
  ReportResult result;
  nlohmann::ordered_json json;
  std::string index;
};
SceneReport report_scene(const ReportOptions& o);

// The suite's page, from every scene's report (folders relative to the suite's).
struct SuiteMember {
  std::string name, folder;
  const SceneReport* report = nullptr;
};
nlohmann::ordered_json suite_json(const std::vector<SuiteMember>& scenes,
                                  const std::string& command, double total_seconds);
std::string build_suite_html(const std::vector<SuiteMember>& scenes,
                             const nlohmann::ordered_json& json, bool plots);
// Writes a string to a file atomically (common/array_io).
void write_text(const std::string& path, const std::string& text);

} // namespace nusselt::report
