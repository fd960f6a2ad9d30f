#pragma once
// Landings run W at a time in SIMD lanes (lanes.h): every landing keeps its own tick
// logic (LandingLane: sensors, faults, metrics) while one controller and one
// integrator work on all lanes at once; a lane whose landing ends takes the next
// one from the queue at once, so the lanes stay full. Each lane computes exactly
// what simulate_landing computes for its landing, so results are the same bits at
// every width.

#include <vector>

#include "landing.h"

namespace isbs {

/// A landing to run: the true plant, the hooks (faults, backup sources), the
/// workspace and an observer. Everything pointed to must stay valid until the
/// landing is reported finished.
struct QueuedLanding {
    const Parameters* plant = nullptr;
    LandingHooks* hooks = nullptr;
    LandingWorkspace* workspace = nullptr;
    TickObserver* observer = nullptr;
};

/// Where a batch takes its landings from and reports their results to.
class LandingQueue {
public:
    virtual ~LandingQueue() = default;
    /// The next landing for lane `lane` (0 ≤ lane < width); false when there is none.
    virtual bool next(int lane, QueuedLanding& landing) = 0;
    /// The landing last taken for `lane` has ended.
    virtual void finished(int lane, const LandingResult& result) = 0;
};

/// The lane widths this CPU runs: 1 (one landing at a time) and 2 (SSE2) always,
/// 4 with AVX2, 8 with AVX-512F/DQ.
std::vector<int> available_lane_widths();
/// The widest available width.
int widest_lane_width();
/// Whether `width` is one of available_lane_widths().
bool lane_width_available(int width);

/// Runs every landing of `queue`, `width` at a time, until the queue is empty.
/// Allocates only at set-up (the lanes' kernel).
void run_landings(int width, const ControllerDesign& design, const IntegratorSettings& settings,
                  LandingQueue& queue);

}  // namespace isbs
