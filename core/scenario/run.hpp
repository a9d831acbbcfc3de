// Runs any runnable scenario: picks the flight model its definition calls
// for, loads its models from the data directory and records its signals.
// The one entry point the batch engine and the CLI use.
#pragma once
#include <filesystem>

#include "core/scenario/simulation.hpp"

namespace sixdof {

// Model-file errors propagate as exceptions (they name the file); numerical
// failures during the run come back as RunResult::ok = false with what was
// recorded so far.
RunResult run_scenario(const Scenario& scenario, const RunSettings& settings, const std::filesystem::path& data_dir);

// The settings a run of the scenario uses: the case's own step when
// step_from_scenario is set.
RunSettings resolved_settings(const Scenario& scenario, const RunSettings& requested);

}  // namespace sixdof
