#include "batch/case_runner.hpp"

#include <tbb/parallel_for.h>

#include "core/scenario/run.hpp"

namespace sixdof::batch {

CaseRun run_case(const Scenario& scenario, const RunSettings& settings, const std::filesystem::path& data_dir) {
  CaseRun run;
  run.scenario = &scenario;
  run.settings = settings;
  // No exception may cross the task boundary: a failure becomes the case's status.
  try {
    run.result = run_scenario(scenario, settings, data_dir);
  } catch (const std::exception& e) {
    run.result.ok = false;
    run.result.status = e.what();
  }
  return run;
}

std::vector<CaseRun> run_cases(const std::vector<const Scenario*>& scenarios, const RunSettings& settings,
                               const std::filesystem::path& data_dir) {
  std::vector<CaseRun> runs(scenarios.size());
  tbb::parallel_for(std::size_t{0}, scenarios.size(),
                    [&](std::size_t i) { runs[i] = run_case(*scenarios[i], settings, data_dir); });
  return runs;
}

}  // namespace sixdof::batch
