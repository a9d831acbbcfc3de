// The initial-conditions block of a run (core/scenario/initial_report.hpp)
// as text: a TOML file another tool or sixdof itself can read back
// (`sixdof run CASE --ic FILE`), JSON, or an aligned table for people.
//
// Every number reads back to the same double (TOML and table: std::to_chars'
// shortest form; JSON: nlohmann-json's), so the [initial_state] table is exact. Keys carry
// their frame and unit; the S-119 (ANSI/AIAA S-119-2011) variable name is
// given where one exists (a comment in TOML, a field in JSON, a column in
// the table).
#pragma once
#include <filesystem>
#include <string>

#include "core/scenario/initial_report.hpp"

namespace sixdof {

enum class InitialConditionsFormat { Table, Toml, Json };
// "table" | "toml" | "json"; std::invalid_argument otherwise.
InitialConditionsFormat initial_conditions_format_from_name(const std::string& name);

std::string initial_conditions_text(const InitialStateReport& report, InitialConditionsFormat format);

// <file> atomically (temp file, fsync, rename), TOML. Throws OutputError.
void write_initial_conditions_toml(const std::filesystem::path& file, const InitialStateReport& report);

}  // namespace sixdof
