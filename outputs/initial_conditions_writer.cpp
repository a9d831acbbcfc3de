#include "outputs/initial_conditions_writer.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/math/units.hpp"
#include "io/csv.hpp"
#include "outputs/nesc_csv_writer.hpp"

namespace sixdof {
namespace {

using namespace units;

// One printed quantity: a scalar, a 3- or 4-vector, a 3x3 matrix (rows = 3) or a string.
struct Item {
  std::string table, key;
  std::vector<double> values;
  int rows = 1;          // matrices: 3 rows of values.size() / 3
  bool scalar = false;
  std::string text;      // a string value when values is empty
  std::string s119;      // S-119 names, comma-separated per component
  std::string note;
};

// Shortest text that reads back to the same double; always a float literal.
std::string number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  std::string s = io::shortest_number(v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::vector<double> vec(const Vector3& v, double scale = 1.0) { return {v.x() * scale, v.y() * scale, v.z() * scale}; }
std::vector<double> mat(const Matrix3& m) {
  std::vector<double> out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.push_back(m(i, j));
  return out;
}
std::string xyz(const std::string& stem) { return stem + "_X, " + stem + "_Y, " + stem + "_Z"; }
std::string rpy(const std::string& stem) { return stem + "_Roll, " + stem + "_Pitch, " + stem + "_Yaw"; }

std::vector<Item> items_of(const InitialStateReport& r) {
  std::vector<Item> it;
  auto scalar = [&](const std::string& t, const std::string& k, double v, const std::string& s119 = "",
                    const std::string& note = "") {
    it.push_back(Item{t, k, {v}, 1, true, "", s119, note});
  };
  auto vector = [&](const std::string& t, const std::string& k, std::vector<double> v, const std::string& s119 = "",
                    const std::string& note = "") { it.push_back(Item{t, k, std::move(v), 1, false, "", s119, note}); };
  auto matrix = [&](const std::string& t, const std::string& k, const Matrix3& m, const std::string& note) {
    it.push_back(Item{t, k, mat(m), 3, false, "", "", note});
  };
  auto text = [&](const std::string& t, const std::string& k, const std::string& v, const std::string& note = "") {
    it.push_back(Item{t, k, {}, 1, false, v, "", note});
  };

  // The exact state: what --ic reads back.
  const std::string S = "initial_state";
  text(S, "frame", r.flight == "orbital" ? "J2000" : "ECI (= ECEF at t = 0)");
  vector(S, "position_eci_m", vec(r.r_EB_I), xyz("eiPosition_m"));
  vector(S, "velocity_eci_m_s", vec(r.v_EB_I), xyz("eiVelocity_m_s"), "inertial velocity");
  vector(S, "quaternion_body_to_eci", {r.q_IB.w(), r.q_IB.x(), r.q_IB.y(), r.q_IB.z()}, "",
         "scalar first; rotates body components into ECI");
  vector(S, "body_rate_wrt_eci_rad_s", vec(r.w_IB_B), rpy("bodyAngularRateWrtEi_rad_s"), "body axes");
  if (r.trim) {
    const std::string T = "initial_state.trim";
    text(T, "definition", std::string(trim_definition_name(r.trim->definition)),
         "straight-and-level definition the trim used");
    scalar(T, "pitch_rad", r.trim->pitch_rad, "eulerAngle_rad_Pitch");
    scalar(T, "throttle_frac", r.trim->throttle_frac, "trimmedPilotControl_throttle");
    scalar(T, "long_stick_frac", r.trim->long_stick_frac, "trimmedPilotControl_long");
  }

  const std::string C = "constants";
  scalar(C, "equatorial_radius_m", r.earth.a_m);
  scalar(C, "equatorial_radius_ft", r.earth.a_m * kMToFt);
  scalar(C, "flattening", r.earth.f);
  if (r.earth.f > 0.0) scalar(C, "inverse_flattening", 1.0 / r.earth.f);
  scalar(C, "polar_radius_m", r.earth.a_m * (1.0 - r.earth.f));
  scalar(C, "gm_m3_s2", r.earth.mu_m3_s2);
  scalar(C, "gm_ft3_s2", r.earth.mu_m3_s2 * kMToFt * kMToFt * kMToFt);
  if (r.flight != "orbital") scalar(C, "j2", r.earth.j2);
  scalar(C, "earth_rotation_rate_rad_s", r.earth.omega_rad_s);
  scalar(C, "earth_rotation_rate_deg_s", r.earth.omega_rad_s * kRadToDeg);
  if (r.sun_gm_m3_s2) scalar(C, "sun_gm_m3_s2", *r.sun_gm_m3_s2);
  if (r.moon_gm_m3_s2) scalar(C, "moon_gm_m3_s2", *r.moon_gm_m3_s2);
  text(C, "gravitation", r.gravitation);
  text(C, "earth_model", r.earth.name);
  scalar(C, "foot_m", kFtToM, "", "exact (international foot)");
  scalar(C, "slug_kg", kSlugToKg, "", "exact: lbf / (ft/s^2)");
  scalar(C, "lbf_n", kLbfToN, "", "exact");
  scalar(C, "nautical_mile_m", kNmiToM, "", "exact");

  const std::string O = "earth_orientation";
  if (r.flight == "orbital") {
    text(O, "epoch_utc", r.epoch_utc);
    if (r.jd_tt) scalar(O, "julian_date_tt", *r.jd_tt);
    scalar(O, "gast_deg", r.earth_rotation_angle_rad * kRadToDeg, "", "Greenwich apparent sidereal time at t = 0");
    if (r.gmst_rad) scalar(O, "gmst_deg", *r.gmst_rad * kRadToDeg);
    matrix(O, "eci_to_ecef", r.R_EI, "J2000 -> Earth-fixed: IAU-76/80 precession, nutation, GAST (ERFA)");
  } else {
    scalar(O, "earth_rotation_angle_deg", 0.0, "", "ECI is the ECEF frame at t = 0");
    matrix(O, "eci_to_ecef", r.R_EI, "identity at t = 0");
  }

  const std::string G = "geodetic";
  scalar(G, "latitude_deg", r.position.lat_rad * kRadToDeg, "latitude_deg", "geodetic");
  scalar(G, "longitude_deg", r.position.lon_rad * kRadToDeg, "longitude_deg");
  scalar(G, "altitude_m", r.position.h_m, "altitudeMsl_m", "above the ellipsoid");
  scalar(G, "altitude_ft", r.position.h_m * kMToFt, "altitudeMsl_ft", "above the ellipsoid");
  scalar(G, "geocentric_latitude_deg", r.geocentric_latitude_rad * kRadToDeg);

  const std::string E = "ecef";
  vector(E, "position_m", vec(r.r_EB_E), xyz("gePosition_m"));
  vector(E, "position_ft", vec(r.r_EB_E, kMToFt), xyz("gePosition_ft"));
  vector(E, "velocity_wrt_earth_m_s", vec(r.v_EB_E), "", "ECEF axes");
  vector(E, "velocity_wrt_earth_ft_s", vec(r.v_EB_E, kMToFt), "", "ECEF axes");

  const std::string I = "eci";
  vector(I, "position_m", vec(r.r_EB_I), xyz("eiPosition_m"));
  vector(I, "position_ft", vec(r.r_EB_I, kMToFt), xyz("eiPosition_ft"));
  vector(I, "velocity_m_s", vec(r.v_EB_I), xyz("eiVelocity_m_s"), "inertial");
  vector(I, "velocity_ft_s", vec(r.v_EB_I, kMToFt), xyz("eiVelocity_ft_s"), "inertial");

  const std::string N = "ned";
  vector(N, "velocity_wrt_earth_m_s", vec(r.v_EB_N), xyz("feVelocity_m_s"), "north, east, down");
  vector(N, "velocity_wrt_earth_ft_s", vec(r.v_EB_N, kMToFt), xyz("feVelocity_ft_s"), "north, east, down");
  if (r.flight != "orbital") {
    vector(N, "wind_m_s", vec(r.wind_N), "", "air mass relative to the Earth");
    vector(N, "velocity_wrt_air_m_s", vec(r.v_air_N));
    vector(N, "velocity_wrt_air_ft_s", vec(r.v_air_N, kMToFt));
  }

  const std::string A = "attitude";
  const std::vector<double> e_deg{r.euler_BN.roll_rad * kRadToDeg, r.euler_BN.pitch_rad * kRadToDeg, r.euler_BN.yaw_rad * kRadToDeg};
  vector(A, "euler_ned_deg", e_deg, rpy("eulerAngle_deg"), "roll, pitch, yaw; 3-2-1 from local NED");
  vector(A, "euler_ned_rad", {r.euler_BN.roll_rad, r.euler_BN.pitch_rad, r.euler_BN.yaw_rad}, rpy("eulerAngle_rad"));
  if (r.euler_BL) {
    const EulerAngles& l = *r.euler_BL;
    vector(A, "euler_lvlh_deg", {l.roll_rad * kRadToDeg, l.pitch_rad * kRadToDeg, l.yaw_rad * kRadToDeg}, "",
           "roll, pitch, yaw angles from LVLH, in the case's sequence");
    text(A, "euler_lvlh_sequence", euler_sequence_name(r.euler_BL_sequence));
  }
  vector(A, "quaternion_body_to_eci", {r.q_IB.w(), r.q_IB.x(), r.q_IB.y(), r.q_IB.z()}, "", "scalar first");
  matrix(A, "dcm_body_to_eci", r.R_IB, "columns: body axes in ECI");

  const std::string B = "body_rates";
  vector(B, "wrt_eci_rad_s", vec(r.w_IB_B), rpy("bodyAngularRateWrtEi_rad_s"));
  vector(B, "wrt_eci_deg_s", vec(r.w_IB_B, kRadToDeg), rpy("bodyAngularRateWrtEi_deg_s"));
  vector(B, "wrt_earth_rad_s", vec(r.w_EB_B));
  vector(B, "wrt_earth_deg_s", vec(r.w_EB_B, kRadToDeg));

  if (r.trim) {
    const AircraftTrim& t = *r.trim;
    const std::string T = "trim";
    text(T, "definition", std::string(trim_definition_name(t.definition)));
    text(T, "solved", r.trim_given ? "no: given" : "yes, " + std::to_string(t.iterations) + " Newton iterations");
    scalar(T, "pitch_deg", t.pitch_rad * kRadToDeg, "eulerAngle_deg_Pitch");
    scalar(T, "angle_of_attack_deg", t.alpha_rad * kRadToDeg, "angleOfAttack_deg");
    scalar(T, "elevator_deg", t.elevator_rad * kRadToDeg);
    scalar(T, "throttle_frac", t.throttle_frac);
    scalar(T, "long_stick_frac", t.long_stick_frac);
    scalar(T, "true_airspeed_m_s", t.tas_m_s, "trueAirspeed_m_s");
    scalar(T, "equivalent_airspeed_kt", t.eas_m_s / kKnotToMPerS);
    scalar(T, "mach", t.mach, "mach");
    vector(T, "residual_dv_body_m_s2", vec(t.residual.dv_B_m_s2), "", "u', v', w' at the solution");
    vector(T, "residual_dw_body_rad_s2", vec(t.residual.dw_B_rad_s2), "", "p', q', r' at the solution");
  }
  return it;
}

std::string toml_string(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}

std::string value_text(const Item& i) {
  if (i.values.empty()) return toml_string(i.text);
  if (i.scalar) return number(i.values[0]);
  const std::size_t cols = i.values.size() / static_cast<std::size_t>(i.rows);
  std::string o = i.rows > 1 ? "[" : "";
  for (int row = 0; row < i.rows; ++row) {
    o += row ? ", [" : "[";
    for (std::size_t c = 0; c < cols; ++c) o += (c ? ", " : "") + number(i.values[static_cast<std::size_t>(row) * cols + c]);
    o += "]";
  }
  return i.rows > 1 ? o + "]" : o;
}

std::string header(const InitialStateReport& r) {
  return "sixdof: initial conditions of " + r.case_id + " (" + r.flight +
         "), t = 0";
}

std::string as_toml(const InitialStateReport& r) {
  std::ostringstream o;
  o << "# " << header(r) << "\n"
    << "# [initial_state] is exact (every number reads back to the same double): `sixdof run " << r.case_id
    << " --ic FILE -o OUT`\n"
    << "# starts from it and reproduces the run bit for bit. The other tables derive from it, for reading and\n"
    << "# for starting another tool; frames and units are in the keys, S-119 names in the comments.\n"
    << "case = " << toml_string(r.case_id) << "\nflight = " << toml_string(r.flight) << "\n";
  std::string table;
  for (const Item& i : items_of(r)) {
    if (i.table != table) {
      table = i.table;
      o << "\n[" << table << "]\n";
    }
    std::string line = i.key + " = " + value_text(i);
    std::string comment = i.s119;
    if (!i.note.empty()) comment += (comment.empty() ? "" : "; ") + i.note;
    if (!comment.empty()) line += (line.size() < 60 ? std::string(60 - line.size(), ' ') : " ") + "# " + comment;
    o << line << "\n";
  }
  return o.str();
}

// Through nlohmann::ordered_json: the keys keep the order of the tables, and
// its doubles read back to the same value (non-finite ones become null).
std::string as_json(const InitialStateReport& r) {
  nlohmann::ordered_json doc;
  doc["case"] = r.case_id;
  doc["flight"] = r.flight;
  nlohmann::ordered_json names = nlohmann::ordered_json::object();
  for (const Item& i : items_of(r)) {
    nlohmann::ordered_json& value = doc[i.table][i.key];
    if (i.values.empty()) {
      value = i.text;
    } else if (i.scalar) {
      value = i.values[0];
    } else {
      const std::size_t cols = i.values.size() / static_cast<std::size_t>(i.rows);
      auto row = [&](int k) {
        const auto from = i.values.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(k) * cols);
        return nlohmann::ordered_json(std::vector<double>(from, from + static_cast<std::ptrdiff_t>(cols)));
      };
      if (i.rows == 1) {
        value = row(0);
      } else {
        value = nlohmann::ordered_json::array();
        for (int k = 0; k < i.rows; ++k) value.push_back(row(k));
      }
    }
    if (!i.s119.empty()) names[i.table + "." + i.key] = i.s119;
  }
  doc["s119_names"] = std::move(names);
  return doc.dump(2) + "\n";
}

std::string as_table(const InitialStateReport& r) {
  std::ostringstream o;
  o << header(r) << "\n";
  std::string table;
  for (const Item& i : items_of(r)) {
    if (i.table != table) {
      table = i.table;
      o << "\n" << table << "\n";
    }
    std::string v = value_text(i);
    std::string line = "  " + i.key + std::string(i.key.size() < 28 ? 28 - i.key.size() : 1, ' ') + v;
    if (!i.s119.empty() || !i.note.empty())
      line += (line.size() < 100 ? std::string(100 - line.size(), ' ') : "  ") + i.s119 +
              (i.s119.empty() || i.note.empty() ? "" : "; ") + i.note;
    o << line << "\n";
  }
  return o.str();
}

}  // namespace

InitialConditionsFormat initial_conditions_format_from_name(const std::string& name) {
  if (name == "table") return InitialConditionsFormat::Table;
  if (name == "toml") return InitialConditionsFormat::Toml;
  if (name == "json") return InitialConditionsFormat::Json;
  throw std::invalid_argument("--format " + name + ": expected table, toml or json");
}

std::string initial_conditions_text(const InitialStateReport& report, InitialConditionsFormat format) {
  switch (format) {
    case InitialConditionsFormat::Table: return as_table(report);
    case InitialConditionsFormat::Toml: return as_toml(report);
    case InitialConditionsFormat::Json: return as_json(report);
  }
  return {};
}

void write_initial_conditions_toml(const std::filesystem::path& file, const InitialStateReport& report) {
  const std::string text = as_toml(report);
  io::write_file_atomically(file, text.data(), text.size(), "write");
}

}  // namespace sixdof
