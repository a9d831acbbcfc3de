// Reads the [initial_state] table of an initial-conditions file (what
// `sixdof ic --format toml` and every run's <case-id>.ic.toml contain) as a
// scenario's given initial state. The derived tables (geodetic, ned, ...) are
// for people and other tools and are not read; [initial_state] is strict: a
// missing, misspelt or non-finite entry is a ScenarioError naming file and line.
#pragma once
#include <filesystem>
#include <string>

#include "core/scenario/scenario.hpp"

namespace sixdof::reference {

// `case_id`: the case the file is applied to; a file written for another case
// is an error. An aircraft case needs [initial_state.trim].
GivenInitialState read_initial_state_file(const std::filesystem::path& file, const Scenario& scenario);

}  // namespace sixdof::reference
