#include "sweeps/variant_options.hpp"

#include <charconv>
#include <sstream>
#include <stdexcept>

namespace sixdof::sweeps {

Atmosphere parse_atmosphere_form(const std::string& text) {
  if (text == "equations") return Atmosphere::equations();
  const std::string prefix = "table-";
  if (text.rfind(prefix, 0) == 0 && text.size() > prefix.size() + 1 && text.back() == 'm') {
    const std::string num = text.substr(prefix.size(), text.size() - prefix.size() - 1);
    double step_m = 0.0;
    const auto [ptr, ec] = std::from_chars(num.data(), num.data() + num.size(), step_m);
    if (ec == std::errc() && ptr == num.data() + num.size() && step_m > 0.0) return Atmosphere::table_uniform(step_m);
  }
  throw std::invalid_argument("atmosphere form '" + text + "': expected 'equations' or 'table-<step>m' (e.g. table-1000m)");
}

GravityDirection parse_gravity_direction(const std::string& text) {
  if (text == "full") return GravityDirection::FullVector;
  if (text == "geocentric") return GravityDirection::GeocentricRadial;
  throw std::invalid_argument("gravity direction '" + text + "': expected 'full' or 'geocentric'");
}

std::string gravity_direction_name(GravityDirection d) {
  return d == GravityDirection::FullVector ? "full" : "geocentric";
}

std::string describe(const RunSettings& s) {
  std::ostringstream o;
  o << integrator_name(s.integrator);
  if (s.integrator == IntegratorKind::DormandPrince54)
    o << ", rtol " << s.error_control.rtol << ", atol " << s.error_control.atol;
  else
    o << ", step " << s.step_s << " s";
  o << ", " << s.atmosphere.description() << ", gravity " << gravity_direction_name(s.gravity_direction);
  return o.str();
}

}  // namespace sixdof::sweeps
