#include "sweeps/grid_axes.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "core/integrators/steppers.hpp"
#include "core/scenario/choice_names.hpp"
#include "io/csv.hpp"
#include "sweeps/variant_options.hpp"
#include "sweeps/variant_spec.hpp"

namespace sixdof::sweeps {
namespace {

double parse_number(const std::string& text, const char* what) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v))
    throw std::invalid_argument(std::string(what) + " '" + text + "' is not a finite number");
  return v;
}

// integrator
std::string integrators_accepted() {
  std::string out = integrator_names();  // then one line each, from the integrator table
  for (const IntegratorInfo& i : kIntegrators)
    out += std::string("\n  ") + i.name + ": " + i.words + " (order " + std::to_string(i.order) + ")";
  return out;
}
void integrator_check(const std::string& v) { integrator_from_name(v); }
void integrator_apply(const std::string& v, Scenario&, RunSettings& s) { s.integrator = integrator_from_name(v); }

// step_s: 0 is the case's own step (Scenario::default_step_s).
std::string step_accepted() { return "a step in seconds > 0, or 0 for the case's own (5 ms atmospheric, 1 s orbital)"; }
double step_value(const std::string& v) {
  const double h = parse_number(v, "step");
  if (!(h >= 0.0)) throw std::invalid_argument("step '" + v + "': must be positive (or 0 for the case's own step)");
  return h;
}
void step_check(const std::string& v) { step_value(v); }
void step_apply(const std::string& v, Scenario&, RunSettings& s) {
  s.step_s = step_value(v);
  s.step_from_scenario = s.step_s == 0.0;
}

// atmosphere
std::string atmosphere_accepted() {
  return "equations | table-<step>m | table-1000m-500m | table:<metres,...>, suffix +english-sea-level, then "
         "+vacuum-above-86km or +isothermal-above-86km";
}
void atmosphere_check(const std::string& v) { parse_atmosphere_form(v); }
void atmosphere_apply(const std::string& v, Scenario&, RunSettings& s) { s.atmosphere = parse_atmosphere_form(v); }
std::vector<RunAxis> atmosphere_departs(const std::string& v) {
  const Atmosphere a = parse_atmosphere_form(v);
  std::vector<RunAxis> out;
  if (a.form() != Atmosphere::Form::Equations || a.sea_level() != SeaLevelSet::Standard) out.push_back(RunAxis::Atmosphere);
  if (a.above_86km() != Above86km::Standard) out.push_back(RunAxis::UpperAtmosphere);
  return out;
}

// gravity_direction
void gravity_check(const std::string& v) { parse_gravity_direction(v); }
void gravity_apply(const std::string& v, Scenario&, RunSettings& s) { s.gravity_direction = parse_gravity_direction(v); }

// constants
std::string constants_accepted() { return "si | spreadsheet"; }
ConstantsSet constants_value(const std::string& v) {
  try {
    return parse_constants_set(v);
  } catch (const SpecError& e) {
    throw std::invalid_argument(e.what());
  }
}
void constants_check(const std::string& v) { constants_value(v); }
void constants_apply(const std::string& v, Scenario& sc, RunSettings&) { apply_constants_set(sc, constants_value(v)); }

// recording_lag_frames
std::string lag_accepted() { return "a whole number of integration frames, 0..1000000"; }
int lag_value(const std::string& v) {
  const double lag = parse_number(v, "recording lag");
  // Checked before the conversion: a double outside int's range does not convert.
  if (!(lag >= 0.0 && lag <= 1e6 && lag == std::floor(lag)))
    throw std::invalid_argument("recording lag '" + v + "': expected " + lag_accepted());
  return static_cast<int>(lag);
}
void lag_check(const std::string& v) { lag_value(v); }
void lag_apply(const std::string& v, Scenario&, RunSettings& s) { s.recording_lag_steps = lag_value(v); }

// upper_atmosphere: what sits above 86 km, on top of the atmosphere form
// (applied after it, so after any suffix of the form: validate() refuses a
// grid that gives both).
constexpr Above86km kAbove86kmChoices[] = {Above86km::Standard, Above86km::Vacuum, Above86km::Isothermal};
const char* above_86km_name(Above86km a) {
  switch (a) {
    case Above86km::Standard: return "standard";
    case Above86km::Vacuum: return "vacuum";
    case Above86km::Isothermal: return "isothermal";
  }
  return "?";
}
std::string upper_accepted() { return choice_names(kAbove86kmChoices, above_86km_name); }
Above86km upper_value(const std::string& v) {
  for (Above86km a : kAbove86kmChoices)
    if (v == above_86km_name(a)) return a;
  throw std::invalid_argument("upper atmosphere '" + v + "': expected " + upper_accepted());
}
void upper_check(const std::string& v) { upper_value(v); }
void upper_apply(const std::string& v, Scenario&, RunSettings& s) {
  if (const Above86km a = upper_value(v); a != Above86km::Standard) s.atmosphere = s.atmosphere.with_above_86km(a);
}

// trim_definition
std::string trim_accepted() { return trim_definition_names(); }
void trim_check(const std::string& v) { trim_definition_from_name(v); }
void trim_apply(const std::string& v, Scenario&, RunSettings& s) { s.trim_definition = trim_definition_from_name(v); }

// control_law
std::string control_accepted() { return "step | continuous | <frame s>"; }
void control_check(const std::string& v) {
  RunSettings scratch;
  apply_control_law_timing(v, scratch);
}
void control_apply(const std::string& v, Scenario&, RunSettings& s) { apply_control_law_timing(v, s); }

// inertia_rate_term
std::string inertia_accepted() { return inertia_rate_term_names(); }
void inertia_check(const std::string& v) { inertia_rate_term_from_name(v); }
void inertia_apply(const std::string& v, Scenario&, RunSettings& s) { s.rocket.inertia_rate = inertia_rate_term_from_name(v); }

}  // namespace

// The defaults are RunSettings' own (tests/sweeps/test_grid_axes.cpp checks
// that a default grid point applies to a default RunSettings unchanged).
const std::array<GridAxis, kGridAxisCount> kGridAxes{{
    {GridAxisId::Integrator, "integrator", "integrator", "integrator", "--integrators", "--integrator", GridColumn::Text, "", "rk4",
     integrators_accepted, integrator_check, integrator_apply, RunAxis::Integrator, nullptr},
    {GridAxisId::Step, "step_s", "step [s]", "integration step [s] (initial step of dp54 and rkf78)", "--steps", "--step", GridColumn::Float64, "s", "0", step_accepted, step_check,
     step_apply, RunAxis::Integrator, nullptr},
    {GridAxisId::Atmosphere, "atmosphere", "atmosphere", "US 1976 atmosphere form", "--atmospheres", "--atmosphere", GridColumn::Text, "", "equations",
     atmosphere_accepted, atmosphere_check, atmosphere_apply, RunAxis::Atmosphere, atmosphere_departs},
    {GridAxisId::GravityDirection, "gravity_direction", "gravity", "direction of the J2 gravity", "--gravity-directions", "--gravity-direction",
     GridColumn::Text, "", "full", gravity_direction_names, gravity_check, gravity_apply, RunAxis::GravityDirection, nullptr},
    // A constants set rescales the scenario's Earth: only batches offer it.
    {GridAxisId::Constants, "constants", "constants", "Earth constants set", "--constants", nullptr, GridColumn::Text, "", "si",
     constants_accepted, constants_check, constants_apply, RunAxis::Constants, nullptr},
    {GridAxisId::RecordingLag, "recording_lag_frames", "recording lag [frames]", "recording lag in integration frames", "--lags", "--recording-lag-frames",
     GridColumn::Int32, "", "0", lag_accepted, lag_check, lag_apply, RunAxis::RecordingLag, nullptr},
    {GridAxisId::UpperAtmosphere, "upper_atmosphere", "above 86 km", "the air above 86 km (case 17)", "--upper-atmospheres", "--upper-atmosphere",
     GridColumn::Text, "", "standard", upper_accepted, upper_check, upper_apply, RunAxis::UpperAtmosphere, nullptr},
    {GridAxisId::TrimDefinition, "trim_definition", "trim", "aircraft trim definition", "--trim-definitions", "--trim-definition",
     GridColumn::Text, "", "hold-local-level", trim_accepted, trim_check, trim_apply, RunAxis::TrimDefinition, nullptr},
    {GridAxisId::ControlLaw, "control_law", "control law", "aircraft control-law timing: sampled every step, continuous, or every <frame> s", "--control-laws", "--control-law", GridColumn::Text,
     "", "step", control_accepted, control_check, control_apply, RunAxis::ControlLaw, nullptr},
    {GridAxisId::InertiaRateTerm, "inertia_rate_term", "inertia rate", "case 17: the k J-dot omega term of Euler's equation with varying inertia", "--inertia-rate-terms", "--inertia-rate-term",
     GridColumn::Text, "", "omitted", inertia_accepted, inertia_check, inertia_apply, RunAxis::InertiaRateTerm, nullptr},
}};

RunSettings run_settings(const GridPoint& point, bool stop_outside_tables) {
  RunSettings s;
  Scenario unused;  // only the constants set, which has no run option, changes the scenario
  for (const GridAxis& axis : kGridAxes) {
    if (!axis.run_option) continue;
    axis.check(point[axis.id]);
    axis.apply(point[axis.id], unused, s);
  }
  s.stop_outside_tables = stop_outside_tables;
  return s;
}

const GridAxis& grid_axis(GridAxisId id) { return kGridAxes[static_cast<std::size_t>(id)]; }

GridPoint::GridPoint() {
  static const std::shared_ptr<Values> defaults = [] {
    auto v = std::make_shared<Values>();
    for (const GridAxis& a : kGridAxes) (*v)[static_cast<std::size_t>(a.id)] = a.default_value;
    return v;
  }();
  values_ = defaults;
}

GridPoint::Values& GridPoint::own() {
  if (values_.use_count() > 1) values_ = std::make_shared<Values>(*values_);
  return *values_;
}

std::vector<RunAxis> departs_on(const GridAxis& axis, const std::string& value) {
  if (axis.departs_on) return axis.departs_on(value);
  if (value == axis.default_value) return {};
  return {axis.moves};
}

std::string unhonoured(const Scenario& s, const GridAxis& axis, const std::string& value) {
  for (RunAxis r : departs_on(axis, value))
    if (!honours(s.kind, r))
      return "the " + std::string(kind_name(s.kind)) + " flight of case " + s.id + " does not use its " +
             std::string(run_axis_name(r)) + " (no value but the default applies to it)";
  return "";
}

void apply_grid_point(const GridPoint& point, Scenario& scenario, RunSettings& settings) {
  for (const GridAxis& a : kGridAxes) {
    a.check(point[a.id]);
    a.apply(point[a.id], scenario, settings);
  }
}

std::string grid_point_text(const GridPoint& point, std::string_view separator) {
  std::string out;
  for (std::size_t k = 0; k < kGridAxisCount; ++k) {
    if (k) out += separator;
    out += point[k];
  }
  return out;
}

std::string grid_number_text(double value) { return io::shortest_number(value); }

double grid_number(const std::string& text) {
  // from_chars, not stod: stod throws out_of_range for a subnormal.
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
    throw std::invalid_argument("'" + text + "' is not a number");
  return v;
}

std::string canonical_value(const GridAxis& axis, const std::string& value) {
  axis.check(value);
  return axis.column == GridColumn::Text ? value : grid_number_text(grid_number(value));
}

}  // namespace sixdof::sweeps
