// The sea-level constant sets of the US 1976 hydrostatic part
// (us1976::SeaLevelConstants): the standard's set is the default and keeps the
// standard's arithmetic bit for bit; the rounded English handbook set is
// checked against its closed form in English units and against SIM 05's
// published atmosphere of NESC case 1 (docs/results.md, "F-16 cases").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "core/atmosphere/us1976.hpp"
#include "core/math/units.hpp"
#include "reference/nesc_csv.hpp"
#include "sweeps/variant_options.hpp"

using namespace sixdof;

namespace {

constexpr double kP0_lbf_ft2 = 2116.22, kRho0_slug_ft3 = 0.0023769, kT0_R = 518.67, kG0_ft_s2 = 32.17405;
// Lapse rate of the first layer in English units: 0.0065 K/m' * 1.8 R/K * 0.3048 m/ft.
constexpr double kL_R_ft = 0.0065 * 1.8 * 0.3048;

// A few double operations and one pow with exponent ~5.26: a relative rounding
// of a few 1e-16 in T/T0 grows by the exponent to ~3e-15. 1e-13 is 30 times
// that; the standard and the English sets differ by ~1e-6.
constexpr double kRoundingRel = 1e-13;

double rel(double a, double b) { return std::abs(a / b - 1.0); }
bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }  // a is NaN above 86 km

}  // namespace

TEST(AtmosphereConstants, StandardSetIsBitIdenticalToTheStandardEquations) {
  const Atmosphere std_set = Atmosphere::equations().with_sea_level(SeaLevelSet::Standard);
  for (double z : {-5000.0, 0.0, 3051.9624, 11000.0, 25000.0, 60000.0, 85999.0, 120000.0}) {
    const AtmosphereState a = std_set.at(z), b = us1976::equations(z);
    EXPECT_EQ(a.temperature_K, b.temperature_K) << z;
    EXPECT_EQ(a.pressure_Pa, b.pressure_Pa) << z;
    EXPECT_EQ(a.density_kg_m3, b.density_kg_m3) << z;
    EXPECT_TRUE(same(a.speed_of_sound_m_s, b.speed_of_sound_m_s)) << z;
  }
}

TEST(AtmosphereConstants, EnglishSetAtSeaLevelIsTheHandbookValues) {
  const AtmosphereState s = Atmosphere::equations().with_sea_level(SeaLevelSet::EnglishHandbook).at(0.0);
  using namespace units;
  EXPECT_LT(rel(s.pressure_Pa / kLbfPerFt2ToPa, kP0_lbf_ft2), kRoundingRel);
  EXPECT_LT(rel(s.density_kg_m3 / kSlugPerFt3ToKgPerM3, kRho0_slug_ft3), kRoundingRel);
  EXPECT_LT(rel(s.temperature_K * kRankinePerKelvin, kT0_R), kRoundingRel);
  const double R_ft2_s2R = kP0_lbf_ft2 / (kRho0_slug_ft3 * kT0_R);
  EXPECT_LT(rel(s.speed_of_sound_m_s / kFtToM, std::sqrt(1.4 * R_ft2_s2R * kT0_R)), kRoundingRel);
}

// The first layer in English units, from the handbook constants alone:
// T = T0 - L H, p = p0 (T/T0)^(g0 / (R L)), rho = p / (R T), a = sqrt(1.4 R T).
TEST(AtmosphereConstants, EnglishSetFollowsItsClosedFormInTheTroposphere) {
  const Atmosphere eng = Atmosphere::equations().with_sea_level(SeaLevelSet::EnglishHandbook);
  const double R = kP0_lbf_ft2 / (kRho0_slug_ft3 * kT0_R);
  for (double h_ft : {1000.0, 10013.0, 30000.0}) {
    const double z_m = h_ft * units::kFtToM;
    const double H_ft = us1976::geopotential_from_geometric_m(z_m) / units::kFtToM;
    const double T = kT0_R - kL_R_ft * H_ft;
    const double p = kP0_lbf_ft2 * std::pow(T / kT0_R, kG0_ft_s2 / (R * kL_R_ft));
    const AtmosphereState s = eng.at(z_m);
    EXPECT_LT(rel(s.temperature_K * 1.8, T), kRoundingRel) << h_ft;
    EXPECT_LT(rel(s.pressure_Pa / units::kLbfPerFt2ToPa, p), kRoundingRel) << h_ft;
    EXPECT_LT(rel(s.density_kg_m3 / units::kSlugPerFt3ToKgPerM3, p / (R * T)), kRoundingRel) << h_ft;
    EXPECT_LT(rel(s.speed_of_sound_m_s / units::kFtToM, std::sqrt(1.4 * R * T)), kRoundingRel) << h_ft;
  }
}

// SIM 05 prints 17 significant digits. Its atmosphere in case 1 (30000 ft to
// 15600 ft) is the English set, and is not the standard's: the standard's
// speed of sound is 1.1e-6 above it, its pressure 1.2e-6 below. Tolerance:
// SIM 05's geopotential radius is 20855531.5 ft (its temperatures fit that to
// 2e-16), 1.2 mm more than 6356766 m, which lowers T by up to 7e-14 relative
// at 30000 ft and p by the exponent 5.26 times that, 3.7e-13; 1e-12 bounds it.
TEST(AtmosphereConstants, EnglishSetIsSim05sAtmosphere) {
  const TimeHistory sim5 =
      reference::read_nesc_csv(std::filesystem::path(SIXDOF_TEST_DATA_DIR) / "atmospheric/case_01_DroppedSphere/Atmos_01_sim_05.csv");
  const long h = sim5.find("altitudeMsl_ft"), T = sim5.find("ambientTemperature_dgR"),
             p = sim5.find("ambientPressure_lbf_ft2"), rho = sim5.find("airDensity_slug_ft3"),
             a = sim5.find("speedOfSound_ft_s");
  ASSERT_TRUE(h >= 0 && T >= 0 && p >= 0 && rho >= 0 && a >= 0);
  const Atmosphere eng = Atmosphere::equations().with_sea_level(SeaLevelSet::EnglishHandbook);
  double worst_eng = 0.0, worst_std_a = 0.0, worst_std_p = 0.0;
  for (std::size_t i = 0; i < sim5.rows(); i += 10) {
    const double z_m = sim5.columns[h][i] * units::kFtToM;
    const AtmosphereState e = eng.at(z_m), s = us1976::equations(z_m);
    worst_eng = std::max({worst_eng, rel(e.temperature_K * 1.8, sim5.columns[T][i]),
                          rel(e.pressure_Pa / units::kLbfPerFt2ToPa, sim5.columns[p][i]),
                          rel(e.density_kg_m3 / units::kSlugPerFt3ToKgPerM3, sim5.columns[rho][i]),
                          rel(e.speed_of_sound_m_s / units::kFtToM, sim5.columns[a][i])});
    worst_std_a = std::max(worst_std_a, rel(s.speed_of_sound_m_s / units::kFtToM, sim5.columns[a][i]));
    worst_std_p = std::max(worst_std_p, rel(s.pressure_Pa / units::kLbfPerFt2ToPa, sim5.columns[p][i]));
  }
  EXPECT_LT(worst_eng, 1e-12);
  EXPECT_GT(worst_std_a, 1e-6);
  EXPECT_GT(worst_std_p, 1e-6);
}

TEST(AtmosphereConstants, ParsedAsASuffixAndCombinedWithTablesAndTheUpperAtmosphere) {
  const Atmosphere e = sweeps::parse_atmosphere_form("equations+english-sea-level");
  EXPECT_EQ(e.sea_level(), SeaLevelSet::EnglishHandbook);
  EXPECT_EQ(e.form(), Atmosphere::Form::Equations);
  EXPECT_NE(e.description().find("English sea-level constants"), std::string::npos) << e.description();
  EXPECT_EQ(sweeps::parse_atmosphere_form("equations").sea_level(), SeaLevelSet::Standard);

  // A table of the English set holds the English equations at its breakpoints.
  const Atmosphere t = sweeps::parse_atmosphere_form("table-1000m+english-sea-level+vacuum-above-86km");
  EXPECT_EQ(t.form(), Atmosphere::Form::Table);
  EXPECT_EQ(t.above_86km(), Above86km::Vacuum);
  for (double z : {0.0, 3000.0, 11000.0}) EXPECT_EQ(t.at(z).density_kg_m3, e.at(z).density_kg_m3) << z;
  EXPECT_EQ(t.at(100000.0).density_kg_m3, 0.0);
  EXPECT_THROW(sweeps::parse_atmosphere_form("equations+english"), std::invalid_argument);
}
