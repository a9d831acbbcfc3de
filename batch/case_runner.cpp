#include "batch/case_runner.hpp"

#include <tbb/parallel_for.h>

namespace sixdof::batch {

std::vector<CaseRun> run_cases(const std::vector<const Scenario*>& scenarios, const RunSettings& settings,
                               const std::filesystem::path& data_dir) {
  std::vector<CaseRun> runs(scenarios.size());
  tbb::parallel_for(std::size_t{0}, scenarios.size(), [&](std::size_t i) {
    CaseRun& run = runs[i];
    run.scenario = scenarios[i];
    run.settings = settings;
    // No exception may cross the task boundary: a failure becomes the case's status.
    try {
      const Vehicle vehicle = load_vehicle(*run.scenario, data_dir);
      run.result = simulate(*run.scenario, vehicle, settings);
    } catch (const std::exception& e) {
      run.result.ok = false;
      run.result.status = e.what();
    }
  });
  return runs;
}

}  // namespace sixdof::batch
