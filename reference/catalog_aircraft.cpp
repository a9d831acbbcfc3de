// Scenario reader for the aircraft cases (F-16, atmos-11 .. atmos-16):
// [vehicle] with the five S-119 models, [trim], [autopilot], [[events]]
// (docs/scenario-format.md §3). Strict: unknown keys, unknown event kinds and
// trim settings sixdof does not implement are errors naming file and line.
#include <memory>
#include <string>

#include "core/math/units.hpp"
#include "core/scenario/aircraft_definition.hpp"
#include "reference/scenario_reader.hpp"

namespace sixdof::reference {
namespace {

using units::kDegToRad;
using units::kFtToM;
using units::kKnotToMPerS;

ControlLaw control_law(const ScenarioReader& r, const toml::table& t, const std::string& path) {
  const std::string v = r.string(t, "control_law", path + ".control_law");
  if (v == "control") return ControlLaw::Control;
  if (v == "gnc") return ControlLaw::Gnc;
  r.fail(t.get("control_law"), path + ".control_law '" + v + "': expected control or gnc");
}

void require_zero(const ScenarioReader& r, const toml::table& t, const char* key, const std::string& path,
                  const char* why) {
  if (r.number(t, key, path) != 0.0) r.fail(t.get(key), "'" + path + "' must be 0: " + why);
}

void read_trim(const ScenarioReader& r, const toml::table& root, const Scenario& s, AircraftDefinition& a) {
  const toml::table& t = r.table(root, "trim", "trim");
  r.only_keys(t, {"condition", "stability_augmentation_on", "autopilot_on", "free_variables",
                  "initial_guess_throttle_frac", "initial_guess_long_stick_frac", "initial_guess_alpha_deg",
                  "true_airspeed_ft_s", "altitude_msl_ft", "heading_deg", "flight_path_angle_deg", "roll_deg",
                  "sideslip_deg", "body_rate_wrt_local_ned_deg_s"},
              "trim");
  const std::string cond = r.string(t, "condition", "trim.condition");
  if (cond != "wings-level-unaccelerated-level-flight")
    r.fail(t.get("condition"), "trim.condition '" + cond + "': expected wings-level-unaccelerated-level-flight");
  if (r.boolean(t, "stability_augmentation_on", "trim.stability_augmentation_on") ||
      r.boolean(t, "autopilot_on", "trim.autopilot_on"))
    r.fail(&t, "[trim]: sixdof trims with SAS and autopilot off (README-F16); both must be false");
  const toml::node* fv = t.get("free_variables");
  const toml::array* fva = fv ? fv->as_array() : nullptr;
  const char* expected[] = {"trimmedPilotControl_throttle", "trimmedPilotControl_long", "pitch_deg"};
  bool ok = fva && fva->size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    const toml::node& e = *fva->get(i);
    ok = e.is_string() && e.as_string()->get() == expected[i];
  }
  if (!ok)
    r.fail(fv ? fv : &t,
           "trim.free_variables must be [\"trimmedPilotControl_throttle\", \"trimmedPilotControl_long\", \"pitch_deg\"]");
  TrimCondition& tc = a.trim;
  tc.initial_guess_throttle_frac = r.number(t, "initial_guess_throttle_frac", "trim.initial_guess_throttle_frac");
  tc.initial_guess_long_stick_frac = r.number(t, "initial_guess_long_stick_frac", "trim.initial_guess_long_stick_frac");
  tc.initial_guess_alpha_rad = r.number(t, "initial_guess_alpha_deg", "trim.initial_guess_alpha_deg") * kDegToRad;
  for (const char* guess : {"trim.initial_guess_throttle_frac", "trim.initial_guess_long_stick_frac", "trim.initial_guess_alpha_deg"})
    r.not_used(guess, "where the trim iteration starts; the converged trim does not depend on it");
  tc.true_airspeed_m_s = r.number(t, "true_airspeed_ft_s", "trim.true_airspeed_ft_s") * kFtToM;
  if (!(tc.true_airspeed_m_s > 0.0)) r.fail(t.get("true_airspeed_ft_s"), "trim.true_airspeed_ft_s must be positive");
  tc.position = s.initial.position;
  tc.position.h_m = r.number(t, "altitude_msl_ft", "trim.altitude_msl_ft") * kFtToM;
  tc.heading_rad = r.number(t, "heading_deg", "trim.heading_deg") * kDegToRad;
  tc.roll_rad = r.number(t, "roll_deg", "trim.roll_deg") * kDegToRad;
  require_zero(r, t, "flight_path_angle_deg", "trim.flight_path_angle_deg", "sixdof trims level flight");
  require_zero(r, t, "sideslip_deg", "trim.sideslip_deg", "sixdof trims without sideslip");
  if (r.vector3(t, "body_rate_wrt_local_ned_deg_s", "trim.body_rate_wrt_local_ned_deg_s") != Vector3::Zero())
    r.fail(t.get("body_rate_wrt_local_ned_deg_s"),
           "trim.body_rate_wrt_local_ned_deg_s must be [0, 0, 0]; the body-rate definition of the trim is the run "
           "setting --trim-definition");
  r.not_used("trim.flight_path_angle_deg", "sixdof trims level flight (0 only)");
  r.not_used("trim.sideslip_deg", "sixdof trims without sideslip (0 only)");
  r.not_used("trim.body_rate_wrt_local_ned_deg_s", "the trim's body rate is the trim definition (grid.trim_definition)");
  // The aircraft starts from its trim: the trim point is the initial condition.
  const char* from_trim = "the F-16 starts from its trim; disperse the trim point (trim.true_airspeed_ft_s, "
                          "trim.altitude_msl_ft, trim.heading_deg, initial.latitude_deg, initial.longitude_deg)";
  for (const char* p : {"initial.altitude_msl_ft", "initial.velocity_ned_ft_s", "initial.euler_deg", "initial.body_rate_deg_s"})
    r.not_used(p, from_trim);
}

void read_autopilot(const ScenarioReader& r, const toml::table& root, AircraftDefinition& a) {
  const toml::table& t = r.table(root, "autopilot", "autopilot");
  r.only_keys(t, {"control_law", "stability_augmentation_on", "autopilot_on", "engage_time_s",
                  "altitude_msl_command_ft", "equivalent_airspeed_command_from_trim", "true_base_course_command_deg",
                  "lateral_deviation_error_ft", "select_circumnavigator", "design_references_from_trim"},
              "autopilot");
  if (control_law(r, t, "autopilot") != a.control_law)
    r.fail(t.get("control_law"), "autopilot.control_law differs from vehicle.control_law");
  AutopilotSettings& ap = a.autopilot;
  ap.stability_augmentation_on = r.boolean(t, "stability_augmentation_on", "autopilot.stability_augmentation_on");
  ap.autopilot_on = r.boolean(t, "autopilot_on", "autopilot.autopilot_on");
  if (t.get("design_references_from_trim"))
    ap.design_references_from_trim =
        r.boolean(t, "design_references_from_trim", "autopilot.design_references_from_trim");
  // With the autopilot off the control laws use their design references, not
  // the commands (F16_control keasCmdSw/thetaCmdSw): the commands then default
  // to the trim condition and need not be given.
  ap.altitude_command_m = a.trim.position.h_m;
  ap.true_base_course_rad = a.trim.heading_rad;
  if (t.get("engage_time_s")) {
    require_zero(r, t, "engage_time_s", "autopilot.engage_time_s",
                 "the autopilot engages at t0; a later engagement is an [[events]] autopilot_engage");
    r.not_used("autopilot.engage_time_s", "the autopilot engages at t0 (0 only)");
  }
  if (ap.autopilot_on || t.get("altitude_msl_command_ft")) {
    ap.altitude_command_m = r.number(t, "altitude_msl_command_ft", "autopilot.altitude_msl_command_ft") * kFtToM;
    ap.eas_command_from_trim =
        r.boolean(t, "equivalent_airspeed_command_from_trim", "autopilot.equivalent_airspeed_command_from_trim");
    if (!ap.eas_command_from_trim)
      r.fail(t.get("equivalent_airspeed_command_from_trim"),
             "autopilot.equivalent_airspeed_command_from_trim = false needs a command value, which the format does not have");
  }
  if (a.control_law == ControlLaw::Control && ap.autopilot_on) {
    ap.true_base_course_rad =
        r.number(t, "true_base_course_command_deg", "autopilot.true_base_course_command_deg") * kDegToRad;
    ap.lateral_deviation_m = r.number(t, "lateral_deviation_error_ft", "autopilot.lateral_deviation_error_ft") * kFtToM;
  }
  if (a.control_law == ControlLaw::Gnc) {
    const toml::node* n = t.get("select_circumnavigator");
    if (!n || !n->is_integer() || (n->as_integer()->get() != 0 && n->as_integer()->get() != 1))
      r.fail(n ? n : &t, "autopilot.select_circumnavigator must be the integer 1 (North Pole) or 0 (equator/date line)");
    ap.select_circumnavigator = static_cast<int>(n->as_integer()->get());
  } else if (t.get("select_circumnavigator")) {
    r.fail(t.get("select_circumnavigator"), "autopilot.select_circumnavigator is an F16_gnc input (control_law = \"gnc\")");
  }
}

void read_events(const ScenarioReader& r, const toml::table& root, AircraftDefinition& a) {
  const toml::node* n = root.get("events");
  if (!n) return;
  const toml::array* arr = n->as_array();
  if (!arr || !arr->is_array_of_tables()) r.fail(n, "'events' must be an array of tables ([[events]])");
  using K = AircraftEvent::Kind;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::table& e = *arr->get(i)->as_table();
    const std::string p = "events[" + std::to_string(i) + "]";
    AircraftEvent ev;
    ev.time_s = r.number(e, "time_s", p + ".time_s");
    if (!(ev.time_s >= 0.0)) r.fail(e.get("time_s"), p + ".time_s must be >= 0");
    const std::string what = r.string(e, "what", p + ".what");
    auto sign = [&](const char* positive, const char* negative) {
      const std::string f = r.string(e, "first", p + ".first");
      if (f == positive) return 1.0;
      if (f == negative) return -1.0;
      r.fail(e.get("first"), p + ".first '" + f + "': expected " + positive + " or " + negative);
    };
    auto doublet = [&](K kind, const char* positive, const char* negative) {
      r.only_keys(e, {"time_s", "what", "amplitude_frac", "half_period_s", "first"}, p);
      ev.kind = kind;
      ev.value_1 = sign(positive, negative) * r.number(e, "amplitude_frac", p + ".amplitude_frac");
      ev.value_2 = r.number(e, "half_period_s", p + ".half_period_s");
      if (!(ev.value_2 > 0.0)) r.fail(e.get("half_period_s"), p + ".half_period_s must be positive");
    };
    if (what == "altitude_msl_command_step") {
      r.only_keys(e, {"time_s", "what", "delta_ft"}, p);
      ev.kind = K::AltitudeCommandStep;
      ev.value_1 = r.number(e, "delta_ft", p + ".delta_ft") * kFtToM;
    } else if (what == "equivalent_airspeed_command_step") {
      r.only_keys(e, {"time_s", "what", "delta_kt"}, p);
      ev.kind = K::EasCommandStep;
      ev.value_1 = r.number(e, "delta_kt", p + ".delta_kt") * kKnotToMPerS;
    } else if (what == "true_base_course_command_step") {
      r.only_keys(e, {"time_s", "what", "delta_deg"}, p);
      ev.kind = K::CourseCommandStep;
      ev.value_1 = r.number(e, "delta_deg", p + ".delta_deg") * kDegToRad;
    } else if (what == "lateral_course_offset") {
      r.only_keys(e, {"time_s", "what", "offset_right_ft"}, p);
      ev.kind = K::LateralCourseOffset;
      ev.value_1 = r.number(e, "offset_right_ft", p + ".offset_right_ft") * kFtToM;
    } else if (what == "pilot_throttle_pulse") {
      r.only_keys(e, {"time_s", "what", "delta_frac", "duration_s"}, p);
      ev.kind = K::ThrottlePulse;
      ev.value_1 = r.number(e, "delta_frac", p + ".delta_frac");
      ev.value_2 = r.number(e, "duration_s", p + ".duration_s");
      if (!(ev.value_2 > 0.0)) r.fail(e.get("duration_s"), p + ".duration_s must be positive");
    } else if (what == "pilot_long_stick_doublet") {
      doublet(K::LongStickDoublet, "aft", "forward");
    } else if (what == "pilot_pedal_doublet") {
      doublet(K::PedalDoublet, "right", "left");
    } else if (what == "pilot_lat_stick_doublet") {
      doublet(K::LatStickDoublet, "right", "left");
    } else if (what == "autopilot_engage") {
      r.only_keys(e, {"time_s", "what", "mode"}, p);
      if (a.control_law != ControlLaw::Gnc)
        r.fail(e.get("what"), p + ": autopilot_engage with a circumnavigation mode needs control_law = \"gnc\"");
      const std::string mode = r.string(e, "mode", p + ".mode");
      ev.kind = K::AutopilotEngage;
      if (mode == "circumnavigate-north-pole") ev.value_1 = 1.0;
      else if (mode == "circumnavigate-equator-date-line") ev.value_1 = 0.0;
      else r.fail(e.get("mode"), p + ".mode '" + mode + "': expected circumnavigate-north-pole or circumnavigate-equator-date-line");
      if (static_cast<int>(ev.value_1) != a.autopilot.select_circumnavigator)
        r.fail(e.get("mode"), p + ".mode contradicts autopilot.select_circumnavigator");
    } else {
      r.fail(e.get("what"), p + ".what '" + what + "': unknown event kind (docs/scenario-format.md §3.4)");
    }
    a.events.push_back(ev);
  }
}

}  // namespace

void read_aircraft_case(const ScenarioReader& r, const toml::table& root, Scenario& s) {
  r.only_keys(root, {"id", "title", "verifies", "category", "runnable", "not_runnable_reason", "nesc_folder",
                     "duration_s", "record_interval_s", "sources", "environment", "vehicle", "initial", "trim",
                     "autopilot", "events"},
              "");
  read_environment(r, root, s);
  read_initial(r, root, s);
  auto a = std::make_shared<AircraftDefinition>();
  const toml::table& veh = r.table(root, "vehicle", "vehicle");
  r.only_keys(veh, {"aero", "inertia", "propulsion", "control", "gnc", "control_law", "cg_percent_mac",
                    "moment_reference_percent_mac"},
              "vehicle");
  a->aero_model = r.string(veh, "aero", "vehicle.aero");
  a->inertia_model = r.string(veh, "inertia", "vehicle.inertia");
  a->propulsion_model = r.string(veh, "propulsion", "vehicle.propulsion");
  a->control_law = control_law(r, veh, "vehicle");
  if (a->control_law == ControlLaw::Control || veh.get("control"))
    a->control_model = r.string(veh, "control", "vehicle.control");
  if (a->control_law == ControlLaw::Gnc || veh.get("gnc")) a->gnc_model = r.string(veh, "gnc", "vehicle.gnc");
  a->cg_percent_mac = r.number(veh, "cg_percent_mac", "vehicle.cg_percent_mac");
  // The MRC position is built into the inertia model's bodyPositionOfCmWrtMrc
  // (F16_inertia: DXCG = 0.01 cbar (35 - CG)); the key documents it and is
  // checked to be the F-16's 35 % MAC so that a different value is not silently ignored.
  if (r.number(veh, "moment_reference_percent_mac", "vehicle.moment_reference_percent_mac") != 35.0)
    r.fail(veh.get("moment_reference_percent_mac"),
           "vehicle.moment_reference_percent_mac: the F-16 inertia model fixes the moment reference centre at 35 % MAC");
  r.not_used("vehicle.moment_reference_percent_mac", "the F-16 inertia model fixes the moment reference centre at 35 % MAC");
  s.aero_model = a->aero_model;
  s.inertia_model = a->inertia_model;
  read_trim(r, root, s, *a);
  read_autopilot(r, root, *a);
  read_events(r, root, *a);
  s.kind = Aircraft{std::move(a)};
}

}  // namespace sixdof::reference
