#include "runs_csv.h"

#include <cmath>

#include "configurations.h"
#include "outcomes.h"
#include "strata.h"
#include "text.h"

namespace isbs {
namespace {

std::string cell(double value) { return std::isnan(value) ? std::string() : shortest_text(value); }

void write_row(std::ostream& out, const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) out << (i ? "," : "") << cells[i];
    out << '\n';
}

}  // namespace

std::vector<std::string> run_columns(const Campaign& campaign) {
    std::vector<std::string> columns = {"run", "stratum", "configuration", "weight"};
    for (const CampaignInput& input : campaign.inputs) columns.push_back(input.key);
    for (const CampaignFault& fault : campaign.faults) {
        columns.push_back(fault.name);
        columns.push_back(fault.name + ".onset_s");
        for (const FaultParameterDraw& parameter : fault.parameters) {
            if (parameter.key == "value") columns.push_back(fault.name + ".mode");
            columns.push_back(fault.name + "." + parameter.key);
        }
    }
    for (const ResultField& field : result_fields()) columns.emplace_back(field.name);
    for (const char* twin : {"twin", "twin_status", "twin_stop_distance_m", "attributable"}) columns.emplace_back(twin);
    return columns;
}

std::vector<std::string> run_cells(const Campaign& campaign, const std::vector<Stratum>& strata, const RunRecord& r) {
    std::vector<std::string> cells = {
        std::to_string(r.run), strata[static_cast<std::size_t>(r.stratum)].label,
        std::string(configuration_info(campaign.configurations[static_cast<std::size_t>(r.configuration)]).id),
        shortest_text(r.weight)};
    for (std::size_t i = 0; i < campaign.inputs.size(); ++i) {
        const CampaignInput& input = campaign.inputs[i];
        cells.push_back(input.is_runway() ? input.runway_conditions().names[static_cast<std::size_t>(r.inputs[i])]
                                          : shortest_text(r.inputs[i]));
    }
    for (std::size_t f = 0; f < campaign.faults.size(); ++f) {
        const FaultDraw& draw = r.faults[f];
        const CampaignFault& fault = campaign.faults[f];
        const auto if_present = [&](std::string text) { return draw.present ? text : std::string(); };
        cells.push_back(draw.present ? "1" : "0");
        cells.push_back(if_present(shortest_text(draw.onset_s)));
        std::size_t severity = 0;
        for (const FaultParameterDraw& parameter : fault.parameters) {
            if (parameter.key == "value") {
                cells.push_back(if_present(
                    draw.mode >= 0 ? std::string(fault_info(fault.kind).modes[static_cast<std::size_t>(draw.mode)].name)
                                   : std::string()));
                cells.push_back(if_present(shortest_text(draw.mode_value)));
            } else {
                cells.push_back(if_present(shortest_text(draw.severity[severity++])));
            }
        }
    }
    for (const ResultField& field : result_fields())
        cells.push_back(field.name == "status" ? std::string(status_name(r.landing.status)) : cell(field.get(r)));
    const bool twin_known = r.twin.source != TwinSource::not_needed;
    cells.emplace_back(twin_source_name(r.twin.source));
    cells.push_back(twin_known ? std::string(status_name(r.twin.status)) : std::string());
    cells.push_back(twin_known ? cell(r.twin.stop_distance_m) : std::string());
    cells.emplace_back(attribution_name(attribution(campaign, r)));
    return cells;
}

std::vector<Rows> write_runs_csv(std::ostream& out, const Campaign& campaign, const RecordStore& store, long runs_done) {
    const std::vector<Stratum> strata = campaign_strata(campaign);
    write_row(out, run_columns(campaign));
    return read_rows(campaign, store, runs_done,
                     [&](const RunRecord& r) { write_row(out, run_cells(campaign, strata, r)); });
}

}  // namespace isbs
