#include "core/scenario/run.hpp"

#include "core/scenario/flight_kind.hpp"

namespace sixdof {

RunSettings resolved_settings(const Scenario& scenario, const RunSettings& requested) {
  RunSettings settings = requested;
  if (settings.step_from_scenario) settings.step_s = scenario.default_step_s;
  return settings;
}

RunResult run_scenario(const Scenario& scenario, const RunSettings& requested, const std::filesystem::path& data_dir) {
  const RunSettings settings = resolved_settings(scenario, requested);
  return run_kind(scenario, settings, data_dir);
}

}  // namespace sixdof
