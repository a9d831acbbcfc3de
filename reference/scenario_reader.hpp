// Internal to reference/: the located, strict TOML reader shared by the
// scenario section readers (catalog.cpp and the per-vehicle-kind readers).
// Kept out of catalog.hpp so that toml++ stays inside reference/*.cpp.
#pragma once
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <sstream>
#include <string>
#include <vector>
#include <toml++/toml.h>

#include "core/math/types.hpp"
#include "reference/catalog.hpp"

namespace sixdof::reference {

// Reads one scenario file with uniform, located error messages.
class ScenarioReader {
 public:
  ScenarioReader(const std::filesystem::path& file, const toml::table& root) : file_(file), root_(root) {}

  [[noreturn]] void fail(const toml::node* where, const std::string& what) const {
    std::ostringstream m;
    m << file_.string();
    if (where && where->source().begin.line) m << ":" << where->source().begin.line;
    m << ": " << what;
    throw ScenarioError(m.str());
  }

  const toml::table& table(const toml::table& parent, const char* key, const std::string& path) const {
    const toml::node* n = parent.get(key);
    if (!n) fail(&parent, "missing table [" + path + "]");
    if (!n->is_table()) fail(n, "'" + path + "' must be a table");
    return *n->as_table();
  }

  std::string string(const toml::table& t, const char* key, const std::string& path) const {
    const toml::node* n = t.get(key);
    if (!n) fail(&t, "missing key '" + path + "' (a string)");
    if (!n->is_string()) fail(n, "'" + path + "' must be a string");
    return n->as_string()->get();
  }

  double number(const toml::table& t, const char* key, const std::string& path) const {
    const toml::node* n = t.get(key);
    if (!n) fail(&t, "missing key '" + path + "' (a number)");
    if (n->is_floating_point()) {
      // TOML allows nan and inf; no quantity of a scenario or spec is either.
      const double v = n->as_floating_point()->get();
      if (!std::isfinite(v)) fail(n, "'" + path + "' must be a finite number");
      record(path, -1, v, true);
      return v;
    }
    if (n->is_integer()) {
      const double v = static_cast<double>(n->as_integer()->get());
      record(path, -1, v, true);
      return v;
    }
    fail(n, "'" + path + "' must be a number");
  }

  bool boolean(const toml::table& t, const char* key, const std::string& path) const {
    const toml::node* n = t.get(key);
    if (!n) fail(&t, "missing key '" + path + "' (true or false)");
    if (!n->is_boolean()) fail(n, "'" + path + "' must be true or false");
    return n->as_boolean()->get();
  }

  Vector3 vector3(const toml::table& t, const char* key, const std::string& path) const {
    const toml::node* n = t.get(key);
    if (!n) fail(&t, "missing key '" + path + "' (an array of 3 numbers)");
    const toml::array* a = n->as_array();
    if (!a || a->size() != 3) fail(n, "'" + path + "' must be an array of 3 numbers");
    Vector3 v;
    for (std::size_t i = 0; i < 3; ++i) {
      const toml::node& e = *a->get(i);
      if (e.is_floating_point() && std::isfinite(e.as_floating_point()->get())) v[static_cast<int>(i)] = e.as_floating_point()->get();
      else if (e.is_integer()) v[static_cast<int>(i)] = static_cast<double>(e.as_integer()->get());
      else fail(&e, "'" + path + "' element " + std::to_string(i) + " must be a finite number");
    }
    for (int i = 0; i < 3; ++i) record(path, i, v[i], true);
    return v;
  }

  // A number the file may leave out: its value, or `absent` (recorded as the
  // default a dispersion of it starts from).
  double optional_number(const toml::table& t, const char* key, const std::string& path, double absent) const {
    if (t.get(key)) return number(t, key, path);
    record(path, -1, absent, false);
    return absent;
  }
  Vector3 optional_vector3(const toml::table& t, const char* key, const std::string& path, const Vector3& absent) const {
    if (t.get(key)) return vector3(t, key, path);
    for (int i = 0; i < 3; ++i) record(path, i, absent[i], false);
    return absent;
  }

  // The numbers read so far are listed in *parameters (Scenario::parameters);
  // off (null) for files that are not scenarios.
  void list_parameters_in(std::vector<ScenarioParameter>* parameters) { parameters_ = parameters; }
  // A number (or every component of a vector) the reader took but the
  // kind's flight does not use: listed as refused, with the reason.
  void not_used(const std::string& path, const std::string& why) const {
    if (!parameters_) return;
    for (ScenarioParameter& p : *parameters_)
      if (p.name == path || p.name.rfind(path + ".", 0) == 0) p.refused = why;
  }
  // The entries just recorded for `path` are inserted, when a dispersion adds
  // them to a file without them, together with key = value in the same table.
  void inserted_with(const std::string& path, const std::string& key, const std::string& value) const {
    if (!parameters_) return;
    for (ScenarioParameter& p : *parameters_)
      if (p.name == path || p.name.rfind(path + ".", 0) == 0) {
        p.inserted_with_key = key;
        p.inserted_with_value = value;
      }
  }

  // Every key of t must be in `allowed`: a misspelt key is an error, never ignored.
  void only_keys(const toml::table& t, std::initializer_list<const char*> allowed, const std::string& path) const {
    only_keys(t, std::vector<const char*>(allowed), path);
  }
  void only_keys(const toml::table& t, const std::vector<const char*>& allowed, const std::string& path) const {
    for (const auto& [k, v] : t) {
      // The key is named (not the binding k) inside the lambda: clang before
      // 16 cannot capture structured bindings (the sanitizer/fuzz build).
      const std::string_view key = k.str();
      const bool ok = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; });
      if (!ok) fail(&v, "unknown key '" + std::string(k.str()) + "' in " + (path.empty() ? "the top level" : "[" + path + "]"));
    }
  }

  const std::filesystem::path& file_;
  const toml::table& root_;

 private:
  // Component names of a 3-vector key, as the files write them (frames in
  // the key names: _ned, euler, body_rate; everything else X, Y, Z).
  static const char* axis_name(const std::string& path, int i) {
    const std::string key = path.substr(path.rfind('.') == std::string::npos ? 0 : path.rfind('.') + 1);
    static const char* const kBodyRate[] = {"p", "q", "r"};
    static const char* const kEuler[] = {"roll", "pitch", "yaw"};
    static const char* const kNed[] = {"N", "E", "D"};
    static const char* const kXyz[] = {"X", "Y", "Z"};
    if (key.find("body_rate") != std::string::npos && key.find("in_lvlh") == std::string::npos) return kBodyRate[i];
    if (key.rfind("euler", 0) == 0) return kEuler[i];
    if (key.find("_ned") != std::string::npos) return kNed[i];
    return kXyz[i];
  }
  void record(const std::string& path, int component, double value, bool present) const {
    if (!parameters_) return;
    ScenarioParameter p;
    p.name = component < 0 ? path : path + "." + axis_name(path, component);
    const std::size_t dot = path.rfind('.');
    p.table = dot == std::string::npos ? "" : path.substr(0, dot);
    p.key = dot == std::string::npos ? path : path.substr(dot + 1);
    p.component = component;
    p.nominal = value;
    p.present = present;
    for (ScenarioParameter& q : *parameters_)
      if (q.name == p.name) {  // read twice (a shared section): one entry
        p.refused = q.refused;
        q = p;
        return;
      }
    parameters_->push_back(std::move(p));
  }
  std::vector<ScenarioParameter>* parameters_ = nullptr;
};


// vehicle.<key> = { varID = number, ... }: DAVE-ML overrides of the case file.
void read_model_overrides(const ScenarioReader& r, const toml::table& t, const char* key, const std::string& path,
                          std::vector<std::pair<std::string, double>>& out);
// Sections every atmospheric case has: [environment] and [initial] (SI on return).
void read_environment(const ScenarioReader& r, const toml::table& root, Scenario& s);
void read_initial(const ScenarioReader& r, const toml::table& root, Scenario& s);
// The aircraft cases ([trim] present): reference/catalog_aircraft.cpp.
void read_aircraft_case(const ScenarioReader& r, const toml::table& root, Scenario& s);
// Case 17, the two-stage rocket (catalog_rocket.cpp).
void read_rocket_case(const ScenarioReader& r, const toml::table& root, Scenario& s);

}  // namespace sixdof::reference
