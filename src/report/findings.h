// Where the method pays and where it does not: the (alpha, beta) set-ups of the scene
// against the cone's exact relative variance there, and one sentence per finding computed
// from the measured numbers (small lights, sharp glossy lobes with MIS, fully shadowed
// pixels). Never tuned: a finding that goes against projected sampling is stated as such.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report/report_data.h"

namespace nusselt::report {

// The best projected entry of a sampler at equal time (null: none).
const Entry* best_projected(const ReportResult& res, rd::SamplerKind sampler);

// Totals, median alpha, the small-cap fraction and the set-ups' mean relative variance of
// one cone sample, from a render::RenderResult::alpha_beta histogram (at bin centres: the
// beta bins are 5 degrees wide, too coarse for the narrow horizon band of small caps); the
// horizon-crossing fraction exactly, from the configuration counts (ellipse + lune and
// lune). Empty counts give zeros.
AlphaBeta summarize_alpha_beta(const std::vector<uint64_t>& counts,
                               const std::vector<uint64_t>& configurations);

// Needs measure()'s regions, baselines and verdicts.
std::vector<Finding> findings(const ReportResult& res);

// The figure's data (plots/cone_variance.png): the cone's relative variance on a fine
// (alpha, beta) grid and each overlay's set-up density; drawn by nusselt_plots.py
// ("variance").
struct Overlay {
  std::string label;
  std::vector<uint64_t> counts;
};
nlohmann::ordered_json variance_figure_data(const std::vector<Overlay>& overlays,
                                            const std::string& title);

} // namespace nusselt::report
