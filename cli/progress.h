#pragma once
// Campaign progress on stderr: a live line on a terminal (runs done / total, runs
// per second, ETA, overruns so far), else a line every ~10 % and a final line.

#include <mutex>

#include "engine.h"

namespace isbs::cli {

class ProgressReporter {
public:
    explicit ProgressReporter(long items_total);
    /// Thread-safe; prints when due.
    void update(const EngineProgress& progress);
    /// The final line, with the campaign's wall time.
    void finish(double wall_time_s);

private:
    void print(const EngineProgress& progress, bool final);

    std::mutex mutex_;
    bool terminal_;
    long next_decile_ = 1;
    double last_print_s_ = -1;
    long items_total_;
    EngineProgress latest_{};
};

}  // namespace isbs::cli
