#include "core/recording/orbital_signals.hpp"

#include <cmath>
#include <stdexcept>

#include "core/earth/lvlh.hpp"
#include "core/scenario/orbital_flight.hpp"

namespace sixdof {
namespace {

void add(TimeHistory& h, const std::string& name, const std::string& unit) {
  h.names.push_back(name);
  h.units.push_back(unit);
}

void add3(TimeHistory& h, const std::string& base, const std::string& unit, const char* a, const char* b,
          const char* c) {
  add(h, base + a, unit);
  add(h, base + b, unit);
  add(h, base + c, unit);
}

}  // namespace

bool PlanetaryConstants::known(const std::string& n) {
  for (const char* k : {"gm_m3_s2", "equatorial_radius_m", "polar_radius_m", "eccentricity", "eccentricity_squared",
                        "flattening", "inverse_flattening", "earth_rotation_rate_rad_s", "gravity_radius_m",
                        "sun_gm_m3_s2", "moon_gm_m3_s2"})
    if (n == k) return true;
  return false;
}

double PlanetaryConstants::value(const std::string& n) const {
  const double f = 1.0 / inverse_flattening;
  if (n == "gm_m3_s2") return gm_m3_s2;
  if (n == "equatorial_radius_m") return equatorial_radius_m;
  if (n == "polar_radius_m") return equatorial_radius_m * (1.0 - f);
  if (n == "eccentricity") return std::sqrt(f * (2.0 - f));
  if (n == "eccentricity_squared") return f * (2.0 - f);
  if (n == "flattening") return f;
  if (n == "inverse_flattening") return inverse_flattening;
  if (n == "earth_rotation_rate_rad_s") return earth_rotation_rate_rad_s;
  if (n == "gravity_radius_m") return gravity_radius_m;
  if (n == "sun_gm_m3_s2") return sun_gm_m3_s2;
  if (n == "moon_gm_m3_s2") return moon_gm_m3_s2;
  throw std::invalid_argument("unknown planetary constant '" + n + "'");
}

TimeHistory make_orbital_history(const OrbitalSignalLayout& L) {
  TimeHistory h;
  add3(h, "gePosition_m_", "m", "X", "Y", "Z");
  add3(h, "eiPosition_m_", "m", "X", "Y", "Z");
  add3(h, "eiVelocity_m_s_", "m_s", "X", "Y", "Z");
  add3(h, "eiAccel_m_s2_", "m_s2", "X", "Y", "Z");
  add(h, "semiMajorAxis_m", "m");
  add(h, "gast_rad", "rad");
  add3(h, "eulerAngle_rad_", "rad", "Roll", "Pitch", "Yaw");
  add3(h, "eulerAngleWrtEi_rad_", "rad", "Roll", "Pitch", "Yaw");
  add3(h, "bodyAngularRateWrtEi_rad_s_", "rad_s", "Roll", "Pitch", "Yaw");
  add(h, "altitudeMsl_m", "m");
  if (L.density) add(h, "airDensity_kg_m3", "kg_m3");
  if (L.temperature) add(h, "ambientTemperature_dgK", "dgK");
  add3(h, "eiGravitation_m_s2_", "m_s2", "X", "Y", "Z");
  for (const std::string& c : L.constants) {
    // The unit is the suffix the name carries (gm_m3_s2 -> m3_s2); ratios are "nd".
    std::string unit = "nd";
    for (const char* u : {"_m3_s2", "_rad_s", "_m"})
      if (c.size() > std::string(u).size() && c.compare(c.size() - std::string(u).size(), std::string::npos, u) == 0) {
        unit = std::string(u).substr(1);
        break;
      }
    add(h, c, unit);
  }
  h.columns.resize(h.names.size());
  return h;
}

void record_orbital(TimeHistory& h, const OrbitalSignalLayout& L, const OrbitalObservation& o, double gm,
                    const PlanetaryConstants& constants) {
  const Matrix3 R_LI = dcm_lvlh_from_inertial(o.r_EB_I, o.v_EB_I);
  const EulerAngles e_L = euler_from_dcm(L.euler_sequence, o.R_BI * R_LI.transpose());
  const EulerAngles e_I = euler_from_dcm(L.euler_sequence, o.R_BI);
  const double a = 1.0 / (2.0 / o.r_EB_I.norm() - o.v_EB_I.squaredNorm() / gm);  // vis-viva
  std::vector<double> v;
  v.reserve(h.names.size());
  for (int i = 0; i < 3; ++i) v.push_back(o.r_EB_E[i]);
  for (int i = 0; i < 3; ++i) v.push_back(o.r_EB_I[i]);
  for (int i = 0; i < 3; ++i) v.push_back(o.v_EB_I[i]);
  for (int i = 0; i < 3; ++i) v.push_back(o.a_EB_I[i]);
  v.push_back(a);
  v.push_back(o.earth.gast_rad);
  for (const EulerAngles& e : {e_L, e_I}) {
    v.push_back(e.roll_rad);
    v.push_back(e.pitch_rad);
    v.push_back(e.yaw_rad);
  }
  for (int i = 0; i < 3; ++i) v.push_back(o.w_IB_B[i]);
  v.push_back(o.position.h_m);
  if (L.density) v.push_back(o.density_kg_m3);
  if (L.temperature) v.push_back(o.temperature_K);
  for (int i = 0; i < 3; ++i) v.push_back(o.g_planet_I[i]);
  for (const std::string& c : L.constants) v.push_back(constants.value(c));
  if (v.size() != h.columns.size()) throw std::logic_error("orbital recorder: column count mismatch");
  h.time_s.push_back(o.t_s);
  for (std::size_t k = 0; k < v.size(); ++k) h.columns[k].push_back(v[k]);
}

}  // namespace sixdof
