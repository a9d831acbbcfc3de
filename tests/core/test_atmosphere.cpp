// US 1976 against the standard's published Table 4 values at the layer bases,
// and the tabulated form against the equations.
#include <gtest/gtest.h>

#include <cmath>

#include "core/atmosphere/us1976.hpp"

using namespace sixdof;

namespace {
double geometric_from_geopotential(double H) { return us1976::kR0_m * H / (us1976::kR0_m - H); }

struct LayerBase {
  double H_m, T_K, p_Pa;
};
// U.S. Standard Atmosphere 1976, Table 4 (base of each layer). Pressures are
// printed to 7 significant digits, so agreement is expected to about 1e-6.
constexpr LayerBase kTable4[] = {{0.0, 288.15, 101325.0},   {11000.0, 216.65, 22632.06}, {20000.0, 216.65, 5474.889},
                                 {32000.0, 228.65, 868.0187}, {47000.0, 270.65, 110.9063}, {51000.0, 270.65, 66.93887},
                                 {71000.0, 214.65, 3.956420}, {84852.0, 186.946, 0.3733836}};
}  // namespace

TEST(Us1976, LayerBasesMatchTable4) {
  for (const LayerBase& b : kTable4) {
    const AtmosphereState s = us1976::equations(geometric_from_geopotential(b.H_m));
    EXPECT_NEAR(s.temperature_K, b.T_K, 5e-4) << "H = " << b.H_m;
    EXPECT_NEAR(s.pressure_Pa / b.p_Pa, 1.0, 2e-6) << "H = " << b.H_m;
  }
}

TEST(Us1976, SeaLevelValues) {
  const AtmosphereState s = us1976::equations(0.0);
  EXPECT_NEAR(s.density_kg_m3, 1.2250, 5e-5);          // Table I: 1.2250 kg/m^3
  EXPECT_NEAR(s.speed_of_sound_m_s, 340.294, 5e-4);    // Table I: 340.294 m/s
}

TEST(Us1976, RangeIsEnforced) {
  EXPECT_THROW(us1976::equations(1000001.0), AtmosphereRangeError);  // top of the standard: 1000 km (issue 5)
  EXPECT_THROW(us1976::equations(-5001.0), AtmosphereRangeError);
  EXPECT_THROW(us1976::equations(std::nan("")), AtmosphereRangeError);
}

TEST(Us1976, TableEqualsEquationsAtBreakpointsAndIsCloseBetween) {
  const Atmosphere table = Atmosphere::table_uniform(1000.0);
  for (double z = 0.0; z <= 86000.0; z += 1000.0) {
    const AtmosphereState a = table.at(z), b = us1976::equations(z);
    EXPECT_DOUBLE_EQ(a.density_kg_m3, b.density_kg_m3);
  }
  // Linear interpolation of a nearly exponential density over dz errs at the
  // midpoint by cosh(dz / 2H) - 1 ~ (dz/H)^2/8 relative. A lower bound on the
  // density scale height is H_min = R T_min / g0 (coldest temperature,
  // 186.946 K, with sea-level gravity; in those layers the lapse rate only
  // flattens the profile): 5472 m, so the bound is 4.2e-3 for dz = 1 km.
  const double h_min_m = us1976::kRstar_J_kmolK / us1976::kM0_kg_kmol * 186.946 / us1976::kG0_m_s2;
  const double bound = std::cosh(1000.0 / (2.0 * h_min_m)) - 1.0;
  for (double z = 500.0; z < 86000.0; z += 1000.0) {
    const double rel = table.at(z).density_kg_m3 / us1976::equations(z).density_kg_m3 - 1.0;
    EXPECT_LT(std::abs(rel), bound) << "z = " << z;
    EXPECT_GT(rel, 0.0);  // a convex function lies below its chords
  }
}
