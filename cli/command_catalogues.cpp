// `isbs faults` and `isbs configs`: the fault catalogue, runway conditions and the
// redundancy configurations with their parameters.

#include <iostream>

#include "atomic_file.h"
#include "commands.h"
#include "configurations.h"
#include "fault_catalogue.h"
#include "parameter_table.h"
#include "runway_conditions.h"
#include "text.h"

namespace isbs::cli {
namespace {

std::string range(double min, double max) { return "[" + shortest_text(min) + ", " + shortest_text(max) + "]"; }

int run_faults() {
    std::cout << "Faults (SPEC = ID[:key=value[,key=value]][@ONSET_S]; onset in s from touchdown, default 0):\n";
    for (const auto& fault : fault_catalogue()) {
        std::cout << "\n  " << fault.id << (fault.latent() ? "  (latent: present from touchdown, no onset)" : "")
                  << "\n      " << fault.doc << '\n';
        for (const auto& s : fault.severities)
            std::cout << "      " << s.key << " = " << shortest_text(s.default_value) << "  "
                      << range(s.min_value, s.max_value) << (s.unit == "-" ? "" : " " + std::string(s.unit)) << "  "
                      << s.doc << '\n';
        for (const auto& m : fault.modes)
            std::cout << "      mode=" << m.name
                      << (m.value_unit.empty() ? std::string()
                                               : ",value in " + range(m.min_value, m.max_value) +
                                                     (m.value_unit == "-" ? "" : " " + std::string(m.value_unit)))
                      << "  " << m.doc << '\n';
    }
    std::cout << "\nRunway conditions (--runway; magic-formula B, C, D, E):\n";
    for (const auto& c : runway_conditions())
        std::cout << "  " << c.name << "  B=" << shortest_text(c.coefficients.B) << " C=" << shortest_text(c.coefficients.C)
                  << " D=" << shortest_text(c.coefficients.D) << " E=" << shortest_text(c.coefficients.E) << "  "
                  << c.doc << '\n';
    return 0;
}

void print_parameters(std::string_view prefix) {
    for (const auto& info : parameter_table())
        if (info.key.starts_with(prefix))
            std::cout << "      " << info.key << " = " << shortest_text(info.default_value)
                      << (info.unit == "-" ? "" : " " + std::string(info.unit)) << "  " << info.doc << '\n';
}

int run_configs() {
    std::cout << "Redundancy configurations (--config):\n";
    for (const auto& c : configurations()) {
        std::cout << "\n  " << c.id << "  (paper " << c.figure << ")\n      " << c.doc << '\n';
        if (!c.parameter_prefix.empty()) print_parameters(c.parameter_prefix);
        if (c.kind == Configuration::aux_motor || c.kind == Configuration::backup_motor) print_parameters("motors.");
    }
    std::cout << "\n  supply-pressure monitor (trips the backup and central fallbacks):\n";
    print_parameters("monitor.");
    return 0;
}

}  // namespace

Command add_faults(CLI::App&) { return run_faults; }
Command add_configs(CLI::App&) { return run_configs; }

}  // namespace isbs::cli
