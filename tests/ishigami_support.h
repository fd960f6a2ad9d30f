#pragma once
// The Ishigami function (Ishigami & Homma 1990) on a pick-freeze design, and its exact
// Sobol' indices: f(x) = sin x1 + a sin² x2 + b x3⁴ sin x1, x_i ~ U(−π, π):
//   V1 = ½ (1 + b π⁴/5)²,  V2 = a²/8,  V13 = b² π⁸ (1/18 − 1/50),  V = V1 + V2 + V13,
//   S1 = V1/V, S2 = V2/V, S3 = 0, ST1 = (V1 + V13)/V, ST2 = S2, ST3 = V13/V.

#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "pick_freeze.h"
#include "random_stream.h"

namespace isbs::test {

inline constexpr double ishigami_a = 7.0;
inline constexpr double ishigami_b = 0.1;

inline double ishigami(const std::array<double, 3>& x) {
    return std::sin(x[0]) + ishigami_a * std::sin(x[1]) * std::sin(x[1]) +
           ishigami_b * std::pow(x[2], 4) * std::sin(x[0]);
}

struct IshigamiIndices {
    std::array<double, 3> first, total;
};

inline IshigamiIndices ishigami_exact() {
    const double pi = std::numbers::pi;
    const double v1 = 0.5 * std::pow(1.0 + ishigami_b * std::pow(pi, 4) / 5.0, 2);
    const double v2 = ishigami_a * ishigami_a / 8.0;
    const double v13 = ishigami_b * ishigami_b * std::pow(pi, 8) * (1.0 / 18.0 - 1.0 / 50.0);
    const double v = v1 + v2 + v13;
    return {{v1 / v, v2 / v, 0.0}, {(v1 + v13) / v, v2 / v, v13 / v}};
}

/// The N (3 + 2) pick-freeze inputs (row-major, 3 per evaluation) and outputs of a
/// random design: base row k is 6 uniforms of the stream (seed, "test:ishigami", k).
struct IshigamiSample {
    std::vector<double> inputs;
    std::vector<double> outputs;
};

inline IshigamiSample ishigami_sample(long base_rows, std::uint64_t seed) {
    const auto n = static_cast<std::size_t>(base_rows);
    IshigamiSample sample{std::vector<double>(n * 5 * 3), std::vector<double>(n * 5)};
    std::array<double, 6> design_point{};
    std::array<double, 3> x{};
    for (std::size_t e = 0; e < n * 5; ++e) {
        const PickFreezeCell cell = pick_freeze_cell(static_cast<long>(e), base_rows);
        RandomStream stream(seed, stream_id("test:ishigami"), static_cast<std::uint64_t>(cell.row));
        for (double& u : design_point) u = std::numbers::pi * (2.0 * stream.uniform() - 1.0);
        pick_freeze_point(design_point, cell.block, x);
        for (std::size_t i = 0; i < 3; ++i) sample.inputs[3 * e + i] = x[i];
        sample.outputs[e] = ishigami(x);
    }
    return sample;
}

}  // namespace isbs::test
