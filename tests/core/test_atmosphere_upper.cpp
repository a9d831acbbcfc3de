// US 1976 from 86 km to 1000 km against the standard's Table I (NOAA-S/T
// 76-1562, geometric altitude), at both ends, across 86 km and in between.
#include <gtest/gtest.h>

#include <cmath>

#include "core/atmosphere/us1976.hpp"

using namespace sixdof;

namespace {

struct Row {
  double z_m, T_K, p_Pa, rho_kg_m3;
};
// Table I values as printed: T to 0.01 K, p to 5 and rho to 4 significant digits.
constexpr Row kTable[] = {
    {90000.0, 186.87, 1.8359e-1, 3.416e-6},  {100000.0, 195.08, 3.2011e-2, 5.604e-7},
    {110000.0, 240.00, 7.1042e-3, 9.708e-8}, {120000.0, 360.00, 2.5382e-3, 2.222e-8},
    {150000.0, 634.39, 4.5422e-4, 2.076e-9}, {200000.0, 854.56, 8.4736e-5, 2.541e-10},
    {300000.0, 976.01, 8.7704e-6, 1.916e-11}, {500000.0, 999.24, 3.0236e-7, 5.215e-13},
    {1000000.0, 1000.00, 7.5138e-9, 3.561e-15},
};
// Tolerances: half a unit in the last printed digit, widened to 1e-4 relative
// for p (the standard integrated its number densities numerically with
// rounded coefficients; ours differ from its print by up to 4e-5 at 110 km)
// and for rho to half a unit of its 4th printed digit (2.4e-4 relative at
// 2.076e-9) plus 5e-5 for the same integration differences.
constexpr double kTTol_K = 0.005;
constexpr double kPRelTol = 1e-4;
constexpr double kRhoRelTol = 1.5e-4;  // at 86 km (6.958e-6: half a unit = 7e-5)
double rho_rel_tol(double printed) {
  const double unit = std::pow(10.0, std::floor(std::log10(printed)) - 3.0);  // 4 significant digits
  return 0.5 * unit / printed + 5e-5;
}

}  // namespace

TEST(Us1976Upper, MatchesTableOne) {
  for (const Row& r : kTable) {
    const AtmosphereState s = us1976::equations(r.z_m);
    EXPECT_NEAR(s.temperature_K, r.T_K, kTTol_K) << r.z_m;
    EXPECT_NEAR(s.pressure_Pa / r.p_Pa, 1.0, kPRelTol) << r.z_m;
    EXPECT_NEAR(s.density_kg_m3 / r.rho_kg_m3, 1.0, rho_rel_tol(r.rho_kg_m3)) << r.z_m;
    EXPECT_TRUE(std::isnan(s.speed_of_sound_m_s)) << "the standard defines no speed of sound above 86 km";
  }
}

TEST(Us1976Upper, SeaLevelEndUnchanged) {
  const AtmosphereState s = us1976::equations(0.0);
  EXPECT_DOUBLE_EQ(s.temperature_K, 288.15);
  EXPECT_DOUBLE_EQ(s.pressure_Pa, 101325.0);
  EXPECT_NEAR(s.density_kg_m3, 1.2250, 5e-5);
  EXPECT_NEAR(s.speed_of_sound_m_s, 340.294, 5e-4);
}

TEST(Us1976Upper, ContinuousAcross86km) {
  // Below: the hydrostatic part (molecular-scale temperature 186.946 K); above:
  // kinetic temperature 186.8673 K = T_M * M/M0 with M/M0 = 0.999579 (table 8).
  // Table I at 86 km: p = 3.7338e-1 Pa, rho = 6.958e-6 kg/m^3.
  const AtmosphereState below = us1976::equations(86000.0);
  const AtmosphereState above = us1976::equations(86000.0 + 1e-6);
  EXPECT_NEAR(below.pressure_Pa / 3.7338e-1, 1.0, kPRelTol);
  EXPECT_NEAR(above.pressure_Pa / 3.7338e-1, 1.0, kPRelTol);
  EXPECT_NEAR(below.density_kg_m3 / 6.958e-6, 1.0, kRhoRelTol);
  EXPECT_NEAR(above.density_kg_m3 / 6.958e-6, 1.0, kRhoRelTol);
  EXPECT_NEAR(above.temperature_K, 186.87, kTTol_K);
  EXPECT_NEAR(above.temperature_K / below.temperature_K, 0.999579, 1e-6);
  // Continuity of the upper part between its 100 m integration nodes.
  for (double z = 86050.0; z < 999000.0; z += 12345.678) {
    const double a = us1976::equations(z).density_kg_m3;
    const double b = us1976::equations(z + 1e-3).density_kg_m3;
    EXPECT_NEAR(b / a, 1.0, 1e-6) << z;  // 1 mm is < 1e-6 of any scale height (>= 5 km)
  }
}

TEST(Us1976Upper, RangeAndVariants) {
  EXPECT_THROW(us1976::equations(1000000.5), AtmosphereRangeError);
  const Atmosphere vac = Atmosphere::equations().with_above_86km(Above86km::Vacuum);
  EXPECT_EQ(vac.at(100000.0).density_kg_m3, 0.0);
  EXPECT_EQ(vac.at(80000.0).density_kg_m3, Atmosphere::equations().at(80000.0).density_kg_m3);
  const Atmosphere iso = Atmosphere::equations().with_above_86km(Above86km::Isothermal);
  EXPECT_EQ(iso.at(100000.0).temperature_K, us1976::equations(86000.0).temperature_K);
  EXPECT_LT(iso.at(150000.0).density_kg_m3, us1976::equations(150000.0).density_kg_m3);
}
