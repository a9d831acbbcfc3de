// Geodesy: geodetic <-> ECEF round trip everywhere, including the poles, and
// closed-form points on the ellipsoid.
#include <gtest/gtest.h>

#include <random>

#include "core/earth/ellipsoid.hpp"
#include "core/math/units.hpp"

using namespace sixdof;

namespace {
// 1e-6 m is the accuracy the foundation issue requires anywhere.
constexpr double kRoundTripTol_m = 1e-6;
}

TEST(Earth, ClosedFormPoints) {
  const EarthModel w = wgs84_rotating();
  EXPECT_NEAR((ecef_from_geodetic(w, {0, 0, 0}) - Vector3(w.a_m, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((ecef_from_geodetic(w, {units::kPi / 2, 0, 0}) - Vector3(0, 0, w.b_m())).norm(), 0.0, 1e-9);
  EXPECT_NEAR((ecef_from_geodetic(w, {-units::kPi / 2, 1.0, 100.0}) - Vector3(0, 0, -w.b_m() - 100.0)).norm(), 0.0, 1e-8);
  // WGS-84 polar radius b = 6356752.314245 m (NIMA TR8350.2 Table 3.1)
  EXPECT_NEAR(w.b_m(), 6356752.314245, 1e-6);
}

TEST(Earth, GeodeticRoundTripEverywhere) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> lat(-units::kPi / 2, units::kPi / 2), lon(-units::kPi, units::kPi),
      h(-10000.0, 2.0e6);
  for (const EarthModel& e : {wgs84_rotating(), round_rotating()}) {
    for (int i = 0; i < 20000; ++i) {
      Geodetic g{lat(rng), lon(rng), h(rng)};
      if (i % 50 == 0) g.lat_rad = (i % 100 == 0 ? 1 : -1) * units::kPi / 2;  // exactly at a pole
      if (i % 70 == 0) g.lat_rad = 0.0;
      if (i % 90 == 0) g.lat_rad = units::kPi / 2 - 1e-12;                 // next to a pole
      const Vector3 r = ecef_from_geodetic(e, g);
      const Geodetic back = geodetic_from_ecef(e, r);
      const Vector3 r2 = ecef_from_geodetic(e, back);
      ASSERT_LT((r2 - r).norm(), kRoundTripTol_m) << e.name << " lat " << g.lat_rad << " h " << g.h_m;
      ASSERT_NEAR(back.h_m, g.h_m, kRoundTripTol_m);
      // Latitude error corresponding to 1e-6 m along the meridian.
      ASSERT_NEAR(back.lat_rad, g.lat_rad, kRoundTripTol_m / 6.3e6);
    }
  }
}

TEST(Earth, NedFrameAxes) {
  // At (0, 0): North = +z_E, East = +y_E, Down = -x_E.
  const Matrix3 R = dcm_ned_from_ecef(0.0, 0.0);
  EXPECT_NEAR((R * Vector3(0, 0, 1) - Vector3(1, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((R * Vector3(0, 1, 0) - Vector3(0, 1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((R * Vector3(1, 0, 0) - Vector3(0, 0, -1)).norm(), 0.0, 1e-15);
  // Orthonormal anywhere.
  const Matrix3 R2 = dcm_ned_from_ecef(0.7, -2.1);
  EXPECT_NEAR((R2 * R2.transpose() - Matrix3::Identity()).norm(), 0.0, 1e-15);
  // Down is the ellipsoid normal: moving along -Down from a surface point raises the height only.
  const EarthModel w = wgs84_rotating();
  const Geodetic g{0.7, -2.1, 0.0};
  const Vector3 up_E = -R2.transpose().col(2);
  const Geodetic g2 = geodetic_from_ecef(w, ecef_from_geodetic(w, g) + 1000.0 * up_E);
  EXPECT_NEAR(g2.h_m, 1000.0, 1e-7);
  EXPECT_NEAR(g2.lat_rad, g.lat_rad, 1e-13);
}
