// The NESC orbital output signals in SI (ORBITAL_CASES.md §5.1 column names):
// gePosition_m_*, eiPosition_m_*, eiVelocity_m_s_*, eiAccel_m_s2_*,
// semiMajorAxis_m, gast_rad, eulerAngle_rad_* (body w.r.t. LVLH),
// eulerAngleWrtEi_rad_* (body w.r.t. J2000), bodyAngularRateWrtEi_rad_s_*,
// altitudeMsl_m (geodetic height above the WGS-84 ellipsoid),
// airDensity_kg_m3 / ambientTemperature_dgK (when the case has an atmosphere
// model that gives them), eiGravitation_m_s2_* (Earth gravitation, J2000),
// then case 1's planetary constants, one column each.
#pragma once
#include <string>
#include <vector>

#include "core/math/euler_sequences.hpp"
#include "core/recording/time_history.hpp"

namespace sixdof {

struct OrbitalObservation;
struct EarthModel;

struct OrbitalSignalLayout {
  bool density = false;
  bool temperature = false;
  std::vector<std::string> constants;  // names as in the case file (log_constants)
  EulerSequence euler_sequence = EulerSequence::Yaw321;
};

struct PlanetaryConstants {
  double gm_m3_s2, equatorial_radius_m, inverse_flattening, earth_rotation_rate_rad_s, gravity_radius_m,
      sun_gm_m3_s2, moon_gm_m3_s2;
  // The derived constants of JEOD RUN_1's log (polar radius, e, e^2, f) by name.
  double value(const std::string& name) const;  // std::invalid_argument for an unknown name
  static bool known(const std::string& name);
};

TimeHistory make_orbital_history(const OrbitalSignalLayout& layout);
void record_orbital(TimeHistory& h, const OrbitalSignalLayout& layout, const OrbitalObservation& o, double gm_m3_s2,
                    const PlanetaryConstants& constants);

}  // namespace sixdof
