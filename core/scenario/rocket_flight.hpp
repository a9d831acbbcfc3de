// Case 17: the two-stage rocket as a Flight for run_flight (run_loop.hpp).
//
// State (15): the 13 rigid-body states of eom/rigid_body.hpp (position and
// velocity of the CURRENT centre of mass) plus propellant used by stage 1 and
// stage 2 [kg]. Mass, CM and inertia follow from the propellant used
// (twostage_inertia.dml); thrust and flow from the firing flags
// (twostage_prop.dml); aero about the moving moment reference centre,
// transferred to the CM: M_cm = M_mrc - r_(mrc->cm) x F.
//
// Events, landed on exactly (burnout times in closed form: constant thrust
// and Isp give t_bo = t_ign + propellant / mdot):
//   t_bo1  stage-1 cut-off (propellant used snapped to the capacity);
//   t_sep = t_bo1 + coast: stage 1 dropped, stage 2 ignited. The CM jumps
//          forward along body x (9.42 m -> 4.80 m aft of the nose): position
//          += R_IB dr_B, velocity += R_IB (w x dr_B) (same rigid motion);
//   t_bo2  stage-2 cut-off.
//
// Euler's equation with time-varying inertia J(t): J w' = M - w x (J w) - k J' w.
//   k = 0 (InertiaRateTerm::Omitted, default): the quasi-rigid form. For a
//     body that loses mass, the -J' w of d(Jw)/dt = M is cancelled to first
//     order by the angular momentum the exhaust carries away (the rocket does
//     not spin up because it burns propellant); the remaining jet-damping
//     term needs the nozzle geometry, which the models do not give.
//   k = 1 (Full): d(J w)/dt = M, angular momentum of the remaining mass kept.
//   k = 1/2 (Half): rotational kinetic energy kept (w ~ J^-1/2 when torque-free).
// The variants exist for the case-17 sweep (docs/case17.md).
#pragma once
#include <array>
#include <filesystem>
#include <limits>

#include "core/scenario/rocket_definition.hpp"
#include "core/scenario/run_loop.hpp"
#include "core/scenario/scenario.hpp"
#include "core/scenario/rocket_options.hpp"
#include "core/scenario/simulation.hpp"
#include "core/vehicle/rocket/two_stage.hpp"

namespace sixdof {

// InertiaRateTerm, MomentTransfer, RocketOptions: core/scenario/rocket_options.hpp (RunSettings::rocket).

class RocketFlight {
 public:
  using State = Eigen::Matrix<double, 15, 1>;
  RocketFlight(const Scenario& scenario, const TwoStageRocket& rocket, const RunSettings& settings,
               const RocketOptions& options = {});

  State initial_state() const;
  void operator()(double t, const State& x, State& dxdt);
  void project(State& x) const { x.segment<4>(6).normalize(); }
  double next_event_after(double t) const;
  void apply_event(double t, State& x);
  void record(TimeHistory& h, double t, const State& x);
  Observation observe(double t, const State& x);

  // Event times [s]: stage-1 ignition, stage-1 burnout, separation + stage-2 ignition, stage-2 burnout.
  const std::array<double, 4>& event_times() const { return events_; }

 private:
  void evaluate(double t, const State& x, Observation& o, State* dxdt);

  const Scenario& scenario_;
  const RocketDefinition& def_;
  const TwoStageRocket& rocket_;
  RocketOptions options_;
  GravityField gravity_;
  Atmosphere atmosphere_;
  TwoStageWorkspace ws_;
  std::array<double, 4> events_{};
  int passed_ = 0;  // events applied so far
  bool firing1_ = false, firing2_ = false, staged_ = false;
  Matrix3 dJ_dused1_, dJ_dused2_;  // inertia slope per kg of propellant (the model is linear)
};

// The three DMLs from <data>/models/ with the scenario's overrides. The
// scenario's stage thrusts and specific impulses ([propulsion]) are the
// propulsion model's stg1maxThrust, stg2maxThrust, stg1isp and stg2isp: set
// from the scenario, so that dispersing them in the scenario moves the run.
TwoStageRocket load_two_stage_rocket(const Scenario& scenario, const std::filesystem::path& data_dir,
                                     bool stop_outside_tables = false);
// The propulsion-model varIDs the scenario's [propulsion] numbers set (load_two_stage_rocket).
inline constexpr const char* kRocketScenarioBoundPropVars[] = {"stg1maxThrust", "stg2maxThrust", "stg1isp", "stg2isp"};

// Loads the rocket (load_two_stage_rocket) and runs the scenario.
RunResult simulate_rocket(const Scenario& scenario, const RunSettings& settings, const std::filesystem::path& data_dir,
                          const RocketOptions& options = {});

}  // namespace sixdof
