#pragma once
// What the coverage experiments of the statistics tests share: the nominal level,
// the number of experiments, the Monte Carlo allowance on an observed coverage,
// and a deterministic generator (no std:: distributions).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace isbs::test {

constexpr double kNominal = 0.95;
constexpr int kExperiments = 2000;
/// Three standard deviations of an observed coverage at kNominal over kExperiments.
inline const double kAllowance = 3.0 * std::sqrt(kNominal * (1.0 - kNominal) / kExperiments);

/// splitmix64 (Steele, Lea, Flood 2014) and uniforms on [0, 1) from its top 53 bits.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    bool bernoulli(double p) { return uniform() < p; }
    long binomial(long n, double p) {
        long k = 0;
        for (long i = 0; i < n; ++i) k += bernoulli(p) ? 1 : 0;
        return k;
    }
    /// Box–Muller, the cosine branch only.
    double normal() {
        const double u = 1.0 - uniform();  // (0, 1]
        return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * uniform());
    }
    std::vector<double> sorted_uniforms(std::size_t n) {
        std::vector<double> sample(n);
        for (double& x : sample) x = uniform();
        std::sort(sample.begin(), sample.end());
        return sample;
    }

private:
    std::uint64_t state_;
};

}  // namespace isbs::test
