// Reader of the orbital case files (reference/cases/orbit-*.toml; format in
// docs/scenario-format.md, definitions in ORBITAL_CASES.md). English units
// never appear here: the orbital files are SI (degrees only in *_deg keys).
#include <algorithm>
#include <cstdio>
#include <memory>

#include "core/gravitation/gravity_coefficients.hpp"
#include "core/math/units.hpp"
#include "core/recording/orbital_signals.hpp"
#include "core/scenario/orbital_definition.hpp"
#include "reference/scenario_reader.hpp"

namespace sixdof::reference {
namespace {

using units::kDegToRad;

CalendarUtc parse_epoch(const ScenarioReader& r, const toml::table& t) {
  const std::string text = r.string(t, "epoch_utc", "orbit.epoch_utc");
  CalendarUtc e;
  char z = 0;
  int consumed = 0;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%c%n", &e.year, &e.month, &e.day, &e.hour, &e.minute, &e.second,
                  &z, &consumed) != 7 ||
      z != 'Z' || consumed != static_cast<int>(text.size()))
    r.fail(t.get("epoch_utc"), "orbit.epoch_utc '" + text + "': expected YYYY-MM-DDThh:mm:ssZ (UTC)");
  return e;
}

void read_orbit(const ScenarioReader& r, const toml::table& root, OrbitalDefinition& d) {
  const toml::table& o = r.table(root, "orbit", "orbit");
  r.only_keys(o, {"epoch_utc", "inertial_frame", "tai_minus_utc_s", "ut1_minus_utc_s", "polar_motion", "earth_orientation",
                  "time_models",
                  "gm_m3_s2", "earth_rotation_rate_rad_s", "equatorial_radius_m", "inverse_flattening", "sun_gm_m3_s2",
                  "moon_gm_m3_s2"},
              "orbit");
  d.epoch_utc = parse_epoch(r, o);
  if (r.string(o, "inertial_frame", "orbit.inertial_frame") != "J2000")
    r.fail(o.get("inertial_frame"), "orbit.inertial_frame: expected \"J2000\"");
  d.time_offsets.tai_minus_utc_s = r.number(o, "tai_minus_utc_s", "orbit.tai_minus_utc_s");
  d.time_offsets.ut1_minus_utc_s = r.number(o, "ut1_minus_utc_s", "orbit.ut1_minus_utc_s");
  if (r.boolean(o, "polar_motion", "orbit.polar_motion"))
    r.fail(o.get("polar_motion"), "orbit.polar_motion = true is not supported (the cases run with it off)");
  if (r.string(o, "earth_orientation", "orbit.earth_orientation") != "iau76-80")
    r.fail(o.get("earth_orientation"), "orbit.earth_orientation: expected \"iau76-80\"");
  if (o.get("time_models")) {
    const std::string tm = r.string(o, "time_models", "orbit.time_models");
    if (tm == "interpolated") d.time_models = OrbitalTimeModels::Interpolated;
    else if (tm == "direct") d.time_models = OrbitalTimeModels::Direct;
    else r.fail(o.get("time_models"), "orbit.time_models '" + tm + "': expected interpolated or direct");
  }
  auto positive = [&](const char* key) {
    const double v = r.number(o, key, std::string("orbit.") + key);
    if (!(v > 0.0)) r.fail(o.get(key), std::string("orbit.") + key + " must be positive");
    return v;
  };
  d.gm_m3_s2 = positive("gm_m3_s2");
  d.earth_rotation_rate_rad_s = positive("earth_rotation_rate_rad_s");
  d.equatorial_radius_m = positive("equatorial_radius_m");
  d.inverse_flattening = positive("inverse_flattening");
  d.sun_gm_m3_s2 = positive("sun_gm_m3_s2");
  d.moon_gm_m3_s2 = positive("moon_gm_m3_s2");
}

void read_orbital_environment(const ScenarioReader& r, const toml::table& root, OrbitalDefinition& d) {
  const toml::table& e = r.table(root, "environment", "environment");
  r.only_keys(e, {"gravitation", "gravity_field_file", "sun_gravity", "moon_gravity", "ephemeris",
                  "sun_position_for_atmosphere", "atmosphere", "constant_density_kg_m3", "f107_sfu", "f107_average_sfu",
                  "geomagnetic_ap", "atmosphere_corotates", "drag", "gravity_gradient_torque"},
              "environment");
  const std::string g = r.string(e, "gravitation", "environment.gravitation");
  int n = 0, m = 0;
  char tail = 0;
  if (g == "inverse-square") {
    d.gravity = OrbitalGravity::InverseSquare;
  } else if (std::sscanf(g.c_str(), "gemt1-%dx%d%c", &n, &m, &tail) == 2 && n == m && n >= 2 &&
             n <= 36) {
    d.gravity = OrbitalGravity::SphericalHarmonics;
    d.gravity_degree = n;
    d.gravity_field_file = r.string(e, "gravity_field_file", "environment.gravity_field_file");
  } else {
    r.fail(e.get("gravitation"), "environment.gravitation '" + g + "': expected inverse-square or gemt1-NxN (2 <= N <= 36)");
  }
  if (d.gravity == OrbitalGravity::InverseSquare && e.get("gravity_field_file"))
    r.fail(e.get("gravity_field_file"), "environment.gravity_field_file given for inverse-square gravitation");
  d.sun_gravity = r.boolean(e, "sun_gravity", "environment.sun_gravity");
  d.moon_gravity = r.boolean(e, "moon_gravity", "environment.moon_gravity");
  const std::string eph = r.string(e, "ephemeris", "environment.ephemeris");
  if (eph == "none") d.ephemeris = OrbitalEphemeris::None;
  else if (eph == "erfa") d.ephemeris = OrbitalEphemeris::Erfa;
  else r.fail(e.get("ephemeris"), "environment.ephemeris '" + eph + "': expected none or erfa");
  if ((d.sun_gravity || d.moon_gravity) && d.ephemeris == OrbitalEphemeris::None)
    r.fail(e.get("ephemeris"), "Sun or Moon gravitation needs environment.ephemeris = \"erfa\"");
  r.boolean(e, "sun_position_for_atmosphere", "environment.sun_position_for_atmosphere");  // documentation (MET)
  const std::string atm = r.string(e, "atmosphere", "environment.atmosphere");
  if (atm == "off") d.atmosphere = OrbitalAtmosphere::Off;
  else if (atm == "met2") d.atmosphere = OrbitalAtmosphere::Met2;
  else if (atm == "constant-density") {
    d.atmosphere = OrbitalAtmosphere::ConstantDensity;
    d.constant_density_kg_m3 = r.number(e, "constant_density_kg_m3", "environment.constant_density_kg_m3");
    if (!(d.constant_density_kg_m3 >= 0.0))
      r.fail(e.get("constant_density_kg_m3"), "environment.constant_density_kg_m3 must be >= 0");
  } else {
    r.fail(e.get("atmosphere"), "environment.atmosphere '" + atm + "': expected off, met2 or constant-density");
  }
  if (d.atmosphere != OrbitalAtmosphere::ConstantDensity && e.get("constant_density_kg_m3"))
    r.fail(e.get("constant_density_kg_m3"), "environment.constant_density_kg_m3 given without atmosphere = \"constant-density\"");
  d.f107_sfu = r.number(e, "f107_sfu", "environment.f107_sfu");
  d.f107_average_sfu = r.number(e, "f107_average_sfu", "environment.f107_average_sfu");
  d.geomagnetic_ap = r.number(e, "geomagnetic_ap", "environment.geomagnetic_ap");
  d.atmosphere_corotates = r.boolean(e, "atmosphere_corotates", "environment.atmosphere_corotates");
  d.drag = r.boolean(e, "drag", "environment.drag");
  if (d.drag && d.atmosphere == OrbitalAtmosphere::Off)
    r.fail(e.get("drag"), "environment.drag = true needs an atmosphere (met2 or constant-density)");
  d.gravity_gradient_torque = r.boolean(e, "gravity_gradient_torque", "environment.gravity_gradient_torque");
  if (d.atmosphere != OrbitalAtmosphere::Met2)
    for (const char* p : {"environment.f107_sfu", "environment.f107_average_sfu", "environment.geomagnetic_ap"})
      r.not_used(p, "an input of the MET thermosphere, which this case does not fly (atmosphere = \"met2\" only)");
  if (!d.drag) r.not_used("environment.constant_density_kg_m3", "this case has no drag (environment.drag = false)");
}

void read_orbital_vehicle(const ScenarioReader& r, const toml::table& root, OrbitalDefinition& d, Scenario& s) {
  const toml::table& v = r.table(root, "vehicle", "vehicle");
  r.only_keys(v, {"name", "inertia", "drag_cd", "drag_area_m2", "inertia_overrides"}, "vehicle");
  d.vehicle_name = r.string(v, "name", "vehicle.name");
  d.inertia_model = r.string(v, "inertia", "vehicle.inertia");
  if (d.drag) {
    d.drag_cd = r.number(v, "drag_cd", "vehicle.drag_cd");
    d.drag_area_m2 = r.number(v, "drag_area_m2", "vehicle.drag_area_m2");
    if (!(d.drag_cd > 0.0) || !(d.drag_area_m2 > 0.0)) r.fail(&v, "vehicle.drag_cd and drag_area_m2 must be positive");
  } else if (v.get("drag_cd") || v.get("drag_area_m2")) {
    r.fail(v.get("drag_cd") ? v.get("drag_cd") : v.get("drag_area_m2"), "vehicle.drag_cd/drag_area_m2 given with drag = false");
  }
  read_model_overrides(r, v, "inertia_overrides", "vehicle", s.overrides.inertia);
}

void read_orbital_initial(const ScenarioReader& r, const toml::table& root, OrbitalDefinition& d) {
  const toml::table& i = r.table(root, "initial", "initial");
  r.only_keys(i, {"orbit", "position_eci_m", "velocity_eci_m_s", "euler_wrt_lvlh_deg", "euler_sequence", "body_rate_mode",
                  "body_rate_wrt_lvlh_deg_s", "body_rate_wrt_inertial_in_lvlh_deg_s"},
              "initial");
  const std::string orbit = r.string(i, "orbit", "initial.orbit");
  if (orbit != "circular" && orbit != "elliptic") r.fail(i.get("orbit"), "initial.orbit: expected circular or elliptic");
  d.r_EB_I_m = r.vector3(i, "position_eci_m", "initial.position_eci_m");
  d.v_EB_I_m_s = r.vector3(i, "velocity_eci_m_s", "initial.velocity_eci_m_s");
  if (!(d.r_EB_I_m.norm() > d.equatorial_radius_m))
    r.fail(i.get("position_eci_m"), "initial.position_eci_m lies inside the Earth");
  const Vector3 e = r.vector3(i, "euler_wrt_lvlh_deg", "initial.euler_wrt_lvlh_deg") * kDegToRad;
  d.attitude_BL = {e.x(), e.y(), e.z()};
  try {
    d.attitude_sequence = euler_sequence_from_name(r.string(i, "euler_sequence", "initial.euler_sequence"));
  } catch (const std::invalid_argument& ex) {
    r.fail(i.get("euler_sequence"), std::string("initial.") + ex.what());
  }
  const std::string mode = r.string(i, "body_rate_mode", "initial.body_rate_mode");
  const Vector3 w_LB = r.vector3(i, "body_rate_wrt_lvlh_deg_s", "initial.body_rate_wrt_lvlh_deg_s") * kDegToRad;
  const Vector3 w_IL = r.vector3(i, "body_rate_wrt_inertial_in_lvlh_deg_s", "initial.body_rate_wrt_inertial_in_lvlh_deg_s") *
                       kDegToRad;
  if (mode == "lvlh-held") {
    // The inertial part is computed from the state; the xlsx figure stays information.
    d.rate_mode = OrbitalRateMode::LvlhHeld;
    d.w_LB_B_rad_s = w_LB;
    r.not_used("initial.body_rate_wrt_inertial_in_lvlh_deg_s",
               "information with body_rate_mode = \"lvlh-held\" (the rate follows from the orbit)");
  } else if (mode == "inertial") {
    d.rate_mode = OrbitalRateMode::Inertial;
    if (w_LB.norm() != 0.0)
      r.fail(i.get("body_rate_wrt_lvlh_deg_s"), "initial.body_rate_wrt_lvlh_deg_s must be zero with body_rate_mode = \"inertial\"");
    d.w_IB_L_rad_s = w_IL;
    r.not_used("initial.body_rate_wrt_lvlh_deg_s", "0 with body_rate_mode = \"inertial\"");
  } else {
    r.fail(i.get("body_rate_mode"), "initial.body_rate_mode '" + mode + "': expected lvlh-held or inertial");
  }
}

void read_events(const ScenarioReader& r, const toml::table& root, double duration_s, OrbitalDefinition& d) {
  const toml::node* ev = root.get("events");
  if (!ev) return;
  const toml::array* a = ev->as_array();
  if (!a) r.fail(ev, "'events' must be an array of tables ([[events]])");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& n = *a->get(i);
    const toml::table* t = n.as_table();
    if (!t) r.fail(&n, "each [[events]] entry must be a table");
    const std::string ev = "events[" + std::to_string(i) + "]";
    r.only_keys(*t, {"kind", "start_s", "duration_s", "vector_body_N", "vector_body_N_m"}, ev);
    BodyPulse p;
    const std::string kind = r.string(*t, "kind", ev + ".kind");
    if (kind == "force") {
      p.kind = BodyPulse::Kind::Force;
      p.vector_B = r.vector3(*t, "vector_body_N", ev + ".vector_body_N");
      if (t->get("vector_body_N_m")) r.fail(t->get("vector_body_N_m"), "a force event takes vector_body_N, not vector_body_N_m");
    } else if (kind == "torque") {
      p.kind = BodyPulse::Kind::Torque;
      p.vector_B = r.vector3(*t, "vector_body_N_m", ev + ".vector_body_N_m");
      if (t->get("vector_body_N")) r.fail(t->get("vector_body_N"), "a torque event takes vector_body_N_m, not vector_body_N");
    } else {
      r.fail(t->get("kind"), ev + ".kind '" + kind + "': expected force or torque");
    }
    p.start_s = r.number(*t, "start_s", ev + ".start_s");
    const double dur = r.number(*t, "duration_s", ev + ".duration_s");
    if (!(p.start_s >= 0.0) || !(dur > 0.0) || p.start_s + dur > duration_s)
      r.fail(t, "events: need 0 <= start_s, duration_s > 0 and the pulse inside the run");
    p.end_s = p.start_s + dur;
    d.pulses.push_back(p);
  }
}

}  // namespace

void read_orbital_case(const ScenarioReader& r, const toml::table& root, Scenario& s) {
  r.only_keys(root, {"id", "title", "verifies", "category", "runnable", "not_runnable_reason", "nesc_folder", "jeod_run",
                     "duration_s", "record_interval_s", "sources", "log_constants", "integration_step_s",
                     "output_euler_sequence", "orbit", "environment", "vehicle", "initial", "events"},
              "");
  auto d = std::make_shared<OrbitalDefinition>();
  read_orbit(r, root, *d);
  read_orbital_environment(r, root, *d);
  read_orbital_vehicle(r, root, *d, s);
  read_orbital_initial(r, root, *d);
  read_events(r, root, s.duration_s, *d);
  d->integration_step_s = r.number(root, "integration_step_s", "integration_step_s");
  if (!(d->integration_step_s > 0.0)) r.fail(root.get("integration_step_s"), "integration_step_s must be positive");
  r.not_used("integration_step_s", "the step is a grid axis (grid.step_s)");
  s.default_step_s = d->integration_step_s;
  if (root.get("output_euler_sequence")) {
    try {
      d->output_euler_sequence = euler_sequence_from_name(r.string(root, "output_euler_sequence", "output_euler_sequence"));
    } catch (const std::invalid_argument& ex) {
      r.fail(root.get("output_euler_sequence"), ex.what());
    }
  }
  if (const toml::node* lc = root.get("log_constants")) {
    const toml::array* a = lc->as_array();
    if (!a) r.fail(lc, "log_constants must be an array of names");
    for (const toml::node& n : *a) {
      if (!n.is_string()) r.fail(&n, "log_constants entries must be strings");
      const std::string name = n.as_string()->get();
      if (!PlanetaryConstants::known(name)) r.fail(&n, "log_constants: unknown constant '" + name + "'");
      d->log_constants.push_back(name);
    }
  }
  // Constants the case reads but whose model it does not fly (unless it records them).
  const auto logged = [&](const char* name) {
    return std::find(d->log_constants.begin(), d->log_constants.end(), name) != d->log_constants.end();
  };
  if (!(d->drag && d->atmosphere_corotates) && !logged("earth_rotation_rate_rad_s"))
    r.not_used("orbit.earth_rotation_rate_rad_s",
               "the Earth turns by IAU-76/80 GAST; the rate enters only the drag of a co-rotating atmosphere, "
               "which this case does not have");
  if (!d->sun_gravity && !logged("sun_gm_m3_s2"))
    r.not_used("orbit.sun_gm_m3_s2", "this case has no Sun gravitation (environment.sun_gravity = false)");
  if (!d->moon_gravity && !logged("moon_gm_m3_s2"))
    r.not_used("orbit.moon_gm_m3_s2", "this case has no Moon gravitation (environment.moon_gravity = false)");
  s.kind = Orbital{std::move(d)};
}

}  // namespace sixdof::reference
