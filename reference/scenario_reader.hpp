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
      return v;
    }
    if (n->is_integer()) return static_cast<double>(n->as_integer()->get());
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
    return v;
  }

  // Every key of t must be in `allowed`: a misspelt key is an error, never ignored.
  void only_keys(const toml::table& t, std::initializer_list<const char*> allowed, const std::string& path) const {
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
};


// Sections every atmospheric case has: [environment] and [initial] (SI on return).
void read_environment(const ScenarioReader& r, const toml::table& root, Scenario& s);
void read_initial(const ScenarioReader& r, const toml::table& root, Scenario& s);
// The aircraft cases ([trim] present): reference/catalog_aircraft.cpp.
void read_aircraft_case(const ScenarioReader& r, const toml::table& root, Scenario& s);
// Case 17, the two-stage rocket (catalog_rocket.cpp).
void read_rocket_case(const ScenarioReader& r, const toml::table& root, Scenario& s);

}  // namespace sixdof::reference
