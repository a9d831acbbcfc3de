// The scenario (case) TOML reader: every section reader of reference/. The
// reader requires the id to be the file's name, so the input is read as the
// file its own id names (read_scenario_text: no file is written); a name
// taken from a fixed "case.toml" would stop every input at that first check.
#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "reference/catalog.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

// The value of the top-level `id = "..."` (or '...'), found by a line scan
// rather than a TOML parse (the reader parses it anyway); "case" when there
// is none, so that the id check itself is fuzzed too.
std::string id_of(std::string_view text) {
  while (!text.empty()) {
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view{} : text.substr(eol + 1);
    line.remove_prefix(std::min(line.find_first_not_of(" \t"), line.size()));
    if (line.starts_with('[')) break;  // the top level ends at the first table
    if (!line.starts_with("id")) continue;
    line.remove_prefix(2);
    line.remove_prefix(std::min(line.find_first_not_of(" \t"), line.size()));
    if (!line.starts_with('=')) continue;
    line.remove_prefix(1);
    line.remove_prefix(std::min(line.find_first_not_of(" \t"), line.size()));
    if (line.empty() || (line[0] != '"' && line[0] != '\'')) continue;
    const std::size_t close = line.find(line[0], 1);
    if (close != std::string_view::npos) return std::string(line.substr(1, close - 1));
  }
  return "case";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace sixdof;
  std::string text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path file = std::filesystem::path("fuzz") / (id_of(text) + ".toml");
  fuzz::expect_typed<reference::ScenarioError>([&] {
    const Scenario s = reference::read_scenario_text(file, std::move(text));
    // What a dispersion does to it: every number it may change, changed
    // (inserted when absent) and the text read again by its kind's reader.
    std::vector<reference::ParameterEdit> edits;
    for (const ScenarioParameter& p : s.parameters)
      if (p.refused.empty()) edits.push_back({p.name, 1.0});
    reference::load_scenario_with(s, edits);
  });
  return 0;
}
