#include "trace.h"

#include "atomic_file.h"
#include "text.h"

namespace isbs {

TraceWriter::TraceWriter(std::ostream& out, const Parameters& plant, long decimation)
    : out_(out), plant_(plant), decimation_(decimation < 1 ? 1 : decimation) {
    out_ << "time_s";
    for (const char* name : kStateNames) out_ << ',' << name;
    out_ << ",slip,brake_torque_nm,pump_flow_m3ps,pressure_command_pa,braking\n";
}

void TraceWriter::write_row(const TickSample& s) {
    const PlantOutputs outputs = plant_outputs(plant_, s.state, s.inputs);
    out_ << shortest_text(s.time_s);
    for (int i = 0; i < kStateSize; ++i) out_ << ',' << shortest_text(s.state[i]);
    out_ << ',' << shortest_text(outputs.slip) << ',' << shortest_text(outputs.brake_torque_nm) << ','
         << shortest_text(outputs.pump_flow_m3ps) << ',' << shortest_text(s.command.pressure_command_pa) << ','
         << (s.command.braking ? 1 : 0) << '\n';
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
