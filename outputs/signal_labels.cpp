#include "outputs/signal_labels.hpp"

#include <cctype>
#include <string_view>
#include <vector>

namespace sixdof::report {

namespace {

// Quantity names. "{c}" is replaced by the component's word (the component
// words of the entry, else the generic ones below); an entry without "{c}"
// appends the component.
struct Quantity {
  std::string_view key, words;
  std::string_view x = {}, y = {}, z = {};  // words for components X, Y, Z if not "x", "y", "z"
};
constexpr Quantity kQuantities[] = {
    {"time", "time"},
    {"altitudeMsl", "altitude MSL"},
    {"altitudeRateWrtMsl", "climb rate"},
    {"trueAirspeed", "true airspeed"},
    {"latitude", "geodetic latitude"},
    {"longitude", "longitude"},
    {"mach", "Mach number"},
    {"dynamicPressure", "dynamic pressure"},
    {"airDensity", "air density"},
    {"ambientPressure", "ambient pressure"},
    {"ambientTemperature", "ambient temperature"},
    {"speedOfSound", "speed of sound"},
    {"localGravity", "local gravity"},
    {"semiMajorAxis", "semi-major axis"},
    {"eulerAngle", "{c} angle"},
    {"eulerAngleWrtEi", "{c} angle wrt inertial"},
    {"bodyAngularRateWrtEi", "body {c} rate wrt inertial"},
    {"eiPosition", "inertial position {c}"},
    {"eiVelocity", "inertial velocity {c}"},
    {"eiAccel", "inertial acceleration {c}"},
    {"eiGravitation", "inertial gravitation {c}"},
    {"gePosition", "Earth-fixed position {c}"},
    {"feVelocity", "{c} velocity wrt Earth", "north", "east", "down"},
    {"aero_bodyForce", "aerodynamic body force {c}"},
    {"aero_bodyMoment", "aerodynamic {c} moment"},
};

// Components: axes, attitude angles and the body moments L, M, N.
std::string component_word(std::string_view c, const Quantity* q) {
  if (q && c == "X" && !q->x.empty()) return std::string(q->x);
  if (q && c == "Y" && !q->y.empty()) return std::string(q->y);
  if (q && c == "Z" && !q->z.empty()) return std::string(q->z);
  if (c == "Roll" || c == "Pitch" || c == "Yaw") {
    std::string w(c);
    w[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(w[0])));
    return w;
  }
  if (c == "L") return "rolling";
  if (c == "M") return "pitching";
  if (c == "N") return "yawing";
  return std::string(c);  // X, Y, Z
}
bool is_component(std::string_view t) {
  for (std::string_view c : {"X", "Y", "Z", "Roll", "Pitch", "Yaw", "L", "M", "N"})
    if (t == c) return true;
  return false;
}

// Unit tokens, optionally with a power digit ("s2", "ft3").
struct UnitWord {
  std::string_view token, text;
};
constexpr UnitWord kUnits[] = {{"ft", "ft"},     {"m", "m"},       {"s", "s"},        {"min", "min"},  {"h", "h"},
                               {"deg", "deg"},   {"rad", "rad"},   {"nmi", "nmi"},    {"lbf", "lbf"},  {"ftlbf", "ft·lbf"},
                               {"slug", "slug"}, {"kg", "kg"},     {"dgR", "°R"},     {"dgK", "K"},    {"N", "N"},
                               {"Nm", "N·m"},    {"kn", "kn"},     {"Pa", "Pa"}};
std::string unit_text(std::string_view token) {
  std::string_view base = token, power;
  if (!token.empty() && (token.back() == '2' || token.back() == '3')) {
    base = token.substr(0, token.size() - 1);
    power = token.substr(token.size() - 1);
  }
  for (const UnitWord& u : kUnits)
    if (u.token == base) return std::string(u.text) + (power == "2" ? "²" : power == "3" ? "³" : "");
  return {};
}

// "fooBarBaz" -> "foo bar baz"; a run of capitals stays one word ("wrtEI").
std::string split_camel(std::string_view s) {
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const bool upper = std::isupper(static_cast<unsigned char>(s[i]));
    const bool prev_upper = i > 0 && std::isupper(static_cast<unsigned char>(s[i - 1]));
    if (upper && i > 0 && !prev_upper) o += ' ';
    o += upper && !(i + 1 < s.size() && std::isupper(static_cast<unsigned char>(s[i + 1]))) && !prev_upper
             ? static_cast<char>(std::tolower(static_cast<unsigned char>(s[i])))
             : s[i];
  }
  return o;
}

}  // namespace

SignalLabel signal_label(const std::string& signal) {
  std::vector<std::string> tok;
  for (std::size_t start = 0;;) {
    const std::size_t us = signal.find('_', start);
    tok.push_back(signal.substr(start, us - start));
    if (us == std::string::npos) break;
    start = us + 1;
  }
  // The quantity is the longest table key made of leading tokens
  // ("aero_bodyForce"), else the first token.
  const Quantity* q = nullptr;
  std::size_t used = 1;
  for (const Quantity& e : kQuantities) {
    std::string key;
    for (std::size_t n = 0; n < tok.size(); ++n) {
      if (n) key += '_';
      key += tok[n];
      if (key == e.key && n + 1 >= (q ? used : 0)) {
        q = &e;
        used = n + 1;
      }
    }
  }
  std::string component;
  std::size_t end = tok.size();
  if (end > used && is_component(tok[end - 1])) component = tok[--end];
  // Unit tokens: every remaining token must be one, else the whole rest is
  // read as part of the quantity (a name this table does not know).
  std::string unit;
  bool all_units = true;
  for (std::size_t k = used; k < end; ++k) all_units = all_units && !unit_text(tok[k]).empty();
  std::string quantity;
  if (q) {
    quantity = std::string(q->words);
  } else {
    quantity = split_camel(tok[0]);
  }
  if (all_units) {
    for (std::size_t k = used; k < end; ++k) {
      if (k > used) unit += '/';
      unit += unit_text(tok[k]);
    }
  } else {
    for (std::size_t k = used; k < end; ++k) {
      quantity += ' ';
      quantity += split_camel(tok[k]);
    }
  }
  const std::string word = component.empty() ? std::string() : component_word(component, q);
  if (const std::size_t at = quantity.find("{c}"); at != std::string::npos) {
    quantity.replace(at, 3, word);
    // No component ("eulerAngle_deg"): drop the doubled space the empty word leaves.
    if (word.empty()) {
      const std::size_t dbl = quantity.find("  ");
      if (dbl != std::string::npos) quantity.erase(dbl, 1);
      while (!quantity.empty() && quantity.front() == ' ') quantity.erase(0, 1);
      while (!quantity.empty() && quantity.back() == ' ') quantity.pop_back();
    }
  } else if (!word.empty()) {
    quantity += ' ';
    quantity += word;
  }
  if (q && q->key == "time" && unit.empty()) unit = "s";
  return {quantity, unit};
}

std::string axis_label(const std::string& signal) { return signal_label(signal).axis(); }

}  // namespace sixdof::report
