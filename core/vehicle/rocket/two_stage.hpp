// The two-stage rocket's models (twostage_aero/prop/inertia.dml), compiled
// once and evaluated per derivative in the caller's workspaces, in SI.
//   mass_properties(staged, used1, used2): mass, inertia about the CM, CM
//     relative to the current moment reference centre (body axes), linear in
//     the propellant used (twostage_inertia.dml).
//   propulsion(firing1, firing2): thrust along +body x and propellant flow.
//   aero(alpha, beta, qbar): forces in body axes and moments about the MRC.
//     CL is normal to the flight path (in the body x-z plane), CD along
//     -velocity, CY along body y (README-2stage, table 2).
#pragma once
#include <filesystem>
#include <vector>

#include "core/math/types.hpp"
#include "core/vehicle/coefficient_aero.hpp"
#include "core/vehicle/daveml/model.hpp"
#include "core/vehicle/mass_properties.hpp"

namespace sixdof {

struct PropulsionOutput {
  double thrust_N = 0.0;
  double mass_flow_kg_s = 0.0;
};

struct TwoStageWorkspace {
  std::vector<double> aero, inertia, prop;
};

class TwoStageRocket {
 public:
  using Overrides = std::vector<std::pair<std::string, double>>;  // daveml::LoadOptions::overrides
  static TwoStageRocket load(const std::filesystem::path& aero_dml, const std::filesystem::path& inertia_dml,
                             const std::filesystem::path& prop_dml, bool stop_outside_tables = false,
                             const Overrides& aero_overrides = {}, const Overrides& inertia_overrides = {},
                             const Overrides& prop_overrides = {});
  TwoStageWorkspace make_workspace() const;

  MassProperties mass_properties(bool staged, double used1_kg, double used2_kg, TwoStageWorkspace& ws) const;
  // Propellant capacity of each stage, from the inertia model.
  double capacity_kg(int stage) const { return stage == 1 ? capacity1_kg_ : capacity2_kg_; }
  PropulsionOutput propulsion(bool firing1, bool firing2, TwoStageWorkspace& ws) const;
  AeroLoads aero(const AirData& air, TwoStageWorkspace& ws) const;
  // Position of the CM aft of the nose [m] (vrsPositionOfCM_X).
  double cm_aft_of_nose_m(bool staged, double used1_kg, double used2_kg, TwoStageWorkspace& ws) const;

 private:
  daveml::Model aero_, inertia_, prop_;
  // Workspace slots.
  int a_alpha_, a_beta_, a_cl_, a_cd_, a_cy_, a_cll_, a_cm_, a_cn_, a_sref_, a_cbar_, a_bspan_;
  int i_staged_, i_used1_, i_used2_, i_mass_, i_ixx_, i_iyy_, i_izz_, i_ixy_, i_iyz_, i_izx_, i_dx_, i_dy_, i_dz_,
      i_cm_;
  int p_f1_, p_f2_, p_thrust_, p_mdot_;
  // Unit scale factors (DAVE-ML units -> SI) of the outputs used.
  double s_mass_, s_inertia_, s_dx_, s_dy_, s_dz_, s_cm_, s_thrust_, s_mdot_, s_sref_, s_cbar_, s_bspan_;
  double capacity1_kg_ = 0.0, capacity2_kg_ = 0.0;
};

}  // namespace sixdof
