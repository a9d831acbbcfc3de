#include "core/scenario/initial_report.hpp"

#include <cmath>
#include <cstdio>

#include "core/earth/lvlh.hpp"
#include "core/scenario/flight_kind.hpp"
#include "core/scenario/orbital_flight.hpp"

namespace sixdof {
namespace {

std::string gravitation_in_words(const Scenario& s, const RunSettings& settings) {
  std::string g = s.gravitation == GravitationModel::J2 ? "J2" : "inverse square";
  if (settings.gravity_direction == GravityDirection::GeocentricRadial) g += ", along the geocentric radius";
  return g;
}

// Everything that follows from the state and the frames at t = 0, common to all flights.
void fill_frames(InitialStateReport& r, const Matrix3& R_BI) {
  r.r_EB_I = StateView::r_EB_I(r.x);
  r.v_EB_I = StateView::v_EB_I(r.x);
  r.w_IB_B = StateView::w_IB_B(r.x);
  r.q_IB = StateView::q_IB(r.x);
  r.R_IB = R_BI.transpose();
  const Vector3 omega_IE_E(0.0, 0.0, r.earth.omega_rad_s);
  r.r_EB_E = r.R_EI * r.r_EB_I;
  r.v_EB_E = r.R_EI * r.v_EB_I - omega_IE_E.cross(r.r_EB_E);
  r.position = geodetic_from_ecef(r.earth, r.r_EB_E);
  r.geocentric_latitude_rad = std::atan2(r.r_EB_E.z(), std::hypot(r.r_EB_E.x(), r.r_EB_E.y()));
  const Matrix3 R_NE = dcm_ned_from_ecef(r.position.lat_rad, r.position.lon_rad);
  r.v_EB_N = R_NE * r.v_EB_E;
  const Matrix3 R_BN = R_BI * r.R_EI.transpose() * R_NE.transpose();
  r.euler_BN = euler321_from_dcm(R_BN);
  r.w_EB_B = r.w_IB_B - R_BI * r.R_EI.transpose() * omega_IE_E;
  r.v_air_N = r.v_EB_N - r.wind_N;
}

std::string iso_utc(const CalendarUtc& c) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%06.3fZ", c.year, c.month, c.day, c.hour, c.minute,
                c.second);
  return buf;
}

}  // namespace

void report_orbital_initial_state(const Scenario& scenario, const OrbitalDefinition& def,
                                  const std::filesystem::path& data_dir, InitialStateReport& r) {
  r.gravitation = def.gravity == OrbitalGravity::InverseSquare
                      ? std::string("inverse square")
                      : std::to_string(def.gravity_degree) + "x" + std::to_string(def.gravity_degree) +
                            " spherical harmonics (" + def.gravity_field_file + ")";
  if (def.sun_gravity) r.gravitation += " + Sun";
  if (def.moon_gravity) r.gravitation += " + Moon";
  const OrbitalModels m = load_orbital_models(scenario, data_dir);
  const OrbitalFlight flight(def, m,
                             scenario.given_initial ? std::optional<State13>(scenario.given_initial->x) : std::nullopt);
  r.x = flight.initial_state();
  r.earth = flight.ellipsoid();
  r.earth.mu_m3_s2 = def.gm_m3_s2;
  r.earth.j2 = 0.0;  // the zonal terms are in the harmonic field, not a separate J2
  if (def.sun_gravity) r.sun_gm_m3_s2 = def.sun_gm_m3_s2;
  if (def.moon_gravity) r.moon_gm_m3_s2 = def.moon_gm_m3_s2;
  const EarthOrientationState eo = flight.earth_orientation().at(0.0);
  r.R_EI = eo.R_EI;
  r.earth_rotation_angle_rad = eo.gast_rad;
  r.gmst_rad = eo.gmst_rad;
  r.epoch_utc = iso_utc(def.epoch_utc);
  const JulianDate tt = flight.earth_orientation().time().tt(0.0);
  r.jd_tt = tt.jd1 + tt.jd2;
  const Matrix3 R_BI = StateView::q_IB(r.x).toRotationMatrix().transpose();
  r.R_IB = R_BI.transpose();
  const Matrix3 R_LI = dcm_lvlh_from_inertial(StateView::r_EB_I(r.x), StateView::v_EB_I(r.x));
  r.euler_BL_sequence = def.attitude_sequence;
  r.euler_BL = euler_from_dcm(def.attitude_sequence, R_BI * R_LI.transpose());
}

InitialStateReport initial_state_report(const Scenario& scenario, const RunSettings& settings,
                                        const std::filesystem::path& data_dir) {
  InitialStateReport r;
  r.case_id = scenario.id;
  r.earth = scenario.earth;
  r.gravitation = gravitation_in_words(scenario, settings);
  // The kind builds its own flight and fills x, R_EI, R_IB and the wind (flight_kind.cpp).
  report_initial_state(scenario, settings, data_dir, r);
  fill_frames(r, r.R_IB.transpose());
  return r;
}

}  // namespace sixdof
