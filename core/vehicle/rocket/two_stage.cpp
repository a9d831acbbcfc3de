#include "core/vehicle/rocket/two_stage.hpp"

#include <cmath>

namespace sixdof {
namespace {

double si_scale(const daveml::Model& m, int slot) { return daveml::variable_unit_to_si(m, slot).scale; }

}  // namespace

TwoStageRocket TwoStageRocket::load(const std::filesystem::path& aero_dml, const std::filesystem::path& inertia_dml,
                                    const std::filesystem::path& prop_dml, bool stop_outside_tables,
                                    const Overrides& aero_overrides, const Overrides& inertia_overrides,
                                    const Overrides& prop_overrides) {
  TwoStageRocket r;
  daveml::LoadOptions options;
  options.stop_outside_tables = stop_outside_tables;
  options.overrides = aero_overrides;
  r.aero_ = daveml::Model::load(aero_dml, options);
  options.overrides = inertia_overrides;
  r.inertia_ = daveml::Model::load(inertia_dml, options);
  options.overrides = prop_overrides;
  r.prop_ = daveml::Model::load(prop_dml, options);
  const daveml::Model& a = r.aero_;
  r.a_alpha_ = a.require("alpha");
  r.a_beta_ = a.require("beta");
  r.a_cl_ = a.require("totalCoefficientOfLift");
  r.a_cd_ = a.require("totalCoefficientOfDrag");
  r.a_cy_ = a.require("aeroBodyForceCoefficient_Y");
  r.a_cll_ = a.require("aeroBodyMomentCoefficient_Roll");
  r.a_cm_ = a.require("aeroBodyMomentCoefficient_Pitch");
  r.a_cn_ = a.require("aeroBodyMomentCoefficient_Yaw");
  r.a_sref_ = a.require("sref");
  r.a_cbar_ = a.require("cbar");
  r.a_bspan_ = a.require("bspan");
  const daveml::Model& i = r.inertia_;
  r.i_staged_ = i.require("stagedFlag");
  r.i_used1_ = i.require("stg1fuelUsed");
  r.i_used2_ = i.require("stg2fuelUsed");
  r.i_mass_ = i.require("XMASS");
  r.i_ixx_ = i.require("XIXX");
  r.i_iyy_ = i.require("XIYY");
  r.i_izz_ = i.require("XIZZ");
  r.i_ixy_ = i.require("XIXY");
  r.i_iyz_ = i.require("XIYZ");
  r.i_izx_ = i.require("XIZX");
  r.i_dx_ = i.require("DXCG");
  r.i_dy_ = i.require("DYCG");
  r.i_dz_ = i.require("DZCG");
  r.i_cm_ = i.require("vrsPositionOfCM_X");
  const daveml::Model& p = r.prop_;
  r.p_f1_ = p.require("stg1firing");
  r.p_f2_ = p.require("stg2firing");
  r.p_thrust_ = p.require("thrust");
  r.p_mdot_ = p.require("mdot");
  r.s_mass_ = si_scale(i, r.i_mass_);
  r.s_inertia_ = si_scale(i, r.i_ixx_);
  r.s_dx_ = si_scale(i, r.i_dx_);
  r.s_dy_ = si_scale(i, r.i_dy_);  // "ft" in the file (value 0)
  r.s_dz_ = si_scale(i, r.i_dz_);
  r.s_cm_ = si_scale(i, r.i_cm_);
  r.s_thrust_ = si_scale(p, r.p_thrust_);
  r.s_mdot_ = si_scale(p, r.p_mdot_);
  r.s_sref_ = si_scale(a, r.a_sref_);
  r.s_cbar_ = si_scale(a, r.a_cbar_);
  r.s_bspan_ = si_scale(a, r.a_bspan_);
  std::vector<double> ws = i.make_workspace();
  i.evaluate(ws);
  r.capacity1_kg_ = ws[static_cast<std::size_t>(i.require("stg1maxFuel"))] * r.s_mass_;
  r.capacity2_kg_ = ws[static_cast<std::size_t>(i.require("stg2maxFuel"))] * r.s_mass_;
  return r;
}

TwoStageWorkspace TwoStageRocket::make_workspace() const {
  return {aero_.make_workspace(), inertia_.make_workspace(), prop_.make_workspace()};
}

MassProperties TwoStageRocket::mass_properties(bool staged, double used1, double used2, TwoStageWorkspace& w) const {
  std::vector<double>& ws = w.inertia;
  ws[i_staged_] = staged ? 1.0 : 0.0;
  ws[i_used1_] = used1 / s_mass_;
  ws[i_used2_] = used2 / s_mass_;
  inertia_.evaluate(ws);
  MassProperties m;
  m.mass_kg = ws[i_mass_] * s_mass_;
  m.inertia_B_kg_m2 = inertia_tensor(ws[i_ixx_], ws[i_iyy_], ws[i_izz_], ws[i_ixy_], ws[i_iyz_], ws[i_izx_]) * s_inertia_;
  m.r_MrcToCm_B_m = Vector3(ws[i_dx_] * s_dx_, ws[i_dy_] * s_dy_, ws[i_dz_] * s_dz_);
  return m;
}

double TwoStageRocket::cm_aft_of_nose_m(bool staged, double used1, double used2, TwoStageWorkspace& w) const {
  mass_properties(staged, used1, used2, w);
  return w.inertia[i_cm_] * s_cm_;
}

PropulsionOutput TwoStageRocket::propulsion(bool firing1, bool firing2, TwoStageWorkspace& w) const {
  std::vector<double>& ws = w.prop;
  ws[p_f1_] = firing1 ? 1.0 : 0.0;
  ws[p_f2_] = firing2 ? 1.0 : 0.0;
  prop_.evaluate(ws);
  return {ws[p_thrust_] * s_thrust_, ws[p_mdot_] * s_mdot_};
}

AeroLoads TwoStageRocket::aero(const AirData& air, TwoStageWorkspace& w) const {
  std::vector<double>& ws = w.aero;
  constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;  // the model's inputs are in deg
  ws[a_alpha_] = air.alpha_rad * kRadToDeg;
  ws[a_beta_] = air.beta_rad * kRadToDeg;
  aero_.evaluate(ws);
  const double qS = air.qbar_Pa * ws[a_sref_] * s_sref_;
  const double ca = std::cos(air.alpha_rad), sa = std::sin(air.alpha_rad);
  // Drag along -v (unit air velocity in body axes), lift normal to v in the
  // body x-z plane (stability axes), side force along body y.
  const Vector3 v_hat = air.tas_m_s > 0.0 ? Vector3(air.v_air_B_m_s / air.tas_m_s) : Vector3(1.0, 0.0, 0.0);
  AeroLoads l;
  l.force_B_N = qS * (-ws[a_cd_] * v_hat + ws[a_cl_] * Vector3(sa, 0.0, -ca) + ws[a_cy_] * Vector3::UnitY());
  l.moment_Mrc_B_Nm = qS * Vector3(ws[a_cll_] * ws[a_bspan_] * s_bspan_, ws[a_cm_] * ws[a_cbar_] * s_cbar_,
                                   ws[a_cn_] * ws[a_bspan_] * s_bspan_);
  return l;
}

}  // namespace sixdof
