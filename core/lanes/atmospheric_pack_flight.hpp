// The lane pack as a Flight for run_flight (core/scenario/run_loop.hpp): W
// variants of one sphere/brick case, state W x 13 structure-of-arrays
// (column k = state component k of every lane), its derivative evaluated by
// the lane kernels (pack_kernel.hpp) around one daveml::LaneProgram pass.
// Used through simulate_pack (atmospheric_pack.hpp); exposed for the tests
// (the step loop allocates nothing). simulate_pack runs W = 2, 4, 8.
#pragma once
#include <array>
#include <limits>
#include <span>
#include <vector>

#include "core/lanes/pack_kernel.hpp"
#include "core/math/rotations.hpp"
#include "core/recording/signals.hpp"
#include "core/scenario/simulation.hpp"
#include "core/vehicle/daveml/model.hpp"

namespace sixdof::lanes {

// The pack's shared environment and per-lane mass properties as the kernels
// take them (atmospheric_pack.cpp).
PackEnvironment pack_environment(const Scenario& scenario, const RunSettings& settings);
PackVehicles pack_vehicles(std::span<const Vehicle* const> vehicles);

template <int W>
class AtmosphericPack {
 public:
  using State = Eigen::Matrix<double, W, 13>;  // column-major: column k = component k of every lane

  AtmosphericPack(std::span<const Scenario* const> scenarios, std::span<const Vehicle* const> vehicles,
                  const RunSettings& settings, LaneIsa isa = best_lane_isa())
      : kernels_(kernels(isa, W)), atmosphere_(settings.atmosphere) {
    std::vector<daveml::Model> models;
    flights_.reserve(W);
    for (int l = 0; l < W; ++l) {
      flights_.emplace_back(*scenarios[static_cast<std::size_t>(l)], *vehicles[static_cast<std::size_t>(l)],
                            settings);
      models.push_back(vehicles[static_cast<std::size_t>(l)]->aero.model());
      histories_[static_cast<std::size_t>(l)] = make_nesc_atmospheric_history();
    }
    aero_ = daveml::LaneProgram(models);
    aero_ws_ = aero_.make_workspace();
    env_ = pack_environment(*scenarios.front(), settings);
    vehicles_ = pack_vehicles(vehicles);
  }

  State initial_state() const {
    State x;
    for (int l = 0; l < W; ++l) x.row(l) = flights_[static_cast<std::size_t>(l)].initial_state().transpose();
    return x;
  }

  void operator()(double t, const State& x, State& dxdt) {
    const Matrix3 R_EI = rotation_z_passive(env_.omega_rad_s * t);  // once for the pack
    kernels_.environment(env_, R_EI(0, 0), R_EI(0, 1), x.data(), s_);
    for (int l = 0; l < W; ++l) {
      const double h = s_.h_m[l];
      if (env_.atmosphere_equations && h >= env_.min_altitude_m && h <= env_.max_altitude_m) continue;
      // Tables, above 86 km, or out of range (throws here as the scalar path does).
      const AtmosphereState a = atmosphere_.at(h);
      s_.density_kg_m3[l] = a.density_kg_m3;
      s_.speed_of_sound_m_s[l] = a.speed_of_sound_m_s;
    }
    kernels_.air_data(env_, x.data(), s_);
    // The lanes share the model file, so lane 0's ports serve all of them.
    const CoefficientAero& aero = flights_.front().vehicle().aero;
    double alpha_rad[W] = {}, beta_rad[W] = {};
    if (aero.reads_alpha() || aero.reads_beta())
      for (int l = 0; l < W; ++l) {
        const Vector3 v_air_B(s_.v_air_B[0][l], s_.v_air_B[1][l], s_.v_air_B[2][l]);
        alpha_rad[l] = angle_of_attack_rad(v_air_B);
        beta_rad[l] = sideslip_rad(v_air_B, s_.tas_m_s[l]);
      }
    const double* w_air[3] = {s_.w_air_B[0], s_.w_air_B[1], s_.w_air_B[2]};
    aero.write_inputs_of_lanes(aero_ws_.data(), W, s_.tas_m_s, w_air, alpha_rad, beta_rad, s_.mach);
    aero_.evaluate(aero_ws_);
    double* const coefficients[9] = {s_.cd, s_.cl, s_.cy, s_.croll, s_.cpitch, s_.cyaw, s_.sref_m2, s_.bspan_m, s_.cbar_m};
    aero.coefficients_of_lanes(aero_ws_.data(), W, coefficients);
    kernels_.derivative(vehicles_, s_, x.data(), dxdt.data());
  }

  void project(State& x) { kernels_.normalize_attitude(x.data()); }
  double next_event_after(double) const { return std::numeric_limits<double>::infinity(); }
  void apply_event(double, State&) const {}
  // Each lane into its own history (the scalar observation of the lane's
  // state); run_flight's own history stays empty.
  void record(TimeHistory&, double t, const State& x) {
    for (int l = 0; l < W; ++l) {
      const auto ul = static_cast<std::size_t>(l);
      flights_[ul].record(histories_[ul], t, x.row(l).transpose());
    }
  }

  std::array<TimeHistory, W>& histories() { return histories_; }

 private:
  const KernelFunctions& kernels_;
  Atmosphere atmosphere_;
  std::vector<AtmosphericFlight> flights_;  // per lane: initial state, aero ports, recording (the scalar code)
  daveml::LaneProgram aero_;
  std::vector<double> aero_ws_;
  PackEnvironment env_;
  PackVehicles vehicles_;
  PackScratch s_;
  std::array<TimeHistory, W> histories_;
};

}  // namespace sixdof::lanes
