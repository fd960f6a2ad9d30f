#include "controller.h"

#include "lqr.h"

namespace isbs {

ControllerDesign design_controller(const Parameters& nominal) {
    // Slip-error dynamics as a double integrator on [z, e]: A = [[0,1],[0,0]], B = [0,1]ᵀ.
    Eigen::MatrixXd A(2, 2), B(2, 1), Q(2, 2), R(1, 1);
    A << 0, 1, 0, 0;
    B << 0, 1;
    Q << nominal.controller.q1, 0, 0, nominal.controller.q2;
    R << nominal.controller.r;
    const Eigen::MatrixXd K = lqr_gain(A, B, Q, R);
    return ControllerDesign{nominal, K(0, 0), K(0, 1)};
}

}  // namespace isbs
