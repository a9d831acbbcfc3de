// The case catalog: one scenario file per NESC check case in
// reference/cases/<id>.toml (format in docs/scenario-format.md). Reading
// converts the file's English units to SI and rejects anything unexpected
// with a message naming the file, the line and the key.
#pragma once
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/scenario/scenario.hpp"

namespace sixdof::reference {

struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Scenario load_scenario(const std::filesystem::path& file);

class Catalog {
 public:
  // Loads every *.toml in dir, sorted by id; an unreadable or invalid file is an error.
  static Catalog load(const std::filesystem::path& dir);
  const std::vector<Scenario>& all() const { return scenarios_; }
  // Throws ScenarioError listing the known ids when `id` is not one of them.
  const Scenario& find(const std::string& id) const;
  std::vector<const Scenario*> runnable() const;

 private:
  std::vector<Scenario> scenarios_;
};

}  // namespace sixdof::reference
