#pragma once
// Time-series CSV of one landing: time, every state, slip, brake torque, pump flow
// and pressure command, every `decimation`-th tick and always the last one.

#include <array>
#include <ostream>

#include "tick_observer.h"

namespace isbs {

/// Columns of a trace: time, the states, slip, brake torque, pump flow, pressure command, braking.
inline constexpr int kTraceColumns = 1 + kStateSize + 5;

/// Their names, in order (the CSV header).
const std::array<const char*, kTraceColumns>& trace_column_names();

/// One tick's row, the plant's forces and flows evaluated on `plant` (braking as 1 or 0).
std::array<double, kTraceColumns> trace_row(const Parameters& plant, const TickSample& sample);

class TraceWriter : public TickObserver {
public:
    /// `plant` is the true system the trace's forces and flows are evaluated on.
    TraceWriter(std::ostream& out, const Parameters& plant, long decimation);
    void on_tick(const TickSample& sample) override;
    /// Writes the last tick if decimation skipped it; call once the landing is done.
    void finish();

private:
    void write_row(const TickSample& sample);

    std::ostream& out_;
    const Parameters& plant_;
    long decimation_;
    long tick_ = 0;
    bool last_written_ = false;
    double last_time_s_ = 0;
    State last_state_ = State::Zero();
    PlantInputs last_inputs_;
    ControllerCommand last_command_;
};

}  // namespace isbs
