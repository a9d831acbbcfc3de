#include "reference/data_dir.hpp"

#include <cstdlib>
#include <system_error>

namespace sixdof::reference {

const char* to_string(DataDirSource source) {
  switch (source) {
    case DataDirSource::CommandLine: return "--data";
    case DataDirSource::Environment: return "SIXDOF_DATA";
    case DataDirSource::Default: return "default";
  }
  return "?";
}

std::filesystem::path resolve_data_dir(std::optional<std::string> cli_value,
                                       const char* default_dir) {
  namespace fs = std::filesystem;
  std::string chosen;
  DataDirSource source;
  if (cli_value) {
    chosen = *cli_value;
    source = DataDirSource::CommandLine;
  } else if (const char* env = std::getenv("SIXDOF_DATA"); env && *env) {
    // An empty variable counts as unset (the usual shell convention).
    chosen = env;
    source = DataDirSource::Environment;
  } else {
    if (!default_dir || !*default_dir)
      throw DataDirError(
          "no NESC data directory: --data not given, SIXDOF_DATA unset and no default",
          DataDirSource::Default);
    chosen = default_dir;
    source = DataDirSource::Default;
  }

  const std::string where = std::string(" (from ") + to_string(source) + ")";
  if (chosen.empty()) throw DataDirError("NESC data directory is an empty path" + where, source);

  const fs::path dir(chosen);
  std::error_code ec;
  if (!fs::exists(dir, ec))
    throw DataDirError("NESC data directory '" + dir.string() + "'" + where + " does not exist",
                       source);
  if (!fs::is_directory(dir, ec))
    throw DataDirError("NESC data directory '" + dir.string() + "'" + where +
                           " is not a directory",
                       source);
  if (!fs::is_directory(dir / "atmospheric", ec))
    throw DataDirError("NESC data directory '" + dir.string() + "'" + where +
                           " has no atmospheric/ subdirectory",
                       source);
  return dir;
}

std::filesystem::path resolve_cases_dir(const std::optional<std::string>& cli_value, const char* default_dir) {
  if (cli_value) return *cli_value;
  if (const char* env = std::getenv("SIXDOF_CASES"); env && *env) return env;
  return default_dir ? default_dir : "";
}

}  // namespace sixdof::reference
