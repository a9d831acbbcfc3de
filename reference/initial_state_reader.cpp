#include "reference/initial_state_reader.hpp"

#include <cmath>

#include "reference/scenario_reader.hpp"

namespace sixdof::reference {
namespace {

// Every component finite; the quaternion of unit length. Printed with the
// shortest round-trip digits a unit quaternion stays unit to ~1e-16; 1e-12
// accepts hand-typed 13-digit values and still rejects a mistyped component.
// It is not renormalised: that would change the state the file gives.
constexpr double kUnitQuaternionTolerance = 1e-12;

}  // namespace

GivenInitialState read_initial_state_file(const std::filesystem::path& file, const Scenario& scenario) {
  toml::table root;
  try {
    root = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    std::string m = file.string();
    if (e.source().begin.line) m += ":" + std::to_string(e.source().begin.line);
    throw ScenarioError(m + ": " + std::string(e.description()));
  }
  ScenarioReader rd(file, root);
  const std::string id = rd.string(root, "case", "case");
  if (id != scenario.id)
    rd.fail(root.get("case"), "initial conditions of case " + id + ", not of " + scenario.id);
  const toml::table& s = rd.table(root, "initial_state", "initial_state");
  rd.only_keys(s, {"frame", "position_eci_m", "velocity_eci_m_s", "quaternion_body_to_eci", "body_rate_wrt_eci_rad_s",
                   "trim"},
               "initial_state");
  GivenInitialState g;
  const Vector3 r = rd.vector3(s, "position_eci_m", "initial_state.position_eci_m");
  const Vector3 v = rd.vector3(s, "velocity_eci_m_s", "initial_state.velocity_eci_m_s");
  const Vector3 w = rd.vector3(s, "body_rate_wrt_eci_rad_s", "initial_state.body_rate_wrt_eci_rad_s");
  const toml::node* qn = s.get("quaternion_body_to_eci");
  const toml::array* qa = qn ? qn->as_array() : nullptr;
  if (!qa || qa->size() != 4) rd.fail(qn ? qn : &s, "'initial_state.quaternion_body_to_eci' must be an array of 4 numbers (scalar first)");
  double q[4];
  for (std::size_t i = 0; i < 4; ++i) {
    const toml::node& e = *qa->get(i);
    if (e.is_floating_point()) q[i] = e.as_floating_point()->get();
    else if (e.is_integer()) q[i] = static_cast<double>(e.as_integer()->get());
    else rd.fail(&e, "'initial_state.quaternion_body_to_eci' element " + std::to_string(i) + " must be a number");
  }
  g.x << r, v, q[0], q[1], q[2], q[3], w;
  for (int i = 0; i < 13; ++i)
    if (!std::isfinite(g.x[i])) rd.fail(&s, "[initial_state] holds a non-finite value (component " + std::to_string(i) + ")");
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(norm - 1.0) > kUnitQuaternionTolerance)
    rd.fail(qn, "'initial_state.quaternion_body_to_eci' has length " + std::to_string(norm) + ", not 1");

  if (const toml::node* tn = s.get("trim")) {
    if (!tn->is_table()) rd.fail(tn, "'initial_state.trim' must be a table");
    const toml::table& t = *tn->as_table();
    rd.only_keys(t, {"definition", "pitch_rad", "throttle_frac", "long_stick_frac"}, "initial_state.trim");
    GivenTrim tr;
    tr.pitch_rad = rd.number(t, "pitch_rad", "initial_state.trim.pitch_rad");
    tr.throttle_frac = rd.number(t, "throttle_frac", "initial_state.trim.throttle_frac");
    tr.long_stick_frac = rd.number(t, "long_stick_frac", "initial_state.trim.long_stick_frac");
    if (!std::isfinite(tr.pitch_rad) || !std::isfinite(tr.throttle_frac) || !std::isfinite(tr.long_stick_frac))
      rd.fail(&t, "[initial_state.trim] holds a non-finite value");
    g.trim = tr;
  }
  if (trims_at_start(scenario.kind) && !g.trim)
    rd.fail(&s, scenario.id + " is an aircraft case: [initial_state.trim] (pitch_rad, throttle_frac, long_stick_frac) is needed");
  return g;
}

}  // namespace sixdof::reference
