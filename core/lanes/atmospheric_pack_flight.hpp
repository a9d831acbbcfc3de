// The lane pack as a Flight for run_flight (core/scenario/run_loop.hpp): W
// variants of one sphere/brick case, state W x 13 structure-of-arrays
// (column k = state component k of every lane). Used through simulate_pack
// (atmospheric_pack.hpp); exposed for the tests (the step loop allocates
// nothing). simulate_pack runs W = 2, 4, 8.
#pragma once
#include <array>
#include <limits>
#include <span>
#include <vector>

#include "core/recording/signals.hpp"
#include "core/scenario/simulation.hpp"
#include "core/vehicle/daveml/model.hpp"

namespace sixdof::lanes {

template <int W>
class AtmosphericPack {
 public:
  using State = Eigen::Matrix<double, W, 13>;  // column-major: column k = component k of every lane

  AtmosphericPack(std::span<const Scenario* const> scenarios, std::span<const Vehicle* const> vehicles,
                  const RunSettings& settings) {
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
  }

  State initial_state() const {
    State x;
    for (int l = 0; l < W; ++l) x.row(l) = flights_[static_cast<std::size_t>(l)].initial_state().transpose();
    return x;
  }

  void operator()(double t, const State& x, State& dxdt) {
    double* ws = aero_ws_.data();
    for (int l = 0; l < W; ++l) {
      const auto ul = static_cast<std::size_t>(l);
      x_[ul] = x.row(l).transpose();
      flights_[ul].environment(t, x_[ul], obs_[ul]);
      flights_[ul].vehicle().aero.write_inputs(obs_[ul].air, ws + l, W);
    }
    aero_.evaluate(aero_ws_);
    for (int l = 0; l < W; ++l) {
      const auto ul = static_cast<std::size_t>(l);
      const AtmosphericFlight& f = flights_[ul];
      obs_[ul].aero_Mrc = f.vehicle().aero.loads_from_outputs(obs_[ul].air, ws + l, W);
      f.complete(obs_[ul]);
      dxdt.row(l) = f.derivative(x_[ul], obs_[ul]).transpose();
    }
  }

  void project(State& x) {
    for (int l = 0; l < W; ++l) {
      State13 xl = x.row(l).transpose();
      flights_[static_cast<std::size_t>(l)].project(xl);
      x.row(l) = xl.transpose();
    }
  }
  double next_event_after(double) const { return std::numeric_limits<double>::infinity(); }
  void apply_event(double, State&) const {}
  // Each lane into its own history; run_flight's own history stays empty.
  void record(TimeHistory&, double t, const State& x) {
    for (int l = 0; l < W; ++l) {
      const auto ul = static_cast<std::size_t>(l);
      flights_[ul].record(histories_[ul], t, x.row(l).transpose());
    }
  }

  std::array<TimeHistory, W>& histories() { return histories_; }

 private:
  std::vector<AtmosphericFlight> flights_;  // per lane: environment, loads, recording (the scalar code)
  daveml::LaneProgram aero_;
  std::vector<double> aero_ws_;
  std::array<State13, W> x_;
  std::array<Observation, W> obs_;
  std::array<TimeHistory, W> histories_;
};

}  // namespace sixdof::lanes
