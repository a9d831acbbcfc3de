// The orbital check cases (NESC 2015 orbital set, ORBITAL_CASES.md) as a
// Flight for run_flight (run_loop.hpp).
//
// State: the rigid-body State13 of eom/rigid_body.hpp in the J2000 frame I.
// Forces on the centre of mass (inertial components):
//   Earth gravitation   inverse square, or GEM-T1 n x n in the Earth-fixed
//                       frame E (R_EI from core/earth/orientation.hpp)
//   Sun, Moon           point masses with the indirect term (third_body.hpp)
//   drag                -1/2 rho CD S |v_rel| v_rel, v_rel = v_EB_I - w_IE x r_EB_I,
//                       rho constant (6A) or MET 2.0 (JEOD variant) evaluated at
//                       every derivative call (JEOD: once per 1/32 s step)
//                       (co-rotating atmosphere), no torque (ballistic drag
//                       through the CM, as JEOD's DRAG_OPT_CD)
//   force pulses        body-fixed, through the CM
// Earth orientation and the Sun and Moon depend on time only: by default
// they come from a per-flight Chebyshev cache (OrbitalDefinition::time_models,
// InterpolatedEarthOrientation, InterpolatedEphemeris; errors at the rounding
// level, tests/orbital/test_time_model_cache.cpp), or from ERFA directly.
// Torques about the CM (body axes): central-field gravity gradient
// (gravity_gradient.hpp) and body-fixed torque pulses.
//
// Pulse edges are events (next_event_after), so the steps land on them and
// every integrator step sees one constant set of pulses: the set is chosen in
// apply_event(t) for [t, next edge), which makes a pulse active on exactly
// [start, end).
//
// Step: an orbital case's file names its fixed step (integration_step_s,
// 1 s: RK4 at 1 s is ~1e-5 m over 8 h on these orbits, see
// tests/orbital/test_orbital_cases.cpp); the catalog reader makes it the
// scenario's default step, which run_scenario uses unless the run settings
// ask for a step explicitly (RunSettings::step_from_scenario = false).
#pragma once
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>

#include "core/atmosphere/met.hpp"
#include "core/earth/ellipsoid.hpp"
#include "core/earth/orientation.hpp"
#include "core/eom/rigid_body.hpp"
#include "core/gravitation/spherical_harmonics.hpp"
#include "core/gravitation/third_body.hpp"
#include "core/recording/time_history.hpp"
#include "core/scenario/orbital_definition.hpp"
#include "core/scenario/simulation.hpp"
#include "core/vehicle/mass_properties.hpp"

namespace sixdof {

// The immutable models an orbital case needs, read once from the data directory.
struct OrbitalModels {
  MassProperties mass;
  std::shared_ptr<const SphericalHarmonicGravity> harmonics;  // null for inverse square
  std::shared_ptr<const Ephemeris> ephemeris;                 // null when no third body is on
};
OrbitalModels load_orbital_models(const Scenario& scenario, const std::filesystem::path& data_dir);

// Everything derived from the state at one instant (SI, frames in the names).
struct OrbitalObservation {
  double t_s = 0.0;
  Vector3 r_EB_I, v_EB_I, w_IB_B;
  Matrix3 R_BI;
  EarthRotation earth{};           // valid when has_earth
  bool has_earth = false;
  Vector3 r_EB_E = Vector3::Zero();
  Geodetic position;
  Vector3 g_planet_I = Vector3::Zero();     // Earth gravitation (no centrifugal term)
  Vector3 a_third_body_I = Vector3::Zero();
  Vector3 a_drag_I = Vector3::Zero();
  Vector3 force_pulse_B_N = Vector3::Zero();
  Vector3 torque_B_Nm = Vector3::Zero();    // gravity gradient + pulses, about the CM
  Vector3 gg_torque_B_Nm = Vector3::Zero();
  double density_kg_m3 = 0.0;               // valid when has_atmosphere; NaN outside MET's 90-2500 km
  double temperature_K = 0.0;
  bool has_atmosphere = false;
  Vector3 a_EB_I = Vector3::Zero();         // total inertial acceleration of the CM
};

class OrbitalFlight {
 public:
  using State = State13;
  // given_initial_state: start from this state instead of the definition's
  // (Scenario::given_initial, the round trip of `sixdof ic`).
  OrbitalFlight(const OrbitalDefinition& def, const OrbitalModels& models,
                std::optional<State13> given_initial_state = std::nullopt);

  State13 initial_state() const;
  void operator()(double t, const State13& x, State13& dxdt) const;
  void project(State13& x) const { normalize_attitude(x); }
  double next_event_after(double t) const;
  void apply_event(double t, State13& x);
  void record(TimeHistory& h, double t, const State13& x) const;
  OrbitalObservation observe(double t, const State13& x) const { return evaluate(t, x, true); }

  TimeHistory make_history() const;
  const EarthOrientation& earth_orientation() const { return orientation_; }
  const EarthModel& ellipsoid() const { return ellipsoid_; }
  // The MET 2.0 inputs at t seconds after the epoch and geodetic position p
  // (JEOD variant, Sun from the time, the case's F10.7 / mean / Ap).
  MetInputs met_inputs(double t, const Geodetic& p) const;

 private:
  std::optional<State13> given_initial_state_;
  OrbitalObservation evaluate(double t, const State13& x, bool for_output) const;
  bool records_atmosphere() const;
  // The time-only models as def_.time_models asks (cached or direct).
  EarthRotation earth_rotation(double t) const;
  SunMoonPositions sun_moon(double t) const;

  const OrbitalDefinition& def_;
  const OrbitalModels& models_;
  EarthOrientation orientation_;
  // Interpolated time models: per flight (one thread), filled lazily segment
  // by segment as the run's time advances; mutable because a derivative
  // evaluation (const) may have to build the next segment. Empty when
  // def_.time_models is Direct (the ephemeris also when no third body is on).
  mutable std::optional<InterpolatedEarthOrientation> cached_orientation_;
  mutable std::optional<InterpolatedEphemeris> cached_sun_moon_;
  EarthModel ellipsoid_;
  Matrix3 inertia_inv_B_;
  Vector3 active_force_B_ = Vector3::Zero();
  Vector3 active_torque_B_ = Vector3::Zero();
};

// Integrates an orbital scenario (Scenario::orbital()) from 0 to duration_s.
RunResult simulate_orbital(const Scenario& scenario, const RunSettings& settings,
                           const std::filesystem::path& data_dir);

}  // namespace sixdof
