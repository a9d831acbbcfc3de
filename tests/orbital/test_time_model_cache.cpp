// The time-only models' cache (core/math/chebyshev.hpp; InterpolatedEarthOrientation in
// core/earth/orientation.hpp, InterpolatedEphemeris in core/gravitation/third_body.hpp)
// against the direct ERFA evaluation: the interpolation error bound (1) of chebyshev.hpp
// with a derivative bound from each model's spectrum, the requirements of issue 19
// (<= 1e-10 rad in orientation, <= 1 mm in the 8 h end state through the Sun and Moon),
// and controls that show each measurement resolves its bound (a coarse cache fails it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/earth/orientation.hpp"
#include "core/gravitation/third_body.hpp"
#include "core/math/chebyshev.hpp"
#include "orbital_test_support.hpp"

using namespace sixdof;
using namespace sixdof::orbital_test;

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kDay_s = 86400.0;
constexpr double kArcsec_rad = M_PI / 180.0 / 3600.0;
constexpr double kSpan_s = 28800.0;  // the orbital cases' 8 h
// Sample times: every 7.3 s, never on a Chebyshev node or a segment edge in
// a pattern, plus the last instant of the span.
constexpr double kSampleStep_s = 7.3;

// The orbital cases' cache (OrbitalDefinition::time_model_cache) and a coarse
// one that must fail the requirements (the controls).
const ChebyshevSettings kCases = OrbitalDefinition{}.time_model_cache;
constexpr ChebyshevSettings kCoarse{kDay_s, 2};

TimeScales nesc_time() { return TimeScales(CalendarUtc{2007, 11, 20, 0, 0, 0.0}, TimeScaleOffsets{32.0, -0.469}); }
EarthOrientation nesc_orientation() { return EarthOrientation(nesc_time(), 7.292115146706388e-5); }

template <class F>
void for_each_sample(double span_s, F f) {
  for (double t = 0.0; t < span_s; t += kSampleStep_s) f(t);
  f(span_s);
}

// Rounding part of the error (chebyshev.hpp): the Lebesgue constant of N + 1
// Chebyshev points (<= 2/pi ln(N + 1) + 1) applied to the samples' error,
// plus the direct value compared against (1 x), plus Clenshaw's
// 2 (N + 1) eps max|f|.
double rounding_bound(const ChebyshevSettings& s, double sample_error, double max_abs) {
  const double lebesgue = 2.0 / M_PI * std::log(s.degree + 1.0) + 1.0;
  return (lebesgue + 1.0) * sample_error + 2.0 * (s.degree + 1) * kEps * max_abs;
}

// ---- Spectra of the interpolated functions (the derivative bound of (1)).
//
// Nutation (IAU 1980, the 106 terms of ERFA nut80.c): the fastest argument
// is 2l + 2F + 2D + 2 Omega, 76.87 deg/day (4.68 d); the amplitudes sum to
// 19.6" in dpsi and 10.1" in deps. NP's elements and the equation of the
// equinoxes (dpsi cos eps) move with them to first order with coefficients
// <= 1 (squares: 1e-8 rad, negligible); precession (a cubic in time at
// 50"/yr) adds nothing at derivative order >= 2 that matters. So A = 30".
const double kNutationW_rad_s = 2.0 * M_PI / (4.68 * kDay_s);
const double kNutationA_rad = 30.0 * kArcsec_rad;
// Moon (eraMoon98, Meeus's ELP-2000/82 truncation): the monthly motion at
// n_M with terms in harmonics k of it whose relative amplitudes fall at
// least like e^(k-1), e = 0.055 (variation 0.0115, 2l 0.0037, ...). For
// N + 1 <= 10, sum_k e^(k-1) (k n_M)^(N+1) <= (2 n_M)^(N+1), so w = 2 n_M
// with A = the apogee distance bounds |f^(N+1)|.
const double kMoonW_rad_s = 2.0 * 2.0 * M_PI / (27.321662 * kDay_s);
constexpr double kMoonA_m = 4.067e8;
// Sun (eraEpv00 heliocentric Earth): the annual motion (e = 0.0167, the same
// argument with w = 2 n_S) plus the Earth's monthly motion about the
// Earth-Moon barycentre, |r_EM| mu_M/(mu_E + mu_M) <= 4.067e8 m x 0.01215,
// with the Moon's spectrum.
const double kSunW_rad_s = 2.0 * 2.0 * M_PI / (365.25636 * kDay_s);
constexpr double kSunA_m = 1.521e11;
constexpr double kBarycentreA_m = 4.067e8 * 0.01215;
// Rounding of the direct series themselves (what the samples and the
// compared values carry). eraEpv00: t in Julian years (7.9 at the epoch),
// 0.5 ulp = 4.4e-16 yr = 1.4e-8 s, 0.4 mm at the Earth's 30 km/s; the
// principal argument 6.283 t = 49.5 rad, 0.5 ulp = 3.6e-15 rad on 1 au,
// 0.5 mm; with the next terms and the sums, 2 mm. eraMoon98: t in Julian
// centuries, 0.5 ulp(0.079) = 2.2e-8 s at 1 km/s, 2e-5 m; arguments of
// ~4e4 deg, 0.5 ulp = 6.4e-14 rad on 3.8e8 m, 2.4e-5 m; with the sums,
// 1e-4 m. ERFA's orientation: a few eps on elements of order 1.
constexpr double kSunSeriesRounding_m = 2e-3;
constexpr double kMoonSeriesRounding_m = 1e-4;
constexpr double kOrientationSeriesRounding = 8.0 * kEps;

double orientation_bound(const ChebyshevSettings& s) {
  return chebyshev_truncation_bound(s, kNutationA_rad, kNutationW_rad_s) +
         rounding_bound(s, kOrientationSeriesRounding, 1.0);
}
double moon_bound(const ChebyshevSettings& s) {
  return chebyshev_truncation_bound(s, kMoonA_m, kMoonW_rad_s) + rounding_bound(s, kMoonSeriesRounding_m, kMoonA_m);
}
double sun_bound(const ChebyshevSettings& s) {
  return chebyshev_truncation_bound(s, kSunA_m, kSunW_rad_s) +
         chebyshev_truncation_bound(s, kBarycentreA_m, kMoonW_rad_s) +
         rounding_bound(s, kSunSeriesRounding_m, kSunA_m);
}

// ---- The requirements turned into position tolerances.
//
// A third-body position error ds changes the perturbation by
// mu [G(s - r) - G(s)] ds, G(s) = (I - 3 s^ s^T)/|s|^3, whose norm is
// <= 12 mu |r| / (|s| - |r|)^4 ds (the gradient of G is <= 12/|s|^4): the
// tidal cancellation. An acceleration error alpha moves a near-circular
// orbit's end state by at most ~ 3/2 alpha T^2 (Clohessy-Wiltshire: an
// along-track force drifts the along-track position by 3/2 a t^2, the worst
// direction). So 1 mm at T = 8 h allows ds <= 1e-3 / (1.5 T^2 12 mu |r| / (|s| - |r|)^4).
constexpr double kEndStateRequirement_m = 1e-3;  // issue 19
constexpr double kOrientationRequirement_rad = 1e-10;  // issue 19
constexpr double kMaxOrbitRadius_m = 7.2e6;      // the cases' orbits (apogee 7A-7D)
double position_tolerance(double mu, double min_distance_m) {
  const double sensitivity = 12.0 * mu * kMaxOrbitRadius_m / std::pow(min_distance_m - kMaxOrbitRadius_m, 4);
  return kEndStateRequirement_m / (1.5 * kSpan_s * kSpan_s * sensitivity);
}
const double kMoonTolerance_m = position_tolerance(4.902801076e12, 3.56e8);  // perigee: ~28 m
const double kSunTolerance_m = position_tolerance(1.32712440e20, 1.471e11);  // perihelion: ~3e4 m

// Rotation angle between two nearly equal rotations, |R_a - R_b|_F / sqrt(2)
// (exact to first order for a rotation; also counts any loss of orthogonality).
double angle_between(const Matrix3& a, const Matrix3& b) { return (a - b).norm() / std::sqrt(2.0); }

double max_orientation_error(const ChebyshevSettings& s, double span_s) {
  const EarthOrientation direct = nesc_orientation();
  InterpolatedEarthOrientation cached(direct, s);
  double worst = 0.0;
  for_each_sample(span_s, [&](double t) {
    const EarthRotation a = cached.rotation(t), b = direct.rotation(t);
    worst = std::max({worst, angle_between(a.R_EI, b.R_EI), std::abs(std::remainder(a.gast_rad - b.gast_rad, 2 * M_PI))});
  });
  return worst;
}

struct PositionErrors {
  double sun_m = 0.0, moon_m = 0.0;
};
PositionErrors max_position_errors(const ChebyshevSettings& s, double span_s) {
  const auto eph = std::make_shared<const ErfaEphemeris>();
  InterpolatedEphemeris cached(eph, nesc_time(), s);
  PositionErrors e;
  for_each_sample(span_s, [&](double t) {
    const SunMoonPositions a = cached.at(t), b = sun_moon_positions(*eph, nesc_time(), t);
    e.sun_m = std::max(e.sun_m, (a.r_ES_I - b.r_ES_I).norm());
    e.moon_m = std::max(e.moon_m, (a.r_EM_I - b.r_EM_I).norm());
  });
  return e;
}

}  // namespace

// ---- The interpolator on a function with a known derivative bound.

TEST(ChebyshevCache, ErrorBoundHoldsAndIsAttained) {
  // f = A sin(w t + 0.3): |f^(N+1)| <= A w^(N+1), the bound (1) with equality
  // possible up to the node polynomial's phase; a correct interpolant stays
  // below it and, for a pure sinusoid, within a small factor of it (which
  // shows the bound's formula and the fit agree, not only that both are small).
  for (const ChebyshevSettings s : {ChebyshevSettings{600.0, 4}, ChebyshevSettings{3600.0, 6}, ChebyshevSettings{900.0, 10}}) {
    const double A = 3.0, w = 2e-3;
    ChebyshevSegments<1> cheb(s, [&](double t) { return std::array<double, 1>{A * std::sin(w * t + 0.3)}; });
    double worst = 0.0;
    for (double t = 0.0; t <= 3.0 * s.segment_s; t += s.segment_s / 997.0)
      worst = std::max(worst, std::abs(cheb(t)[0] - A * std::sin(w * t + 0.3)));
    const double bound = chebyshev_truncation_bound(s, A, w) + rounding_bound(s, 2.0 * kEps * A, A);
    EXPECT_LE(worst, bound) << s.segment_s << " s, degree " << s.degree;
    EXPECT_GE(worst, 0.2 * chebyshev_truncation_bound(s, A, w)) << s.segment_s << " s, degree " << s.degree;
  }
}

TEST(ChebyshevCache, BuildsSegmentsLazilyInAnyOrder) {
  int calls = 0;
  ChebyshevSegments<2> cheb(ChebyshevSettings{100.0, 5}, [&](double t) {
    ++calls;
    return std::array<double, 2>{t, t * t};
  });
  EXPECT_EQ(cheb.segments_built(), 0u);
  // A polynomial of degree <= N is reproduced to rounding.
  EXPECT_NEAR(cheb(150.0)[1], 22500.0, 1e-9);
  EXPECT_EQ(cheb.segments_built(), 1u);
  EXPECT_EQ(calls, 6);
  EXPECT_NEAR(cheb(-250.0)[0], -250.0, 1e-11);  // before the start, then back
  EXPECT_NEAR(cheb(199.999)[0], 199.999, 1e-11);
  EXPECT_NEAR(cheb(200.0)[0], 200.0, 1e-11);      // a segment's start belongs to it
  EXPECT_EQ(cheb.segments_built(), 3u);
  EXPECT_EQ(calls, 18);
  // A copy owns its segments: using it after the original is gone is safe.
  auto copy = std::make_unique<ChebyshevSegments<2>>(cheb);
  EXPECT_NEAR((*copy)(120.0)[1], 14400.0, 1e-9);
  EXPECT_THROW(cheb(std::numeric_limits<double>::quiet_NaN()), std::domain_error);
  EXPECT_THROW(cheb(std::numeric_limits<double>::infinity()), std::domain_error);
  EXPECT_THROW(ChebyshevSegments<1>(ChebyshevSettings{0.0, 4}, [](double) { return std::array<double, 1>{}; }),
               std::invalid_argument);
}

// ---- Earth orientation: interpolated NP and equation of the equinoxes, analytic GMST.

TEST(TimeModelCache, OrientationWithinItsBoundAndTheRequirement) {
  // Two days: the 8 h span and more segments than the cases use.
  const double err = max_orientation_error(kCases, 2.0 * kDay_s);
  EXPECT_LE(orientation_bound(kCases), kOrientationRequirement_rad);
  EXPECT_LE(err, orientation_bound(kCases));
  std::cout << "orientation: max error " << err << " rad, bound " << orientation_bound(kCases) << " rad\n";
}

TEST(TimeModelCache, OrientationControlCoarseCacheFailsTheRequirement) {
  // 1-day segments of degree 2: the 13.66 d nutation term alone gives
  // ~ 1.4e-6 rad (w L/2)^3 / (4 3!) ~ 7e-10 rad. The bound still holds
  // (it is a bound where truncation, not rounding, dominates); the
  // requirement does not, so the measurement resolves 1e-10 rad.
  const double err = max_orientation_error(kCoarse, 2.0 * kDay_s);
  EXPECT_LE(err, orientation_bound(kCoarse));
  EXPECT_GT(err, kOrientationRequirement_rad);
}

// ---- Sun and Moon positions over the cases' 8 h.

TEST(TimeModelCache, SunAndMoonWithinTheirBoundsAndTolerances) {
  const PositionErrors e = max_position_errors(kCases, kSpan_s);
  EXPECT_LE(e.moon_m, moon_bound(kCases));
  EXPECT_LE(e.sun_m, sun_bound(kCases));
  EXPECT_LE(moon_bound(kCases), kMoonTolerance_m);
  EXPECT_LE(sun_bound(kCases), kSunTolerance_m);
  std::cout << "Moon: max error " << e.moon_m << " m (bound " << moon_bound(kCases) << ", tolerance "
            << kMoonTolerance_m << ")\nSun: max error " << e.sun_m << " m (bound " << sun_bound(kCases)
            << ", tolerance " << kSunTolerance_m << ")\n";
}

TEST(TimeModelCache, SunAndMoonControlCoarseCacheFailsTheTolerance) {
  // 1-day segments of degree 2: truncation dominates, so the bound is
  // exercised (it must still hold) and the Moon misses its tolerance.
  const PositionErrors e = max_position_errors(kCoarse, kSpan_s);
  EXPECT_LE(e.moon_m, moon_bound(kCoarse));
  EXPECT_LE(e.sun_m, sun_bound(kCoarse));
  EXPECT_GT(e.moon_m, kMoonTolerance_m);
}

// ---- The requirement itself: the 8 h end state of a case with Sun and Moon.

namespace {
Vector3 end_position(OrbitalTimeModels models, const ChebyshevSettings& cache) {
  const RunResult run = run_variant("orbit-07A", 1.0, [&](OrbitalDefinition& d) {
    d.time_models = models;
    d.time_model_cache = cache;
  });
  EXPECT_TRUE(run.ok) << run.status;
  EXPECT_EQ(run.history.time_s.back(), kSpan_s);
  return column3(run.history, "eiPosition_m_", run.history.rows() - 1);
}
}  // namespace

TEST(TimeModelCache, EndStateOfCase7AMatchesDirectEvaluation) {
  // orbit-07A: GEM-T1 4x4 in the Earth-fixed frame (orientation) plus Sun
  // and Moon, 8 h of RK4 at 1 s. Requirement: 1 mm.
  const Vector3 direct = end_position(OrbitalTimeModels::Direct, kCases);
  const double diff = (end_position(OrbitalTimeModels::Interpolated, kCases) - direct).norm();
  EXPECT_LE(diff, kEndStateRequirement_m);
  std::cout << "orbit-07A end position, cache vs direct: " << diff << " m\n";
  // Control: the coarse cache moves the end state by more than 1 mm, so this
  // comparison resolves the requirement.
  EXPECT_GT((end_position(OrbitalTimeModels::Interpolated, kCoarse) - direct).norm(), kEndStateRequirement_m);
}

// ---- The user's choice: [orbit] time_models in a case file.

TEST(TimeModelCache, CaseFileChoosesInterpolatedOrDirect) {
  const Scenario& s = catalog().find("orbit-07A");
  EXPECT_EQ(s.orbital().time_models, OrbitalTimeModels::Interpolated);  // the default
  const std::string anchor = "earth_orientation = \"iau76-80\"";
  auto with = [&](const std::string& line) {
    std::string text = s.source_text;
    const std::size_t at = text.find(anchor);
    EXPECT_NE(at, std::string::npos);
    text.insert(at + anchor.size(), "\n" + line);
    return reference::read_scenario_text(s.file, text);
  };
  EXPECT_EQ(with("time_models = \"direct\"").orbital().time_models, OrbitalTimeModels::Direct);
  EXPECT_EQ(with("time_models = \"interpolated\"").orbital().time_models, OrbitalTimeModels::Interpolated);
  try {
    with("time_models = \"hermite\"");
    ADD_FAILURE() << "accepted time_models = \"hermite\"";
  } catch (const reference::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("orbit.time_models 'hermite': expected interpolated or direct"),
              std::string::npos)
        << e.what();
  }
}
