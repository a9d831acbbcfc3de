#include "core/recording/signals.hpp"

#include <array>

#include "core/math/units.hpp"
#include "core/scenario/simulation.hpp"

namespace sixdof {
namespace {

using namespace units;

struct SignalSpec {
  const char* name;
  const char* unit;
};

// Column order follows SIM05's files (the most complete layout).
constexpr std::array<SignalSpec, 36> kSignals{{
    {"eiPosition_ft_X", "ft"}, {"eiPosition_ft_Y", "ft"}, {"eiPosition_ft_Z", "ft"},
    {"gePosition_ft_X", "ft"}, {"gePosition_ft_Y", "ft"}, {"gePosition_ft_Z", "ft"},
    {"eiVelocity_ft_s_X", "ft_s"}, {"eiVelocity_ft_s_Y", "ft_s"}, {"eiVelocity_ft_s_Z", "ft_s"},
    {"feVelocity_ft_s_X", "ft_s"}, {"feVelocity_ft_s_Y", "ft_s"}, {"feVelocity_ft_s_Z", "ft_s"},
    {"altitudeMsl_ft", "ft"}, {"longitude_deg", "deg"}, {"latitude_deg", "deg"},
    {"localGravity_ft_s2", "ft_s2"},
    {"eulerAngle_deg_Yaw", "deg"}, {"eulerAngle_deg_Pitch", "deg"}, {"eulerAngle_deg_Roll", "deg"},
    {"bodyAngularRateWrtEi_deg_s_Roll", "deg_s"}, {"bodyAngularRateWrtEi_deg_s_Pitch", "deg_s"},
    {"bodyAngularRateWrtEi_deg_s_Yaw", "deg_s"},
    {"altitudeRateWrtMsl_ft_min", "ft_min"}, {"speedOfSound_ft_s", "ft_s"}, {"airDensity_slug_ft3", "slug_ft3"},
    {"ambientPressure_lbf_ft2", "lbf_ft2"}, {"ambientTemperature_dgR", "dgR"},
    {"aero_bodyForce_lbf_X", "lbf"}, {"aero_bodyForce_lbf_Y", "lbf"}, {"aero_bodyForce_lbf_Z", "lbf"},
    {"aero_bodyMoment_ftlbf_L", "ftlbf"}, {"aero_bodyMoment_ftlbf_M", "ftlbf"}, {"aero_bodyMoment_ftlbf_N", "ftlbf"},
    {"mach", "nd"}, {"dynamicPressure_lbf_ft2", "lbf_ft2"}, {"trueAirspeed_nmi_h", "nmi_h"},
}};

}  // namespace

TimeHistory make_nesc_atmospheric_history() {
  TimeHistory h;
  for (const SignalSpec& s : kSignals) {
    h.names.emplace_back(s.name);
    h.units.emplace_back(s.unit);
  }
  h.columns.resize(kSignals.size());
  return h;
}

void record_nesc_atmospheric(TimeHistory& h, const Observation& o) {
  const EulerAngles e = euler321_from_dcm(o.R_BN);
  const Vector3 force_lbf = o.aero_Mrc.force_B_N / kLbfToN;
  // The published moments are about the centre of mass (equal to the MRC for the sphere and brick).
  const Vector3 moment_ftlbf = o.aero_moment_Cm_B_Nm / kFtLbfToNm;
  const std::array<double, kSignals.size()> v{
      o.r_EB_I.x() * kMToFt, o.r_EB_I.y() * kMToFt, o.r_EB_I.z() * kMToFt,
      o.r_EB_E.x() * kMToFt, o.r_EB_E.y() * kMToFt, o.r_EB_E.z() * kMToFt,
      o.v_EB_I.x() * kMToFt, o.v_EB_I.y() * kMToFt, o.v_EB_I.z() * kMToFt,
      o.v_EB_N.x() * kMToFt, o.v_EB_N.y() * kMToFt, o.v_EB_N.z() * kMToFt,
      o.position.h_m * kMToFt, o.position.lon_rad * kRadToDeg, o.position.lat_rad * kRadToDeg,
      o.g_I.norm() * kMToFt,
      e.yaw_rad * kRadToDeg, e.pitch_rad * kRadToDeg, e.roll_rad * kRadToDeg,
      o.w_IB_B.x() * kRadToDeg, o.w_IB_B.y() * kRadToDeg, o.w_IB_B.z() * kRadToDeg,
      -o.v_EB_N.z() * kMToFt * 60.0,
      o.air_state.speed_of_sound_m_s * kMToFt,
      o.air_state.density_kg_m3 / kSlugPerFt3ToKgPerM3,
      o.air_state.pressure_Pa / kLbfPerFt2ToPa,
      o.air_state.temperature_K * kRankinePerKelvin,
      force_lbf.x(), force_lbf.y(), force_lbf.z(),
      moment_ftlbf.x(), moment_ftlbf.y(), moment_ftlbf.z(),
      o.air.mach, o.air.qbar_Pa / kLbfPerFt2ToPa, o.air.tas_m_s / kKnotToMPerS,
  };
  h.time_s.push_back(o.t_s);
  for (std::size_t k = 0; k < v.size(); ++k) h.columns[k].push_back(v[k]);
}

}  // namespace sixdof
