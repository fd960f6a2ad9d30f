#pragma once
// The SIMD half of a batch of landings (batch_landing.h): W landings' controllers
// and integrators in the lanes of W-wide vectors. Its implementation
// (lane_kernel.cpp) is compiled once per width with that width's instruction set,
// each in its own namespace; this interface names no vector type, so the code that
// drives it runs on any x86-64 and only the kernel the CPU supports is ever called.

#include "controller.h"
#include "plant.h"
#include "rosenbrock.h"

namespace isbs {

class LaneKernel {
public:
    virtual ~LaneKernel();

    virtual int width() const = 0;
    /// A new landing on `plant` starts in `lane`; `scales` are its state scales (kStateSize values).
    virtual void start(int lane, const Parameters& plant, const double* scales) = 0;
    /// The commands of all lanes from each lane's tick time and sensed signals (width() values each).
    virtual void control(const double* time_s, const double* ground_speed_mps, const double* wheel_speed_radps,
                         ControllerCommand* commands) = 0;
    /// What `lane` integrates over the next period: its held inputs (`switched`: an input
    /// other than the pressure command changed since the last period or the start, and the
    /// Jacobian is stale), its state (kStateSize values) and the period.
    virtual void set_period(int lane, const PlantInputs& inputs, bool switched, const double* state,
                            double duration_s) = 0;
    /// `lane` has no landing this period.
    virtual void set_idle(int lane) = 0;
    /// Integrates every lane over its period; `succeeded[lane]` is false where it failed.
    virtual void advance(bool* succeeded) = 0;
    /// The state of `lane` after advance (kStateSize values).
    virtual void state(int lane, double* state) const = 0;
    virtual IntegratorStats stats(int lane) const = 0;
};

/// One factory per compiled width; each returns a new kernel (the caller owns it).
namespace lanes_w2 {
LaneKernel* make_lane_kernel(const ControllerDesign& design, const IntegratorSettings& settings);
}
namespace lanes_w4 {
LaneKernel* make_lane_kernel(const ControllerDesign& design, const IntegratorSettings& settings);
}
namespace lanes_w8 {
LaneKernel* make_lane_kernel(const ControllerDesign& design, const IntegratorSettings& settings);
}

}  // namespace isbs
