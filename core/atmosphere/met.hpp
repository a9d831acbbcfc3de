// Marshall Engineering Thermosphere (MET), version 2.0: Jacchia 1970 static-
// diffusion thermosphere with the two Jacchia 1971 seasonal-latitudinal
// additions, 90-2500 km (NASA/TM-2002-211786, Owens 2002). Implemented from
// /work/shared/nesc/orbital/MET.md (section numbers "MET.md §x" below); see
// docs/met.md for the equations, the variants and the test values.
//
// Pure function, no global state, no allocation, no I/O: safe to call from
// any number of threads and once per derivative evaluation.
#pragma once
#include <array>
#include <stdexcept>

namespace sixdof {

// Thrown for an input outside MET's validity (MET.md §2): the message names
// the input, its value and the allowed range.
struct MetRangeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The two variants that differ in the details listed in MET.md §6.
//   V2_0 - MET-V2.0 as published (TM02): Astronomical-Almanac Sun (§4.2.1),
//          H placeholder 1e6 m^-3, q0(Ar) = 0.009343, exact T-profile ratios,
//          lower-thermosphere phase 2*pi*(d+100)/365.2422, He constants
//          eps0 = 0.40909079 rad with exact pi/4 and sin^3(pi/4).
//          Reproduces the TM02 §4.3 sample output (MET.md §9.1).
//   Jeod - the NASA/JSC JEOD C++ MET that flew the NESC orbital suite
//          (MET.md §6 column "JEOD", §8): MET-88 Sun (§4.2.2) with JEOD's
//          rounded 2*pi, 3*pi/2 and 1 deg, H placeholder 1 m^-3,
//          q0(Ar) = 0.0093432, k1 = 0.054285714, phase 2*pi*d/365.2422 + 1.72,
//          He constants 0.4091 / pi/4 / 0.35355. Reproduces JEOD's regression
//          outputs (MET.md §9.2) and the NESC-epoch values of §9.4.
// Both use the smooth cos^2 fairing 440-500 km, the 7-decimal Gauss nodes and
// the seconds of the UTC time (continuous in time; see docs/met.md).
enum class MetVariant { V2_0, Jeod };

// Which geomagnetic index is supplied (MET.md §2, TM02 INDATA(9)).
enum class MetGeomagneticIndex { Ap, Kp };

// Where the Sun's declination and hour angle come from.
//   FromTime    - computed from the UTC time with the variant's formulas
//                 (§4.2.1 for V2_0, §4.2.2 for Jeod);
//   EcefVector  - from sun_direction_ecef (§4.2.3), e.g. an ephemeris Sun.
enum class MetSunSource { FromTime, EcefVector };

struct MetInputs {
  // Position. Geodetic altitude above the WGS-84 ellipsoid [m], 90e3..2500e3
  // (MET.md §2/§8: JEOD feeds geodetic altitude; the spherical altitude would
  // change rho by ~25 % at 435 km). Geodetic latitude [rad], -pi/2..pi/2.
  // East longitude [rad], any finite value (wrapped internally).
  double altitude_m = 400e3;
  double geodetic_latitude_rad = 0.0;
  double longitude_rad = 0.0;

  // Time, UTC. MET needs the Gregorian year (1950..2050, TM02 Table 1), the
  // day of the year counted from 1 on 1 January (MET.md §4.1; an integer, as
  // in every MET program) and the UTC seconds of that day [0, 86400].
  // Fill them with met_utc_from_julian_date() or met_utc_from_calendar().
  int year = 2000;
  int day_of_year = 1;
  double utc_seconds = 0.0;

  // Solar and geomagnetic activity (MET.md §2). F10.7 in solar flux units
  // (1 sfu = 1e-22 W m^-2 Hz^-1): the previous day's value (0..400) and its
  // 162-day centred mean (0..250). The 3-hourly ap (0..400) or Kp (0..9)
  // from about 6.7 h before the time of interest.
  double f107_sfu = 128.8;
  double f107_average_sfu = 128.8;
  double ap = 15.7;
  double kp = 0.0;
  MetGeomagneticIndex geomagnetic_index = MetGeomagneticIndex::Ap;

  // Sun. With EcefVector, sun_direction_ecef is the geocentric direction of
  // the Sun (any nonzero length) in the Earth-fixed, true-equator-of-date
  // frame (the frame in which longitude_rad is measured).
  MetSunSource sun_source = MetSunSource::FromTime;
  std::array<double, 3> sun_direction_ecef{1.0, 0.0, 0.0};

  MetVariant variant = MetVariant::V2_0;
};

// Species order of MetState::number_density_m3.
enum MetSpecies : int { kMetN2 = 0, kMetO2, kMetO, kMetAr, kMetHe, kMetH, kMetSpeciesCount };

struct MetState {
  double density_kg_m3;              // total mass density (OUT 10)
  double log10_density;              // log10 of density in kg/m^3 (OUT 11)
  double temperature_K;              // local temperature T(z) (OUT 2)
  double exospheric_temperature_K;   // T_inf (OUT 1)
  double mean_molecular_weight;      // kg/kmol (OUT 9; not updated by the density corrections, as in MET)
  double pressure_Pa;                // rho * 8314.32 * T / M (OUT 12)
  std::array<double, kMetSpeciesCount> number_density_m3;  // N2, O2, O, Ar, He, H (OUT 3-8)
  // Thermodynamic outputs (MET.md §4.17).
  double gravity_m_s2;               // 9.80665/(1+z/6356.766 km)^2
  double specific_heat_ratio;        // gamma
  double pressure_scale_height_m;    // p/(rho g)
  double cp_J_kgK, cv_J_kgK;
  // The Sun as MET used it.
  double solar_declination_rad;
  double solar_hour_angle_rad;       // at the point, in [-pi, pi]; local solar time = 12 h + H/15 deg
};

// Intermediate values (MET.md §9.1/§9.4 "intermediate values"), for tests and
// debugging. Filled only when a pointer is passed.
struct MetTrace {
  double d;                          // day of year used
  double tau, theta, eta;            // diurnal angles [rad]
  double t_c, t_l, delta_t_g, tau_s, delta_t_s;
  double t_x, t_105;
  double integral_barometric;        // I_b, 90 -> min(z,105) km
  double density_105_kg_m3;          // rho(min(z,105))
  double integral_diffusion;         // I_d, 105 -> z (0 if z <= 105)
  double log10_lower_thermosphere;   // §4.13 correction applied to log10 rho (0 above 170 km)
  double log10_helium;               // §4.14 correction to log10 n_He before fairing (0 below 440 km)
  double fairing_weight;             // C(z) of §4.15 (1 at/below 440 km, 0 at/above 500 km)
  double density_uncorrected_kg_m3;  // sum M_i n_i / N_A before §4.13-§4.15
};

// MET at one point and instant. Throws MetRangeError for inputs outside
// MET's validity (or non-finite).
MetState met2(const MetInputs& in, MetTrace* trace = nullptr);

// UTC time as MET needs it.
struct MetUtc {
  int year;
  int day_of_year;     // 1 on 1 January
  double utc_seconds;  // seconds of the UTC day
};
// From a two-part UTC Julian date jd1 + jd2 (any split; e.g. 2454424.5 + t/86400).
// Leap seconds are not represented (a UTC JD cannot represent 23:59:60).
MetUtc met_utc_from_julian_date(double jd1, double jd2 = 0.0);
// From a Gregorian calendar date and time of day.
MetUtc met_utc_from_calendar(int year, int month, int day, int hour, int minute, double second);

}  // namespace sixdof
