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
// The same from text already read: as if `file` held it (its stem must be
// the id; messages name it), nothing is read from disk. load_scenario is
// this after reading the file; the fuzz target calls it directly.
Scenario read_scenario_text(const std::filesystem::path& file, std::string text);

// A change of one number of a scenario file (Scenario::parameters): delta in
// the file's unit for that number.
struct ParameterEdit {
  std::string name;  // e.g. "initial.velocity_ned_ft_s.E", "trim.altitude_msl_ft", "propulsion.stage1_thrust_N"
  double delta = 0.0;
};
// The scenario read again, by its kind's own reader, from its file text with
// the edits applied (several edits of one vector add up). ScenarioError
// naming the file when a name is not a number of the file, is refused by its
// kind, or the edited file is invalid (e.g. a mass that became negative).
Scenario load_scenario_with(const Scenario& nominal, const std::vector<ParameterEdit>& edits);
// The entry of s.parameters with that name, or null.
const ScenarioParameter* find_parameter(const Scenario& s, const std::string& name);

class Catalog {
 public:
  // Loads every *.toml in dir, sorted by id; an unreadable or invalid file is an error.
  static Catalog load(const std::filesystem::path& dir);
  const std::vector<Scenario>& all() const { return scenarios_; }
  // Throws ScenarioError listing the known ids when `id` is not one of them.
  const Scenario& find(const std::string& id) const;
  // find(), and std::invalid_argument with the reason when it is not runnable yet.
  const Scenario& find_runnable(const std::string& id) const;
  std::vector<const Scenario*> runnable() const;

 private:
  std::vector<Scenario> scenarios_;
};

}  // namespace sixdof::reference
