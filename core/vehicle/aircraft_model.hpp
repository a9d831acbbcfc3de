// An aircraft assembled from S-119 (DAVE-ML) models, as the NESC F-16
// package defines it (models/F16_package/README/README.html):
//   aero     body-axis total coefficients aeroBodyForceCoefficient_X/Y/Z and
//            aeroBodyMomentCoefficient_Roll/Pitch/Yaw about the moment
//            reference centre (MRC), reference area/span/chord; inputs
//            trueAirspeed, angleOfAttack, angleOfSideslip, bodyAngularRate_*,
//            elevator/aileron/rudderDeflection;
//   prop     thrustBodyForce_X/Y/Z and thrustBodyMoment_* about the MRC from
//            powerLeverAngle, altitudeMSL, mach (steady-state thrust: the
//            model has no engine lag, so neither does the assembly);
//   inertia  mass, inertia about the CM, bodyPositionOfCmWrtMrc_* for the
//            input vrsPositionOfCM (% MAC);
//   control  the control law (F16_control or F16_gnc): pilot controls, trim
//            controls, SAS/autopilot switches, commands and state feedback in,
//            surface deflections and power lever angle out.
// The control law has no internal states (README-F16: "the control system
// has no integrated states"), so the whole vehicle is algebraic in the
// rigid-body state. Ports are bound by the S-119 standard names once at load;
// evaluation does no lookups. Units are converted at this boundary: every
// quantity in and out of this class is SI (fractions for controls).
#pragma once
#include <filesystem>
#include <span>
#include <vector>

#include "core/earth/ellipsoid.hpp"
#include "core/math/rotations.hpp"
#include "core/vehicle/coefficient_aero.hpp"
#include "core/vehicle/daveml/model.hpp"
#include "core/vehicle/mass_properties.hpp"

namespace sixdof {

struct AircraftModelFiles {
  std::filesystem::path aero, propulsion, inertia, control_law;
  double cg_percent_mac = 25.0;
  // Replaced initialValues per model, by varID or name (daveml::LoadOptions::overrides),
  // e.g. the control law's design references designAngleOfAttack / designEulerAngle_Pitch.
  std::vector<std::pair<std::string, double>> aero_overrides, propulsion_overrides, inertia_overrides;
  std::vector<std::pair<std::string, double>> control_law_overrides;
  bool stop_outside_tables = false;  // aero and propulsion tables (daveml::LoadOptions)
};

// Control-law inputs that are not state feedback.
struct ControlInputs {
  double pilot_throttle_frac = 0.0, pilot_long_frac = 0.0, pilot_lat_frac = 0.0, pilot_yaw_frac = 0.0;
  double trim_throttle_frac = 0.0, trim_long_frac = 0.0;
  bool sas_on = false, autopilot_on = false;
  double eas_command_m_s = 0.0;
  double altitude_command_m = 0.0;
  double lateral_deviation_m = 0.0;  // + aircraft right of the desired course (F16_control)
  double base_course_rad = 0.0;      // F16_control trueBaseCourseCommand
  int select_circumnavigator = 0;    // F16_gnc
};

// State feedback to the control law and the models (SI).
struct AircraftFeedback {
  AirData air;                  // alpha, beta, TAS, Mach; w_air_B = body rate relative to the air mass
  double eas_m_s = 0.0;
  Geodetic position;            // altitude MSL = height above the ellipsoid
  EulerAngles attitude_BN;
  Vector3 w_sas_B = Vector3::Zero();  // body rate fed to the SAS (bodyAngularRate_* of the control law)
};

struct AircraftLoads {
  Vector3 aero_force_B_N = Vector3::Zero();
  Vector3 aero_moment_Mrc_B_Nm = Vector3::Zero();
  Vector3 thrust_force_B_N = Vector3::Zero();
  Vector3 thrust_moment_Mrc_B_Nm = Vector3::Zero();
  double elevator_rad = 0.0, aileron_rad = 0.0, rudder_rad = 0.0;
  double power_lever_frac = 0.0;  // 0..1 (0.5 = MIL)
};

// The control law's outputs (what the aero and propulsion models take from it).
struct ControlOutputs {
  double elevator_rad = 0.0, aileron_rad = 0.0, rudder_rad = 0.0;
  double power_lever_frac = 0.0;
};

class AircraftModel {
 public:
  static AircraftModel load(const AircraftModelFiles& files);

  struct Workspace {
    std::vector<double> aero, prop, control;
  };
  Workspace make_workspace() const;

  // Runs control law -> aero and propulsion. No allocation.
  AircraftLoads loads(const ControlInputs& in, const AircraftFeedback& fb, Workspace& ws) const;
  // The two halves: the control law alone, and aero and propulsion for given
  // control outputs (a control law sampled and held between samples).
  ControlOutputs control(const ControlInputs& in, const AircraftFeedback& fb, Workspace& ws) const;
  AircraftLoads loads(const ControlOutputs& u, const AircraftFeedback& fb, Workspace& ws) const;

  const MassProperties& mass() const { return mass_; }
  const daveml::Model& control_model() const { return control_; }

  using Port = daveml::Port;

 private:
  daveml::Model aero_, prop_, control_;
  MassProperties mass_;
  // aero
  Port vt_, alpha_, beta_, p_, q_, r_, el_in_, ail_in_, rdr_in_, cx_, cy_, cz_, cl_, cm_, cn_, sref_, bspan_, cbar_;
  // propulsion
  Port pla_in_, alt_in_, mach_in_, fex_, fey_, fez_, tel_, tem_, ten_;
  // control law
  Port c_throttle_, c_long_, c_lat_, c_yaw_, c_trim_throttle_, c_trim_long_, c_sas_, c_ap_, c_keas_cmd_, c_alt_cmd_,
      c_lat_err_, c_course_, c_select_, c_geo_lat_, c_geo_lon_, c_alt_, c_keas_, c_alpha_, c_beta_, c_phi_, c_theta_, c_psi_,
      c_p_, c_q_, c_r_, c_el_, c_ail_, c_rdr_, c_pla_;
};

}  // namespace sixdof
