// A check case as sixdof runs it: environment, vehicle and initial state, in
// SI. Built from a scenario file (reference/catalog.hpp reads them); units
// from the file are converted at that edge.
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/atmosphere/us1976.hpp"
#include "core/atmosphere/wind.hpp"
#include "core/earth/ellipsoid.hpp"
#include "core/eom/rigid_body.hpp"
#include "core/gravitation/gravitation.hpp"
#include "core/math/rotations.hpp"
#include "core/scenario/flight_kind.hpp"
#include "core/scenario/orbital_definition.hpp"

namespace sixdof {

enum class BodyRateReference { Inertial, Earth };

struct InitialConditions {
  Geodetic position;                    // geodetic latitude, longitude, height above the ellipsoid
  Vector3 v_EB_N_m_s = Vector3::Zero(); // velocity relative to the Earth, local NED
  EulerAngles attitude_BN;              // 3-2-1 Euler angles from local NED to body
  Vector3 w_B_rad_s = Vector3::Zero();  // body rates, body axes, relative to `rate_reference`
  BodyRateReference rate_reference = BodyRateReference::Inertial;
};

// The exact state a run starts from, given instead of derived from the case's
// initial conditions: `sixdof ic` prints it (17 significant digits, so it reads
// back to the same doubles) and `sixdof run --ic FILE` starts from it, which
// reproduces the run bit for bit. For an aircraft case the trim's unknowns are
// given too and the trim is not solved again.
struct GivenTrim {
  double pitch_rad = 0.0;        // the trim's pitch unknown (design reference of the autopilot cases)
  double throttle_frac = 0.0;    // trimmedPilotControl_throttle
  double long_stick_frac = 0.0;  // trimmedPilotControl_long
};
struct GivenInitialState {
  State13 x = State13::Zero();   // r_EB_I, v_EB_I, q_IB (body -> inertial), w_IB_B at t = 0
  std::optional<GivenTrim> trim;
};

// DAVE-ML constants replaced before a model is compiled, per role, by varID
// and in the model's own units (daveml::LoadOptions::overrides): the case
// file's own overrides and a Monte-Carlo sample's model constants.
struct ModelOverrides {
  std::vector<std::pair<std::string, double>> aero, inertia, propulsion, control;
  std::vector<std::pair<std::string, double>>& of(ModelRole role);
  const std::vector<std::pair<std::string, double>>& of(ModelRole role) const;
};

// One number of the scenario file, by the name a dispersion gives it: its
// TOML path, with a vector's components by their axis names
// ("initial.velocity_ned_ft_s.E", "initial.euler_deg.pitch",
// "events[0].delta_ft"). The kind's reader lists every number it reads, and
// says which of them its flight does not use (`refused`, with why): those
// cannot be dispersed. A number the file may leave out has its default as
// `nominal` and `present = false` (a dispersion inserts it).
struct ScenarioParameter {
  std::string name;            // the dispersion parameter name
  std::string table;           // TOML path of the table holding it ("" = top level, "events[0]")
  std::string key;             // its key in that table
  int component = -1;          // -1: a scalar; 0..2: element of a 3-vector
  double nominal = 0.0;        // file units
  bool present = true;
  std::string refused;         // non-empty: why a dispersion of it is refused
  // Set with the number when it is inserted (e.g. environment.wind = "steady"
  // for a wind added to a case without one).
  std::string inserted_with_key, inserted_with_value;
};

struct Scenario {
  // Catalog entry
  std::string id;                       // e.g. "atmos-09"
  std::string title;
  std::string verifies;
  std::string category;                 // "atmospheric" | "orbital" (the NESC set it belongs to)
  bool runnable = false;
  std::string not_runnable_reason;
  std::optional<std::string> nesc_folder;  // reference-data folder under <data>/atmospheric/
  double duration_s = 0.0;
  double record_interval_s = 0.1;
  double default_step_s = 0.005;        // the case's integration step, used when a run does not choose one
  std::filesystem::path file;           // the scenario file it came from
  std::string source_text;              // its full text (stored with every result)
  std::vector<ScenarioParameter> parameters;  // every number of the file (the dispersible ones unless refused)

  // Definition (meaningful when runnable)
  FlightKind kind;                      // which flight, with its kind-specific definition
  EarthModel earth = wgs84_rotating();
  GravitationModel gravitation = GravitationModel::J2;
  WindModel wind;
  AtmospherePerturbation atmosphere_perturbation;  // [environment] density_factor, temperature_offset_K
  std::string aero_model;               // DAVE-ML path relative to <data>/models/ (coefficient body, rocket)
  std::string inertia_model;
  ModelOverrides overrides;
  InitialConditions initial;
  std::optional<GivenInitialState> given_initial;  // when set, the run starts from it (see above)

  // The kind's definition; std::invalid_argument naming the case when the
  // scenario is another kind (for code that has already visited the kind, and tests).
  const AircraftDefinition& aircraft() const;
  const RocketDefinition& rocket() const;
  const OrbitalDefinition& orbital() const;
};

}  // namespace sixdof
