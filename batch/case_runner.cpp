#include "batch/case_runner.hpp"

#include <tbb/parallel_for.h>

#include "core/scenario/run.hpp"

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
      run.result = run_scenario(*run.scenario, settings, data_dir);
    } catch (const std::exception& e) {
      run.result.ok = false;
      run.result.status = e.what();
    }
  });
  return runs;
}

}  // namespace sixdof::batch
