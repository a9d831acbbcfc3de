// Earth orientation against JEOD's logged RNP (ORBITAL_CASES.md §6.3, J-VAL
// RUN_6B log_Earth_RNP_ascii.csv) at t = 0 and 28800 s.
#include <gtest/gtest.h>

#include <cmath>

#include "core/earth/orientation.hpp"

using namespace sixdof;

namespace {

// The NESC/JEOD epoch and time-scale overrides (ORBITAL_CASES.md §1.2).
EarthOrientation nesc_orientation() {
  return EarthOrientation(TimeScales(CalendarUtc{2007, 11, 20, 0, 0, 0.0}, TimeScaleOffsets{32.0, -0.469}),
                          7.292115146706388e-5);
}

// The brief's requirement: 1e-9 rad. JEOD logs 16 digits; the remaining
// differences come from JEOD's own series evaluation (ORBITAL_CASES.md reports
// 2e-10 rad for GAST), so 1e-9 rad holds with margin and is the check.
constexpr double kTolRad = 1e-9;

}  // namespace

TEST(EarthOrientation, MatchesJeodAtEpoch) {
  const EarthOrientationState s = nesc_orientation().at(0.0);
  EXPECT_NEAR(s.dpsi_rad, 3.106219588431975e-05, kTolRad);
  EXPECT_NEAR(s.deps_rad, 3.880859209539256e-05, kTolRad);
  // JEOD logs the equation of the equinoxes in seconds of time.
  EXPECT_NEAR(s.equation_of_equinoxes_rad, 0.3918859307407608 * 2.0 * M_PI / 86400.0, kTolRad);
  EXPECT_NEAR(s.gast_rad, 1.023319446211014, kTolRad);
  Matrix3 T;
  T << 0.5220631475846322, 0.8529067224982529, -4.389206242509629e-04,
      -0.8529064801634415, 0.5220633307031007, 6.440732829556199e-04,
      7.784787958251097e-04, 3.811131932611407e-05, 0.9999996962590998;
  // Element-wise difference of two rotation matrices bounds the rotation
  // angle between them (to first order) by sqrt(2) x the largest element.
  const double max_diff = (s.R_EI - T).cwiseAbs().maxCoeff();
  EXPECT_LT(max_diff, kTolRad) << "R_EI vs JEOD T_J2000->ECEF:\n" << s.R_EI - T;
}

TEST(EarthOrientation, MatchesJeodAfterEightHours) {
  const EarthOrientationState s = nesc_orientation().at(28800.0);
  EXPECT_NEAR(s.gast_rad, 3.123448683889198, kTolRad);
  EXPECT_NEAR(s.dpsi_rad, 3.09219603474572e-05, kTolRad);
}

TEST(EarthOrientation, MeanRateOverFirstMinute) {
  // §6.3: JEOD's GAST advanced at 7.29211542e-5 rad/s over the first 60 s
  // (printed to 9 digits, so 1e-13 rad/s is the comparison resolution).
  const EarthOrientation eo = nesc_orientation();
  const double rate = (eo.at(60.0).gast_rad - eo.at(0.0).gast_rad) / 60.0;
  EXPECT_NEAR(rate, 7.29211542e-5, 1e-13);
}

TEST(EarthOrientation, RotationIsOrthonormal) {
  const Matrix3 R = nesc_orientation().R_EI(12345.0);
  EXPECT_LT((R * R.transpose() - Matrix3::Identity()).cwiseAbs().maxCoeff(), 1e-15);
}
