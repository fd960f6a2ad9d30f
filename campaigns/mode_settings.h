#pragma once
// The settings of a campaign's estimation mode (campaigns/README.md "Modes"): one
// struct per mode, and `ModeSettings` the variant of them, so a mode's keys exist only
// in the campaigns of that mode.

#include <cstddef>
#include <type_traits>
#include <variant>

#include "subset_simulation.h"

namespace isbs {

/// How runs are drawn and estimated: plain Monte Carlo (with a random, Latin-hypercube
/// or Sobol' design), fault strata, importance sampling of faults, a pick-freeze design
/// for Sobol' sensitivity indices, or subset simulation of the fault-free overrun.
/// Enumerator i is alternative i of ModeSettings.
enum class CampaignMode { monte_carlo, stratified, importance, sensitivity, subset };

/// Where a monte-carlo campaign's uniforms come from (sample_design.h): independent
/// streams, or R independent randomisations of a Latin hypercube or a scrambled Sobol'
/// sequence.
enum class SampleDesign { random, lhs, sobol };

/// monte-carlo: the design and its R independent replicates (runs / R runs each).
struct MonteCarloSettings {
    SampleDesign design = SampleDesign::random;
    int replicates = 1;
};

/// stratified: every fault combination up to this order is a stratum.
struct StratifiedSettings {
    int max_order = 2;
};

/// importance: fault i is drawn at q_i = max(p_i, min(bias p_i, cap)) and its run
/// weighted by p_i/q_i when present, (1 − p_i)/(1 − q_i) when absent.
struct ImportanceSettings {
    double bias = 1000;
    double cap = 0.5;
};

/// sensitivity: N base rows, runs = N (d + 2) for d uncertain draws, and the bootstrap
/// resamples of the indices' intervals.
struct SensitivitySettings {
    long base_samples = 0;
    long bootstrap_resamples = 1000;
};

/// subset: SubsetSettings, N, p0, max_levels and w of P(stop distance > runway, no fault).
using ModeSettings =
    std::variant<MonteCarloSettings, StratifiedSettings, ImportanceSettings, SensitivitySettings, SubsetSettings>;

/// `Settings` is the alternative of `mode`.
template <CampaignMode mode, class Settings>
inline constexpr bool settings_of_mode =
    std::is_same_v<std::variant_alternative_t<static_cast<std::size_t>(mode), ModeSettings>, Settings>;
static_assert(settings_of_mode<CampaignMode::monte_carlo, MonteCarloSettings> &&
              settings_of_mode<CampaignMode::stratified, StratifiedSettings> &&
              settings_of_mode<CampaignMode::importance, ImportanceSettings> &&
              settings_of_mode<CampaignMode::sensitivity, SensitivitySettings> &&
              settings_of_mode<CampaignMode::subset, SubsetSettings> &&
              std::variant_size_v<ModeSettings> == 5);

/// The mode of `settings`.
inline CampaignMode mode_of(const ModeSettings& settings) { return static_cast<CampaignMode>(settings.index()); }

}  // namespace isbs
