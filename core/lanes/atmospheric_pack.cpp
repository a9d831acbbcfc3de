#include "core/lanes/atmospheric_pack.hpp"
#include "core/lanes/atmospheric_pack_flight.hpp"

#include <array>
#include <limits>
#include <stdexcept>

#include "core/recording/signals.hpp"

namespace sixdof::lanes {
namespace {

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
         settings.recording_lag_steps == 0 && !settings.stop_outside_tables;  // no per-lane excursion slot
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
