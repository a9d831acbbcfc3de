#include "core/vehicle/coefficient_aero.hpp"

#include <cmath>

namespace sixdof {

CoefficientAero CoefficientAero::load(const std::filesystem::path& file,
                                      const std::vector<std::pair<std::string, double>>& overrides,
                                      bool stop_outside_tables) {
  CoefficientAero a;
  daveml::LoadOptions opt;
  opt.overrides = overrides;
  opt.stop_outside_tables = stop_outside_tables;
  a.model_ = daveml::Model::load(file, opt);
  a.vrw_ = daveml::bind_port(a.model_, "trueAirspeed", false);
  a.pb_ = daveml::bind_port(a.model_, "bodyAngularRate_Roll", false);
  a.qb_ = daveml::bind_port(a.model_, "bodyAngularRate_Pitch", false);
  a.rb_ = daveml::bind_port(a.model_, "bodyAngularRate_Yaw", false);
  a.alpha_ = daveml::bind_port(a.model_, "angleOfAttack", false);
  a.beta_ = daveml::bind_port(a.model_, "angleOfSideslip", false);
  a.mach_ = daveml::bind_port(a.model_, "mach", false);
  a.cd_ = daveml::bind_port(a.model_, "totalCoefficientOfDrag", true);
  a.cl_ = daveml::bind_port(a.model_, "totalCoefficientOfLift", true);
  a.cy_ = daveml::bind_port(a.model_, "aeroBodyForceCoefficient_Y", true);
  a.croll_ = daveml::bind_port(a.model_, "aeroBodyMomentCoefficient_Roll", true);
  a.cpitch_ = daveml::bind_port(a.model_, "aeroBodyMomentCoefficient_Pitch", true);
  a.cyaw_ = daveml::bind_port(a.model_, "aeroBodyMomentCoefficient_Yaw", true);
  a.sref_ = daveml::bind_port(a.model_, "referenceWingArea", true);
  a.bspan_ = daveml::bind_port(a.model_, "referenceWingSpan", false);
  a.cbar_ = daveml::bind_port(a.model_, "referenceWingChord", false);
  return a;
}

AeroLoads CoefficientAero::loads(const AirData& air, std::span<double> ws) const {
  write_inputs(air, ws.data(), 1);
  model_.evaluate(ws);
  return loads_from_outputs(air, ws.data(), 1);
}

void CoefficientAero::write_inputs(const AirData& air, double* ws, std::size_t stride) const {
  vrw_.write_si(ws, stride, air.tas_m_s);
  pb_.write_si(ws, stride, air.w_air_B_rad_s.x());
  qb_.write_si(ws, stride, air.w_air_B_rad_s.y());
  rb_.write_si(ws, stride, air.w_air_B_rad_s.z());
  alpha_.write_si(ws, stride, air.alpha_rad);
  beta_.write_si(ws, stride, air.beta_rad);
  mach_.write_si(ws, stride, air.mach);
}

AeroCoefficients CoefficientAero::coefficients(const double* ws, std::size_t stride) const {
  AeroCoefficients k;
  k.cd = cd_.read_si(ws, stride);
  k.cl = cl_.read_si(ws, stride);
  k.cy = cy_.read_si(ws, stride);
  k.croll = croll_.read_si(ws, stride);
  k.cpitch = cpitch_.read_si(ws, stride);
  k.cyaw = cyaw_.read_si(ws, stride);
  k.sref_m2 = sref_.read_si(ws, stride);
  k.bspan_m = bspan_.read_si(ws, stride);
  k.cbar_m = cbar_.read_si(ws, stride);
  check_reference_lengths(k.croll, k.cpitch, k.cyaw);
  return k;
}

void CoefficientAero::check_reference_lengths(double croll, double cpitch, double cyaw) const {
  if ((croll != 0.0 || cyaw != 0.0) && bspan_.slot < 0)
    throw daveml::ModelError(model_.file().string() + ": rolling/yawing moment coefficient without referenceWingSpan");
  if (cpitch != 0.0 && cbar_.slot < 0)
    throw daveml::ModelError(model_.file().string() + ": pitching moment coefficient without referenceWingChord");
}

namespace {
void write_lanes(const daveml::Port& port, double* ws, std::size_t n, const double* si) {
  if (port.bound())
    for (std::size_t l = 0; l < n; ++l) port.write_si(ws + l, n, si[l]);
}
void read_lanes(const daveml::Port& port, const double* ws, std::size_t n, double* si) {
  for (std::size_t l = 0; l < n; ++l) si[l] = port.read_si(ws + l, n);
}
}  // namespace

void CoefficientAero::write_inputs_of_lanes(double* ws, std::size_t n, const double* tas_m_s,
                                            const double* const w_air_B_rad_s[3], const double* alpha_rad,
                                            const double* beta_rad, const double* mach) const {
  write_lanes(vrw_, ws, n, tas_m_s);
  write_lanes(pb_, ws, n, w_air_B_rad_s[0]);
  write_lanes(qb_, ws, n, w_air_B_rad_s[1]);
  write_lanes(rb_, ws, n, w_air_B_rad_s[2]);
  write_lanes(alpha_, ws, n, alpha_rad);
  write_lanes(beta_, ws, n, beta_rad);
  write_lanes(mach_, ws, n, mach);
}

void CoefficientAero::coefficients_of_lanes(const double* ws, std::size_t n, double* const out[9]) const {
  const daveml::Port* ports[9] = {&cd_, &cl_, &cy_, &croll_, &cpitch_, &cyaw_, &sref_, &bspan_, &cbar_};
  for (int k = 0; k < 9; ++k) read_lanes(*ports[k], ws, n, out[k]);
  for (std::size_t l = 0; l < n; ++l) check_reference_lengths(out[3][l], out[4][l], out[5][l]);
}

AeroLoads CoefficientAero::loads_from_outputs(const AirData& air, const double* ws, std::size_t stride) const {
  AeroLoads out;
  if (air.qbar_Pa <= 0.0 || air.tas_m_s <= 0.0) return out;  // no air-relative motion, no load
  const AeroCoefficients k = coefficients(ws, stride);
  const double qs = air.qbar_Pa * k.sref_m2;
  const Vector3 v_hat = air.v_air_B_m_s / air.tas_m_s;
  // Lift is normal to V in the body x-z plane, positive towards -z (stability axes).
  const Vector3 lift_hat(std::sin(air.alpha_rad), 0.0, -std::cos(air.alpha_rad));
  out.force_B_N = qs * (-k.cd * v_hat + k.cl * lift_hat + Vector3(0.0, k.cy, 0.0));
  out.moment_Mrc_B_Nm = qs * Vector3(k.croll * k.bspan_m, k.cpitch * k.cbar_m, k.cyaw * k.bspan_m);
  return out;
}

}  // namespace sixdof
