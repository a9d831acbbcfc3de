// DAVE-ML units strings -> SI factor (DAVEML.md §4). DAVE-ML itself never
// converts (units are labels); this is only for the simulation boundary.
//
// Grammar (the S-119 convention as the NESC files use it):
//   units  := [factor] { '_' factor }      first factor numerator, the rest denominators
//   factor := { symbol [['-'] digits] }    concatenated symbols, trailing power
// Symbols are matched longest first and case-sensitively ("min" before "mi"
// before "m"; "N" is newton, "nmi" nautical mile).
#include <array>
#include <cctype>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>

#include "core/vehicle/daveml/model.hpp"

namespace sixdof::daveml {

namespace {

struct Symbol {
  std::string_view text;
  double si;
};

constexpr double kFt = 0.3048;
constexpr double kLbf = 4.4482216152605;  // lbm * standard g
constexpr double kNmi = 1852.0;
constexpr double kDeg = std::numbers::pi / 180.0;

// The scan takes the longest matching symbol: "slug" over "s", "min" over "mi"
// over "m", "ft" over "f".
constexpr std::array kSymbols = {
    Symbol{"percent", 0.01}, Symbol{"fract", 1.0}, Symbol{"slug", kLbf / kFt}, Symbol{"frac", 1.0},
    Symbol{"lbm", 0.45359237}, Symbol{"lbf", kLbf}, Symbol{"nmi", kNmi}, Symbol{"mi", 1609.344},
    Symbol{"min", 60.0}, Symbol{"sec", 1.0}, Symbol{"rad", 1.0}, Symbol{"deg", kDeg},
    Symbol{"dgR", 5.0 / 9.0}, Symbol{"pct", 0.01}, Symbol{"psf", kLbf / (kFt * kFt)},
    Symbol{"psi", kLbf / (0.0254 * 0.0254)}, Symbol{"kPa", 1000.0}, Symbol{"kts", kNmi / 3600.0},
    Symbol{"kt", kNmi / 3600.0}, Symbol{"kn", kNmi / 3600.0}, Symbol{"kg", 1.0}, Symbol{"km", 1000.0},
    Symbol{"cm", 0.01}, Symbol{"mm", 0.001}, Symbol{"ft", kFt}, Symbol{"in", 0.0254}, Symbol{"hr", 3600.0},
    Symbol{"kN", 1000.0}, Symbol{"Pa", 1.0}, Symbol{"Hz", 1.0}, Symbol{"nd", 1.0}, Symbol{"%", 0.01},
    Symbol{"f", kFt},  // S-119/HL-20 style ("f_s", "f2")
    Symbol{"m", 1.0}, Symbol{"g", 0.001}, Symbol{"s", 1.0}, Symbol{"h", 3600.0}, Symbol{"N", 1.0},
    Symbol{"J", 1.0}, Symbol{"W", 1.0}, Symbol{"K", 1.0},
};

// Whole strings that do not follow the grammar, all seen in the NESC files.
struct Alias {
  std::string_view text;
  double si;
};
constexpr std::array kAliases = {
    Alias{"", 1.0},
    Alias{"ND", 1.0},
    Alias{"kgm", 1.0},                  // orbital_*_inertia.dml: moments of inertia, meant as kg*m^2
    Alias{"lb", kLbf},                  // F16_prop.dml thrust tables (pounds of thrust)
    Alias{"nim_h", kNmi / 3600.0},      // F16_control/gnc.dml typo for nmi_h (trimmedKEAS)
    Alias{"s_r", 1.0},                  // F16_control/gnc.dml: s/rad (r = rad)
    Alias{"ft_d", kFt / kDeg},          // F16_gnc.dml: ft per degree of latitude/longitude
};

[[noreturn]] void unknown(std::string_view units, std::string_view why) {
  throw UnitError("unknown units string '" + std::string(units) + "': " + std::string(why));
}

double factor(std::string_view whole, std::string_view f) {
  double scale = 1.0;
  std::size_t i = 0;
  while (i < f.size()) {
    const Symbol* match = nullptr;  // longest symbol that matches here
    for (const Symbol& s : kSymbols)
      if (f.substr(i, s.text.size()) == s.text && (!match || s.text.size() > match->text.size())) match = &s;
    if (!match) unknown(whole, "no unit symbol at '" + std::string(f.substr(i)) + "'");
    i += match->text.size();
    int power = 1;
    const std::size_t p0 = i;
    const bool neg = i < f.size() && f[i] == '-';
    if (neg) ++i;
    if (i < f.size() && std::isdigit(static_cast<unsigned char>(f[i]))) {
      power = 0;
      while (i < f.size() && std::isdigit(static_cast<unsigned char>(f[i]))) power = power * 10 + (f[i++] - '0');
      if (neg) power = -power;
    } else if (neg) {
      i = p0;
      unknown(whole, "'-' not followed by a power");
    }
    scale *= std::pow(match->si, power);
  }
  return scale;
}

}  // namespace

UnitToSi unit_to_si(std::string_view units) {
  const auto b = units.find_first_not_of(" \t\r\n");
  units = b == std::string_view::npos ? std::string_view{} : units.substr(b, units.find_last_not_of(" \t\r\n") - b + 1);
  for (const Alias& a : kAliases)
    if (units == a.text) return {a.si, 0.0};
  // Affine temperatures only make sense on their own.
  if (units == "dgC") return {1.0, 273.15};
  if (units == "dgF") return {5.0 / 9.0, 459.67 * 5.0 / 9.0};
  if (units.find("dgC") != std::string_view::npos || units.find("dgF") != std::string_view::npos)
    unknown(units, "degrees Celsius/Fahrenheit cannot be part of a compound unit (use K or dgR)");

  double scale = 1.0;
  std::size_t start = 0;
  bool numerator = true;
  while (true) {
    const std::size_t us = units.find('_', start);
    const std::string_view f = units.substr(start, us == std::string_view::npos ? std::string_view::npos : us - start);
    if (f.empty() && !(numerator && us != std::string_view::npos))  // only the numerator may be empty ("_rad")
      unknown(units, "empty factor");
    const double s = factor(units, f);
    scale = numerator ? s : scale / s;
    numerator = false;
    if (us == std::string_view::npos) break;
    start = us + 1;
  }
  return {scale, 0.0};
}

}  // namespace sixdof::daveml
