// An S-119 aircraft (the NESC F-16, cases 11-16) flying over the rotating
// WGS-84 Earth: trimmed at t0 (core/trim/, with RunSettings::trim_definition),
// then integrated with its control law in the loop and the scenario's timed
// inputs (command steps, lateral course offset, pilot pulses and doublets).
// A Flight for run_flight (run_loop.hpp). Environment evaluation is shared
// with AtmosphericFlight (observe_environment, simulation.hpp).
//
// Forces and moments: aero and thrust act about the moment reference centre
// (README-F16 "Trimmed flight conditions"); the moment about the CM is
//   M_cm = M_mrc - r_MrcToCm x F.
// The recorded aero_bodyForce / aero_bodyMoment columns are the aerodynamic
// part only (no thrust), the moment about the CM.
#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/scenario/aircraft_definition.hpp"
#include "core/scenario/simulation.hpp"
#include "core/trim/level_flight.hpp"
#include "core/vehicle/aircraft_model.hpp"

namespace sixdof {

// The scenario's five models with its overrides (Scenario::overrides), then
// control_law_overrides on top. stop_outside_tables:
// daveml::LoadOptions::stop_outside_tables for the aero and propulsion tables.
AircraftModel load_aircraft_model(const Scenario& scenario, const std::filesystem::path& data_dir,
                                  const std::vector<std::pair<std::string, double>>& control_law_overrides = {},
                                  bool stop_outside_tables = false);

// The trim did not converge (a numerical failure of the run, not bad input).
struct TrimError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct AircraftTrim {
  TrimDefinition definition = TrimDefinition::HoldLocalLevel;
  bool converged = false;
  int iterations = 0;
  double pitch_rad = 0.0, alpha_rad = 0.0;
  double throttle_frac = 0.0, long_stick_frac = 0.0;   // trimmedPilotControl_throttle / _long
  double elevator_rad = 0.0, power_lever_frac = 0.0;
  double eas_m_s = 0.0, tas_m_s = 0.0, mach = 0.0;
  Vector3 w_IB_B = Vector3::Zero();
  LevelFlightResidual residual;                         // at the solution, all six components
  Vector3 tolerance = Vector3::Zero();                  // on (u', w', q') [m/s^2, m/s^2, rad/s^2]
  State13 state = State13::Zero();
};

class AircraftFlight {
 public:
  using State = State13;
  // Trims at construction; throws TrimError if the trim does not converge.
  AircraftFlight(const Scenario& scenario, const AircraftModel& model, const RunSettings& settings);

  const AircraftTrim& trim() const { return trim_; }
  State13 initial_state() const { return trim_.state; }
  void operator()(double t, const State13& x, State13& dxdt);
  // Samples the control law at the start of a control frame (RunSettings::control_frame_s).
  void begin_step(double t, const State13& x);
  void project(State13& x) const { normalize_attitude(x); }
  double next_event_after(double t) const;
  void apply_event(double t, State13& x);
  void record(TimeHistory& h, double t, const State13& x);
  Observation observe(double t, const State13& x);

 private:
  struct Edge {
    enum class Op { AddAltitudeCmd, AddEasCmd, AddCourseCmd, LateralOffset, AddThrottle, AddLongStick, AddPedal,
                    AddLatStick, EngageAutopilot };
    double t_s;
    Op op;
    double value;
  };
  // The control-law inputs at (t, x): the commands, and the cross-track
  // distance once a lateral course offset is active.
  ControlInputs inputs_at(double t, const State13& x) const;
  // The environment at (t, x) into o and what the control law and the
  // models are fed from it.
  AircraftFeedback feedback(double t, const State13& x, Observation& o) const;
  AircraftFeedback feedback_from(const Observation& o) const;
  // held: control outputs to use instead of evaluating the control law.
  void derive(double t, const State13& x, const ControlInputs& in, State13& xdot, Observation& o,
              const ControlOutputs* held = nullptr);
  void solve_trim(TrimDefinition definition);
  void use_given_trim(const GivenInitialState& given, TrimDefinition definition);
  void describe_trim(const ControlInputs& in, const Observation& o);

  const Scenario& scenario_;
  const AircraftDefinition& def_;
  const AircraftModel& model_;
  GravityField gravity_;
  Atmosphere atmosphere_;
  double rho_sea_level_kg_m3_ = 0.0;
  Matrix3 inertia_inv_B_;
  AircraftModel::Workspace ws_;
  AircraftTrim trim_;
  ControlInputs inputs_;
  std::vector<Edge> edges_;
  std::size_t next_edge_ = 0;
  // Lateral course offset: signed cross-track distance from the line through
  // track_ref_E_ along the base course, measured along right_E_ (+ right).
  bool track_active_ = false;
  Vector3 track_ref_E_ = Vector3::Zero(), right_E_ = Vector3::Zero();
  double track_offset_m_ = 0.0;
  // Sampled control law: frame (0 = continuous), next sample time, held outputs.
  double control_frame_s_ = 0.0;
  double next_sample_s_ = 0.0;
  ControlOutputs held_;
  ControlOutputs last_control_;  // of the last derive
};

// Loads the models from <data>/models/, trims and integrates the case.
RunResult simulate_aircraft(const Scenario& scenario, const RunSettings& settings, const std::filesystem::path& data_dir);

}  // namespace sixdof
