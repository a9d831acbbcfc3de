#include "core/vehicle/coefficient_aero.hpp"

#include <cmath>

namespace sixdof {

CoefficientAero::Port CoefficientAero::port(const char* id, bool required) const {
  Port p;
  p.slot = required ? model_.require(id) : model_.find(id);
  if (p.slot >= 0) {
    const daveml::UnitToSi u = daveml::unit_to_si(model_.units(p.slot));
    p.scale = u.scale;
    p.offset = u.offset;
  }
  return p;
}

CoefficientAero CoefficientAero::load(const std::filesystem::path& file,
                                      const std::vector<std::pair<std::string, double>>& overrides) {
  CoefficientAero a;
  daveml::LoadOptions opt;
  opt.overrides = overrides;
  a.model_ = daveml::Model::load(file, opt);
  a.vrw_ = a.port("trueAirspeed", false);
  a.pb_ = a.port("bodyAngularRate_Roll", false);
  a.qb_ = a.port("bodyAngularRate_Pitch", false);
  a.rb_ = a.port("bodyAngularRate_Yaw", false);
  a.alpha_ = a.port("angleOfAttack", false);
  a.beta_ = a.port("angleOfSideslip", false);
  a.mach_ = a.port("mach", false);
  a.cd_ = a.port("totalCoefficientOfDrag", true);
  a.cl_ = a.port("totalCoefficientOfLift", true);
  a.cy_ = a.port("aeroBodyForceCoefficient_Y", true);
  a.croll_ = a.port("aeroBodyMomentCoefficient_Roll", true);
  a.cpitch_ = a.port("aeroBodyMomentCoefficient_Pitch", true);
  a.cyaw_ = a.port("aeroBodyMomentCoefficient_Yaw", true);
  a.sref_ = a.port("referenceWingArea", true);
  a.bspan_ = a.port("referenceWingSpan", false);
  a.cbar_ = a.port("referenceWingChord", false);
  return a;
}

void CoefficientAero::set_input(std::span<double> ws, const Port& p, double value_si) const {
  if (p.slot >= 0) ws[static_cast<std::size_t>(p.slot)] = (value_si - p.offset) / p.scale;
}

double CoefficientAero::get_output(std::span<double> ws, const Port& p) const {
  return p.slot >= 0 ? ws[static_cast<std::size_t>(p.slot)] * p.scale + p.offset : 0.0;
}

AeroLoads CoefficientAero::loads(const AirData& air, std::span<double> ws) const {
  set_input(ws, vrw_, air.tas_m_s);
  set_input(ws, pb_, air.w_air_B_rad_s.x());
  set_input(ws, qb_, air.w_air_B_rad_s.y());
  set_input(ws, rb_, air.w_air_B_rad_s.z());
  set_input(ws, alpha_, air.alpha_rad);
  set_input(ws, beta_, air.beta_rad);
  set_input(ws, mach_, air.mach);
  model_.evaluate(ws);

  AeroLoads out;
  if (air.qbar_Pa <= 0.0 || air.tas_m_s <= 0.0) return out;  // no air-relative motion, no load
  const double qs = air.qbar_Pa * get_output(ws, sref_);
  const Vector3 v_hat = air.v_air_B_m_s / air.tas_m_s;
  // Lift is normal to V in the body x-z plane, positive towards -z (stability axes).
  const Vector3 lift_hat(std::sin(air.alpha_rad), 0.0, -std::cos(air.alpha_rad));
  out.force_B_N = qs * (-get_output(ws, cd_) * v_hat + get_output(ws, cl_) * lift_hat +
                        Vector3(0.0, get_output(ws, cy_), 0.0));
  const double b = get_output(ws, bspan_), c = get_output(ws, cbar_);
  const double cl = get_output(ws, croll_), cm = get_output(ws, cpitch_), cn = get_output(ws, cyaw_);
  if ((cl != 0.0 || cn != 0.0) && bspan_.slot < 0)
    throw daveml::ModelError(model_.file().string() + ": rolling/yawing moment coefficient without referenceWingSpan");
  if (cm != 0.0 && cbar_.slot < 0)
    throw daveml::ModelError(model_.file().string() + ": pitching moment coefficient without referenceWingChord");
  out.moment_Mrc_B_Nm = qs * Vector3(cl * b, cm * c, cn * b);
  return out;
}

}  // namespace sixdof
