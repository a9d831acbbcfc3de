#include "sweeps/variant_options.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/scenario/choice_names.hpp"

namespace sixdof::sweeps {

Atmosphere parse_atmosphere_form(const std::string& text) {
  // A suffix chooses what sits above 86 km (case 17, docs/case17.md).
  for (const auto& [suffix, above] : {std::pair<const char*, Above86km>{"+vacuum-above-86km", Above86km::Vacuum},
                                      {"+isothermal-above-86km", Above86km::Isothermal}}) {
    const std::string sfx = suffix;
    if (text.size() > sfx.size() && text.compare(text.size() - sfx.size(), sfx.size(), sfx) == 0)
      return parse_atmosphere_form(text.substr(0, text.size() - sfx.size())).with_above_86km(above);
  }
  // The rounded English sea-level constants (us1976::english_sea_level_constants;
  // SIM 05's atmosphere in the F-16 cases, docs/results.md).
  const std::string english = "+english-sea-level";
  if (text.size() > english.size() && text.compare(text.size() - english.size(), english.size(), english) == 0)
    return parse_atmosphere_form(text.substr(0, text.size() - english.size())).with_sea_level(SeaLevelSet::EnglishHandbook);
  if (text == "equations") return Atmosphere::equations();
  if (text == "table-1000m-500m") {
    // sixdof's definition (docs/batch.md): 1000 m to the tropopause, 500 m above.
    std::vector<double> z;
    for (double h = 0.0; h < 11000.0; h += 1000.0) z.push_back(h);
    for (double h = 11000.0; h < us1976::kLowerTopAltitude_m; h += 500.0) z.push_back(h);
    z.push_back(us1976::kLowerTopAltitude_m);
    return Atmosphere::table(std::move(z));
  }
  if (text.rfind("table:", 0) == 0) {
    std::vector<double> z;
    std::string rest = text.substr(6);
    std::size_t pos = 0;
    while (pos <= rest.size()) {
      const std::size_t comma = std::min(rest.find(',', pos), rest.size());
      const std::string item = rest.substr(pos, comma - pos);
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
      if (item.empty() || ec != std::errc() || ptr != item.data() + item.size())
        throw std::invalid_argument("atmosphere form '" + text + "': breakpoint '" + item + "' is not a number of metres");
      z.push_back(v);
      pos = comma + 1;
    }
    return Atmosphere::table(std::move(z));
  }
  const std::string prefix = "table-";
  if (text.rfind(prefix, 0) == 0 && text.size() > prefix.size() + 1 && text.back() == 'm') {
    const std::string num = text.substr(prefix.size(), text.size() - prefix.size() - 1);
    double step_m = 0.0;
    const auto [ptr, ec] = std::from_chars(num.data(), num.data() + num.size(), step_m);
    if (ec == std::errc() && ptr == num.data() + num.size() && step_m > 0.0) return Atmosphere::table_uniform(step_m);
  }
  throw std::invalid_argument("atmosphere form '" + text + "': expected 'equations', 'table-<step>m' (e.g. table-1000m), 'table-1000m-500m' or 'table:<metres,...>', optionally followed by '+english-sea-level' and/or '+vacuum-above-86km' or '+isothermal-above-86km'");
}

std::string gravity_direction_name(GravityDirection d) {
  switch (d) {
    case GravityDirection::FullVector: return "full";
    case GravityDirection::GeocentricRadial: return "geocentric";
  }
  return "?";
}

std::string gravity_direction_names() { return choice_names(kGravityDirections, gravity_direction_name); }

GravityDirection parse_gravity_direction(const std::string& text) {
  for (GravityDirection d : kGravityDirections)
    if (text == gravity_direction_name(d)) return d;
  throw std::invalid_argument("gravity direction '" + text + "': expected " + gravity_direction_names());
}

void apply_control_law_timing(const std::string& text, RunSettings& s) {
  if (text == "step" || text == "continuous") {
    s.control_law_continuous = text == "continuous";
    s.control_frame_s = 0.0;
    return;
  }
  double frame_s = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), frame_s);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !(frame_s > 0.0) || !std::isfinite(frame_s))
    throw std::invalid_argument("control law '" + text + "': expected 'step', 'continuous' or a positive frame in seconds");
  s.control_law_continuous = false;
  s.control_frame_s = frame_s;
}

std::string control_law_timing_name(const RunSettings& s) {
  if (s.control_law_continuous) return "continuous";
  if (s.control_frame_s == 0.0) return "step";
  std::ostringstream o;
  o << s.control_frame_s;
  return o.str();
}

std::string describe(const RunSettings& s) {
  std::ostringstream o;
  o << integrator_name(s.integrator);
  if (s.step_from_scenario)
    o << ", the case's step";
  else if (is_adaptive(s.integrator))
    o << ", rtol " << s.error_control.rtol << ", atol " << s.error_control.atol;
  else
    o << ", step " << s.step_s << " s";
  o << ", " << s.atmosphere.description() << ", gravity " << gravity_direction_name(s.gravity_direction);
  if (s.control_law_continuous) o << ", control law continuous";
  else if (s.control_frame_s > 0.0) o << ", control frame " << s.control_frame_s << " s";
  if (s.trim_definition != RunSettings{}.trim_definition) o << ", trim " << trim_definition_name(s.trim_definition);
  if (s.recording_lag_steps != 0) o << ", recording lag " << s.recording_lag_steps << " frames";
  if (s.rocket.inertia_rate != InertiaRateTerm::Omitted)
    o << ", inertia-rate term " << inertia_rate_term_name(s.rocket.inertia_rate);
  return o.str();
}

}  // namespace sixdof::sweeps
