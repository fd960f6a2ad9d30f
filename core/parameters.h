#pragma once
// The model's parameters as plain data, SI units (docs/parameters.md).
//
// Field values come only from the parameter table (parameter_table.h): the
// table's defaults, then a scenario file, then `--set` overrides. Nothing else in
// the code holds a parameter value.
//
// The structs the plant reads are templates over the number type (`…Of<Real>`):
// double here, SIMD lanes of W landings' values in the batched integrator
// (plant.h, PlantOf), with the same field names so that each law is written once.

namespace isbs {

template <class Real = double>
struct EnvironmentOf {
    Real gravity_mps2;
    Real air_density_kgpm3;
};
using Environment = EnvironmentOf<>;

template <class Real = double>
struct AircraftOf {
    Real mass_kg;            ///< mass carried by the braked wheel
    Real wing_area_m2;       ///< wing area share of that wheel
    Real drag_coefficient;   ///< C_D during the ground roll
    Real lift_coefficient;   ///< C_L during the ground roll
    Real rolling_f0;         ///< rolling resistance, constant part
    Real rolling_f1_spm;     ///< rolling resistance, speed part [s/m]
    Real fixed_load_n;       ///< fixed vertical load (test bench); 0: M g − F_L
};
using Aircraft = AircraftOf<>;

template <class Real = double>
struct WheelOf {
    Real radius_m;
    Real inertia_kgm2;
    Real slip_speed_floor_mps;  ///< s = (v − ωR)/max(v, floor)
};
using Wheel = WheelOf<>;

/// Magic-formula coefficients μ(s) = D sin(C atan(B s − E (B s − atan(B s)))).
template <class Real = double>
struct TyreRunwayOf {
    Real B, C, D, E;
};
using TyreRunway = TyreRunwayOf<>;

template <class Real = double>
struct BrakeOf {
    Real torque_gain_nmpa;   ///< k_T = f_c R_b A_b N_f
    Real return_pressure_pa;
    Real omega_eps_radps;    ///< friction regularisation speed
};
using Brake = BrakeOf<>;

template <class Real = double>
struct PumpOf {
    Real displacement_m3prev;
    Real gear_ratio;
    Real eta_volumetric;
    Real eta_mechanical;
    Real set_pressure_pa;
    Real regulation_band_pa;
    Real swash_time_constant_s;
};
using Pump = PumpOf<>;

template <class Real = double>
struct ReliefOf {
    Real crack_pressure_pa;
    Real gain_m3pspa;
};
using Relief = ReliefOf<>;

template <class Real = double>
struct SupplyOf {
    Real line_volume_m3;
    Real initial_pressure_pa;
};
using Supply = SupplyOf<>;

template <class Real = double>
struct FluidOf {
    Real bulk_modulus_pa;
};
using Fluid = FluidOf<>;

template <class Real = double>
struct AccumulatorOf {
    Real gas_volume_m3;      ///< V0, gas volume at precharge
    Real precharge_pa;       ///< p0
    Real polytropic_exponent;
};
using Accumulator = AccumulatorOf<>;

template <class Real = double>
struct ServoOf {
    Real pilot_leak_m3pspa;
    Real flow_gain_m3pssqrtpa;
    Real time_constant_s;
    Real feedback_gain;
    Real feedback_reference_pa;
    Real orifice_eps_pa;
};
using Servo = ServoOf<>;

template <class Real = double>
struct ActuatorOf {
    Real volume_m3;
    Real gap_volume_m3;
    Real contact_pressure_pa;
    Real compliance_m3ppa;
    Real leak_m3pspa;
    Real contact_width_pa;
};
using Actuator = ActuatorOf<>;

struct ControllerParameters {
    double period_s;
    double brake_speed_mps;
    double slip_ref;
    double q1, q2, r;          ///< LQR weights Q = diag(q1, q2), R = r
    double integral_limit;     ///< |z| clamp
    double pressure_command_max_pa;
    double antiskid_off_speed_mps;
    double hold_pressure_pa;
    double brake_start_time_s; ///< < 0: start braking by speed
};

struct RunParameters {
    double touchdown_speed_mps;
    double stop_speed_mps;
    double max_time_s;
    double hold_speed_time_s;  ///< test-bench drum: v reset to v0 at ticks before this
    double max_distance_m;     ///< the run ends (an overrun) once x passes this; 0: no limit
    /// Scales the true runway's peak friction D (the scenario's or the drawn condition's,
    /// faults/run.h): runway friction scatter beside a runway condition.
    double runway_friction_factor;
};

/// The supply-pressure monitor of the redundancy configurations (docs/faults.md, "Redundancy configurations").
struct MonitorParameters {
    double low_pressure_pa;            ///< trips when p_s stays below this
    double detect_time_s;              ///< ... for this long
    double arm_time_s;                 ///< armed this long after braking starts
    double min_speed_mps;              ///< ... and only at sensed speeds from this up
};

/// A motor-driven backup pump's sizing (aux or backup motor, docs/faults.md, "Redundancy configurations").
struct MotorParameters {
    double power_max_w;
    double flow_max_m3ps;
    double efficiency;
};

struct AuxMotorParameters {
    double on_speed_mps;               ///< runs while braking and sensed v below this
    MotorParameters motor;
};

struct BackupMotorParameters {
    double engage_time_s;              ///< delay from the monitor trip
    MotorParameters motor;
};

template <class Real = double>
struct MotorLawParametersOf {
    Real pressure_floor_pa;          ///< the power law's p_s floor: η P_max / max(p_s, floor)
};
using MotorLawParameters = MotorLawParametersOf<>;

struct CentralParameters {
    double switch_time_s;              ///< selector-valve delay from the monitor trip
    double supply_pressure_pa;
    double line_gain_m3pssqrtpa;
};

/// Thresholds that define the reported per-landing metrics (docs/model.md §8).
struct MetricParameters {
    double lock_slip;                  ///< a wheel counts as locked at slip ≥ this
    double accumulator_supply_max_speed_mps;
    double accumulator_supply_pressure_pa;
};

/// The design case of the sizing method (docs/model.md §11, paper §3).
struct SizingParameters {
    double stop_time_s;                ///< T of the uniform deceleration from v0
    double brake_flow_m3ps;            ///< rated (mean) brake-actuator flow Q_b
    double min_pressure_pa;            ///< lowest accumulator pressure allowed
};

/// Step-size control of the integrator.
struct SolverParameters {
    double rtol;                       ///< relative tolerance
    double atol_fraction;              ///< absolute tolerance as a fraction of each state's scale
    double jacobian_max_age;           ///< steps a Jacobian is reused for (W-method)
};

struct Parameters {
    Environment env;
    Aircraft aircraft;
    Wheel wheel;
    TyreRunway runway;
    Brake brake;
    Pump pump;
    Relief relief;
    Supply supply;
    Fluid fluid;
    Accumulator accumulator;
    Servo servo;
    Actuator actuator;
    ControllerParameters controller;
    MonitorParameters monitor;
    AuxMotorParameters aux_motor;
    BackupMotorParameters backup_motor;
    MotorLawParameters motors;
    CentralParameters central;
    RunParameters run;
    MetricParameters metrics;
    SizingParameters sizing;
    SolverParameters solver;
};

}  // namespace isbs
