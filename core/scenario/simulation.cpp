#include "core/scenario/simulation.hpp"

#include <cmath>

#include "core/recording/signals.hpp"

namespace sixdof {

Vehicle load_vehicle(const Scenario& s, const std::filesystem::path& data_dir, bool stop_outside_tables) {
  const std::filesystem::path models = data_dir / "models";
  return Vehicle{load_mass_properties(models / s.inertia_model, s.overrides.inertia),
                 CoefficientAero::load(models / s.aero_model, s.overrides.aero, stop_outside_tables)};
}

AtmosphericFlight::AtmosphericFlight(const Scenario& scenario, const Vehicle& vehicle, const RunSettings& settings)
    : scenario_(scenario),
      vehicle_(vehicle),
      atmosphere_(settings.atmosphere.with_perturbation(scenario.atmosphere_perturbation)) {
  gravity_ = gravity_field(scenario, settings);
  inertia_inv_B_ = vehicle.mass.inertia_B_kg_m2.inverse();
  aero_ws_ = vehicle.aero.make_workspace();
}

State13 AtmosphericFlight::initial_state() const { return initial_state_of(scenario_); }

State13 initial_state_of(const Scenario& scenario) {
  if (scenario.given_initial) return scenario.given_initial->x;
  return initial_state_from(scenario.earth, scenario.initial);
}

State13 initial_state_from(const EarthModel& earth, const InitialConditions& ic) {
  // ECI and ECEF coincide at t = 0 (Earth rotation angle 0, CASES.md §0 r15).
  const Vector3 r_E = ecef_from_geodetic(earth, ic.position);
  const Matrix3 R_NE = dcm_ned_from_ecef(ic.position.lat_rad, ic.position.lon_rad);
  const Vector3 v_I = R_NE.transpose() * ic.v_EB_N_m_s + earth.omega_IE_E().cross(r_E);
  const Matrix3 R_BE = dcm_from_euler321(ic.attitude_BN) * R_NE;
  const Quaternion q_IB(R_BE.transpose());
  Vector3 w_IB_B = ic.w_B_rad_s;
  if (ic.rate_reference == BodyRateReference::Earth) w_IB_B += R_BE * earth.omega_IE_E();
  return pack_state(r_E, v_I, q_IB.normalized(), w_IB_B);
}

GravityField gravity_field(const Scenario& scenario, const RunSettings& settings) {
  GravityField g;
  g.model = scenario.gravitation;
  g.direction = settings.gravity_direction;
  g.mu_m3_s2 = scenario.earth.mu_m3_s2;
  g.j2 = scenario.earth.j2;
  // J2's reference radius is the equatorial radius of the WGS-84 ellipsoid
  // (for the round Earths J2 is not used by any case).
  g.r_ref_m = scenario.earth.f > 0.0 ? scenario.earth.a_m : g.r_ref_m;
  return g;
}

void observe_environment(const EarthModel& earth, const GravityField& gravity, const Atmosphere& atmosphere,
                         const WindModel& wind, double t, const State13& x, Observation& o) {
  const Vector3 omega_IE = earth.omega_IE_E();  // same components in I and E (common z axis)
  o.t_s = t;
  o.r_EB_I = StateView::r_EB_I(x);
  o.v_EB_I = StateView::v_EB_I(x);
  o.w_IB_B = StateView::w_IB_B(x);
  const Matrix3 R_EI = rotation_z_passive(earth.omega_rad_s * t);
  o.r_EB_E = R_EI * o.r_EB_I;
  o.position = geodetic_from_ecef(earth, o.r_EB_E);
  const Matrix3 R_NE = dcm_ned_from_ecef(o.position.lat_rad, o.position.lon_rad);
  o.v_EB_N = R_NE * (R_EI * (o.v_EB_I - omega_IE.cross(o.r_EB_I)));
  // Inside a step the stage quaternions are not unit length; the rotation
  // uses the normalised one so that R_BI stays orthonormal (otherwise forces
  // turn by ~|q|-1, about 1e-6 at the default step).
  const Matrix3 R_BI = StateView::q_IB(x).normalized().toRotationMatrix().transpose();
  o.R_BI = R_BI;
  o.R_BN = R_BI * R_EI.transpose() * R_NE.transpose();

  o.air_state = atmosphere.at(o.position.h_m);
  const Vector3 v_air_N = o.v_EB_N - wind.velocity_N(o.position.h_m);
  AirData& air = o.air;
  air.v_air_B_m_s = o.R_BN * v_air_N;
  air.tas_m_s = air.v_air_B_m_s.norm();
  air.alpha_rad = angle_of_attack_rad(air.v_air_B_m_s);
  air.beta_rad = sideslip_rad(air.v_air_B_m_s, air.tas_m_s);
  air.mach = air.tas_m_s / o.air_state.speed_of_sound_m_s;
  air.qbar_Pa = 0.5 * o.air_state.density_kg_m3 * air.tas_m_s * air.tas_m_s;
  // The air mass turns with the Earth: body rate relative to it is w_EB.
  air.w_air_B_rad_s = o.w_IB_B - R_BI * omega_IE;
  o.g_I = R_EI.transpose() * gravity.acceleration_E(o.r_EB_E);
}

void AtmosphericFlight::environment(double t, const State13& x, Observation& o) const {
  observe_environment(scenario_.earth, gravity_, atmosphere_, scenario_.wind, t, x, o);
}

void AtmosphericFlight::complete(Observation& o) const {
  // M_cm = M_mrc + r_(cm->mrc) x F = M_mrc - r_(mrc->cm) x F
  o.aero_moment_Cm_B_Nm = o.aero_Mrc.moment_Mrc_B_Nm - vehicle_.mass.r_MrcToCm_B_m.cross(o.aero_Mrc.force_B_N);
  o.a_EB_I = o.g_I + o.R_BI.transpose() * o.aero_Mrc.force_B_N / vehicle_.mass.mass_kg;
}

State13 AtmosphericFlight::derivative(const State13& x, const Observation& o) const {
  return rigid_body_derivative(x, o.a_EB_I, o.aero_moment_Cm_B_Nm, vehicle_.mass.inertia_B_kg_m2, inertia_inv_B_);
}

void AtmosphericFlight::evaluate(double t, const State13& x, Observation& o) {
  environment(t, x, o);
  o.aero_Mrc = vehicle_.aero.loads(o.air, aero_ws_);
  complete(o);
}

void AtmosphericFlight::operator()(double t, const State13& x, State13& dxdt) {
  Observation o;
  evaluate(t, x, o);
  dxdt = derivative(x, o);
}

Observation AtmosphericFlight::observe(double t, const State13& x) {
  Observation o;
  evaluate(t, x, o);
  return o;
}

void AtmosphericFlight::record(TimeHistory& h, double t, const State13& x) {
  record_nesc_atmospheric(h, observe(t, x));
}

RunResult simulate(const Scenario& scenario, const Vehicle& vehicle, const RunSettings& settings) {
  AtmosphericFlight flight(scenario, vehicle, settings);
  return run_flight(flight, scenario.duration_s, scenario.record_interval_s, settings,
                    make_nesc_atmospheric_history());
}

}  // namespace sixdof
