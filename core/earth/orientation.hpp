// Time scales and Earth orientation for the orbital cases, through ERFA.
//
// Frames: I = J2000 mean equator and equinox (the integration frame of the
// NESC/JEOD orbital cases), E = Earth-fixed (ECEF; polar motion off, as the
// cases run it). x_E = R_EI(t) x_I with
//   R_EI = R3(GAST) N(t) P(t)                                 (polar motion off)
//   P    IAU-1976 precession (Lieske et al. 1977; eraPmat76)
//   N    IAU-1980 nutation, 106-term series (eraNut80), about the IAU-1980
//        mean obliquity (eraObl80), assembled by eraNumat
//   GAST = GMST82(UT1) + dpsi cos(eps_A)  (classical equation of the
//        equinoxes, without the 1994 complementary terms, as JEOD's RNP
//        J2000 (JSC-24574) did: ORBITAL_CASES.md §1.5 reproduces JEOD's
//        logged GAST with this form to 2e-10 rad)
// P and N are functions of TT, GMST of UT1. Time scales from the case's
// constant offsets: TT = UTC + (TAI-UTC) + 32.184 s, UT1 = UTC + (UT1-UTC).
// Times t are seconds after the epoch, in UTC seconds (no leap second falls
// inside an 8-hour run, so elapsed SI seconds = elapsed UTC seconds).
#pragma once
#include "core/math/chebyshev.hpp"
#include "core/math/types.hpp"

namespace sixdof {

struct CalendarUtc {
  int year = 2000, month = 1, day = 1, hour = 0, minute = 0;
  double second = 0.0;
};

// A two-part Julian date (ERFA convention: jd1 + jd2).
struct JulianDate {
  double jd1 = 0.0, jd2 = 0.0;
  double days_since(double jd) const { return (jd1 - jd) + jd2; }
};

struct TimeScaleOffsets {
  double tai_minus_utc_s = 0.0;   // leap seconds (constant over the run)
  double ut1_minus_utc_s = 0.0;   // DUT1 (constant over the run)
};

// The time scales at t seconds after a UTC epoch.
class TimeScales {
 public:
  TimeScales(const CalendarUtc& epoch, const TimeScaleOffsets& offsets);
  JulianDate utc(double t_s) const { return shifted(t_s); }
  JulianDate tai(double t_s) const { return shifted(t_s + offsets_.tai_minus_utc_s); }
  JulianDate tt(double t_s) const { return shifted(t_s + offsets_.tai_minus_utc_s + kTtMinusTai_s); }
  JulianDate ut1(double t_s) const { return shifted(t_s + offsets_.ut1_minus_utc_s); }
  // TDB - TT is below 2 ms; for the ephemeris TT stands in for TDB.
  JulianDate tdb(double t_s) const { return tt(t_s); }
  const TimeScaleOffsets& offsets() const { return offsets_; }

  static constexpr double kTtMinusTai_s = 32.184;  // exact by definition (IAU 1991)

 private:
  JulianDate shifted(double dt_s) const;
  JulianDate epoch_utc_;  // quasi-JD of the epoch in UTC (eraDtf2d)
  TimeScaleOffsets offsets_;
};

// Everything the cases log about Earth orientation at one instant.
struct EarthOrientationState {
  Matrix3 P;           // J2000 -> mean of date
  Matrix3 N;           // mean of date -> true of date
  double gast_rad;     // Greenwich apparent sidereal time, [0, 2 pi)
  double gmst_rad;
  double dpsi_rad, deps_rad, mean_obliquity_rad;
  double equation_of_equinoxes_rad;
  Matrix3 R_EI;        // J2000 -> Earth-fixed
};

// What a flight needs of the orientation at every derivative.
struct EarthRotation {
  Matrix3 R_EI;            // J2000 -> Earth-fixed
  double gast_rad = 0.0;   // [0, 2 pi)
};

class EarthOrientation {
 public:
  // omega_rad_s: the Earth rotation rate the case uses for the co-rotating
  // atmosphere (returned by omega_IE_E; the orientation itself follows GAST).
  EarthOrientation(const TimeScales& time, double omega_rad_s) : time_(time), omega_rad_s_(omega_rad_s) {}

  EarthOrientationState at(double t_s) const;
  Matrix3 R_EI(double t_s) const { return at(t_s).R_EI; }
  EarthRotation rotation(double t_s) const;
  // The parts that vary slowly (periods of days and longer), interpolated by
  // InterpolatedEarthOrientation: NP = N P and the equation of the equinoxes.
  struct SlowPart {
    Matrix3 NP;
    double equation_of_equinoxes_rad = 0.0;
  };
  SlowPart slow_part(double t_s) const;
  double gmst_rad(double t_s) const;  // GMST82(UT1): the fast rotation, cheap, kept analytic
  // R_EI = R3(GAST) NP with GAST = GMST + equation of the equinoxes.
  static EarthRotation compose(const SlowPart& slow, double gmst_rad);
  Vector3 omega_IE_E() const { return Vector3(0.0, 0.0, omega_rad_s_); }
  const TimeScales& time() const { return time_; }

 private:
  TimeScales time_;
  double omega_rad_s_;
};

// EarthOrientation::rotation with the slow part (NP, equation of the
// equinoxes: nutation periods >= 4.68 d, precession) from a lazily built
// Chebyshev cache (core/math/chebyshev.hpp), and GMST, the fast rotation,
// analytic. Error against the direct evaluation with 1 h segments of degree 8
// (the orbital cases' setting): rounding level, ~1e-15 rad; the bound and its
// test in tests/orbital/test_time_model_cache.cpp. One instance per flight.
class InterpolatedEarthOrientation {
 public:
  InterpolatedEarthOrientation(const EarthOrientation& direct, const ChebyshevSettings& settings);
  EarthRotation rotation(double t_s);

 private:
  EarthOrientation direct_;
  ChebyshevSegments<10> slow_;  // NP row-major, then the equation of the equinoxes
};

}  // namespace sixdof
