// Shared helpers of the orbital verification tests: run a catalog case (or a
// variant of its definition) and read the JEOD regression rows.
#pragma once
#include <gtest/gtest.h>

#include <map>
#include <vector>
#include <memory>
#include <string>

#include "core/scenario/orbital_flight.hpp"
#include "reference/catalog.hpp"
#include "reference/orbital_checks.hpp"
#include "tests/support/catalog.hpp"

namespace sixdof::orbital_test {

using sixdof::test::catalog;

// Runs case `id` with its definition changed by `edit` and the given fixed RK4 step.
template <class Edit>
RunResult run_variant(const std::string& id, double step_s, Edit edit) {
  Scenario s = catalog().find(id);
  auto def = std::make_shared<OrbitalDefinition>(s.orbital());
  edit(*def);
  s.kind = Orbital{def};
  RunSettings settings;
  settings.step_s = step_s;
  return simulate_orbital(s, settings, SIXDOF_TEST_DATA_DIR);
}
inline RunResult run_case(const std::string& id, double step_s) {
  return run_variant(id, step_s, [](OrbitalDefinition&) {});
}

inline Vector3 column3(const TimeHistory& h, const std::string& base, std::size_t row, const char* a = "X",
                       const char* b = "Y", const char* c = "Z") {
  Vector3 v;
  const char* ax[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    const long k = h.find(base + ax[i]);
    EXPECT_GE(k, 0) << base << ax[i];
    v[i] = h.columns[static_cast<std::size_t>(k)][row];
  }
  return v;
}

// Inertial -> body DCM from the recorded J2000 Euler angles of row `row`.
inline Matrix3 R_BI_at(const Scenario& s, const TimeHistory& h, std::size_t row) {
  const Vector3 e = column3(h, "eulerAngleWrtEi_rad_", row, "Roll", "Pitch", "Yaw");
  return dcm_from_euler(s.orbital().output_euler_sequence, EulerAngles{e.x(), e.y(), e.z()});
}

// Composite Simpson integral of samples f[first..last] (equally spaced by dt,
// an even number of intervals).
inline double simpson(const std::vector<double>& f, double dt, std::size_t first, std::size_t last) {
  EXPECT_EQ((last - first) % 2, 0u);
  double sum = 0.0;
  for (std::size_t i = first; i + 2 <= last; i += 2) sum += dt / 3.0 * (f[i] + 4.0 * f[i + 1] + f[i + 2]);
  return sum;
}

// A JEOD regression row (ORBITAL_CASES.md §6.1), read by the library's reader.
struct JeodRow {
  Vector3 r, v, w;
  Matrix3 T_BI;  // inertial -> body
};

inline std::map<std::string, JeodRow> jeod_rows(double time_s) {
  std::map<std::string, JeodRow> rows;
  for (const auto& [id, states] : reference::read_jeod_end_states(SIXDOF_TEST_DATA_DIR))
    for (const reference::JeodEndState& s : states)
      if (s.time_s == time_s) rows[id] = JeodRow{s.r_m, s.v_m_s, s.w_IB_B_rad_s, s.R_BI};
  return rows;
}

// JEOD's regression runs fit GM = 3.986004415e14 for spherical gravity
// (ORBITAL_CASES.md §6.2): the constants variant for comparing with them.
constexpr double kJeodSphericalGm = reference::kJeodSphericalGm_m3_s2;

}  // namespace sixdof::orbital_test
