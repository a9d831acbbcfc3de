#include "core/scenario/run.hpp"

#include "core/scenario/aircraft_flight.hpp"
#include "core/scenario/orbital_flight.hpp"
#include "core/scenario/rocket_flight.hpp"

namespace sixdof {

RunSettings resolved_settings(const Scenario& scenario, const RunSettings& requested) {
  RunSettings settings = requested;
  if (settings.step_from_scenario) settings.step_s = scenario.default_step_s;
  return settings;
}

RunResult run_scenario(const Scenario& scenario, const RunSettings& requested, const std::filesystem::path& data_dir) {
  const RunSettings settings = resolved_settings(scenario, requested);
  // One branch per kind of flight; the sphere and brick cases are the default.
  if (scenario.aircraft) return simulate_aircraft(scenario, settings, data_dir);
  if (scenario.orbital) return simulate_orbital(scenario, settings, data_dir);
  if (scenario.rocket) return simulate_rocket(scenario, settings, data_dir, settings.rocket);
  const Vehicle vehicle = load_vehicle(scenario, data_dir, settings.stop_outside_tables);
  return simulate(scenario, vehicle, settings);
}

}  // namespace sixdof
