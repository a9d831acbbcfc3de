// One vehicle flying in one environment: the assembled derivative
// (t, x) -> x' for the rigid-body state of eom/rigid_body.hpp, the initial
// state built from a scenario's geodetic initial conditions, and a run loop
// that records the NESC signals at the scenario's record interval.
#pragma once
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "core/atmosphere/us1976.hpp"
#include "core/eom/rigid_body.hpp"
#include "core/integrators/steppers.hpp"
#include "core/recording/time_history.hpp"
#include "core/scenario/rocket_options.hpp"
#include "core/scenario/run_loop.hpp"
#include "core/scenario/scenario.hpp"
#include "core/trim/trim_definition.hpp"
#include "core/vehicle/coefficient_aero.hpp"
#include "core/vehicle/mass_properties.hpp"

namespace sixdof {

// The implementation choices a run makes that the scenario does not fix.
struct RunSettings : LoopSettings {
  // true (the default, also of the CLI and of specs without a step list):
  // run_scenario uses the case's own step, Scenario::default_step_s
  // (5 ms atmospheric, 1 s orbital); false: step_s as set.
  bool step_from_scenario = true;
  Atmosphere atmosphere = Atmosphere::equations();
  GravityDirection gravity_direction = GravityDirection::FullVector;
  // How an aircraft case's trim defines "straight and level" (core/trim/).
  TrimDefinition trim_definition = TrimDefinition::HoldLocalLevel;
  // The two-stage rocket's J-dot omega term and moment transfer (case 17).
  RocketOptions rocket;
  // true: a DAVE-ML table input outside its breakpoints where the table does
  // not extrapolate stops the run (daveml::LoadOptions::stop_outside_tables)
  // instead of holding the end value. Off by default: holding is the DAVE-ML
  // rule, the NESC tools did it, and the NESC cases rely on it (the F-16
  // trim iterates beyond Mach 1, case 17 lifts off at alpha -35 deg).
  bool stop_outside_tables = false;
  // Aircraft control law timing (docs/results.md, "F-16 cases"). Default:
  // sampled once per control frame, at the frame's start, and its outputs
  // (surfaces, power lever) held through the integrator's stages, the frame
  // being the integration step (control_frame_s = 0) or a whole number of
  // steps. control_law_continuous: evaluated in every derivative evaluation,
  // as a static map of the state. Sampling needs a single-step fixed-step
  // integrator (Euler, RK2, RK3, RK4); with ABM4, DP54 and RKF78 the default
  // falls back to continuous (their derivative history and error estimate
  // assume a smooth right-hand side) and an explicit frame is an error.
  bool control_law_continuous = false;
  double control_frame_s = 0.0;
};

struct Vehicle {
  MassProperties mass;
  CoefficientAero aero;
};

// Reads the scenario's DAVE-ML models from <data>/models/.
Vehicle load_vehicle(const Scenario& scenario, const std::filesystem::path& data_dir, bool stop_outside_tables = false);

// Everything derived from the state at one instant (SI).
struct Observation {
  double t_s = 0.0;
  Vector3 r_EB_I, v_EB_I, r_EB_E, v_EB_N;  // v_EB_N: velocity relative to the Earth, local NED
  Geodetic position;
  Matrix3 R_BN;
  Matrix3 R_BI;                             // inertial -> body
  Vector3 w_IB_B;
  Vector3 g_I;                              // gravitation (no centrifugal term)
  AtmosphereState air_state{};
  AirData air;
  AeroLoads aero_Mrc;                       // as the aero model gives them, about the MRC
  Vector3 aero_moment_Cm_B_Nm;              // transferred to the centre of mass
  Vector3 a_EB_I;                           // total inertial acceleration of the CM
};

// The gravitation model a scenario and run settings select, with the
// constants of the scenario's Earth model. Every flight model builds it here.
GravityField gravity_field(const Scenario& scenario, const RunSettings& settings);

// Everything in o that the environment fixes at (t, x): positions and
// velocities in I, E and N, geodetic position, attitude, gravitation g_I, the
// atmosphere and the air data (wind; body rate relative to the air mass).
// The vehicle's loads and a_EB_I are left to the caller. Shared by every
// atmospheric flight model so the formulas exist once.
void observe_environment(const EarthModel& earth, const GravityField& gravity, const Atmosphere& atmosphere,
                         const WindModel& wind, double t, const State13& x, Observation& o);

// The rigid-body state at t = 0 from geodetic initial conditions (ECI = ECEF at t = 0).
State13 initial_state_from(const EarthModel& earth, const InitialConditions& ic);
// The scenario's given initial state if it has one, else initial_state_from.
State13 initial_state_of(const Scenario& scenario);

// The sphere and brick cases (1-10): rigid body, coefficient aerodynamics.
// A Flight for run_flight (run_loop.hpp).
class AtmosphericFlight {
 public:
  using State = State13;
  AtmosphericFlight(const Scenario& scenario, const Vehicle& vehicle, const RunSettings& settings);

  State13 initial_state() const;
  // Non-const: evaluates the DAVE-ML program in this object's own workspace.
  void operator()(double t, const State13& x, State13& dxdt);
  void project(State13& x) const { normalize_attitude(x); }
  double next_event_after(double) const { return std::numeric_limits<double>::infinity(); }
  void apply_event(double, State13&) const {}
  void record(TimeHistory& h, double t, const State13& x);
  Observation observe(double t, const State13& x);
  const Vehicle& vehicle() const { return vehicle_; }

 private:
  // operator() in its pieces: environment fills o up to the air data;
  // complete takes o.aero_Mrc to the moment about the CM and a_EB_I;
  // derivative is the rigid-body x'.
  void environment(double t, const State13& x, Observation& o) const;
  void complete(Observation& o) const;
  State13 derivative(const State13& x, const Observation& o) const;
  void evaluate(double t, const State13& x, Observation& o);

  const Scenario& scenario_;
  const Vehicle& vehicle_;
  GravityField gravity_;
  Atmosphere atmosphere_;
  Matrix3 inertia_inv_B_;
  std::vector<double> aero_ws_;
};

// Integrates the scenario from 0 to duration_s and records every
// record_interval_s (run_flight). The fixed step must divide the record interval.
RunResult simulate(const Scenario& scenario, const Vehicle& vehicle, const RunSettings& settings);

}  // namespace sixdof
