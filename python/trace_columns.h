#pragma once
// A landing's trace (core/trace.h: time, every state, slip, brake torque, pump flow,
// pressure command, braking) at every controller tick, kept in memory and handed to
// Python as numpy arrays, one per column.

#include <array>
#include <vector>

#include <pybind11/pybind11.h>

#include "trace.h"

namespace isbs::python {

class TraceColumns : public TickObserver {
public:
    /// `plant` is the true system the forces and flows are evaluated on; it must outlive the landing.
    explicit TraceColumns(const Parameters& plant) : plant_(plant) {}
    void on_tick(const TickSample& sample) override { rows_.push_back(trace_row(plant_, sample)); }

    /// {column name: float64 array of one value per tick} (braking: 1 or 0).
    pybind11::dict arrays() const;

private:
    const Parameters& plant_;
    std::vector<std::array<double, kTraceColumns>> rows_;
};

}  // namespace isbs::python
