#include "batch_landing.h"

#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "lane_kernel.h"
#include "landing_lane.h"

namespace isbs {

LaneKernel::~LaneKernel() = default;

namespace {

constexpr int kMaxWidth = 8;

LaneKernel* make_lane_kernel(int width, const ControllerDesign& design, const IntegratorSettings& settings) {
    switch (width) {
        case 2: return lanes_w2::make_lane_kernel(design, settings);
        case 4: return lanes_w4::make_lane_kernel(design, settings);
        case 8: return lanes_w8::make_lane_kernel(design, settings);
        default: throw std::invalid_argument("lane width " + std::to_string(width) + " is not one of 1, 2, 4, 8");
    }
}

/// The scalar half of a batch: each lane's LandingLane, fed by the queue.
class Batch {
public:
    Batch(LaneKernel& kernel, const ControllerDesign& design, LandingQueue& queue)
        : kernel_(kernel), design_(design), queue_(queue), width_(kernel.width()) {}

    void run() {
        for (;;) {
            bool any_active = false;
            for (int i = 0; i < width_; ++i) any_active = sense_next(i) || any_active;
            if (!any_active) return;
            kernel_.control(time_s_.data(), ground_speed_mps_.data(), wheel_speed_radps_.data(), commands_.data());
            for (int i = 0; i < width_; ++i) {
                const auto u = static_cast<std::size_t>(i);
                if (!active_[u]) {
                    kernel_.set_idle(i);
                    continue;
                }
                LandingLane& lane = *lanes_[u];
                lane.command(commands_[u]);
                kernel_.set_period(i, lane.held(), lane.inputs_switched(), lane.state().data(), lane.period_s());
            }
            kernel_.advance(succeeded_.data());
            for (int i = 0; i < width_; ++i) {
                const auto u = static_cast<std::size_t>(i);
                if (!active_[u]) continue;
                kernel_.state(i, lanes_[u]->state().data());
                lanes_[u]->end_period(succeeded_[u]);
            }
        }
    }

private:
    /// Brings lane i to its next tick that needs a period: the current landing's, or,
    /// when that one has ended, the next landings' from the queue. False: the lane is idle.
    bool sense_next(int i) {
        const auto u = static_cast<std::size_t>(i);
        active_[u] = false;
        for (;;) {
            if (lanes_[u]) {
                SensedSignals sensed;
                if (lanes_[u]->sense(sensed)) {
                    time_s_[u] = lanes_[u]->time_s();
                    ground_speed_mps_[u] = sensed.ground_speed_mps;
                    wheel_speed_radps_[u] = sensed.wheel_speed_radps;
                    active_[u] = true;
                    return true;
                }
                const LandingResult result = lanes_[u]->finish(kernel_.stats(i));
                lanes_[u].reset();
                queue_.finished(i, result);
            }
            QueuedLanding landing;
            if (!queue_.next(i, landing)) return false;
            lanes_[u].emplace(*landing.plant, design_, *landing.workspace, landing.observer, landing.hooks);
            const State scales = state_scales(*landing.plant);
            kernel_.start(i, *landing.plant, scales.data());
        }
    }

    LaneKernel& kernel_;
    const ControllerDesign& design_;
    LandingQueue& queue_;
    int width_;
    std::array<std::optional<LandingLane>, kMaxWidth> lanes_;
    std::array<bool, kMaxWidth> active_{};
    std::array<double, kMaxWidth> time_s_{}, ground_speed_mps_{}, wheel_speed_radps_{};
    std::array<ControllerCommand, kMaxWidth> commands_{};
    std::array<bool, kMaxWidth> succeeded_{};
};

}  // namespace

std::vector<int> available_lane_widths() {
    std::vector<int> widths{1, 2};
    if (__builtin_cpu_supports("avx2")) widths.push_back(4);
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")) widths.push_back(8);
    return widths;
}

int widest_lane_width() { return available_lane_widths().back(); }

bool lane_width_available(int width) {
    for (const int w : available_lane_widths())
        if (w == width) return true;
    return false;
}

void run_landings(int width, const ControllerDesign& design, const IntegratorSettings& settings,
                  LandingQueue& queue) {
    if (width == 1) {
        QueuedLanding landing;
        while (queue.next(0, landing))
            queue.finished(0, simulate_landing(*landing.plant, design, settings, *landing.workspace, landing.observer,
                                               landing.hooks));
        return;
    }
    const std::unique_ptr<LaneKernel> kernel(make_lane_kernel(width, design, settings));
    Batch(*kernel, design, queue).run();
}

}  // namespace isbs
