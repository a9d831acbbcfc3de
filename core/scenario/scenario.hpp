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

#include "core/atmosphere/wind.hpp"
#include "core/earth/ellipsoid.hpp"
#include "core/eom/rigid_body.hpp"
#include "core/gravitation/gravitation.hpp"
#include "core/math/rotations.hpp"
#include "core/scenario/orbital_definition.hpp"

namespace sixdof {

struct AircraftDefinition;  // core/scenario/aircraft_definition.hpp (F-16 cases)
struct RocketDefinition;    // core/scenario/rocket_definition.hpp (case 17)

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

struct Scenario {
  // Catalog entry
  std::string id;                       // e.g. "atmos-09"
  std::string title;
  std::string verifies;
  std::string category;                 // "atmospheric" | "orbital"
  bool runnable = false;
  std::string not_runnable_reason;
  std::optional<std::string> nesc_folder;  // reference-data folder under <data>/atmospheric/
  double duration_s = 0.0;
  double record_interval_s = 0.1;
  double default_step_s = 0.005;        // the case's integration step, used when a run does not choose one
  std::filesystem::path file;           // the scenario file it came from
  std::string source_text;              // its full text (stored with every result)

  // Definition (meaningful when runnable)
  EarthModel earth = wgs84_rotating();
  GravitationModel gravitation = GravitationModel::J2;
  WindModel wind;
  std::string aero_model;               // DAVE-ML path relative to <data>/models/
  std::string inertia_model;
  std::vector<std::pair<std::string, double>> aero_overrides;     // varID = value
  std::vector<std::pair<std::string, double>> inertia_overrides;  // varID = value (e.g. dispersed XMASS)
  InitialConditions initial;
  std::optional<GivenInitialState> given_initial;  // when set, the run starts from it (see above)
  // Set for the aircraft cases (a [trim] section): models, trim, control law, events.
  std::shared_ptr<const AircraftDefinition> aircraft;
  // Set for the orbital cases (category "orbital"): core/scenario/orbital_definition.hpp.
  std::shared_ptr<const OrbitalDefinition> orbital;
  // Set for the two-stage rocket (a [propulsion] section): propulsion model and staging.
  std::shared_ptr<const RocketDefinition> rocket;
};

}  // namespace sixdof
