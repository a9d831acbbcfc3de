#include "core/vehicle/aircraft_model.hpp"

#include <string>

namespace sixdof {
namespace {

using Port = AircraftModel::Port;

Port bind(const daveml::Model& m, const char* name, bool required) { return daveml::bind_port(m, name, required); }

// An input port must be an input of its model: writing a computed variable
// would be silently overwritten by evaluate(). An optional port binds only to
// an input of that name (F16_gnc computes its own trueBaseCourseCommand, for
// example, where F16_control takes it as an input).
Port bind_input(const daveml::Model& m, const char* name, bool required) {
  Port p = bind(m, name, required);
  if (p.slot >= 0 && !m.is_input(p.slot)) {
    if (!required) return Port{};
    throw daveml::ModelError(m.file().string() + ": variable '" + name + "' must be an input (isInput) of this model");
  }
  return p;
}

inline void put(std::span<double> ws, const Port& p, double si) { p.write_si(ws, si); }
inline double get(std::span<const double> ws, const Port& p) { return p.read_si(ws); }

}  // namespace

AircraftModel AircraftModel::load(const AircraftModelFiles& f) {
  AircraftModel a;
  daveml::LoadOptions aero_options;
  aero_options.stop_outside_tables = f.stop_outside_tables;
  aero_options.overrides = f.aero_overrides;
  a.aero_ = daveml::Model::load(f.aero, aero_options);
  daveml::LoadOptions prop_options = aero_options;
  prop_options.overrides = f.propulsion_overrides;
  a.prop_ = daveml::Model::load(f.propulsion, prop_options);
  daveml::LoadOptions control_options;
  control_options.overrides = f.control_law_overrides;
  a.control_ = daveml::Model::load(f.control_law, control_options);
  // The CG is the inertia model's input vrsPositionOfCM (% MAC): set as its value.
  std::vector<std::pair<std::string, double>> inertia_inputs{{"vrsPositionOfCM", f.cg_percent_mac}};
  inertia_inputs.insert(inertia_inputs.end(), f.inertia_overrides.begin(), f.inertia_overrides.end());
  a.mass_ = load_mass_properties(f.inertia, inertia_inputs);

  const daveml::Model& m = a.aero_;
  a.vt_ = bind_input(m, "trueAirspeed", true);
  a.alpha_ = bind_input(m, "angleOfAttack", true);
  a.beta_ = bind_input(m, "angleOfSideslip", true);
  a.p_ = bind_input(m, "bodyAngularRate_Roll", true);
  a.q_ = bind_input(m, "bodyAngularRate_Pitch", true);
  a.r_ = bind_input(m, "bodyAngularRate_Yaw", true);
  a.el_in_ = bind_input(m, "elevatorDeflection", true);
  a.ail_in_ = bind_input(m, "aileronDeflection", true);
  a.rdr_in_ = bind_input(m, "rudderDeflection", true);
  a.cx_ = bind(m, "aeroBodyForceCoefficient_X", true);
  a.cy_ = bind(m, "aeroBodyForceCoefficient_Y", true);
  a.cz_ = bind(m, "aeroBodyForceCoefficient_Z", true);
  a.cl_ = bind(m, "aeroBodyMomentCoefficient_Roll", true);
  a.cm_ = bind(m, "aeroBodyMomentCoefficient_Pitch", true);
  a.cn_ = bind(m, "aeroBodyMomentCoefficient_Yaw", true);
  a.sref_ = bind(m, "referenceWingArea", true);
  a.bspan_ = bind(m, "referenceWingSpan", true);
  a.cbar_ = bind(m, "referenceWingChord", true);

  const daveml::Model& p = a.prop_;
  a.pla_in_ = bind_input(p, "powerLeverAngle", true);
  a.alt_in_ = bind_input(p, "altitudeMSL", false);
  a.mach_in_ = bind_input(p, "mach", false);
  a.fex_ = bind(p, "thrustBodyForce_X", true);
  a.fey_ = bind(p, "thrustBodyForce_Y", false);
  a.fez_ = bind(p, "thrustBodyForce_Z", false);
  a.tel_ = bind(p, "thrustBodyMoment_Roll", false);
  a.tem_ = bind(p, "thrustBodyMoment_Pitch", false);
  a.ten_ = bind(p, "thrustBodyMoment_Yaw", false);

  const daveml::Model& c = a.control_;
  a.c_throttle_ = bind_input(c, "pilotControl_throttle", true);
  a.c_long_ = bind_input(c, "pilotControl_long", true);
  a.c_lat_ = bind_input(c, "pilotControl_lat", true);
  a.c_yaw_ = bind_input(c, "pilotControl_yaw", true);
  a.c_trim_throttle_ = bind_input(c, "trimmedPilotControl_throttle", true);
  a.c_trim_long_ = bind_input(c, "trimmedPilotControl_long", true);
  a.c_sas_ = bind_input(c, "stabilityAugmentationOn_disc", true);
  a.c_ap_ = bind_input(c, "autopilotOn_disc", true);
  a.c_keas_cmd_ = bind_input(c, "equivalentAirspeedCommand", true);
  a.c_alt_cmd_ = bind_input(c, "altitudeMslCommand", true);
  // F16_control only:
  a.c_lat_err_ = bind_input(c, "lateralDeviationError", false);
  a.c_course_ = bind_input(c, "trueBaseCourseCommand", false);
  // F16_gnc only:
  a.c_select_ = bind_input(c, "selectCircumnavigator_disc", false);
  a.c_geo_lat_ = bind_input(c, "geLatitude", false);
  a.c_geo_lon_ = bind_input(c, "geLongitude", false);
  a.c_alt_ = bind_input(c, "altitudeMsl", true);
  a.c_keas_ = bind_input(c, "equivalentAirspeed", true);
  a.c_alpha_ = bind_input(c, "angleOfAttack", true);
  a.c_beta_ = bind_input(c, "angleOfSideslip", true);
  a.c_phi_ = bind_input(c, "eulerAngle_Roll", true);
  a.c_theta_ = bind_input(c, "eulerAngle_Pitch", true);
  a.c_psi_ = bind_input(c, "eulerAngle_Yaw", true);
  a.c_p_ = bind_input(c, "bodyAngularRate_Roll", true);
  a.c_q_ = bind_input(c, "bodyAngularRate_Pitch", true);
  a.c_r_ = bind_input(c, "bodyAngularRate_Yaw", true);
  a.c_el_ = bind(c, "elevatorDeflection", true);
  a.c_ail_ = bind(c, "aileronDeflection", true);
  a.c_rdr_ = bind(c, "rudderDeflection", true);
  a.c_pla_ = bind(c, "powerLeverAngle", true);
  return a;
}

AircraftModel::Workspace AircraftModel::make_workspace() const {
  return Workspace{aero_.make_workspace(), prop_.make_workspace(), control_.make_workspace()};
}

AircraftLoads AircraftModel::loads(const ControlInputs& in, const AircraftFeedback& fb, Workspace& w) const {
  return loads(control(in, fb, w), fb, w);
}

ControlOutputs AircraftModel::control(const ControlInputs& in, const AircraftFeedback& fb, Workspace& w) const {
  std::span<double> c(w.control);
  put(c, c_throttle_, in.pilot_throttle_frac);
  put(c, c_long_, in.pilot_long_frac);
  put(c, c_lat_, in.pilot_lat_frac);
  put(c, c_yaw_, in.pilot_yaw_frac);
  put(c, c_trim_throttle_, in.trim_throttle_frac);
  put(c, c_trim_long_, in.trim_long_frac);
  put(c, c_sas_, in.sas_on ? 1.0 : 0.0);
  put(c, c_ap_, in.autopilot_on ? 1.0 : 0.0);
  put(c, c_keas_cmd_, in.eas_command_m_s);
  put(c, c_alt_cmd_, in.altitude_command_m);
  put(c, c_lat_err_, in.lateral_deviation_m);
  put(c, c_course_, in.base_course_rad);
  put(c, c_select_, static_cast<double>(in.select_circumnavigator));
  put(c, c_geo_lat_, fb.position.lat_rad);
  put(c, c_geo_lon_, fb.position.lon_rad);
  put(c, c_alt_, fb.position.h_m);
  put(c, c_keas_, fb.eas_m_s);
  put(c, c_alpha_, fb.air.alpha_rad);
  put(c, c_beta_, fb.air.beta_rad);
  put(c, c_phi_, fb.attitude_BN.roll_rad);
  put(c, c_theta_, fb.attitude_BN.pitch_rad);
  put(c, c_psi_, fb.attitude_BN.yaw_rad);
  put(c, c_p_, fb.w_sas_B.x());
  put(c, c_q_, fb.w_sas_B.y());
  put(c, c_r_, fb.w_sas_B.z());
  control_.evaluate(c);
  ControlOutputs u;
  u.elevator_rad = get(c, c_el_);
  u.aileron_rad = get(c, c_ail_);
  u.rudder_rad = get(c, c_rdr_);
  u.power_lever_frac = get(c, c_pla_);
  return u;
}

AircraftLoads AircraftModel::loads(const ControlOutputs& u, const AircraftFeedback& fb, Workspace& w) const {
  AircraftLoads out;
  out.elevator_rad = u.elevator_rad;
  out.aileron_rad = u.aileron_rad;
  out.rudder_rad = u.rudder_rad;
  out.power_lever_frac = u.power_lever_frac;

  // Aerodynamics (rates relative to the air mass).
  std::span<double> a(w.aero);
  put(a, vt_, fb.air.tas_m_s);
  put(a, alpha_, fb.air.alpha_rad);
  put(a, beta_, fb.air.beta_rad);
  put(a, p_, fb.air.w_air_B_rad_s.x());
  put(a, q_, fb.air.w_air_B_rad_s.y());
  put(a, r_, fb.air.w_air_B_rad_s.z());
  put(a, el_in_, out.elevator_rad);
  put(a, ail_in_, out.aileron_rad);
  put(a, rdr_in_, out.rudder_rad);
  aero_.evaluate(a);
  const double qs = fb.air.qbar_Pa * get(a, sref_);
  const double b = get(a, bspan_), cbar = get(a, cbar_);
  out.aero_force_B_N = qs * Vector3(get(a, cx_), get(a, cy_), get(a, cz_));
  out.aero_moment_Mrc_B_Nm = qs * Vector3(b * get(a, cl_), cbar * get(a, cm_), b * get(a, cn_));

  // Propulsion.
  std::span<double> p(w.prop);
  put(p, pla_in_, out.power_lever_frac);
  put(p, alt_in_, fb.position.h_m);
  put(p, mach_in_, fb.air.mach);
  prop_.evaluate(p);
  out.thrust_force_B_N = Vector3(get(p, fex_), get(p, fey_), get(p, fez_));
  out.thrust_moment_Mrc_B_Nm = Vector3(get(p, tel_), get(p, tem_), get(p, ten_));
  return out;
}

}  // namespace sixdof
