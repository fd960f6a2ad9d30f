#pragma once
// Many landings of one run that differ row by row in a few parameters of the true
// plant — as a campaign's [inputs] do: the controller keeps the scenario's model —
// integrated W at a time in SIMD lanes on OpenMP threads (core/batch_landing.h), the
// path `isbs run` and `isbs bench` take. Every row gets the bits simulate_run gives it
// alone, at every thread count: rows are taken in turn but written to their own place.

#include <atomic>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "parameter_table.h"
#include "run.h"
#include "run_record.h"

namespace isbs::python {

/// An (N, D) table of values, any strides (in doubles): row i sets parameter k of its
/// landing's plant to at(i, k).
struct LandingRows {
    std::vector<const ParameterInfo*> keys;
    const double* values = nullptr;
    long rows = 0;
    std::ptrdiff_t row_stride = 0;
    std::ptrdiff_t column_stride = 0;

    double at(long row, std::size_t key) const {
        return values[row * row_stride + static_cast<std::ptrdiff_t>(key) * column_stride];
    }
};

/// The parameters called `keys`; InputError (key "keys") naming the nearest key otherwise.
std::vector<const ParameterInfo*> require_keys(std::span<const std::string> keys);

/// The result fields (run_record.h) called `names`; InputError listing them otherwise.
std::vector<const ResultField*> require_outputs(std::span<const std::string> names);

/// Checks every value against its parameter's allowed range; InputError
/// "values[i]: key: value … out of range: allowed range […] unit" otherwise. Stops
/// at the next row once `interrupt` is set (Ctrl-C; it needs no GIL).
void check_rows(const LandingRows& rows, const std::atomic<bool>* interrupt);

/// Simulates `spec` once per row with the row's values in its plant, on `threads`
/// threads in the widest lanes, and writes output k of row i to out[i·K + k] (K =
/// outputs.size()); the fault injector is left out where it can change no output
/// asked for. Stops taking rows once `interrupt` is set (the rows not taken are left
/// as they were).
void simulate_rows(const RunSpec& spec, const ControllerDesign& design, const IntegratorSettings& settings,
                   const LandingRows& rows, std::span<const ResultField* const> outputs, double* out, int threads,
                   const std::atomic<bool>* interrupt);

}  // namespace isbs::python
