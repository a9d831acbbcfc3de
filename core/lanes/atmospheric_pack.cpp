#include "core/lanes/atmospheric_pack.hpp"

#include <array>
#include <limits>
#include <stdexcept>

#include "core/recording/signals.hpp"

namespace sixdof::lanes {
namespace {

// A Flight for run_flight (run_loop.hpp) whose state is the W lanes.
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

std::vector<RunResult> scalar_runs(std::span<const Scenario* const> scenarios,
                                   std::span<const Vehicle* const> vehicles, const RunSettings& settings) {
  std::vector<RunResult> out;
  for (std::size_t l = 0; l < scenarios.size(); ++l) out.push_back(simulate(*scenarios[l], *vehicles[l], settings));
  return out;
}

template <int W>
std::vector<RunResult> run_pack(std::span<const Scenario* const> scenarios, std::span<const Vehicle* const> vehicles,
                                const RunSettings& settings) {
  AtmosphericPack<W> pack(scenarios, vehicles, settings);
  const Scenario& s = *scenarios.front();
  const RunResult r = run_flight(pack, s.duration_s, s.record_interval_s, settings, TimeHistory{});
  // A failure belongs to one lane; the scalar runs give each lane its own
  // status and partial history.
  if (!r.ok) return scalar_runs(scenarios, vehicles, settings);
  std::vector<RunResult> out(W);
  for (int l = 0; l < W; ++l) {
    out[static_cast<std::size_t>(l)].history = std::move(pack.histories()[static_cast<std::size_t>(l)]);
    out[static_cast<std::size_t>(l)].status = r.status;
  }
  return out;
}

template <int W>
std::vector<State13> derivatives(std::span<const Scenario* const> scenarios, std::span<const Vehicle* const> vehicles,
                                 const RunSettings& settings, long n) {
  AtmosphericPack<W> pack(scenarios, vehicles, settings);
  const typename AtmosphericPack<W>::State x = pack.initial_state();
  typename AtmosphericPack<W>::State d;
  for (long i = 0; i < n; ++i) pack(0.0, x, d);
  std::vector<State13> out;
  for (int l = 0; l < W; ++l) out.push_back(d.row(l).transpose());
  return out;
}

void check_pack(std::span<const Scenario* const> scenarios, std::span<const Vehicle* const> vehicles,
                const RunSettings& settings) {
  if (scenarios.empty() || scenarios.size() != vehicles.size())
    throw std::invalid_argument("lane pack: one vehicle per scenario, at least one lane");
  for (const Scenario* s : scenarios)
    if (!lane_eligible(*s, settings) || !lane_compatible(*scenarios.front(), *s))
      throw std::invalid_argument("lane pack: " + s->id + " cannot share a pack with " + scenarios.front()->id);
}

}  // namespace

bool supported_width(std::size_t lanes) { return lanes == 2 || lanes == 4 || lanes == 8; }

bool lane_eligible(const Scenario& s, const RunSettings& settings) {
  const IntegratorKind k = settings.integrator;
  const bool fixed_explicit = k == IntegratorKind::Euler || k == IntegratorKind::Rk2Heun || k == IntegratorKind::Rk3 ||
                              k == IntegratorKind::Rk4 || k == IntegratorKind::AdamsBashforthMoulton4;
  return s.runnable && s.category == "atmospheric" && !s.aircraft && !s.orbital && !s.rocket && fixed_explicit &&
         settings.recording_lag_steps == 0;
}

bool lane_compatible(const Scenario& a, const Scenario& b) {
  return a.id == b.id && a.duration_s == b.duration_s && a.record_interval_s == b.record_interval_s &&
         a.aero_model == b.aero_model && a.inertia_model == b.inertia_model;
}

std::vector<RunResult> simulate_pack(std::span<const Scenario* const> scenarios,
                                     std::span<const Vehicle* const> vehicles, const RunSettings& settings) {
  check_pack(scenarios, vehicles, settings);
  switch (scenarios.size()) {
    case 2: return run_pack<2>(scenarios, vehicles, settings);
    case 4: return run_pack<4>(scenarios, vehicles, settings);
    case 8: return run_pack<8>(scenarios, vehicles, settings);
    default: return scalar_runs(scenarios, vehicles, settings);
  }
}

std::vector<State13> pack_derivatives(std::span<const Scenario* const> scenarios,
                                      std::span<const Vehicle* const> vehicles, const RunSettings& settings,
                                      long n) {
  check_pack(scenarios, vehicles, settings);
  switch (scenarios.size()) {
    case 2: return derivatives<2>(scenarios, vehicles, settings, n);
    case 4: return derivatives<4>(scenarios, vehicles, settings, n);
    case 8: return derivatives<8>(scenarios, vehicles, settings, n);
    default: throw std::invalid_argument("lane pack: width " + std::to_string(scenarios.size()) + " not supported");
  }
}

}  // namespace sixdof::lanes
