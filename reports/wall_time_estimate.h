#pragma once
// A campaign's wall time, estimated before it runs (`isbs plan`) from a short timing
// sample on this machine: a few runs of every stratum in every configuration, through
// the campaign engine, give seconds per integrator step and each stratum's steps per
// landing.

#include <atomic>

#include "campaign.h"

namespace isbs {

struct WallTimeEstimate {
    double seconds = 0;        ///< the whole campaign on `threads` threads of this machine
    int threads = 1;
    long sample_landings = 0;
    double sample_seconds = 0;
    bool interrupted = false;  ///< `interrupt` stopped the sample: no estimate
};

/// Runs the campaign's own first runs of every stratum (the same landings; drawn at
/// random under an lhs or sobol design, whose points need the whole design), at least
/// 3 of each and 64 landings per configuration, on `threads` threads, and
/// scales the sample's wall time by the steps the whole campaign will integrate. The
/// sample's records go to an unlinked temporary file: nothing is left behind.
WallTimeEstimate estimate_wall_time(const Campaign& campaign, int threads, const std::atomic<bool>* interrupt);

/// The estimate on `cores` cores of this kind (the engine scales with cores; the
/// sample's own thread count measured the per-core cost).
double on_cores(const WallTimeEstimate& estimate, int cores);

/// The core counts a plan shows the estimate on.
inline constexpr int kPlanCoreCounts[] = {1, 2, 8, 64, 512};

}  // namespace isbs
