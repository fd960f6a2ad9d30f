#include "campaign_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "allocation.h"
#include "campaign_toml.h"
#include "fault_injector.h"
#include "fault_spec.h"
#include "parameter_table.h"
#include "runway_conditions.h"
#include "sample_design.h"
#include "text.h"
#include "toml_input.h"

namespace isbs {

using namespace campaign_toml;

namespace {

std::string fnv1a_hex(const std::string& bytes) { return hex16(fnv1a(bytes)); }

std::string range_of(double min, double max, std::string_view unit) {
    return "[" + significant_text(min, 6) + ", " + significant_text(max, 6) + "]" +
           (unit.empty() || unit == "-" ? "" : " " + std::string(unit));
}

/// The distribution's values must lie in [min, max] (the parameter's allowed range).
void check_support(const Context& context, const toml::node& node, const std::string& key,
                   const Distribution& distribution, double min, double max, std::string_view unit) {
    const auto [low, high] = distribution_support(distribution);
    if (low >= min && high <= max) return;
    throw InputError(at(context, node, key),
                     describe(distribution) + " reaches outside the allowed range " + range_of(min, max, unit) +
                         (std::isinf(low) || std::isinf(high) ? "; bound it with min and max" : ""));
}

/// Stage 1: the tables and keys a campaign file may have.
void check_shape(const Context& context, const toml::table& root) {
    check_keys(context, root, "", {"campaign", "set", "inputs", "faults", "criteria"});
    const toml::node* campaign = root.get("campaign");
    if (!campaign || !campaign->is_table())
        throw InputError({context.file, 1, "campaign"}, "a campaign file needs a [campaign] table");
    check_keys(context, *campaign->as_table(), "campaign",
               {"name", "scenario", "configurations", "runs", "seed", "runway_length_m", "overrun_margin_m", "mode",
                "max_order", "bias", "importance_cap", "flight_hours", "major_factor", "confidence", "target_half_width",
                "max_wall_time_s", "allocation", "target_upper", "target_per", "target_configurations", "min_runs",
                "max_runs", "design", "replicates", "base_samples", "bootstrap_resamples", "samples_per_level",
                "level_probability", "max_levels", "proposal_half_width"});
    for (const char* table : {"set", "inputs"})
        if (const toml::node* node = root.get(table); node && !node->is_table())
            throw InputError(at(context, *node, table), "expected a table");
    for (const char* array : {"faults", "criteria"})
        if (const toml::node* node = root.get(array); node && !node->is_array_of_tables())
            throw InputError(at(context, *node, array), std::string("expected an array of tables ([[") + array + "]])");
}

const toml::node& required(const Context& context, const toml::table& table, const std::string& prefix,
                           const char* key) {
    if (const toml::node* node = table.get(key)) return *node;
    throw InputError(toml_location(context.file, table, prefix + "." + key),
                     "missing (required)");
}

/// A non-empty array of distinct configuration ids, each among `allowed` when given.
std::vector<Configuration> configuration_ids(const Context& context, const toml::node& node, const std::string& key,
                                             const std::vector<Configuration>* allowed) {
    const toml::array* ids = node.as_array();
    if (!ids || ids->empty())
        throw InputError(at(context, node, key), "expected a non-empty array of configuration ids " +
                                                     (allowed ? std::string("among campaign.configurations")
                                                              : "(" + configuration_list() + ")"));
    std::vector<Configuration> kinds;
    for (const toml::node& id : *ids) {
        const InputLocation where = at(context, id, key);
        try {
            const Configuration kind = require_configuration(text(context, id, key), "");
            if (allowed && std::find(allowed->begin(), allowed->end(), kind) == allowed->end())
                throw InputError(where, "not among campaign.configurations");
            if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end())
                throw InputError(where, "configuration listed twice");
            kinds.push_back(kind);
        } catch (const InputError& error) {
            throw InputError(where, error.message());
        }
    }
    return kinds;
}

void read_campaign_table(const Context& context, const toml::table& t, Campaign& c) {
    c.name = text(context, required(context, t, "campaign", "name"), "campaign.name");
    // It names the output folder out/<name>: a safe folder name, never a path of its own.
    constexpr std::size_t kMaxNameLength = 100;
    const bool safe = std::all_of(c.name.begin(), c.name.end(), [](char ch) {
        return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '-' ||
               ch == '_' || ch == '.';
    });
    if (!safe || c.name.empty() || c.name.size() > kMaxNameLength || c.name == "." || c.name == "..")
        throw InputError(at(context, *t.get("name"), "campaign.name"),
                         "must be non-empty, not '.' or '..', at most " + std::to_string(kMaxNameLength) +
                             " characters, and only letters A-Z a-z, digits 0-9, '-', '_' and '.' (it names the "
                             "output folder out/<name>)");
    if (const toml::node* node = t.get("mode"))
        c.mode_settings = choice<ModeSettings>(context, *node, "campaign.mode", "mode", "modes",
                                               {{"monte-carlo", MonteCarloSettings{}},
                                                {"stratified", StratifiedSettings{}},
                                                {"importance", ImportanceSettings{}},
                                                {"sensitivity", SensitivitySettings{}},
                                                {"subset", SubsetSettings{}}});
    if (const toml::node* node = t.get("allocation"))
        c.allocation = choice<RunAllocation>(context, *node, "campaign.allocation", "allocation", "allocations",
                              {{"equal", RunAllocation::equal}, {"target", RunAllocation::target}});
    if (c.in_mode<SensitivitySettings>()) {
        if (const toml::node* node = t.get("runs"))
            throw InputError(at(context, *node, "campaign.runs"),
                             "not in mode = \"sensitivity\": give base_samples N, the campaign then runs N (d + 2) "
                             "landings for its d uncertain draws");
    } else if (c.allocation == RunAllocation::equal && !c.in_mode<SubsetSettings>()) {
        c.runs = integer(context, required(context, t, "campaign", "runs"), "campaign.runs", 1, 100000000);
    } else if (const toml::node* node = t.get("runs"); node && c.allocation == RunAllocation::target) {
        throw InputError(at(context, *node, "campaign.runs"),
                         "not with allocation = \"target\": the allocation sets each stratum's runs (bound them "
                         "with min_runs and max_runs)");
    }
    c.seed = static_cast<unsigned long long>(
        integer(context, required(context, t, "campaign", "seed"), "campaign.seed", 0, 9007199254740991LL));
    const auto positive = [&](const char* key, double& slot, double min, double max) {
        const std::string full = std::string("campaign.") + key;
        if (const toml::node* node = t.get(key)) {
            slot = number(context, *node, full);
            if (!(slot >= min && slot <= max))
                throw InputError(at(context, *node, full), "value " + significant_text(slot, 6) +
                                                               " out of range: allowed range " + range_of(min, max, ""));
        }
    };
    required(context, t, "campaign", "runway_length_m");
    positive("runway_length_m", c.runway_length_m, 1, 1e5);
    c.overrun_margin_m = 100;
    positive("overrun_margin_m", c.overrun_margin_m, 0, 1e5);
    ImportanceSettings importance;
    positive("bias", importance.bias, 1, 1e9);
    positive("importance_cap", importance.cap, 1e-6, 0.99);
    if (c.in_mode<ImportanceSettings>()) c.mode_settings = importance;
    positive("flight_hours", c.flight_hours, 1e-3, 1e3);
    positive("major_factor", c.major_factor, 1, 100);
    positive("confidence", c.confidence, 0.5, 0.999999);
    if (const toml::node* node = t.get("target_half_width")) {
        double width = 0;
        positive("target_half_width", width, 1e-15, 1);
        (void)node;
        c.target_half_width = width;
    }
    if (t.get("max_wall_time_s")) {
        double seconds = 0;
        positive("max_wall_time_s", seconds, 1e-3, 1e9);
        c.max_wall_time_s = seconds;
    }

    if (const toml::node* node = t.get("max_order")) {
        auto* stratified = std::get_if<StratifiedSettings>(&c.mode_settings);
        if (!stratified) throw InputError(at(context, *node, "campaign.max_order"), "only for mode = \"stratified\"");
        stratified->max_order = static_cast<int>(integer(context, *node, "campaign.max_order", 0, 4));
    }
    for (const char* key : {"bias", "importance_cap"})
        if (const toml::node* node = t.get(key); node && !c.in_mode<ImportanceSettings>())
            throw InputError(at(context, *node, std::string("campaign.") + key), "only for mode = \"importance\"");

    c.configurations = {Configuration::isbs};
    if (const toml::node* node = t.get("configurations"))
        c.configurations = configuration_ids(context, *node, "campaign.configurations", nullptr);
}

/// The keys of mode = "subset" (subset_simulation.h), which only it has; it takes no
/// run count (its cost is adaptive) and no stopping rule.
void read_subset(const Context& context, const toml::table& t, Campaign& c) {
    auto* settings = std::get_if<SubsetSettings>(&c.mode_settings);
    const bool subset = settings != nullptr;
    const auto given = [&](const char* key) -> const toml::node* {
        const toml::node* node = t.get(key);
        if (node && !subset)
            throw InputError(at(context, *node, std::string("campaign.") + key), "only for mode = \"subset\"");
        return node;
    };
    const toml::node* samples = given("samples_per_level");
    const toml::node* level = given("level_probability");
    const toml::node* levels = given("max_levels");
    const toml::node* width = given("proposal_half_width");
    if (!subset) return;
    for (const char* key : {"runs", "target_half_width", "max_wall_time_s"})
        if (const toml::node* node = t.get(key))
            throw InputError(at(context, *node, std::string("campaign.") + key),
                             "not with mode = \"subset\": its cost is adaptive (samples_per_level landings a level, "
                             "until the runway is reached or max_levels)");
    SubsetSettings& s = *settings;
    s.seed = c.seed;
    if (samples) s.samples_per_level = integer(context, *samples, "campaign.samples_per_level", 2, 100000000);
    if (levels) s.max_levels = static_cast<int>(integer(context, *levels, "campaign.max_levels", 1, 1000));
    if (width) {
        s.proposal_half_width = number(context, *width, "campaign.proposal_half_width");
        if (!(s.proposal_half_width > 0 && s.proposal_half_width <= 100))
            throw InputError(at(context, *width, "campaign.proposal_half_width"),
                             "a proposal half-width in standard deviations must lie in (0, 100]");
    }
    if (level) {
        s.level_probability = number(context, *level, "campaign.level_probability");
        if (!(s.level_probability > 0 && s.level_probability < 1))
            throw InputError(at(context, *level, "campaign.level_probability"), "a probability must lie in (0, 1)");
    }
    if (!whole_level_sizes(s.samples_per_level, s.level_probability))
        throw InputError(level     ? at(context, *level, "campaign.level_probability")
                         : samples ? at(context, *samples, "campaign.samples_per_level")
                                   : InputLocation{context.file, 1, "campaign"},
                         "level_probability " + significant_text(s.level_probability, 6) + " with samples_per_level " +
                             std::to_string(s.samples_per_level) +
                             ": level_probability x samples_per_level (the chains) and 1 / level_probability (the "
                             "states of a chain) must be whole numbers");
}

/// The keys of allocation = "target" (stratified mode only), after the mode and configurations.
void read_allocation(const Context& context, const toml::table& t, Campaign& c) {
    const bool target = c.allocation == RunAllocation::target;
    for (const char* key : {"allocation", "target_upper", "target_per", "target_configurations", "min_runs", "max_runs"}) {
        const toml::node* node = t.get(key);
        if (!node) continue;
        const std::string full = std::string("campaign.") + key;
        if (!c.in_mode<StratifiedSettings>()) throw InputError(at(context, *node, full), "only for mode = \"stratified\"");
        if (!target && std::string_view(key) != "allocation")
            throw InputError(at(context, *node, full), "only for allocation = \"target\"");
    }
    if (!target) return;
    AllocationTarget goal;
    const toml::node& upper = required(context, t, "campaign", "target_upper");
    goal.upper = number(context, upper, "campaign.target_upper");
    if (!(goal.upper > 0 && goal.upper < 1))
        throw InputError(at(context, upper, "campaign.target_upper"), "a probability bound must lie in (0, 1)");
    if (const toml::node* node = t.get("target_per"))
        goal.per = choice<CriterionPer>(context, *node, "campaign.target_per", "", "target_per",
                          {{"landing", CriterionPer::landing}, {"flight-hour", CriterionPer::flight_hour}});
    goal.configurations = c.configurations;
    if (const toml::node* node = t.get("target_configurations"))
        goal.configurations = configuration_ids(context, *node, "campaign.target_configurations", &c.configurations);
    c.target = goal;
    if (const toml::node* node = t.get("min_runs")) c.min_runs = integer(context, *node, "campaign.min_runs", 1, 100000000);
    if (const toml::node* node = t.get("max_runs")) c.max_runs = integer(context, *node, "campaign.max_runs", 1, 100000000);
    if (c.min_runs > c.max_runs)
        throw InputError(at(context, *t.get("min_runs"), "campaign.min_runs"),
                         "min_runs " + std::to_string(c.min_runs) + " is above max_runs " + std::to_string(c.max_runs));
}

/// The design keys (after the faults: a sensitivity campaign's runs count its uncertain draws).
void read_design(const Context& context, const toml::table& t, Campaign& c) {
    const auto only_in = [&](const char* key, bool allowed, const char* where) {
        const toml::node* node = t.get(key);
        if (node && !allowed) throw InputError(at(context, *node, std::string("campaign.") + key), where);
        return node;
    };
    auto* monte_carlo = std::get_if<MonteCarloSettings>(&c.mode_settings);
    if (const toml::node* node = only_in("design", monte_carlo != nullptr, "only for mode = \"monte-carlo\""))
        monte_carlo->design = choice<SampleDesign>(context, *node, "campaign.design", "design", "designs",
                                                   {{"random", SampleDesign::random}, {"lhs", SampleDesign::lhs},
                                                    {"sobol", SampleDesign::sobol}});
    const bool randomised = monte_carlo && monte_carlo->design != SampleDesign::random;
    if (randomised) monte_carlo->replicates = 16;
    if (const toml::node* node = only_in("replicates", randomised, "only for design = \"lhs\" or \"sobol\""))
        monte_carlo->replicates = static_cast<int>(integer(context, *node, "campaign.replicates", 2, 10000));
    if (randomised) {
        const toml::node& runs = *t.get("runs");
        if (c.runs % monte_carlo->replicates != 0)
            throw InputError(at(context, runs, "campaign.runs"),
                             std::to_string(c.runs) + " runs are not a multiple of replicates = " +
                                 std::to_string(monte_carlo->replicates) + " (each replicate is one design of runs / replicates points)");
        if (c.runs / monte_carlo->replicates < 2)
            throw InputError(at(context, runs, "campaign.runs"), "a design needs at least 2 points per replicate");
        if (const toml::node* node = t.get("target_half_width"))
            throw InputError(at(context, *node, "campaign.target_half_width"),
                             std::string("not with design = \"") + std::string(design_name(monte_carlo->design)) +
                                 "\": a design is sized in advance, its replicates are only complete at the end");
    }
    auto* sensitivity = std::get_if<SensitivitySettings>(&c.mode_settings);
    only_in("bootstrap_resamples", sensitivity != nullptr, "only for mode = \"sensitivity\"");
    only_in("base_samples", sensitivity != nullptr, "only for mode = \"sensitivity\"");
    if (!sensitivity) return;
    if (const toml::node* node = t.get("target_half_width"))
        throw InputError(at(context, *node, "campaign.target_half_width"),
                         "not in mode = \"sensitivity\": the indices need the whole pick-freeze design");
    const toml::node& base = required(context, t, "campaign", "base_samples");
    sensitivity->base_samples = integer(context, base, "campaign.base_samples", 2, 10000000);
    if (const toml::node* node = t.get("bootstrap_resamples"))
        sensitivity->bootstrap_resamples = integer(context, *node, "campaign.bootstrap_resamples", 1, 100000);
    const auto inputs = static_cast<long>(uncertain_draw_labels(c).size());
    if (inputs == 0)
        throw InputError(at(context, base, "campaign.base_samples"),
                         "nothing is uncertain: give [inputs] distributions or fault probabilities below 1");
    if (sensitivity->base_samples * (inputs + 2) > 100000000)
        throw InputError(at(context, base, "campaign.base_samples"),
                         std::to_string(sensitivity->base_samples) + " base rows × (" + std::to_string(inputs) +
                             " inputs + 2) exceed 100000000 landings per configuration");
    c.runs = sensitivity->base_samples * (inputs + 2);
}

/// Each stratum's runs from the allocation (once the faults are known); `runs` becomes the largest.
void allocate(const Context& context, const toml::table& t, Campaign& c) {
    try {
        apply_allocation(c);
    } catch (const InputError& error) {
        throw InputError(at(context, *t.get("target_upper"), "campaign.target_upper"), error.message());
    }
}

void read_scenario(const Context& context, const toml::table& t, Campaign& c) {
    std::string scenario = "paper-sim";
    const toml::node* node = t.get("scenario");
    if (node) scenario = text(context, *node, "campaign.scenario");
    const bool builtin = [&] {
        for (const auto& name : builtin_scenario_names())
            if (name == scenario) return true;
        return false;
    }();
    std::string path = scenario;
    if (!builtin && std::filesystem::path(scenario).is_relative())
        path = (std::filesystem::path(context.file).parent_path() / scenario).string();
    try {
        c.scenario = load_scenario(builtin ? scenario : path);
    } catch (const InputError& error) {
        if (!error.where().file.empty()) throw;
        throw InputError(node ? at(context, *node, "campaign.scenario") : InputLocation{context.file, 1, "campaign.scenario"},
                         error.message());
    }
    if (!builtin) c.file_hash = fnv1a_hex(c.file_hash + read_input_file(path));
}

void read_set(const Context& context, const toml::table& set, Campaign& c) {
    for (const auto& [key, node] : set) {
        const std::string k(key.str());
        require_parameter(k, at(context, key, "set." + k));
        set_parameter(c.scenario.parameters, k, number(context, node, "set." + k), at(context, node, "set." + k));
    }
}

void read_inputs(const Context& context, const toml::table& inputs, Campaign& c) {
    for (const auto& [key, node] : inputs) {
        const std::string k(key.str());
        const std::string full = "inputs." + k;
        CampaignInput input{k, distribution(context, node, full)};
        if (input.is_runway()) {
            if (!std::holds_alternative<CategoricalDistribution>(input.distribution))
                throw InputError(at(context, node, full),
                                 "the runway is drawn from a categorical distribution over " + runway_condition_list());
            for (const auto& name : input.runway_conditions().names) {
                try {
                    require_runway_condition(name, full);
                } catch (const InputError& error) {
                    throw InputError(at(context, node, full), error.message());
                }
            }
        } else {
            const ParameterInfo& info = require_parameter(k, at(context, key, full));
            if (std::holds_alternative<CategoricalDistribution>(input.distribution))
                throw InputError(at(context, node, full), "a numeric parameter needs a numeric distribution");
            check_support(context, node, full, input.distribution, info.min_value, info.max_value, info.unit);
            const auto* fixed = std::get_if<FixedDistribution>(&input.distribution);
            if (info.kind == ParameterKind::count && !(fixed && fixed->value == std::floor(fixed->value)))
                throw InputError(at(context, node, full),
                                 "takes whole numbers (" + std::string(info.unit) + "): give a fixed whole value");
        }
        c.inputs.push_back(std::move(input));
    }
    // A drawn runway condition sets all four magic-formula coefficients of the plant.
    const auto drawn = [&](std::string_view key) {
        return std::any_of(c.inputs.begin(), c.inputs.end(), [&](const CampaignInput& i) { return i.key == key; });
    };
    if (!drawn("runway")) return;
    for (const char* key : {"runway.B", "runway.C", "runway.D", "runway.E"})
        if (drawn(key))
            throw InputError(at(context, *inputs.get(key), std::string("inputs.") + key),
                             "the runway condition drawn by inputs.runway sets this coefficient in every run; scatter "
                             "it without inputs.runway (set the condition's coefficients in [set])");
}

void read_fault(const Context& context, const toml::table& t, std::size_t index, Campaign& c) {
    const std::string prefix = "faults[" + std::to_string(index + 1) + "]";
    const std::string id = text(context, required(context, t, prefix, "id"), prefix + ".id");
    const FaultInfo* info = find_fault(id);
    if (!info)
        throw InputError(at(context, *t.get("id"), prefix + ".id"),
                         "unknown fault '" + id + "' (faults: " + std::string(fault_id_list()) + ")");

    std::vector<std::string_view> allowed = {"id", "probability"};
    if (!info->latent()) allowed.push_back("onset_s");
    for (const auto& severity : info->severities) allowed.push_back(severity.key);
    if (!info->modes.empty()) {
        allowed.push_back("mode");
        allowed.push_back("value");
    }
    for (const auto& [key, node] : t) {
        if (std::find(allowed.begin(), allowed.end(), key.str()) != allowed.end()) continue;
        std::string list;
        for (const auto a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        const std::string why = key.str() == "onset_s" ? " is latent (present from touchdown) and takes no onset; "
                                                       : " has no key '" + std::string(key.str()) + "'; ";
        throw InputError(at(context, key, prefix + "." + std::string(key.str())), id + why + "allowed: " + list);
    }

    CampaignFault fault;
    fault.kind = info->kind;
    int same = 0;
    for (const auto& earlier : c.faults) same += earlier.kind == info->kind ? 1 : 0;
    fault.name = same == 0 ? id : id + "#" + std::to_string(same + 1);
    const toml::node& probability = required(context, t, prefix, "probability");
    fault.probability = number(context, probability, prefix + ".probability");
    if (!(fault.probability >= 0 && fault.probability <= 1))
        throw InputError(at(context, probability, prefix + ".probability"),
                         "a probability per landing must lie in [0, 1]");
    if (fault.probability > 0 && fault.probability < kMinFaultProbability)
        throw InputError(at(context, probability, prefix + ".probability"),
                         "a probability per landing must be 0 or lie in [1e-30, 1]: " +
                             significant_text(fault.probability, 6) +
                             " is below any rate a safety assessment states, and products of such probabilities "
                             "leave the range of doubles");

    fault.onset_s = FixedDistribution{0.0};
    if (const toml::node* node = t.get("onset_s")) {
        fault.onset_s = distribution(context, *node, prefix + ".onset_s");
        check_support(context, *node, prefix + ".onset_s", fault.onset_s, 0, 1e6, "s");
    }
    for (const auto& severity : info->severities) {
        Distribution draw = FixedDistribution{severity.default_value};
        if (const toml::node* node = t.get(severity.key)) {
            const std::string full = prefix + "." + std::string(severity.key);
            draw = distribution(context, *node, full);
            check_support(context, *node, full, draw, severity.min_value, severity.max_value, severity.unit);
        }
        fault.parameters.push_back({std::string(severity.key), draw});
    }
    if (!info->modes.empty()) {
        const std::string mode_key = prefix + ".mode";
        const toml::node& mode = required(context, t, prefix, "mode");
        if (mode.is_string()) {
            fault.mode = CategoricalDistribution{.names = {text(context, mode, mode_key)}, .weights = {1.0}};
        } else {
            Distribution drawn = distribution(context, mode, mode_key);
            auto* modes = std::get_if<CategoricalDistribution>(&drawn);
            if (!modes)
                throw InputError(at(context, mode, mode_key), "expected a mode name or a categorical over mode names");
            fault.mode = std::move(*modes);
        }
        bool any_valued = false;
        for (const auto& name : fault.mode.names) {
            FaultSpec probe = default_fault(info->kind);
            set_fault_parameter(probe, "mode", name, at(context, mode, mode_key));
            any_valued = any_valued || !info->modes[static_cast<std::size_t>(probe.mode)].value_unit.empty();
        }
        Distribution value = FixedDistribution{0.0};
        if (const toml::node* node = t.get("value")) {
            if (!any_valued)
                throw InputError(at(context, *node, prefix + ".value"), "the mode(s) given take no value");
            value = distribution(context, *node, prefix + ".value");
            for (const auto& name : fault.mode.names) {
                FaultSpec probe = default_fault(info->kind);
                set_fault_parameter(probe, "mode", name, {});
                const SensorModeInfo& m = info->modes[static_cast<std::size_t>(probe.mode)];
                if (!m.value_unit.empty())
                    check_support(context, *node, prefix + ".value", value, m.min_value, m.max_value, m.value_unit);
            }
        } else if (any_valued) {
            throw InputError(toml_location(context.file, t, prefix + ".value"),
                             "missing (required for mode bias or scale)");
        }
        fault.parameters.push_back({"value", value});
    }
    c.faults.push_back(std::move(fault));
}

/// A Sobol' index criterion's `input` (an uncertain draw) and `output`; refused on other metrics.
void read_index_target(const Context& context, const toml::table& t, const std::string& prefix, const Campaign& c,
                       Criterion& criterion) {
    const bool index = criterion.metric.is_sobol_index();
    if (!index) {
        for (const char* key : {"input", "output"})
            if (const toml::node* node = t.get(key))
                throw InputError(at(context, *node, prefix + "." + key), "only for first_order_index and total_index");
        return;
    }
    if (!c.in_mode<SensitivitySettings>())
        throw InputError(at(context, *t.get("metric"), prefix + ".metric"),
                         criterion.metric.name + " needs mode = \"sensitivity\"");
    const std::vector<std::string> labels = uncertain_draw_labels(c);
    const toml::node& input = required(context, t, prefix, "input");
    criterion.input = text(context, input, prefix + ".input");
    if (std::find(labels.begin(), labels.end(), criterion.input) == labels.end())
        throw InputError(at(context, input, prefix + ".input"),
                         "'" + criterion.input + "' is not an uncertain input of this campaign (inputs: " +
                             join(labels, ", ") + ")");
    const toml::node& output = required(context, t, prefix, "output");
    criterion.output = text(context, output, prefix + ".output");
    const std::vector<std::string>& outputs = sensitivity_output_names();
    if (std::find(outputs.begin(), outputs.end(), criterion.output) == outputs.end())
        throw InputError(at(context, output, prefix + ".output"),
                         "unknown output '" + criterion.output + "' (outputs: " + join(outputs, ", ") + ")");
}

void read_criterion(const Context& context, const toml::table& t, std::size_t index, Campaign& c) {
    const std::string prefix = "criteria[" + std::to_string(index + 1) + "]";
    check_keys(context, t, prefix,
               {"name", "metric", "per", "max", "min", "confidence", "stratum", "configuration", "input", "output"});
    Criterion criterion;
    criterion.line = static_cast<int>(t.source().begin.line);
    criterion.name = text(context, required(context, t, prefix, "name"), prefix + ".name");
    const toml::node& metric = required(context, t, prefix, "metric");
    const std::string metric_name = text(context, metric, prefix + ".metric");
    const std::optional<Metric> parsed = parse_metric(metric_name);
    if (!parsed)
        throw InputError(at(context, metric, prefix + ".metric"),
                         "unknown metric '" + metric_name + "' (metrics: " + metric_names() + ")");
    criterion.metric = *parsed;
    // Subset mode samples no runs to take the other metrics over; only it has an estimate.
    const bool subset_metric = criterion.metric.info->kind == MetricKind::subset_estimate;
    if (subset_metric != c.in_mode<SubsetSettings>() && criterion.metric.info->kind != MetricKind::count)
        throw InputError(at(context, metric, prefix + ".metric"),
                         subset_metric ? "only for mode = \"subset\""
                                       : "not with mode = \"subset\" (it samples no runs; its metrics: "
                                         "subset_overrun_probability, numerical_failures)");
    if (const toml::node* node = t.get("confidence"); node && subset_metric)
        throw InputError(at(context, *node, prefix + ".confidence"),
                         "an estimate with a coefficient of variation has no confidence level (the criterion compares "
                         "the estimate with a margin of its CoV)");
    read_index_target(context, t, prefix, c, criterion);
    const bool probability = criterion.metric.is_probability();
    if (const toml::node* node = t.get("per")) {
        criterion.per = choice<CriterionPer>(context, *node, prefix + ".per", "", "per",
                               {{"landing", CriterionPer::landing}, {"flight-hour", CriterionPer::flight_hour}});
        if (!probability)
            throw InputError(at(context, *node, prefix + ".per"), "only probability metrics are per landing or hour");
    }
    if (const toml::node* node = t.get("max")) criterion.max = number(context, *node, prefix + ".max");
    if (const toml::node* node = t.get("min")) criterion.min = number(context, *node, prefix + ".min");
    if (!criterion.max && !criterion.min)
        throw InputError(at(context, t, prefix + ".max"), "a criterion needs max, min or both");
    if (criterion.max && criterion.min && *criterion.min > *criterion.max)
        throw InputError(at(context, *t.get("min"), prefix + ".min"), "min is above max");
    if (criterion.metric.is_probability_valued())
        for (const char* bound : {"max", "min"})
            if (const toml::node* node = t.get(bound)) {
                const double limit = number(context, *node, prefix + "." + bound);
                if (!(limit >= 0 && limit <= 1))
                    throw InputError(at(context, *node, prefix + "." + bound), "a probability limit must lie in [0, 1]");
            }
    for (const Criterion& earlier : c.criteria)
        if (earlier.name == criterion.name)
            throw InputError(at(context, *t.get("name"), prefix + ".name"),
                             "a criterion of this name is already declared on line " + std::to_string(earlier.line));
    criterion.confidence = c.confidence;
    if (const toml::node* node = t.get("confidence"); node && criterion.metric.is_sobol_index())
        throw InputError(at(context, *node, prefix + ".confidence"),
                         "a Sobol' index's interval is at campaign.confidence (its bootstrap's)");
    if (const toml::node* node = t.get("confidence")) {
        criterion.confidence = number(context, *node, prefix + ".confidence");
        if (!(criterion.confidence >= 0.5 && criterion.confidence <= 0.999999))
            throw InputError(at(context, *node, prefix + ".confidence"), "allowed range [0.5, 0.999999]");
    }
    if (const toml::node* node = t.get("stratum")) {
        const std::string name = text(context, *node, prefix + ".stratum");
        for (const CriterionStratum stratum : {CriterionStratum::all, CriterionStratum::no_fault})
            if (criterion_stratum_name(stratum) == name) criterion.stratum = stratum;
        if (!criterion.stratum)
            throw InputError(at(context, *node, prefix + ".stratum"),
                             "unknown stratum '" + name + "' (strata: all, no-fault)");
        // Only the distributions and P(overrun) are taken over a selection of runs.
        if (!criterion.metric.takes_stratum())
            throw InputError(at(context, *node, prefix + ".stratum"),
                             criterion.metric.name + " takes no stratum (stratum applies to overrun_probability and the "
                                                "stop_distance_* and brake_pressure_* statistics)");
        if (criterion.stratum == CriterionStratum::no_fault)
            for (std::size_t f = 0; f < c.faults.size(); ++f)
                if (c.faults[f].probability == 1.0)
                    throw InputError(at(context, *node, prefix + ".stratum"),
                                     "no landing is fault-free: faults[" + std::to_string(f + 1) + "] (" +
                                         c.faults[f].name + ") has probability 1");
    }
    if (const toml::node* node = t.get("configuration")) {
        try {
            const Configuration kind = require_configuration(text(context, *node, prefix + ".configuration"), "");
            if (std::find(c.configurations.begin(), c.configurations.end(), kind) == c.configurations.end())
                throw InputError({}, "not among campaign.configurations");
            criterion.configuration = kind;
        } catch (const InputError& error) {
            throw InputError(at(context, *node, prefix + ".configuration"), error.message());
        }
    }
    c.criteria.push_back(std::move(criterion));
}

}  // namespace

std::string_view mode_name(CampaignMode mode) {
    switch (mode) {
        case CampaignMode::monte_carlo: return "monte-carlo";
        case CampaignMode::stratified: return "stratified";
        case CampaignMode::importance: return "importance";
        case CampaignMode::sensitivity: return "sensitivity";
        case CampaignMode::subset: return "subset";
    }
    return "unknown";
}

std::string_view criterion_stratum_name(CriterionStratum stratum) {
    switch (stratum) {
        case CriterionStratum::all: return "all";
        case CriterionStratum::no_fault: return "no-fault";
    }
    return "unknown";
}

std::string_view design_name(SampleDesign design) {
    switch (design) {
        case SampleDesign::random: return "random";
        case SampleDesign::lhs: return "lhs";
        case SampleDesign::sobol: return "sobol";
    }
    return "unknown";
}

Campaign parse_campaign(const std::string& text_bytes, const std::string& path) {
    // The outputs record the file's path (summary.json, shard.json) for report and merge to read it again.
    if (!is_valid_utf8(path))
        throw InputError({path, 0, ""}, "not valid UTF-8: a campaign file's path is recorded in its outputs; "
                                        "rename the file (or a folder above it)");
    const Context context{path};
    const toml::table root = parse_toml(text_bytes, path);
    check_shape(context, root);

    Campaign c;
    c.file = path;
    c.file_hash = fnv1a_hex(text_bytes);
    const toml::table& campaign = *root.get("campaign")->as_table();
    read_campaign_table(context, campaign, c);
    read_allocation(context, campaign, c);
    read_subset(context, campaign, c);
    read_scenario(context, campaign, c);
    if (const toml::node* set = root.get("set")) read_set(context, *set->as_table(), c);
    // The run ends as an overrun once past the runway and its margin.
    if (c.scenario.parameters.run.max_distance_m == 0)
        c.scenario.parameters.run.max_distance_m = c.runway_length_m + c.overrun_margin_m;
    if (const toml::node* inputs = root.get("inputs")) read_inputs(context, *inputs->as_table(), c);
    if (c.in_mode<SubsetSettings>() && c.inputs.empty())
        throw InputError(toml_location(path, campaign, "inputs"),
                         "mode = \"subset\" needs at least one uncertain input (each is a dimension of its space)");
    if (const toml::node* faults = root.get("faults")) {
        if (c.in_mode<SubsetSettings>())
            throw InputError(at(context, *faults, "faults"),
                             "not with mode = \"subset\": it estimates the fault-free overrun probability "
                             "P(stop distance > runway, no fault) and samples no faults (the failure risk: mode = "
                             "\"stratified\")");
        std::size_t index = 0;
        for (const toml::node& fault : *faults->as_array()) {
            // Fault combinations are bit masks of 64 bits.
            static_assert(kMaxCampaignFaults <= kMaxRunFaults, "a run can carry every fault of its campaign");
            if (index == kMaxCampaignFaults)
                throw InputError(at(context, fault, "faults[" + std::to_string(index + 1) + "]"),
                                 "a campaign has at most " + std::to_string(kMaxCampaignFaults) + " faults");
            read_fault(context, *fault.as_table(), index++, c);
        }
    }
    if (const toml::node* criteria = root.get("criteria")) {
        std::size_t index = 0;
        for (const toml::node& criterion : *criteria->as_array())
            read_criterion(context, *criterion.as_table(), index++, c);
    }
    read_design(context, campaign, c);
    allocate(context, campaign, c);
    return c;
}

void require_recorded_runs(const Campaign& campaign, const std::string& command) {
    if (campaign.in_mode<SubsetSettings>())
        throw InputError({campaign.file, 0, "campaign.mode"},
                         command + " is not for mode = \"subset\": a subset campaign records no runs (isbs run writes "
                                   "its outputs)");
}

Campaign load_campaign(const std::string& path) { return parse_campaign(read_input_file(path), path); }

}  // namespace isbs
