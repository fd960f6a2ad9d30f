#pragma once
// A queue of the same landing many times over, for timing (isbs bench, bench/):
// threads may share its count, each with its own queue.

#include <array>
#include <atomic>

#include "batch_landing.h"

namespace isbs {

class RepeatedLandings : public LandingQueue {
public:
    /// Takes landings of `plant` while `remaining`, shared by the threads' queues, is positive.
    RepeatedLandings(const Parameters& plant, std::atomic<long>& remaining) : plant_(plant), remaining_(remaining) {}

    bool next(int lane, QueuedLanding& landing) override {
        if (remaining_.fetch_sub(1) <= 0) return false;
        landing = {&plant_, nullptr, &workspaces_[static_cast<std::size_t>(lane)], nullptr};
        return true;
    }
    void finished(int, const LandingResult& result) override {
        accepted_steps += result.integrator.accepted_steps;
        last = result;
    }

    long accepted_steps = 0;  ///< over this queue's landings
    LandingResult last;

private:
    const Parameters& plant_;
    std::atomic<long>& remaining_;
    std::array<LandingWorkspace, 8> workspaces_;
};

}  // namespace isbs
