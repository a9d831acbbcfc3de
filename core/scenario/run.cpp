#include "core/scenario/run.hpp"

namespace sixdof {

RunResult run_scenario(const Scenario& scenario, const RunSettings& settings, const std::filesystem::path& data_dir) {
  // One branch per kind of flight; the sphere and brick cases are the default.
  const Vehicle vehicle = load_vehicle(scenario, data_dir);
  return simulate(scenario, vehicle, settings);
}

}  // namespace sixdof
