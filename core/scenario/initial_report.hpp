// The initial state of a run in every frame the check cases use, with the
// constants that enter it: what `sixdof ic` prints and every run stores, so
// another tool can start from exactly the same point (NESC lesson 6: much of
// the study went into misread initial conditions, Earth- vs inertial-relative
// rates, Euler sequences, constants).
//
// Built by constructing the case's own flight model and asking it for its
// initial state, so it is the state the run integrates from (for the F-16, the
// trimmed state of the run's trim definition), not a second derivation.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "core/earth/ellipsoid.hpp"
#include "core/math/euler_sequences.hpp"
#include "core/scenario/aircraft_flight.hpp"
#include "core/scenario/simulation.hpp"

namespace sixdof {

struct InitialStateReport {
  std::string case_id;
  std::string flight;             // "atmospheric", "aircraft", "rocket", "orbital"
  State13 x = State13::Zero();    // exactly what the run starts from

  // Constants (SI)
  EarthModel earth;               // radius, flattening, rotation rate, GM, J2
  std::string gravitation;        // the gravitation model in words
  std::optional<double> sun_gm_m3_s2, moon_gm_m3_s2;

  // Earth orientation at t = 0: ECI -> ECEF. Atmospheric cases: the ECI frame
  // is the ECEF frame at t = 0 (angle 0). Orbital: J2000 -> Earth-fixed by
  // IAU-76/80 precession-nutation and GAST at the case epoch.
  Matrix3 R_EI = Matrix3::Identity();
  double earth_rotation_angle_rad = 0.0;   // GAST for orbital cases
  std::optional<double> gmst_rad;
  std::string epoch_utc;                   // orbital cases: ISO 8601 UTC
  std::optional<double> jd_tt;             // orbital: Julian date (TT) of the epoch

  // Position and velocity
  Geodetic position;              // geodetic, on the case's ellipsoid
  double geocentric_latitude_rad = 0.0;
  Vector3 r_EB_I = Vector3::Zero(), v_EB_I = Vector3::Zero();   // ECI; v inertial
  Vector3 r_EB_E = Vector3::Zero();                             // ECEF
  Vector3 v_EB_E = Vector3::Zero();                             // velocity relative to the Earth, ECEF axes
  Vector3 v_EB_N = Vector3::Zero();                             // relative to the Earth, NED axes
  Vector3 wind_N = Vector3::Zero();                             // air mass relative to the Earth, NED
  Vector3 v_air_N = Vector3::Zero();                            // relative to the air mass, NED

  // Attitude
  EulerAngles euler_BN;           // 3-2-1 from local NED to body
  std::optional<EulerAngles> euler_BL;   // orbital: from LVLH to body, in `euler_BL_sequence`
  EulerSequence euler_BL_sequence = EulerSequence::Yaw321;
  Quaternion q_IB = Quaternion::Identity();   // body -> ECI (scalar first when printed)
  Matrix3 R_IB = Matrix3::Identity();         // body -> ECI direction cosines

  // Body rates, body axes
  Vector3 w_IB_B = Vector3::Zero();   // w.r.t. inertial space
  Vector3 w_EB_B = Vector3::Zero();   // w.r.t. the Earth

  std::optional<AircraftTrim> trim;   // the F-16's trim (its `state` is x)
  bool trim_given = false;            // taken from Scenario::given_initial, not solved
};

// The initial state of `scenario` run with `settings` (models read from
// <data_dir>/models). Throws what the flight's construction throws (model-file
// errors name the file; an aircraft trim that fails throws TrimError).
InitialStateReport initial_state_report(const Scenario& scenario, const RunSettings& settings,
                                        const std::filesystem::path& data_dir);

// The orbital kind's part of the report: its flight's state, Earth
// orientation at the epoch and the attitude w.r.t. LVLH (report_initial_state).
void report_orbital_initial_state(const Scenario& scenario, const OrbitalDefinition& def,
                                  const std::filesystem::path& data_dir, InitialStateReport& report);

}  // namespace sixdof
