// Shared helpers of the orbital verification tests: run a catalog case (or a
// variant of its definition) and read the JEOD regression rows.
#pragma once
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <vector>
#include <memory>
#include <sstream>
#include <string>

#include "core/scenario/orbital_flight.hpp"
#include "reference/catalog.hpp"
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

// A JEOD regression row (ORBITAL_CASES.md §6.1, jeod_SIM_dyncomp_val_states.csv).
struct JeodRow {
  Vector3 r, v, w;
  Matrix3 T_BI;  // inertial -> body
};

inline std::map<std::string, JeodRow> jeod_rows(double time_s) {
  std::ifstream in(std::string(SIXDOF_TEST_DATA_DIR) + "/orbital/jeod_SIM_dyncomp_val_states.csv");
  EXPECT_TRUE(in.good());
  std::map<std::string, JeodRow> rows;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) { header = true; continue; }
    std::stringstream ss(line);
    std::string id, cell;
    std::getline(ss, id, ',');
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() != 23 || v[0] != time_s) continue;
    JeodRow r;
    r.r = Vector3(v[1], v[2], v[3]);
    r.v = Vector3(v[4], v[5], v[6]);
    r.w = Vector3(v[7], v[8], v[9]);
    for (int i = 0; i < 9; ++i) r.T_BI(i / 3, i % 3) = v[10 + static_cast<std::size_t>(i)];
    rows[id] = r;
  }
  return rows;
}

// JEOD's regression runs fit GM = 3.986004415e14 for spherical gravity
// (ORBITAL_CASES.md §6.2): the constants variant for comparing with them.
constexpr double kJeodSphericalGm = 3.986004415e14;

}  // namespace sixdof::orbital_test
