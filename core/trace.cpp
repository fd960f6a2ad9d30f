#include "trace.h"

#include "atomic_file.h"

namespace isbs {

TraceWriter::TraceWriter(std::ostream& out, long decimation) : out_(out), decimation_(decimation < 1 ? 1 : decimation) {
    out_ << "time_s";
    for (const char* name : kStateNames) out_ << ',' << name;
    out_ << ",slip,brake_torque_nm,pump_flow_m3ps,pressure_command_pa,braking\n";
}

void TraceWriter::write_row(const TickSample& s) {
    out_ << format_number(s.time_s);
    for (int i = 0; i < kStateSize; ++i) out_ << ',' << format_number(s.state[i]);
    out_ << ',' << format_number(s.outputs.slip) << ',' << format_number(s.outputs.brake_torque_nm) << ','
         << format_number(s.outputs.pump_flow_m3ps) << ',' << format_number(s.command.pressure_command_pa) << ','
         << (s.command.braking ? 1 : 0) << '\n';
}

void TraceWriter::on_tick(const TickSample& sample) {
    last_written_ = tick_ % decimation_ == 0;
    if (last_written_) write_row(sample);
    ++tick_;
    last_time_s_ = sample.time_s;
    last_state_ = sample.state;
    last_outputs_ = sample.outputs;
    last_command_ = sample.command;
}

void TraceWriter::finish() {
    if (!last_written_ && tick_ > 0) write_row({last_time_s_, last_state_, last_outputs_, last_command_});
    last_written_ = true;
}

}  // namespace isbs
