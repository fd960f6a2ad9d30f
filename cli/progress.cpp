#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace isbs::cli {

ProgressReporter::ProgressReporter(long items_total) : terminal_(::isatty(2) != 0), items_total_(items_total) {}

void ProgressReporter::print(const EngineProgress& p, bool final) {
    const double rate = p.elapsed_s > 0 ? static_cast<double>(p.items_done) / p.elapsed_s : 0.0;
    const double eta_s = rate > 0 ? static_cast<double>(p.items_total - p.items_done) / rate : 0.0;
    std::fprintf(stderr, "%sruns %ld/%ld (%.1f%%)  %.0f runs/s  ETA %ld:%02ld  overruns %ld%s",
                 terminal_ ? "\r" : "", p.items_done, p.items_total,
                 p.items_total > 0 ? 100.0 * static_cast<double>(p.items_done) / static_cast<double>(p.items_total) : 100.0,
                 rate, static_cast<long>(eta_s) / 60, static_cast<long>(eta_s) % 60, p.overruns,
                 terminal_ && !final ? "   " : "\n");
    std::fflush(stderr);
}

void ProgressReporter::update(const EngineProgress& p) {
    const std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    if (p.items_done > latest_.items_done) latest_ = p;
    if (terminal_) {
        if (p.elapsed_s - last_print_s_ < 0.2) return;
        last_print_s_ = p.elapsed_s;
        print(p, false);
    } else if (p.items_done * 10 >= next_decile_ * items_total_) {
        while (p.items_done * 10 >= next_decile_ * items_total_) ++next_decile_;
        print(p, false);
    }
}

void ProgressReporter::finish(double wall_time_s) {
    const std::lock_guard lock(mutex_);
    latest_.items_total = items_total_;
    latest_.elapsed_s = wall_time_s;
    print(latest_, true);
}

}  // namespace isbs::cli
