#include "sensitivity_analysis.h"

#include <cmath>

#include "sample_design.h"

namespace isbs {

namespace {

double output_value(const Row& row, const std::string& output) {
    if (output == "stop_distance_m") return row.stop_distance_m;
    if (output == "brake_pressure_median_pa") return row.brake_pressure_median_pa;
    return row.overrun ? 1.0 : 0.0;
}

/// Σ (y − ȳ)² / (N − 1) over the first N values (block A).
double block_variance(const std::vector<double>& y, long n) {
    double mean = 0;
    for (long k = 0; k < n; ++k) mean += y[static_cast<std::size_t>(k)];
    mean /= static_cast<double>(n);
    double sum = 0;
    for (long k = 0; k < n; ++k) sum += (y[static_cast<std::size_t>(k)] - mean) * (y[static_cast<std::size_t>(k)] - mean);
    return sum / static_cast<double>(n - 1);
}

}  // namespace

std::vector<OutputSensitivity> sensitivity_analysis(const Campaign& campaign, const Rows& rows, long runs_done) {
    const std::size_t inputs = uncertain_draw_labels(campaign).size();
    const SensitivitySettings& design = campaign.settings<SensitivitySettings>();
    const long n = design.base_samples;
    std::vector<OutputSensitivity> result;
    for (const std::string& output : sensitivity_output_names()) {
        OutputSensitivity s{output, {}, 0, ""};
        if (runs_done < campaign.runs || static_cast<long>(rows.size()) != campaign.runs) {
            s.undefined = "the pick-freeze design is unfinished (" + std::to_string(rows.size()) + " of " +
                          std::to_string(campaign.runs) + " runs)";
            result.push_back(s);
            continue;
        }
        std::vector<double> y;
        y.reserve(rows.size());
        long missing = 0;
        for (const Row& row : rows) {
            y.push_back(output_value(row, output));
            missing += std::isnan(y.back()) ? 1 : 0;
        }
        if (missing > 0) {
            s.undefined = std::to_string(missing) + " run(s) have no value (anti-skid never ran)";
            result.push_back(s);
            continue;
        }
        s.variance = block_variance(y, n);
        if (!(s.variance > 0)) {
            s.undefined = "constant over the base rows: no variance to apportion";
            result.push_back(s);
            continue;
        }
        s.indices = sobol_indices_with_bootstrap(
            y, inputs, {design.bootstrap_resamples, campaign.confidence, campaign.seed});
        result.push_back(s);
    }
    return result;
}

}  // namespace isbs
