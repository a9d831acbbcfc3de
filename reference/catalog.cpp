#include "reference/catalog.hpp"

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
  s.aero_model = r.string(veh, "aero", "vehicle.aero");
  s.inertia_model = r.string(veh, "inertia", "vehicle.inertia");
  if (const toml::node* ov = veh.get("aero_overrides")) {
    if (!ov->is_table()) r.fail(ov, "vehicle.aero_overrides must be a table of varID = number");
    for (const auto& [k, v] : *ov->as_table()) {
      const std::string key(k.str());
      s.aero_overrides.emplace_back(key, r.number(*ov->as_table(), key.c_str(), "vehicle.aero_overrides." + key));
    }
  }
  read_initial(r, root, s);
}

}  // namespace

void read_environment(const ScenarioReader& r, const toml::table& root, Scenario& s) {
  const toml::table& env = r.table(root, "environment", "environment");
  r.only_keys(env, {"earth", "gravitation", "atmosphere", "wind", "wind_ned_ft_s", "wind_east_at_msl_ft_s",
                    "wind_east_per_altitude_ft_s_per_ft"},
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

  const std::string wind = r.string(env, "wind", "environment.wind");
  if (wind == "none") {
    s.wind.kind = WindModel::Kind::None;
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

Scenario load_scenario(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(file.string() + ": cannot open scenario file");
  std::stringstream buf;
  buf << in.rdbuf();
  Scenario s;
  s.file = file;
  s.source_text = buf.str();
  toml::table root;
  try {
    root = toml::parse(s.source_text, file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << file.string() << ":" << e.source().begin.line << ": not valid TOML: " << e.description();
    throw ScenarioError(m.str());
  }
  ScenarioReader r(file, root);
  s.id = r.string(root, "id", "id");
  if (s.id != file.stem().string()) r.fail(root.get("id"), "id '" + s.id + "' does not match the file name");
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
  std::ostringstream m;
  m << "unknown case id '" << id << "'; known ids:";
  for (const Scenario& s : scenarios_) m << " " << s.id;
  throw ScenarioError(m.str());
}

std::vector<const Scenario*> Catalog::runnable() const {
  std::vector<const Scenario*> out;
  for (const Scenario& s : scenarios_)
    if (s.runnable) out.push_back(&s);
  return out;
}

}  // namespace sixdof::reference
