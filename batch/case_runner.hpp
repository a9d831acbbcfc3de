// Runs a list of check cases in parallel (oneTBB), one task per case, each
// with its own vehicle, workspace and recorder. A case that fails (bad model
// file, non-finite state, atmosphere range exceeded) carries its status and
// message; the others go on. Results come back in the order given, whatever
// the thread count or scheduling.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/scenario/simulation.hpp"

namespace sixdof::batch {

struct CaseRun {
  const Scenario* scenario = nullptr;
  RunSettings settings;
  RunResult result;
};

// One case; a failure (any exception) becomes the run's status.
CaseRun run_case(const Scenario& scenario, const RunSettings& settings, const std::filesystem::path& data_dir);

std::vector<CaseRun> run_cases(const std::vector<const Scenario*>& scenarios, const RunSettings& settings,
                               const std::filesystem::path& data_dir);

}  // namespace sixdof::batch
