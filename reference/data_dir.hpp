// Locating the NESC check-case data directory (the tree that holds
// atmospheric/case_*/Atmos_*_sim_*.csv). Resolution order: the --data value,
// then $SIXDOF_DATA, then the build-time default. The chosen directory is
// validated; nothing falls through to a later source once one is chosen, so
// a typo in --data is an error rather than a silent switch to the default.
#pragma once
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace sixdof::reference {

enum class DataDirSource { CommandLine, Environment, Default };

// "--data", "SIXDOF_DATA" or "default": how messages name the source.
const char* to_string(DataDirSource source);

class DataDirError : public std::runtime_error {
 public:
  DataDirError(const std::string& message, DataDirSource source)
      : std::runtime_error(message), source_(source) {}
  DataDirSource source() const { return source_; }

 private:
  DataDirSource source_;
};

// Returns the data directory: cli_value if given (even if empty), else
// $SIXDOF_DATA if set and non-empty, else default_dir (may be null).
// Throws DataDirError, naming the path and its source, if the directory does
// not exist, is not a directory, or has no atmospheric/ subdirectory.
std::filesystem::path resolve_data_dir(std::optional<std::string> cli_value,
                                       const char* default_dir);

// The scenario catalog directory: cli_value if given, else $SIXDOF_CASES if
// set and non-empty, else default_dir (the build's reference/cases). Not
// validated here: Catalog::load names a missing directory.
std::filesystem::path resolve_cases_dir(const std::optional<std::string>& cli_value, const char* default_dir);

}  // namespace sixdof::reference
