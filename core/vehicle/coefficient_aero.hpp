// Aerodynamics given as S-119 total coefficients by a DAVE-ML model (the NESC
// sphere and brick): drag CD along -V_air, lift CL normal to V_air in the body
// x-z plane, side force CY along body y, moment coefficients Cl, Cm, Cn about
// the moment reference centre. The model's inputs that this class feeds, when
// the model declares them: trueAirspeed (VRW), bodyAngularRate_Roll/Pitch/Yaw
// (PB/QB/RB, body rates relative to the air mass), angleOfAttack,
// angleOfSideslip, mach. Units are converted at this boundary.
#pragma once
#include <cmath>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/math/types.hpp"
#include "core/vehicle/daveml/model.hpp"

namespace sixdof {

struct AirData {
  double tas_m_s = 0.0;
  double alpha_rad = 0.0;
  double beta_rad = 0.0;
  double mach = 0.0;
  double qbar_Pa = 0.0;
  Vector3 v_air_B_m_s = Vector3::Zero();  // body velocity relative to the air mass
  Vector3 w_air_B_rad_s = Vector3::Zero();  // body rate relative to the air mass (= w.r.t. Earth)
};

// Air-data angles of the body velocity relative to the air mass (beta 0 at rest).
inline double angle_of_attack_rad(const Vector3& v_air_B_m_s) { return std::atan2(v_air_B_m_s.z(), v_air_B_m_s.x()); }
inline double sideslip_rad(const Vector3& v_air_B_m_s, double tas_m_s) {
  return tas_m_s > 0.0 ? std::asin(v_air_B_m_s.y() / tas_m_s) : 0.0;
}

// The model's outputs in SI: total coefficients and reference geometry.
struct AeroCoefficients {
  double cd = 0.0, cl = 0.0, cy = 0.0, croll = 0.0, cpitch = 0.0, cyaw = 0.0;
  double sref_m2 = 0.0, bspan_m = 0.0, cbar_m = 0.0;
};

struct AeroLoads {
  Vector3 force_B_N = Vector3::Zero();
  Vector3 moment_Mrc_B_Nm = Vector3::Zero();  // about the moment reference centre
};

class CoefficientAero {
 public:
  static CoefficientAero load(const std::filesystem::path& aero_dml,
                              const std::vector<std::pair<std::string, double>>& overrides,
                              bool stop_outside_tables = false);
  std::vector<double> make_workspace() const { return model_.make_workspace(); }
  // ws: a workspace from make_workspace(), owned by the caller (one per simulation).
  AeroLoads loads(const AirData& air, std::span<double> ws) const;
  // loads() in its two halves around the model evaluation, on ws[slot * stride]
  // (stride 1: a scalar workspace; lane l of a daveml::LaneProgram: ws + l, W).
  void write_inputs(const AirData& air, double* ws, std::size_t stride) const;
  AeroLoads loads_from_outputs(const AirData& air, const double* ws, std::size_t stride) const;
  // The same two halves for lanes 0..n-1 of a daveml::LaneProgram workspace
  // (ws[slot * n + lane], lanes of one model file: the same ports), one port
  // at a time over contiguous lanes. Inputs and outputs are per-lane arrays;
  // alpha and beta are read only if the model reads them; out[k] in the
  // order of AeroCoefficients' members.
  void write_inputs_of_lanes(double* ws, std::size_t n, const double* tas_m_s, const double* const w_air_B_rad_s[3],
                             const double* alpha_rad, const double* beta_rad, const double* mach) const;
  void coefficients_of_lanes(const double* ws, std::size_t n, double* const out[9]) const;
  // Whether the model reads the air-data angles (else they need not be computed).
  bool reads_alpha() const { return alpha_.bound(); }
  bool reads_beta() const { return beta_.bound(); }
  const daveml::Model& model() const { return model_; }

 private:
  using Port = daveml::Port;
  // The outputs alone, before they are formed into loads.
  AeroCoefficients coefficients(const double* ws, std::size_t stride) const;
  // A moment coefficient needs its reference length (ModelError naming the file).
  void check_reference_lengths(double croll, double cpitch, double cyaw) const;

  daveml::Model model_;
  Port vrw_, pb_, qb_, rb_, alpha_, beta_, mach_;
  Port cd_, cl_, cy_, croll_, cpitch_, cyaw_, sref_, bspan_, cbar_;
};

}  // namespace sixdof
