#include "reference/catalog.hpp"
#include "reference/nearest_name.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "core/math/units.hpp"
#include "reference/scenario_reader.hpp"

namespace sixdof::reference {

void read_orbital_case(const ScenarioReader& r, const toml::table& root, Scenario& s);  // catalog_orbital.cpp

namespace {

using units::kDegToRad;
using units::kFtToM;

// The sphere and brick cases: a coefficient aero model and an inertia model.
void read_coefficient_aero_case(const ScenarioReader& r, const toml::table& root, Scenario& s) {
  r.only_keys(root, {"id", "title", "verifies", "category", "runnable", "not_runnable_reason", "nesc_folder",
                     "duration_s", "record_interval_s", "sources", "environment", "vehicle", "initial"},
              "");
  read_environment(r, root, s);
  const toml::table& veh = r.table(root, "vehicle", "vehicle");
  r.only_keys(veh, {"aero", "inertia", "aero_overrides"}, "vehicle");
  s.kind = CoefficientAeroBody{};
  s.aero_model = r.string(veh, "aero", "vehicle.aero");
  s.inertia_model = r.string(veh, "inertia", "vehicle.inertia");
  read_model_overrides(r, veh, "aero_overrides", "vehicle", s.overrides.aero);
  read_initial(r, root, s);
}

}  // namespace

void read_model_overrides(const ScenarioReader& r, const toml::table& t, const char* key, const std::string& path,
                          std::vector<std::pair<std::string, double>>& out) {
  const toml::node* ov = t.get(key);
  if (!ov) return;
  const std::string where = path + "." + key;
  if (!ov->is_table()) r.fail(ov, where + " must be a table of varID = number");
  for (const auto& [k, v] : *ov->as_table()) {
    const std::string var(k.str());
    out.emplace_back(var, r.number(*ov->as_table(), var.c_str(), where + "." + var));
  }
}

void read_environment(const ScenarioReader& r, const toml::table& root, Scenario& s) {
  const toml::table& env = r.table(root, "environment", "environment");
  r.only_keys(env, {"earth", "gravitation", "atmosphere", "wind", "wind_ned_ft_s", "wind_east_at_msl_ft_s",
                    "wind_east_per_altitude_ft_s_per_ft", "density_factor", "temperature_offset_K"},
              "environment");
  const std::string earth = r.string(env, "earth", "environment.earth");
  if (earth == "wgs84-rotating") s.earth = wgs84_rotating();
  else if (earth == "round-rotating") s.earth = round_rotating();
  else if (earth == "round-nonrotating") s.earth = round_nonrotating();
  else r.fail(env.get("earth"), "environment.earth '" + earth + "': expected wgs84-rotating, round-rotating or round-nonrotating");

  const std::string grav = r.string(env, "gravitation", "environment.gravitation");
  if (grav == "j2") s.gravitation = GravitationModel::J2;
  else if (grav == "inverse-square") s.gravitation = GravitationModel::InverseSquare;
  else r.fail(env.get("gravitation"), "environment.gravitation '" + grav + "': expected j2 or inverse-square");

  const std::string atm = r.string(env, "atmosphere", "environment.atmosphere");
  if (atm != "us1976") r.fail(env.get("atmosphere"), "environment.atmosphere '" + atm + "': expected us1976");

  // A non-standard day (AtmospherePerturbation); the NESC cases fly the standard one.
  s.atmosphere_perturbation.density_factor = r.optional_number(env, "density_factor", "environment.density_factor", 1.0);
  if (!(s.atmosphere_perturbation.density_factor > 0.0))
    r.fail(env.get("density_factor"), "environment.density_factor must be positive");
  s.atmosphere_perturbation.temperature_offset_K =
      r.optional_number(env, "temperature_offset_K", "environment.temperature_offset_K", 0.0);

  const std::string wind = r.string(env, "wind", "environment.wind");
  if (wind == "none") {
    s.wind.kind = WindModel::Kind::None;
    if (env.get("wind_ned_ft_s")) r.fail(env.get("wind_ned_ft_s"), "environment.wind_ned_ft_s given with wind = \"none\"");
    // A dispersion of the steady wind adds one to a case without wind.
    r.optional_vector3(env, "wind_ned_ft_s", "environment.wind_ned_ft_s", Vector3::Zero());
    r.inserted_with("environment.wind_ned_ft_s", "wind", "steady");
  } else if (wind == "steady") {
    s.wind.kind = WindModel::Kind::Steady;
    s.wind.steady_N_m_s = r.vector3(env, "wind_ned_ft_s", "environment.wind_ned_ft_s") * kFtToM;
  } else if (wind == "linear-shear") {
    s.wind.kind = WindModel::Kind::LinearShear;
    s.wind.east_at_msl_m_s = r.number(env, "wind_east_at_msl_ft_s", "environment.wind_east_at_msl_ft_s") * kFtToM;
    // (ft/s)/ft = 1/s: the same number in SI.
    s.wind.east_per_m_1_s =
        r.number(env, "wind_east_per_altitude_ft_s_per_ft", "environment.wind_east_per_altitude_ft_s_per_ft");
  } else {
    r.fail(env.get("wind"), "environment.wind '" + wind + "': expected none, steady or linear-shear");
  }
}

void read_initial(const ScenarioReader& r, const toml::table& root, Scenario& s) {
  const toml::table& ini = r.table(root, "initial", "initial");
  r.only_keys(ini, {"latitude_deg", "longitude_deg", "altitude_msl_ft", "velocity_ned_ft_s", "euler_deg",
                    "body_rate_deg_s", "body_rate_wrt"},
              "initial");
  InitialConditions& ic = s.initial;
  ic.position.lat_rad = r.number(ini, "latitude_deg", "initial.latitude_deg") * kDegToRad;
  ic.position.lon_rad = r.number(ini, "longitude_deg", "initial.longitude_deg") * kDegToRad;
  // No geoid in these cases: MSL altitude is height above the ellipsoid.
  ic.position.h_m = r.number(ini, "altitude_msl_ft", "initial.altitude_msl_ft") * kFtToM;
  ic.v_EB_N_m_s = r.vector3(ini, "velocity_ned_ft_s", "initial.velocity_ned_ft_s") * kFtToM;
  const Vector3 e = r.vector3(ini, "euler_deg", "initial.euler_deg") * kDegToRad;
  ic.attitude_BN = {e.x(), e.y(), e.z()};
  ic.w_B_rad_s = r.vector3(ini, "body_rate_deg_s", "initial.body_rate_deg_s") * kDegToRad;
  const std::string wrt = r.string(ini, "body_rate_wrt", "initial.body_rate_wrt");
  if (wrt == "inertial") ic.rate_reference = BodyRateReference::Inertial;
  else if (wrt == "earth") ic.rate_reference = BodyRateReference::Earth;
  else r.fail(ini.get("body_rate_wrt"), "initial.body_rate_wrt '" + wrt + "': expected inertial or earth");
}

namespace {

toml::table parse_scenario_text(const std::filesystem::path& file, const std::string& text) {
  try {
    return toml::parse(text, file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << file.string() << ":" << e.source().begin.line << ": not valid TOML: " << e.description();
    throw ScenarioError(m.str());
  }
}

// The whole scenario from its parsed file; s.file and s.source_text are set.
void read_scenario(const toml::table& root, Scenario& s) {
  ScenarioReader r(s.file, root);
  r.list_parameters_in(&s.parameters);
  s.id = r.string(root, "id", "id");
  if (s.id != s.file.stem().string()) r.fail(root.get("id"), "id '" + s.id + "' does not match the file name");
  s.title = r.string(root, "title", "title");
  s.verifies = r.string(root, "verifies", "verifies");
  s.category = r.string(root, "category", "category");
  if (s.category != "atmospheric" && s.category != "orbital")
    r.fail(root.get("category"), "category '" + s.category + "': expected atmospheric or orbital");
  s.runnable = r.boolean(root, "runnable", "runnable");
  if (!s.runnable) s.not_runnable_reason = r.string(root, "not_runnable_reason", "not_runnable_reason");
  if (root.get("nesc_folder")) s.nesc_folder = r.string(root, "nesc_folder", "nesc_folder");
  s.duration_s = r.number(root, "duration_s", "duration_s");
  s.record_interval_s = r.number(root, "record_interval_s", "record_interval_s");
  if (!(s.duration_s > 0.0)) r.fail(root.get("duration_s"), "duration_s must be positive");
  if (!(s.record_interval_s > 0.0)) r.fail(root.get("record_interval_s"), "record_interval_s must be positive");
  const char* grid = "the case's time grid (every variant of a batch records the same times)";
  r.not_used("duration_s", grid);
  r.not_used("record_interval_s", grid);
  // The full definition is read only for runnable cases; the others are
  // catalog entries until the code that runs them exists.
  if (!s.runnable && s.category == "atmospheric" && root.get("trim")) {
    // Aircraft cases are read and validated even when not runnable, so that
    // `sixdof trim` and the tests can use them.
    read_aircraft_case(r, root, s);
  }
  if (s.runnable) {
    // One reader per kind of case, each strict about its own sections.
    if (s.category == "atmospheric" && !root.get("trim") && !root.get("propulsion")) {
      read_coefficient_aero_case(r, root, s);
    } else if (s.category == "atmospheric" && root.get("trim")) {
      read_aircraft_case(r, root, s);
    } else if (s.category == "atmospheric" && root.get("propulsion")) {
      read_rocket_case(r, root, s);  // catalog_rocket.cpp
    } else if (s.category == "orbital") {
      read_orbital_case(r, root, s);  // catalog_orbital.cpp
    } else {
      r.fail(root.get("runnable"), "runnable = true, but sixdof has no runner for this kind of case yet");
    }
  }
}

// Adds delta to the number p names in the parsed file (inserting it, with
// its default, when the file leaves it out).
void edit_number(toml::table& root, const ScenarioParameter& p, double delta, const std::filesystem::path& file) {
  toml::table* table = p.table.empty() ? &root : root.at_path(p.table).as_table();
  if (!table) throw ScenarioError(file.string() + ": no table [" + p.table + "] for " + p.name);
  const double value = p.nominal + delta;
  if (p.component < 0) {
    table->insert_or_assign(p.key, value);
  } else {
    toml::array* a = table->get_as<toml::array>(p.key);
    if (!a) {
      table->insert_or_assign(p.key, toml::array{0.0, 0.0, 0.0});
      a = table->get_as<toml::array>(p.key);
    }
    if (a->size() != 3) throw ScenarioError(file.string() + ": " + p.table + "." + p.key + " is not a 3-vector");
    a->replace(a->cbegin() + p.component, value);
  }
  if (!p.present && !p.inserted_with_key.empty()) table->insert_or_assign(p.inserted_with_key, p.inserted_with_value);
}

}  // namespace

const ScenarioParameter* find_parameter(const Scenario& s, const std::string& name) {
  for (const ScenarioParameter& p : s.parameters)
    if (p.name == name) return &p;
  return nullptr;
}

Scenario load_scenario(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(file.string() + ": cannot open scenario file");
  std::stringstream buf;
  buf << in.rdbuf();
  return read_scenario_text(file, buf.str());
}

Scenario read_scenario_text(const std::filesystem::path& file, std::string text) {
  Scenario s;
  s.file = file;
  s.source_text = std::move(text);
  read_scenario(parse_scenario_text(file, s.source_text), s);
  return s;
}

Scenario load_scenario_with(const Scenario& nominal, const std::vector<ParameterEdit>& edits) {
  // Each number once, from its nominal, with the sum of its deltas (a spec may name it twice).
  std::vector<std::pair<const ScenarioParameter*, double>> changes;
  for (const ParameterEdit& e : edits) {
    const ScenarioParameter* p = find_parameter(nominal, e.name);
    if (!p) throw ScenarioError(nominal.file.string() + ": no number '" + e.name + "' in case " + nominal.id);
    if (!p->refused.empty())
      throw ScenarioError(nominal.file.string() + ": '" + e.name + "' of case " + nominal.id + " cannot be changed: " +
                          p->refused);
    const auto it = std::find_if(changes.begin(), changes.end(), [&](const auto& c) { return c.first == p; });
    if (it != changes.end()) it->second += e.delta;
    else changes.emplace_back(p, e.delta);
  }
  toml::table root = parse_scenario_text(nominal.file, nominal.source_text);
  for (const auto& [p, delta] : changes) edit_number(root, *p, delta, nominal.file);
  Scenario s;
  s.file = nominal.file;
  s.source_text = nominal.source_text;
  read_scenario(root, s);
  return s;
}

Catalog Catalog::load(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw ScenarioError(dir.string() + ": case catalog directory not found");
  Catalog c;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".toml") c.scenarios_.push_back(load_scenario(entry.path()));
  std::sort(c.scenarios_.begin(), c.scenarios_.end(), [](const Scenario& a, const Scenario& b) { return a.id < b.id; });
  if (c.scenarios_.empty()) throw ScenarioError(dir.string() + ": no scenario files (*.toml)");
  return c;
}

const Scenario& Catalog::find(const std::string& id) const {
  for (const Scenario& s : scenarios_)
    if (s.id == id) return s;
  std::vector<std::string> ids;
  for (const Scenario& s : scenarios_) ids.push_back(s.id);
  std::ostringstream m;
  m << "unknown case id '" << id << "'" << did_you_mean(id, ids) << "; known ids:";
  for (const std::string& known : ids) m << " " << known;
  throw ScenarioError(m.str());
}

const Scenario& Catalog::find_runnable(const std::string& id) const {
  const Scenario& s = find(id);
  if (!s.runnable) throw std::invalid_argument("case " + id + " is defined but not runnable yet: " + s.not_runnable_reason);
  return s;
}

std::vector<const Scenario*> Catalog::runnable() const {
  std::vector<const Scenario*> out;
  for (const Scenario& s : scenarios_)
    if (s.runnable) out.push_back(&s);
  return out;
}

}  // namespace sixdof::reference
