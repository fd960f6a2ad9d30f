// The lane kernel of width ISBS_LANE_WIDTH, compiled with that width's instruction
// set (core/CMakeLists.txt) into namespace isbs::lanes_wW. Everything here that
// touches a vector is a template over lanes::Vec<W> or lives in that namespace, so no
// code compiled for this instruction set can be picked by the linker for another
// (tests/check_lane_kernels.sh checks the object file).

#include "lane_kernel.h"

#ifndef ISBS_LANE_WIDTH
#error "ISBS_LANE_WIDTH must be 2, 4 or 8"
#endif

#define ISBS_LANE_CONCAT(a, b) a##b
#define ISBS_LANE_NAMESPACE(w) ISBS_LANE_CONCAT(lanes_w, w)

namespace isbs::ISBS_LANE_NAMESPACE(ISBS_LANE_WIDTH) {
namespace {

constexpr int W = ISBS_LANE_WIDTH;
using V = lanes::Vec<W>;
using Mask = lanes::Mask<V>;

Mask only_lane(int lane) {
    Mask m;
    for (int i = 0; i < W; ++i) m[i] = i == lane ? -1 : 0;
    return m;
}

class Kernel final : public LaneKernel {
public:
    Kernel(const ControllerDesign& design, const IntegratorSettings& settings)
        : integrator_(settings, zero_state()), controller_(design) {
        const PlantOf<double> none{};
        const PlantInputsOf<double> off{};
        for (int i = 0; i < W; ++i) {
            set_lane(plant_, i, none);
            set_lane(inputs_, i, off);
        }
        y_ = zero_state();
        duration_ = lanes::splat<V>(0.0);
        switched_ = duration_ != 0.0;
    }

    int width() const override { return W; }

    void start(int lane, const Parameters& plant, const double* scales) override {
        set_lane(plant_, lane, plant_of(plant));
        set_lane(inputs_, lane, inputs_of(PlantInputs{}));
        StateOf<V> wide = zero_state();
        for (std::size_t k = 0; k < kStateSize; ++k) wide[k][lane] = scales[k];
        const Mask here = only_lane(lane);
        integrator_.reset(here, wide);
        controller_.reset(here);
    }

    void control(const double* time_s, const double* ground_speed_mps, const double* wheel_speed_radps,
                 ControllerCommand* commands) override {
        V t, v, omega;
        for (int i = 0; i < W; ++i) {
            t[i] = time_s[i];
            v[i] = ground_speed_mps[i];
            omega[i] = wheel_speed_radps[i];
        }
        const ControllerCommandOf<V> command = controller_.update(t, v, omega);
        for (int i = 0; i < W; ++i)
            commands[i] = {command.pressure_command_pa[i], command.braking[i] != 0, command.antiskid_on[i] != 0};
    }

    void set_period(int lane, const PlantInputs& inputs, bool switched, const double* state,
                    double duration_s) override {
        // Between switches only the pressure command changes.
        if (switched)
            set_lane(inputs_, lane, inputs_of(inputs));
        else
            inputs_.pressure_command_pa[lane] = inputs.pressure_command_pa;
        for (std::size_t k = 0; k < kStateSize; ++k) y_[k][lane] = state[k];
        duration_[lane] = duration_s;
        switched_[lane] = switched ? -1 : 0;
    }

    void set_idle(int lane) override {
        duration_[lane] = 0.0;
        switched_[lane] = 0;
    }

    void advance(bool* succeeded) override {
        integrator_.invalidate_jacobian(switched_);
        const Mask ok = integrator_.advance(PlantProblem<V>{plant_, inputs_}, y_, duration_);
        for (int i = 0; i < W; ++i) succeeded[i] = ok[i] != 0;
    }

    void state(int lane, double* state) const override {
        for (std::size_t k = 0; k < kStateSize; ++k) state[k] = y_[k][lane];
    }

    IntegratorStats stats(int lane) const override { return integrator_.stats(lane); }

private:
    static StateOf<V> zero_state() {
        StateOf<V> zero;
        zero.fill(lanes::splat<V>(0.0));
        return zero;
    }

    PlantOf<V> plant_;
    PlantInputsOf<V> inputs_;
    StateOf<V> y_;
    V duration_;
    Mask switched_;
    Rosenbrock<V> integrator_;
    AntiSkidControllerOf<V> controller_;
};

}  // namespace

LaneKernel* make_lane_kernel(const ControllerDesign& design, const IntegratorSettings& settings) {
    return new Kernel(design, settings);
}

}  // namespace isbs::ISBS_LANE_NAMESPACE(ISBS_LANE_WIDTH)
