#include "fault_spec.h"

#include "atomic_file.h"
#include "input_error.h"
#include "scenario.h"
#include "text.h"

namespace isbs {
namespace {

std::string choices(const FaultInfo& info) {
    std::string list;
    for (const auto& severity : info.severities) list += (list.empty() ? "" : ", ") + std::string(severity.key);
    if (!info.modes.empty()) list += std::string(list.empty() ? "" : ", ") + "mode, value";
    return list.empty() ? "none" : list;
}

std::string mode_list(const FaultInfo& info) {
    std::string list;
    for (const auto& mode : info.modes) list += (list.empty() ? "" : ", ") + std::string(mode.name);
    return list;
}

InputError fault_error(const InputLocation& where, const FaultInfo& info, const std::string& message) {
    return InputError(where, std::string(info.id) + ": " + message);
}

void check_range(const InputLocation& where, const FaultInfo& info, std::string_view key, double value, double min,
                 double max, std::string_view unit) {
    if (value >= min && value <= max) return;
    const std::string unit_text = unit.empty() || unit == "-" ? "" : " " + std::string(unit);
    throw fault_error(where, info,
                      std::string(key) + " = " + shortest_text(value) + " out of range: allowed range [" +
                          shortest_text(min) + ", " + shortest_text(max) + "]" + unit_text);
}

}  // namespace

FaultSpec default_fault(FaultKind kind) {
    FaultSpec fault;
    fault.kind = kind;
    const FaultInfo& info = fault_info(kind);
    for (std::size_t i = 0; i < info.severities.size(); ++i) fault.severity[i] = info.severities[i].default_value;
    if (!info.modes.empty()) fault.mode = 0;
    fault.text = std::string(info.id);
    return fault;
}

void set_fault_parameter(FaultSpec& fault, std::string_view key, std::string_view value, const InputLocation& where) {
    const FaultInfo& info = fault.info();
    if (!info.modes.empty() && key == "mode") {
        for (std::size_t i = 0; i < info.modes.size(); ++i)
            if (info.modes[i].name == value) {
                fault.mode = static_cast<int>(i);
                return;
            }
        throw fault_error(where, info, "unknown mode '" + std::string(value) + "' (modes: " + mode_list(info) + ")");
    }
    if (!info.modes.empty() && key == "value") {
        fault.mode_value = parse_number(value, where);
        return;
    }
    for (std::size_t i = 0; i < info.severities.size(); ++i) {
        const SeverityInfo& severity = info.severities[i];
        if (severity.key != key) continue;
        const double number = parse_number(value, where);
        check_range(where, info, key, number, severity.min_value, severity.max_value, severity.unit);
        fault.severity[i] = number;
        return;
    }
    throw fault_error(where, info, "has no parameter '" + std::string(key) + "' (parameters: " + choices(info) + ")");
}

void validate_fault(const FaultSpec& fault, const InputLocation& where) {
    const FaultInfo& info = fault.info();
    if (info.latent() && fault.onset_s != 0.0)
        throw fault_error(where, info, "is latent (present from touchdown) and takes no onset");
    if (!(fault.onset_s >= 0.0 && fault.onset_s <= 1e6))
        throw fault_error(where, info, "onset " + shortest_text(fault.onset_s) + " s out of range: allowed range [0, 1e6] s");
    if (fault.mode < 0) return;
    const SensorModeInfo& mode = info.modes[static_cast<std::size_t>(fault.mode)];
    if (mode.value_unit.empty()) {
        if (fault.mode_value != 0.0)
            throw fault_error(where, info, "mode=" + std::string(mode.name) + " takes no value");
    } else {
        check_range(where, info, "value", fault.mode_value, mode.min_value, mode.max_value, mode.value_unit);
    }
}

FaultSpec parse_fault_spec(std::string_view spec) {
    const InputLocation where{"", 0, "--fault " + std::string(spec)};
    std::string_view rest = spec;
    std::string_view onset_text;
    if (const auto at = rest.find('@'); at != std::string_view::npos) {
        onset_text = rest.substr(at + 1);
        rest = rest.substr(0, at);
    }
    std::string_view parameters;
    if (const auto colon = rest.find(':'); colon != std::string_view::npos) {
        parameters = rest.substr(colon + 1);
        rest = rest.substr(0, colon);
    }
    const FaultInfo* info = find_fault(rest);
    if (!info)
        throw InputError(where, "unknown fault '" + std::string(rest) + "' (faults: " + std::string(fault_id_list()) + ")");

    FaultSpec fault = default_fault(info->kind);
    fault.text = std::string(spec);
    bool mode_given = false;
    while (!parameters.empty()) {
        const auto comma = parameters.find(',');
        const std::string_view assignment = parameters.substr(0, comma);
        parameters = comma == std::string_view::npos ? std::string_view{} : parameters.substr(comma + 1);
        const auto equals = assignment.find('=');
        if (equals == std::string_view::npos)
            throw fault_error(where, *info, "expected key=value, got '" + std::string(assignment) + "'");
        const std::string_view key = assignment.substr(0, equals);
        mode_given = mode_given || key == "mode";
        set_fault_parameter(fault, key, assignment.substr(equals + 1), where);
    }
    if (!info->modes.empty() && !mode_given)
        throw fault_error(where, *info, "needs mode=... (modes: " + mode_list(*info) + ")");
    if (!onset_text.empty() || spec.find('@') != std::string_view::npos) {
        if (info->latent()) throw fault_error(where, *info, "is latent (present from touchdown) and takes no onset");
        fault.onset_s = parse_number(onset_text, where);
    }
    validate_fault(fault, where);
    return fault;
}

}  // namespace isbs
