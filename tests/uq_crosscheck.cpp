// Writes what tests/openturns_crosscheck.py compares with OpenTURNS, as JSON on stdout:
// an Ishigami pick-freeze sample (N = 2000, inputs and outputs in the block layout)
// with isbs' Martinez first-order and Jansen total indices, and subset simulation of
// the linear limit state Σ u_j / √d ≥ 4.753 in d = 5 (N = 1000 per level, p0 = 0.1).

#include <cmath>
#include <cstdio>
#include <span>
#include <vector>

#include "ishigami_support.h"
#include "sobol_indices.h"
#include "subset_estimate.h"
#include "subset_simulation.h"

namespace {

void print_array(const char* name, const std::vector<double>& values) {
    std::printf("\"%s\": [", name);
    for (std::size_t i = 0; i < values.size(); ++i) std::printf("%s%.17g", i ? ", " : "", values[i]);
    std::printf("],\n");
}

}  // namespace

int main() {
    const auto sample = isbs::test::ishigami_sample(2000, 21);
    const auto indices = isbs::sobol_indices(sample.outputs, 3);
    constexpr std::size_t d = 5;
    const auto run = isbs::subset_simulation(
        d, 4.753,
        [](std::span<const double> points, std::span<double> responses) {
            for (std::size_t k = 0; k < responses.size(); ++k) {
                double sum = 0.0;
                for (std::size_t j = 0; j < d; ++j) sum += points[k * d + j];
                responses[k] = sum / std::sqrt(static_cast<double>(d));
            }
        },
        {.samples_per_level = 1000, .seed = 3});
    const auto subset = isbs::subset_estimate(run);
    std::printf("{\n\"base_rows\": 2000,\n");
    print_array("inputs", sample.inputs);
    print_array("outputs", sample.outputs);
    print_array("first", indices.first);
    print_array("total", indices.total);
    std::printf("\"subset\": {\"dimensions\": %zu, \"threshold\": 4.753, \"samples_per_level\": 1000, "
                "\"probability\": %.17g, \"cov\": %.17g, \"evaluations\": %ld}\n}\n",
                d, subset.probability, subset.cov, subset.evaluations);
    return 0;
}
