// The definition of an aircraft case (NESC F-16 cases 11-16) beyond the
// common Scenario fields: the five S-119 models, the trim condition, the
// control-law switches and commands at t0, and the timed inputs. SI units
// and radians; the scenario reader (reference/catalog_aircraft.cpp) converts
// the file's units. Format: docs/scenario-format.md §3.
#pragma once
#include <string>
#include <vector>

#include "core/earth/ellipsoid.hpp"
#include "core/math/types.hpp"

namespace sixdof {

enum class ControlLaw {
  Control,  // F16_control.dml: SAS + altitude/airspeed/heading/course autopilot
  Gnc,      // F16_gnc.dml: SAS + circumnavigating navigator
};

// Wings-level, unaccelerated, horizontal flight at a given airspeed, altitude
// and heading; the solver adjusts pitch (= alpha, flight-path angle 0), the
// trimmed throttle and the trimmed longitudinal stick.
struct TrimCondition {
  Geodetic position;                     // held
  double true_airspeed_m_s = 0.0;
  double heading_rad = 0.0;
  double roll_rad = 0.0;                 // 0 (wings level)
  double initial_guess_alpha_rad = 0.0;
  double initial_guess_throttle_frac = 0.0;
  double initial_guess_long_stick_frac = 0.0;
};

// Control-law inputs at t0 (after the trim).
struct AutopilotSettings {
  bool stability_augmentation_on = false;
  bool autopilot_on = false;
  double altitude_command_m = 0.0;
  bool eas_command_from_trim = true;     // equivalentAirspeedCommand = trimmed EAS
  double true_base_course_rad = 0.0;     // F16_control trueBaseCourseCommand
  double lateral_deviation_m = 0.0;      // F16_control lateralDeviationError (+ aircraft right of course)
  int select_circumnavigator = 0;        // F16_gnc: 1 North Pole, 0 equator / date line
  // Replace the control law's design references (designAngleOfAttack,
  // designEulerAngle_Pitch, designEquivalentAirspeed: constants in the DML
  // near, not at, the trim) by the trimmed alpha, pitch and EAS, so that the
  // SAS/autopilot starts from zero error at the trim.
  bool design_references_from_trim = false;
};

// A timed input ([[events]] of the scenario file).
struct AircraftEvent {
  enum class Kind {
    AltitudeCommandStep,     // value_1: delta altitude [m]
    EasCommandStep,          // value_1: delta EAS [m/s]
    CourseCommandStep,       // value_1: delta course [rad], + clockwise
    LateralCourseOffset,     // value_1: offset of the new track to the right [m]
    ThrottlePulse,           // value_1: delta throttle [frac], value_2: duration [s]
    LongStickDoublet,        // value_1: amplitude [frac] (+ aft first, - forward first), value_2: half period [s]
    PedalDoublet,            // value_1: amplitude (+ right first), value_2: half period [s]
    LatStickDoublet,         // value_1: amplitude (+ right first), value_2: half period [s]
    AutopilotEngage,         // value_1: select_circumnavigator (F16_gnc)
  };
  double time_s = 0.0;
  Kind kind = Kind::AltitudeCommandStep;
  double value_1 = 0.0;
  double value_2 = 0.0;
};

struct AircraftDefinition {
  // DAVE-ML files relative to <data>/models/.
  std::string aero_model, propulsion_model, inertia_model, control_model, gnc_model;
  ControlLaw control_law = ControlLaw::Control;
  double cg_percent_mac = 25.0;          // inertia-model input vrsPositionOfCM
  TrimCondition trim;
  AutopilotSettings autopilot;
  std::vector<AircraftEvent> events;     // sorted by time
};

}  // namespace sixdof
