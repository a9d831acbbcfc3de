#include "core/lanes/atmospheric_pack.hpp"
#include "core/lanes/atmospheric_pack_flight.hpp"

#include <array>
#include <limits>
#include <stdexcept>

#include "core/recording/signals.hpp"

namespace sixdof::lanes {
namespace {

// The pack's run; ok = false (with the first failure's status for every
// lane) if any lane failed.
template <int W>
std::vector<RunResult> run_lanes(std::span<const Scenario* const> scenarios, std::span<const Vehicle* const> vehicles,
                                 const RunSettings& settings, LaneIsa isa) {
  AtmosphericPack<W> pack(scenarios, vehicles, settings, isa);
  const Scenario& s = *scenarios.front();
  const RunResult r = run_flight(pack, s.duration_s, s.record_interval_s, settings, TimeHistory{});
  std::vector<RunResult> out(W);
  for (int l = 0; l < W; ++l) {
    out[static_cast<std::size_t>(l)].history = std::move(pack.histories()[static_cast<std::size_t>(l)]);
    out[static_cast<std::size_t>(l)].ok = r.ok;
    out[static_cast<std::size_t>(l)].status = r.status;
  }
  return out;
}

template <int W>
std::vector<RunResult> run_pack(std::span<const Scenario* const> scenarios, std::span<const Vehicle* const> vehicles,
                                const RunSettings& settings, LaneIsa isa) {
  std::vector<RunResult> out = run_lanes<W>(scenarios, vehicles, settings, isa);
  if (out.front().ok) return out;
  // A failure belongs to one lane: each lane again alone gives it its own
  // status and partial history, with the same bits as in the pack.
  for (std::size_t l = 0; l < out.size(); ++l) out[l] = simulate_alone(*scenarios[l], *vehicles[l], settings, isa);
  return out;
}

template <int W>
std::vector<State13> derivatives(std::span<const Scenario* const> scenarios, std::span<const Vehicle* const> vehicles,
                                 const RunSettings& settings, long n, LaneIsa isa, double t_s) {
  AtmosphericPack<W> pack(scenarios, vehicles, settings, isa);
  const typename AtmosphericPack<W>::State x = pack.initial_state();
  typename AtmosphericPack<W>::State d;
  for (long i = 0; i < n; ++i) pack(t_s, x, d);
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

int default_lanes() { return best_lane_isa() == LaneIsa::Avx512 ? 8 : 4; }

bool lane_eligible(const Scenario& s, const RunSettings& settings) {
  const bool fixed_explicit = integrator_info(settings.integrator).lanes;
  // The kernels model the standard day only (no atmosphere perturbation) and
  // have no per-lane excursion slot (stop_outside_tables).
  return s.runnable && runs_in_lanes(s.kind) && s.atmosphere_perturbation.nominal() && fixed_explicit &&
         settings.recording_lag_steps == 0 && !settings.stop_outside_tables;
}

bool lane_compatible(const Scenario& a, const Scenario& b) {
  const EarthModel &ea = a.earth, &eb = b.earth;
  const WindModel &wa = a.wind, &wb = b.wind;
  return a.id == b.id && a.duration_s == b.duration_s && a.record_interval_s == b.record_interval_s &&
         a.aero_model == b.aero_model && a.inertia_model == b.inertia_model && ea.a_m == eb.a_m && ea.f == eb.f &&
         ea.omega_rad_s == eb.omega_rad_s && ea.mu_m3_s2 == eb.mu_m3_s2 && ea.j2 == eb.j2 &&
         a.gravitation == b.gravitation && wa.kind == wb.kind && wa.steady_N_m_s == wb.steady_N_m_s &&
         wa.east_at_msl_m_s == wb.east_at_msl_m_s && wa.east_per_m_1_s == wb.east_per_m_1_s;
}

PackEnvironment pack_environment(const Scenario& scenario, const RunSettings& settings) {
  PackEnvironment e;
  const EarthModel& earth = scenario.earth;
  e.a_m = earth.a_m;
  e.f = earth.f;
  e.e2 = earth.e2();
  e.b_m = earth.b_m();
  e.ep2 = e.e2 / (1.0 - e.e2);
  e.omega_rad_s = earth.omega_rad_s;
  const GravityField g = gravity_field(scenario, settings);
  e.j2 = g.model == GravitationModel::J2;
  e.geocentric_radial = g.direction == GravityDirection::GeocentricRadial;
  e.mu_m3_s2 = g.mu_m3_s2;
  e.j2_coefficient = g.j2;
  e.r_ref_m = g.r_ref_m;
  const WindModel& w = scenario.wind;
  // Exhaustive: a new wind kind is a compile-time warning here, never "no wind".
  e.wind = [&] {
    switch (w.kind) {
      case WindModel::Kind::None: return PackWind::None;
      case WindModel::Kind::Steady: return PackWind::Steady;
      case WindModel::Kind::LinearShear: return PackWind::LinearShear;
    }
    throw std::logic_error("pack_environment: unknown wind kind");
  }();
  for (int i = 0; i < 3; ++i) e.wind_N_m_s[i] = w.steady_N_m_s[i];
  e.wind_east_at_msl_m_s = w.east_at_msl_m_s;
  e.wind_east_per_m_1_s = w.east_per_m_1_s;
  const Atmosphere& atm = settings.atmosphere;
  e.atmosphere_equations = atm.form() == Atmosphere::Form::Equations;
  const us1976::LayerBases& b = atm.layer_bases();
  for (int i = 0; i < 7; ++i) {
    e.layer_H_m[i] = us1976::kLayerBase_m[i];
    e.layer_L_K_m[i] = us1976::kLayerLapse_K_m[i];
    e.layer_T_K[i] = b.T_K[i];
    e.layer_p_Pa[i] = b.p_Pa[i];
  }
  e.gmr_K_m = us1976::gmr_K_m(b.c);
  for (int i = 0; i < 7; ++i) e.layer_exponent[i] = e.layer_L_K_m[i] != 0.0 ? e.gmr_K_m / e.layer_L_K_m[i] : 0.0;
  e.M0_kg_kmol = b.c.M0_kg_kmol;
  e.Rstar_J_kmolK = b.c.Rstar_J_kmolK;
  e.gamma = us1976::kGamma;
  e.R0_m = us1976::kR0_m;
  e.min_altitude_m = us1976::kMinAltitude_m;
  e.max_altitude_m = us1976::kLowerTopAltitude_m;
  return e;
}

PackVehicles pack_vehicles(std::span<const Vehicle* const> vehicles) {
  PackVehicles p;
  for (std::size_t l = 0; l < vehicles.size() && l < static_cast<std::size_t>(kMaxLanes); ++l) {
    const MassProperties& m = vehicles[l]->mass;
    const Matrix3 J_inv = m.inertia_B_kg_m2.inverse();  // as AtmosphericFlight computes it
    p.mass_kg[l] = m.mass_kg;
    for (int i = 0; i < 3; ++i) {
      p.r_MrcToCm_B_m[i][l] = m.r_MrcToCm_B_m[i];
      for (int j = 0; j < 3; ++j) {
        p.J_B[3 * i + j][l] = m.inertia_B_kg_m2(i, j);
        p.J_inv_B[3 * i + j][l] = J_inv(i, j);
      }
    }
  }
  return p;
}

std::vector<RunResult> simulate_pack(std::span<const Scenario* const> scenarios,
                                     std::span<const Vehicle* const> vehicles, const RunSettings& settings,
                                     LaneIsa isa) {
  check_pack(scenarios, vehicles, settings);
  switch (scenarios.size()) {
    case 2: return run_pack<2>(scenarios, vehicles, settings, isa);
    case 4: return run_pack<4>(scenarios, vehicles, settings, isa);
    case 8: return run_pack<8>(scenarios, vehicles, settings, isa);
    default: {
      std::vector<RunResult> out;
      for (std::size_t l = 0; l < scenarios.size(); ++l)
        out.push_back(simulate_alone(*scenarios[l], *vehicles[l], settings, isa));
      return out;
    }
  }
}

RunResult simulate_alone(const Scenario& scenario, const Vehicle& vehicle, const RunSettings& settings, LaneIsa isa) {
  const Scenario* s[2] = {&scenario, &scenario};
  const Vehicle* v[2] = {&vehicle, &vehicle};
  check_pack(s, v, settings);
  return std::move(run_lanes<2>(s, v, settings, isa).front());
}

std::vector<State13> pack_derivatives(std::span<const Scenario* const> scenarios,
                                      std::span<const Vehicle* const> vehicles, const RunSettings& settings,
                                      long n, LaneIsa isa, double t_s) {
  check_pack(scenarios, vehicles, settings);
  switch (scenarios.size()) {
    case 2: return derivatives<2>(scenarios, vehicles, settings, n, isa, t_s);
    case 4: return derivatives<4>(scenarios, vehicles, settings, n, isa, t_s);
    case 8: return derivatives<8>(scenarios, vehicles, settings, n, isa, t_s);
    default: throw std::invalid_argument("lane pack: width " + std::to_string(scenarios.size()) + " not supported");
  }
}

}  // namespace sixdof::lanes
