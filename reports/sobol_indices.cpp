#include "sobol_indices.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "quantiles.h"
#include "random_stream.h"

namespace isbs {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// Block b of the outputs, read through the selected base rows.
struct Block {
    std::span<const double> outputs;
    std::span<const long> rows;
    std::size_t offset;
    double operator[](std::size_t j) const { return outputs[offset + static_cast<std::size_t>(rows[j])]; }
};

double mean_of(const Block& y) {
    double sum = 0.0;
    for (std::size_t j = 0; j < y.rows.size(); ++j) sum += y[j];
    return sum / static_cast<double>(y.rows.size());
}

/// Pearson correlation in two passes (means, then centred sums); NaN for a constant block.
double correlation(const Block& x, const Block& y) {
    const double mean_x = mean_of(x);
    const double mean_y = mean_of(y);
    double xy = 0.0, xx = 0.0, yy = 0.0;
    for (std::size_t j = 0; j < x.rows.size(); ++j) {
        const double dx = x[j] - mean_x;
        const double dy = y[j] - mean_y;
        xy += dx * dy;
        xx += dx * dx;
        yy += dy * dy;
    }
    return xx > 0.0 && yy > 0.0 ? xy / std::sqrt(xx * yy) : nan;
}

/// Σ (yA − mean yA)² / (N − 1).
double variance_of(const Block& y) {
    const double mean = mean_of(y);
    double sum = 0.0;
    for (std::size_t j = 0; j < y.rows.size(); ++j) sum += (y[j] - mean) * (y[j] - mean);
    return sum / static_cast<double>(y.rows.size() - 1);
}

/// The indices from the base rows `rows` (a resample, or 0..N−1).
void indices_of_rows(std::span<const double> outputs, std::size_t base_rows, std::size_t inputs,
                     std::span<const long> rows, SobolIndices& out) {
    const Block y_a{outputs, rows, 0};
    const Block y_b{outputs, rows, base_rows};
    const double variance = variance_of(y_a);
    const double n = static_cast<double>(rows.size());
    for (std::size_t i = 0; i < inputs; ++i) {
        const Block y_e{outputs, rows, (2 + i) * base_rows};
        out.first[i] = correlation(y_b, y_e);
        double squares = 0.0;
        for (std::size_t j = 0; j < rows.size(); ++j) squares += (y_a[j] - y_e[j]) * (y_a[j] - y_e[j]);
        out.total[i] = variance > 0.0 ? squares / (2.0 * n - 1.0) / variance : nan;
    }
}

std::size_t checked_base_rows(std::span<const double> outputs, std::size_t inputs) {
    const std::size_t blocks = inputs + 2;
    if (inputs == 0 || outputs.size() % blocks != 0 || outputs.size() / blocks < 2)
        throw std::invalid_argument("Sobol' indices of " + std::to_string(inputs) + " inputs need N (d + 2) outputs with N >= 2, not " +
                                    std::to_string(outputs.size()));
    return outputs.size() / blocks;
}

/// [q_(α/2), q_(1−α/2)] of the replicates; (−∞, +∞) when one is undefined.
Interval percentile_interval(std::vector<double>& replicates, double confidence) {
    if (std::any_of(replicates.begin(), replicates.end(), [](double r) { return std::isnan(r); }))
        return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    std::sort(replicates.begin(), replicates.end());
    const double alpha = 1.0 - confidence;
    return {exact_quantile(replicates, alpha / 2.0), exact_quantile(replicates, 1.0 - alpha / 2.0)};
}

}  // namespace

SobolIndices sobol_indices(std::span<const double> outputs, std::size_t inputs) {
    const std::size_t base_rows = checked_base_rows(outputs, inputs);
    std::vector<long> rows(base_rows);
    std::iota(rows.begin(), rows.end(), 0L);
    SobolIndices indices{std::vector<double>(inputs), std::vector<double>(inputs)};
    indices_of_rows(outputs, base_rows, inputs, rows, indices);
    return indices;
}

std::vector<SobolIndexEstimate> sobol_indices_with_bootstrap(std::span<const double> outputs, std::size_t inputs,
                                                             const BootstrapSettings& settings) {
    const SobolIndices point = sobol_indices(outputs, inputs);
    if (settings.resamples < 1 || !(settings.confidence > 0.0 && settings.confidence < 1.0))
        throw std::invalid_argument("a bootstrap needs resamples >= 1 and a confidence in (0, 1)");
    const std::size_t base_rows = outputs.size() / (inputs + 2);
    const auto resamples = static_cast<std::size_t>(settings.resamples);
    std::vector<double> first(resamples * inputs), total(resamples * inputs);  // replicate b of input i at i · B + b
    std::vector<long> rows(base_rows);
    SobolIndices replicate{std::vector<double>(inputs), std::vector<double>(inputs)};
    for (std::size_t b = 0; b < resamples; ++b) {
        RandomStream draws(settings.seed, stream_id("sobol:bootstrap"), b);
        for (long& row : rows)
            row = std::min(static_cast<long>(draws.uniform() * static_cast<double>(base_rows)), static_cast<long>(base_rows) - 1);
        indices_of_rows(outputs, base_rows, inputs, rows, replicate);
        for (std::size_t i = 0; i < inputs; ++i) {
            first[i * resamples + b] = replicate.first[i];
            total[i * resamples + b] = replicate.total[i];
        }
    }
    std::vector<SobolIndexEstimate> estimates(inputs);
    std::vector<double> replicates(resamples);
    for (std::size_t i = 0; i < inputs; ++i) {
        const auto of_input = [&](const std::vector<double>& all) {
            std::copy_n(all.begin() + static_cast<std::ptrdiff_t>(i * resamples), resamples, replicates.begin());
            return percentile_interval(replicates, settings.confidence);
        };
        estimates[i] = {point.first[i], of_input(first), point.total[i], of_input(total)};
    }
    return estimates;
}

}  // namespace isbs
