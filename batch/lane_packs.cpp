#include "batch/lane_packs.hpp"

#include <map>
#include <string>
#include <utility>

#include "core/lanes/atmospheric_pack.hpp"
#include "core/scenario/run.hpp"
#include "reference/catalog.hpp"

namespace sixdof::batch {

std::vector<std::vector<std::size_t>> plan_work_units(const std::vector<sweeps::Variant>& variants,
                                                      const std::vector<std::size_t>& indices,
                                                      const reference::Catalog& catalog, int lanes) {
  std::vector<std::vector<std::size_t>> units;
  const bool packing = lanes >= 2 && lanes::supported_width(static_cast<std::size_t>(lanes));
  // Variants that differ only by their sample share a key (the grid point).
  using Key = std::pair<std::string, sweeps::GridPoint>;
  std::map<Key, std::vector<std::size_t>> open;  // a pack being filled, per grid point
  for (std::size_t i : indices) {
    const sweeps::Variant& v = variants[i];
    bool eligible = false;
    if (packing) {
      // The nominal case and the grid choices decide; a dispersion changes
      // neither the flight model nor the integrator.
      RunSettings rs;
      Scenario scratch;  // the grid's constants set would rescale it; eligibility reads only the settings
      sweeps::apply_grid_point(v.grid, scratch, rs);
      eligible = lanes::lane_eligible(catalog.find(v.case_id), rs);
    }
    if (!eligible) {
      units.push_back({i});
      continue;
    }
    std::vector<std::size_t>& pack =
        open[Key{v.case_id, v.grid}];
    pack.push_back(i);
    if (pack.size() == static_cast<std::size_t>(lanes)) {
      units.push_back(std::move(pack));
      pack.clear();
    }
  }
  // Incomplete packs: their variants run alone.
  for (auto& [key, rest] : open)
    for (std::size_t i : rest) units.push_back({i});
  return units;
}

RunResult run_alone(const Scenario& scenario, const RunSettings& requested, const std::filesystem::path& data_dir,
                    bool lanes) {
  const RunSettings settings = resolved_settings(scenario, requested);
  if (!lanes || !lanes::lane_eligible(scenario, settings)) return run_scenario(scenario, settings, data_dir);
  const Vehicle vehicle = load_vehicle(scenario, data_dir, settings.stop_outside_tables);
  return lanes::simulate_alone(scenario, vehicle, settings);
}

std::optional<std::vector<RunResult>> run_lane_pack(const sweeps::VariantSpec& spec,
                                                    const std::vector<sweeps::Variant>& variants,
                                                    const std::vector<std::size_t>& unit,
                                                    const reference::Catalog& catalog,
                                                    const std::filesystem::path& data_dir) {
  try {
    std::vector<Scenario> scenarios;
    std::vector<Vehicle> vehicles;
    std::vector<RunSettings> settings;
    scenarios.reserve(unit.size());
    vehicles.reserve(unit.size());
    for (std::size_t i : unit) {
      auto [s, rs] = sweeps::materialize(spec, variants[i], catalog.find(variants[i].case_id), data_dir);
      settings.push_back(resolved_settings(s, rs));
      vehicles.push_back(load_vehicle(s, data_dir));
      scenarios.push_back(std::move(s));
    }
    std::vector<const Scenario*> sp;
    std::vector<const Vehicle*> vp;
    for (std::size_t l = 0; l < unit.size(); ++l) {
      const RunSettings& a = settings.front();
      const RunSettings& b = settings[l];
      if (a.integrator != b.integrator || a.step_s != b.step_s || a.recording_lag_steps != b.recording_lag_steps ||
          a.gravity_direction != b.gravity_direction || a.atmosphere.description() != b.atmosphere.description() ||
          !lanes::lane_eligible(scenarios[l], b) || !lanes::lane_compatible(scenarios.front(), scenarios[l]))
        return std::nullopt;
      sp.push_back(&scenarios[l]);
      vp.push_back(&vehicles[l]);
    }
    return lanes::simulate_pack(sp, vp, settings.front());
  } catch (const std::exception&) {
    return std::nullopt;  // the variants alone report it
  }
}

}  // namespace sixdof::batch
