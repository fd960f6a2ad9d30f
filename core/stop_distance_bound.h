#pragma once
// A kinematic lower bound on a landing's stop distance, from the aircraft and the
// runway alone (docs/model.md §2): no brake, valve or fault can make the tyre force
// exceed the runway's peak friction, |μ(s)| ≤ |D|, on a load F_v ≤ F_max (M g, or
// the fixed bench load), so with k = ½ ρ C_D S
//     M dv/dt ≥ −(|D| F_max + k v²)
// and integrating from the touchdown speed v0 down to the stop speed v_stop:
//     x_stop ≥ (M / 2k) ln((|D| F_max + k v0²) / (|D| F_max + k v_stop²)),
// which tends to M (v0² − v_stop²) / (2 |D| F_max) as k → 0.
// Campaigns use it to tell, without simulating, that a faulty run cannot be
// beyond major_factor × its fault-free twin's stop distance.

#include "parameters.h"

namespace isbs {

/// The bound [m]; 0 when none holds (the test bench resets v, a zero load or friction).
double stop_distance_lower_bound_m(const Parameters& plant);

}  // namespace isbs
