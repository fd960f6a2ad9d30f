#include "trace.h"

#include "atomic_file.h"
#include "text.h"

namespace isbs {

const std::array<const char*, kTraceColumns>& trace_column_names() {
    static const std::array<const char*, kTraceColumns> names = [] {
        std::array<const char*, kTraceColumns> n{};
        std::size_t i = 0;
        n[i++] = "time_s";
        for (const char* name : kStateNames) n[i++] = name;
        for (const char* name : {"slip", "brake_torque_nm", "pump_flow_m3ps", "pressure_command_pa", "braking"})
            n[i++] = name;
        return n;
    }();
    return names;
}

std::array<double, kTraceColumns> trace_row(const Parameters& plant, const TickSample& s) {
    const PlantOutputs outputs = plant_outputs(plant, s.state, s.inputs);
    std::array<double, kTraceColumns> row{};
    std::size_t i = 0;
    row[i++] = s.time_s;
    for (int k = 0; k < kStateSize; ++k) row[i++] = s.state[k];
    for (const double value : {outputs.slip, outputs.brake_torque_nm, outputs.pump_flow_m3ps,
                               s.command.pressure_command_pa, s.command.braking ? 1.0 : 0.0})
        row[i++] = value;
    return row;
}

TraceWriter::TraceWriter(std::ostream& out, const Parameters& plant, long decimation)
    : out_(out), plant_(plant), decimation_(decimation < 1 ? 1 : decimation) {
    const auto& names = trace_column_names();
    for (std::size_t i = 0; i < names.size(); ++i) out_ << (i ? "," : "") << names[i];
    out_ << '\n';
}

void TraceWriter::write_row(const TickSample& s) {
    const auto row = trace_row(plant_, s);
    for (std::size_t i = 0; i < row.size(); ++i) out_ << (i ? "," : "") << shortest_text(row[i]);
    out_ << '\n';
}

void TraceWriter::on_tick(const TickSample& sample) {
    last_written_ = tick_ % decimation_ == 0;
    if (last_written_) write_row(sample);
    ++tick_;
    last_time_s_ = sample.time_s;
    last_state_ = sample.state;
    last_inputs_ = sample.inputs;
    last_command_ = sample.command;
}

void TraceWriter::finish() {
    if (!last_written_ && tick_ > 0) write_row({last_time_s_, last_state_, last_inputs_, last_command_});
    last_written_ = true;
}

}  // namespace isbs
