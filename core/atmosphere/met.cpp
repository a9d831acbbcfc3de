// Marshall Engineering Thermosphere 2.0. Written from MET.md (section numbers
// in the comments); see met.hpp for the interface and docs/met.md.
#include "core/atmosphere/met.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace sixdof {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDeg = kPi / 180.0;

// ---- §3 constants -----------------------------------------------------------
constexpr double kR = 8.31432;                 // J/(K mol)
constexpr double kRkmol = 8.31432e3;           // J/(K kmol), pressure
constexpr double kAvogadro = 6.02257e23;       // 1/mol
constexpr double kRhoTOverM90 = 2.1926e-5;     // rho90*T90/M90 [kg m^-3 K mol g^-1]
constexpr double kT90 = 183.0;
constexpr double kM0 = 28.96;                  // sea-level mean molecular mass
constexpr double kQN2 = 0.78110, kQO2 = 0.20955, kQHe = 1.289e-5;
constexpr double kQArV20 = 0.009343, kQArJeod = 0.0093432;
// Species masses [g/mol], order N2, O2, O, Ar, He, H.
constexpr double kMass[kMetSpeciesCount] = {28.0134, 31.9988, 15.9994, 39.948, 4.0026, 1.00797};
constexpr double kAlphaHe = -0.38;
constexpr double kMassHe_kg = 6.646e-27;       // He atomic mass (§4.14)
constexpr double kM105 = 27.72594278125;       // M(105 km), exact value of the §4.6 polynomial
// M(z) polynomial in (z - 100 km), §3 / TM02 eq (7), c5 = 1.5044e-6 (TM02 misprint corrected).
constexpr double kMc[7] = {28.15204, -0.085586, 1.284e-4, -1.0056e-5, -1.021e-5, 1.5044e-6, 9.9826e-8};
// T_x = a + b T_inf + c exp(k T_inf), TM02 eq (11).
constexpr double kTxA = 444.3807, kTxB = 0.02385, kTxC = -392.8292, kTxK = -0.0021357;
constexpr double kZx = 125.0;
constexpr double kBprofile = 4.5e-6;
constexpr double kG0 = 9.80665, kRe_km = 6356.766;
// Exospheric temperature (§4.3), radians as the programs give them.
constexpr double kBeta = -0.6457718, kP = 0.1047198, kGamma = 0.7504916;
constexpr double kRdiurnal = 0.31;
constexpr double kYear = 365.2422;
constexpr double kSemiPhase1 = 3.9531708;   // 226.5 deg
constexpr double kSemiPhase2 = 4.3214352;   // 247.6 deg
constexpr double kSemiPhaseTau = 5.9742620; // 342.3 deg
// Helium (§4.14).
constexpr double kHeAmp = 0.65;
// Fairing (§4.15): 1.5 deg per km.
constexpr double kFairK = 1.5 * kDeg;

// Gauss-Legendre nodes and weights, 7 decimals as in the programs (§4.11).
constexpr double kX4[4] = {-0.8611363, -0.3399810, 0.3399810, 0.8611363};
constexpr double kW4[4] = {0.3478548, 0.6521452, 0.6521452, 0.3478548};
constexpr double kX5[5] = {-0.9061798, -0.5384693, 0.0, 0.5384693, 0.9061798};
constexpr double kW5[5] = {0.2369269, 0.4786287, 0.5688889, 0.4786287, 0.2369269};
constexpr double kX6[6] = {-0.9324695, -0.6612094, -0.2386192, 0.2386192, 0.6612094, 0.9324695};
constexpr double kW6[6] = {0.1713245, 0.3607616, 0.4679139, 0.4679139, 0.3607616, 0.1713245};

// Per-variant constants (§6).
struct VariantConstants {
  double two_pi_wrap;       // 2 pi used in the Sun and the angle wrap-arounds
  double three_half_pi;     // 3 pi / 2 in the MET-88 right-ascension quadrants
  double deg;               // 1 degree in the Sun formulas
  double q_ar;
  double k1, k3, k4;        // T profile 90-125 km per unit (T_x - T_90)
  double h_placeholder_m3;  // n_H at or below 500 km
  double he_eps0, he_quarter_pi, he_sin3;
};
constexpr VariantConstants kV20{kTwoPi, 1.5 * kPi, kDeg, kQArV20,
                                1.9 / 35.0, -1.7 / (35.0 * 35.0 * 35.0), -0.8 / (35.0 * 35.0 * 35.0 * 35.0),
                                1.0e6, 0.40909079, 0.25 * kPi, 0.35355339059327373 /* 2^-1.5 */};
constexpr VariantConstants kJeod{6.28318531, 4.71238898, 0.017453293, kQArJeod,
                                 0.054285714, -3.96501457725948e-5, -5.3311120366514e-7,
                                 1.0, 0.4091, 0.25 * kPi, 0.35355};

[[noreturn]] void range_error(const char* name, double value, const char* range) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "MET: input %s = %.17g is outside %s", name, value, range);
  throw MetRangeError(buf);
}

void check_range(const char* name, double v, double lo, double hi, const char* range) {
  if (!(v >= lo && v <= hi)) range_error(name, v, range);  // also catches NaN
}

// Julian day number (noon) of a Gregorian date, Fliegel & Van Flandern (§4.1).
long long julian_day_number(long long y, long long m, long long d) {
  const long long k = (m - 14) / 12;
  return d - 32075 + 1461 * (y + 4800 + k) / 4 + 367 * (m - 2 - 12 * k) / 12 - 3 * ((y + 4900 + k) / 100) / 4;
}

bool is_leap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

double wrap_pm_pi(double a, double two_pi) {
  // Reduce to [-pi, pi] by adding or subtracting two_pi (the programs' way).
  while (a > 0.5 * two_pi) a -= two_pi;
  while (a < -0.5 * two_pi) a += two_pi;
  return a;
}

struct Sun {
  double declination, hour_angle;
};

// §4.2.1, MET-V2.0 Astronomical Almanac Sun. jd0_minus_j2000 = JD0 - 2451545.0,
// t_min = UT minutes, lon_deg = east longitude in degrees.
Sun sun_v20(double jd0_minus_j2000, double t_min, double lon_deg) {
  const double n = jd0_minus_j2000 + t_min / 1440.0;
  const double eps = (23.439 - 0.0000004 * n) * kDeg;
  const double L = 280.460 + 0.9856474 * n;
  const double g = (357.528 + 0.9856003 * n) * kDeg;
  const double lambda = (L + 1.915 * std::sin(g) + 0.020 * std::sin(2.0 * g)) * kDeg;
  const double dec = std::asin(std::sin(eps) * std::sin(lambda));
  const double alpha_deg = std::atan2(std::cos(eps) * std::sin(lambda), std::cos(lambda)) / kDeg;
  double E = std::fmod(L - alpha_deg, 360.0);  // equation of time, reduced to (-180, 180]
  if (E > 180.0) E -= 360.0;
  if (E <= -180.0) E += 360.0;
  double H = std::fmod(t_min / 4.0 - 180.0 + lon_deg + E, 360.0);
  if (H > 180.0) H -= 360.0;
  if (H <= -180.0) H += 360.0;
  return {dec, H * kDeg};
}

// §4.2.2, MET-88 / JEOD Sun. tjt = UTC truncated Julian date JD - 2440000.5,
// lon = east longitude [rad]. The UT minutes are taken from the fraction of
// tjt, as JEOD does (this, not s/60, reproduces JEOD's T_inf to 1e-16).
Sun sun_met88(double tjt, double lon, const VariantConstants& c) {
  const double t_min = (tjt - std::floor(tjt)) * 1440.0;
  const double tc = (std::floor(tjt) + 24980.0 + 0.5) / 36525.0;
  const double N = 4162.0 + tjt;
  double lambda = std::fmod(0.0172028 * N + 0.0335 * std::sin(0.017202 * (N - 3.0)) - 1.407, c.two_pi_wrap);
  if (lambda < 0.0) lambda += c.two_pi_wrap;
  const double eps = (23.4523 - 0.013 * tc) * c.deg;
  const double dec = std::asin(std::sin(lambda) * std::sin(eps));
  double ratio = std::tan(dec) / std::tan(eps);
  ratio = ratio > 1.0 ? 1.0 : (ratio < -1.0 ? -1.0 : ratio);
  const double a0 = std::fabs(std::asin(ratio));
  double alpha;
  if (lambda <= 0.5 * kPi) alpha = a0;
  else if (lambda <= kPi) alpha = kPi - a0;
  else if (lambda <= c.three_half_pi) alpha = kPi + a0;
  else alpha = c.two_pi_wrap - a0;
  const double G = std::fmod(99.6909833 + 36000.76892 * tc + 0.00038708 * tc * tc + 0.250684477 * t_min, 360.0);
  const double H = wrap_pm_pi(G * c.deg + lon - alpha, c.two_pi_wrap);
  return {dec, H};
}

// Temperature profile of §4.4 for one T_inf.
struct Profile {
  double t_inf, t_x, dt, g_x, a, g_over_a;
  double k1, k3, k4;
  double operator()(double z) const {
    const double u = z - kZx;
    if (u <= 0.0) {
      const double u2 = u * u;
      return t_x + dt * (k1 * u + k3 * u2 * u + k4 * u2 * u2);
    }
    return t_x + a * std::atan(g_over_a * u * (1.0 + kBprofile * u * u * std::sqrt(u)));
  }
};

double gravity(double z) {
  const double s = 1.0 + z / kRe_km;
  return kG0 / (s * s);
}

double mol_weight(double z) {
  const double u = z - 100.0;
  double m = kMc[6];
  for (int k = 5; k >= 0; --k) m = m * u + kMc[k];
  return m;
}

// Gauss-Legendre over one cell [a, b] truncated at z (§4.11): the node count
// is fixed, the nodes map onto [a, min(z, b)].
template <int N, class F>
double cell(const double (&x)[N], const double (&w)[N], double a, double b, double z, const F& f) {
  const double top = z < b ? z : b;
  const double half = 0.5 * (top - a);
  double s = 0.0;
  for (int k = 0; k < N; ++k) s += w[k] * f(a + half * (x[k] + 1.0));
  return half * s;
}

// Integral of g/T from z_lo to z over the fixed cells above 105 km. The cells
// whose lower edge is at or above z_lo and below z are used.
double integrate_g_over_t(double z_lo, double z, const Profile& T) {
  struct Cell {
    double a, b;
    int n;
  };
  static constexpr Cell kCells[] = {{105, 125, 5},  {125, 160, 6},  {160, 200, 6},  {200, 300, 6},
                                    {300, 500, 6},  {500, 1500, 6}, {1500, 2500, 6}};
  const auto f = [&T](double zz) { return gravity(zz) / T(zz); };
  double s = 0.0;
  for (const Cell& c : kCells) {
    if (c.a < z_lo || c.a >= z) continue;
    s += c.n == 5 ? cell(kX5, kW5, c.a, c.b, z, f) : cell(kX6, kW6, c.a, c.b, z, f);
  }
  return s;
}

}  // namespace

MetState met2(const MetInputs& in, MetTrace* trace) {
  // ---- validity (MET.md §2) ----
  check_range("altitude_m", in.altitude_m, 90e3, 2500e3, "[90e3, 2500e3] m (MET validity 90-2500 km)");
  check_range("geodetic_latitude_rad", in.geodetic_latitude_rad, -0.5 * kPi, 0.5 * kPi, "[-pi/2, pi/2] rad");
  if (!std::isfinite(in.longitude_rad)) range_error("longitude_rad", in.longitude_rad, "finite values");
  check_range("year", in.year, 1950, 2050, "[1950, 2050] (TM02 Table 1)");
  const int days_in_year = is_leap(in.year) ? 366 : 365;
  check_range("day_of_year", in.day_of_year, 1, days_in_year, "[1, 365 or 366] (1 = 1 January)");
  check_range("utc_seconds", in.utc_seconds, 0.0, 86401.0, "[0, 86401] s of the UTC day");
  check_range("f107_sfu", in.f107_sfu, 0.0, 400.0, "[0, 400] sfu (TM02 Table 1)");
  check_range("f107_average_sfu", in.f107_average_sfu, 0.0, 250.0, "[0, 250] sfu (TM02 Table 1)");
  if (in.geomagnetic_index == MetGeomagneticIndex::Ap) check_range("ap", in.ap, 0.0, 400.0, "[0, 400]");
  else check_range("kp", in.kp, 0.0, 9.0, "[0, 9]");

  const VariantConstants& vc = in.variant == MetVariant::Jeod ? kJeod : kV20;
  const double z = in.altitude_m * 1e-3;  // km
  const double phi = in.geodetic_latitude_rad;
  const double lon = in.longitude_rad;

  // ---- §4.1 calendar ----
  const long long jdn_jan1 = julian_day_number(in.year, 1, 1);
  const long long jdn = jdn_jan1 + in.day_of_year - 1;  // noon JDN of the date; JD0 = jdn - 0.5
  const double t_min = in.utc_seconds / 60.0;
  const double d = in.day_of_year;
  const double y_f = d / kYear;

  // ---- §4.2 Sun ----
  Sun sun{};
  if (in.sun_source == MetSunSource::EcefVector) {
    const auto& s = in.sun_direction_ecef;
    const double r = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    if (!(r > 0.0) || !std::isfinite(r)) range_error("|sun_direction_ecef|", r, "finite nonzero vectors");
    sun.declination = std::asin(s[2] / r);
    sun.hour_angle = wrap_pm_pi(lon - std::atan2(s[1], s[0]), kTwoPi);
  } else if (in.variant == MetVariant::V2_0) {
    // JD0 - 2451545.0 = (jdn - 0.5) - 2451545.0, exact in integers.
    sun = sun_v20(static_cast<double>(jdn - 2451545) - 0.5, t_min, lon / kDeg);
  } else {
    // TJT = JD - 2440000.5 = (jdn - 0.5 - 2440000.5) + s/86400.
    const double tjt = static_cast<double>(jdn - 2440001) + in.utc_seconds / 86400.0;
    sun = sun_met88(tjt, lon, vc);
  }
  const double dec = sun.declination, H = sun.hour_angle;

  // ---- §4.3 exospheric temperature ----
  const double F = in.f107_sfu, Fb = in.f107_average_sfu;
  const double t_c = 383.0 + 3.32 * Fb + 1.8 * (F - Fb);
  const double theta = 0.5 * std::fabs(phi + dec);
  const double eta = 0.5 * std::fabs(phi - dec);
  double tau = H + kBeta + kP * std::sin(H + kGamma);
  if (tau > kPi) tau -= vc.two_pi_wrap;
  if (tau < -kPi) tau += vc.two_pi_wrap;
  const double st = std::sin(theta), ce = std::cos(eta), ct2 = std::cos(0.5 * tau);
  const double sin_m_theta = st * st * std::sqrt(st);   // m = 2.5
  const double cos_m_eta = ce * ce * std::sqrt(ce);
  const double cos_n_tau = ct2 * ct2 * ct2;              // n = 3 (cos(tau/2) >= 0)
  const double t_l = t_c * (1.0 + kRdiurnal * sin_m_theta + kRdiurnal * cos_n_tau * (cos_m_eta - sin_m_theta));
  double dt_g;
  if (in.geomagnetic_index == MetGeomagneticIndex::Ap) dt_g = in.ap + 100.0 * (1.0 - std::exp(-0.08 * in.ap));
  else dt_g = 28.0 * in.kp + 0.03 * std::exp(in.kp);
  const double tau_s =
      y_f + 0.1145 * (std::pow(0.5 * (1.0 + std::sin(kTwoPi * y_f + kSemiPhaseTau)), 2.16) - 0.5);
  const double dt_s = 2.41 + Fb * (0.349 + 0.206 * std::sin(kTwoPi * tau_s + kSemiPhase1)) *
                                 std::sin(2.0 * kTwoPi * tau_s + kSemiPhase2);
  const double t_inf = t_l + dt_g + dt_s;

  // ---- §4.4 temperature profile ----
  Profile T{};
  T.t_inf = t_inf;
  T.t_x = kTxA + kTxB * t_inf + kTxC * std::exp(kTxK * t_inf);
  T.dt = T.t_x - kT90;
  T.k1 = vc.k1;
  T.k3 = vc.k3;
  T.k4 = vc.k4;
  T.g_x = vc.k1 * T.dt;
  T.a = 2.0 * (t_inf - T.t_x) / kPi;
  if (!(T.a > 0.0)) range_error("exospheric temperature (T_inf - T_x)", t_inf - T.t_x, "(0, inf) K");
  T.g_over_a = T.g_x / T.a;
  const double t_z = T(z);

  // ---- §4.7 barometric region 90 -> zb ----
  const double zb = z < 105.0 ? z : 105.0;
  const double i_b = zb > 90.0 ? cell(kX4, kW4, 90.0, 105.0, zb, [&T](double zz) {
    return mol_weight(zz) * gravity(zz) / T(zz);
  })
                               : 0.0;
  const double m_b = zb < 105.0 ? mol_weight(zb) : kM105;
  const double t_b = zb < 105.0 ? T(zb) : T(105.0);
  const double rho_b = kRhoTOverM90 * m_b / t_b * std::exp(-i_b / kR);  // kg/m^3

  // ---- §4.8 composition at zb ----
  const double P = kAvogadro * rho_b * 1e3;  // m^-3 * g/mol
  std::array<double, kMetSpeciesCount> n{};
  n[kMetN2] = kQN2 * P / kM0;
  n[kMetAr] = vc.q_ar * P / kM0;
  n[kMetHe] = kQHe * P / kM0;
  n[kMetO] = 2.0 * (P / m_b) * (1.0 - m_b / kM0);
  n[kMetO2] = (P / m_b) * ((m_b / kM0) * (1.0 + kQO2) - 1.0);
  n[kMetH] = vc.h_placeholder_m3;

  double rho, mbar, i_d = 0.0;
  if (z <= 105.0) {
    rho = rho_b;
    mbar = m_b;
  } else {
    // ---- §4.9 diffusion 105 -> z ----
    i_d = integrate_g_over_t(105.0, z, T);
    const double r_t = t_b / t_z;
    for (int i = 0; i < kMetH; ++i) {
      const double expo = i == kMetHe ? 1.0 + kAlphaHe : 1.0;
      n[i] *= (i == kMetHe ? std::pow(r_t, expo) : r_t) * std::exp(-kMass[i] * i_d / kR);
    }
    // ---- §4.10 hydrogen above 500 km ----
    if (z > 500.0) {
      const double t500 = T(500.0);
      const double lt = std::log10(t500);
      const double n_h500 = std::pow(10.0, 79.13 - 39.40 * lt + 5.5 * lt * lt);  // m^-3
      const double i_h = integrate_g_over_t(500.0, z, T);
      n[kMetH] = n_h500 * (t500 / t_z) * std::exp(-kMass[kMetH] * i_h / kR);
    }
    for (double& v : n) v = v < 1.0 ? 1.0 : v;  // 1 m^-3 floor (JEOD)
    // ---- §4.12 totals ----
    double sm = 0.0, sn = 0.0;
    for (int i = 0; i < kMetSpeciesCount; ++i) {
      sm += kMass[i] * n[i];
      sn += n[i];
    }
    rho = sm / kAvogadro * 1e-3;
    mbar = sm / sn;
  }
  const double rho_uncorrected = rho;

  // ---- §4.13 lower-thermosphere seasonal-latitudinal, z <= 170 km ----
  double dlog_lt = 0.0;
  if (z <= 170.0) {
    const double u = z - 90.0;
    const double S = 0.014 * u * std::exp(-0.0013 * u * u);
    const double Pph = in.variant == MetVariant::Jeod ? std::sin(kTwoPi * d / kYear + 1.72)
                                                      : std::sin(kTwoPi * (d + 100.0) / kYear);
    const double sp = std::sin(phi);
    dlog_lt = S * Pph * sp * sp * (phi > 0.0 ? 1.0 : (phi < 0.0 ? -1.0 : 0.0));
    rho *= std::pow(10.0, dlog_lt);
  }

  // ---- §4.14 helium and §4.15 fairing, z > 440 km ----
  double dlog_he = 0.0, fair = 1.0;
  if (z > 440.0) {
    const double a = std::fabs(kHeAmp * dec / vc.he_eps0);
    const double b = dec >= 0.0 ? 0.5 * phi : -0.5 * phi;
    const double s = std::sin(vc.he_quarter_pi - b);
    dlog_he = a * (s * s * s - vc.he_sin3);
    const double he1 = n[kMetHe], rho1 = rho;
    const double he2 = he1 * std::pow(10.0, dlog_he);
    const double rho2 = rho1 + kMassHe_kg * (he2 - he1);
    if (z < 500.0) {
      const double c = std::cos(kFairK * (z - 440.0));
      fair = c * c;
      rho = rho2 * std::pow(rho1 / rho2, fair);
      n[kMetHe] = he2 * std::pow(he1 / he2, fair);
    } else {
      fair = 0.0;
      rho = rho2;
      n[kMetHe] = he2;
    }
  }

  // ---- §4.16 / §4.17 outputs ----
  MetState out{};
  out.density_kg_m3 = rho;
  out.log10_density = std::log10(rho);
  out.temperature_K = t_z;
  out.exospheric_temperature_K = t_inf;
  out.mean_molecular_weight = mbar;
  out.pressure_Pa = rho * kRkmol * t_z / mbar;
  out.number_density_m3 = n;
  out.gravity_m_s2 = gravity(z);
  double sn = 0.0;
  for (double v : n) sn += v;
  out.specific_heat_ratio =
      (1.4 * (n[kMetN2] + n[kMetO2]) + 1.67 * (n[kMetO] + n[kMetAr] + n[kMetHe] + n[kMetH])) / sn;
  out.pressure_scale_height_m = out.pressure_Pa / (rho * out.gravity_m_s2);
  out.cv_J_kgK = out.gravity_m_s2 * out.pressure_scale_height_m / ((out.specific_heat_ratio - 1.0) * t_z);
  out.cp_J_kgK = out.specific_heat_ratio * out.cv_J_kgK;
  out.solar_declination_rad = dec;
  out.solar_hour_angle_rad = H;

  if (trace) {
    trace->d = d;
    trace->tau = tau;
    trace->theta = theta;
    trace->eta = eta;
    trace->t_c = t_c;
    trace->t_l = t_l;
    trace->delta_t_g = dt_g;
    trace->tau_s = tau_s;
    trace->delta_t_s = dt_s;
    trace->t_x = T.t_x;
    trace->t_105 = T(105.0);
    trace->integral_barometric = i_b;
    trace->density_105_kg_m3 = rho_b;
    trace->integral_diffusion = i_d;
    trace->log10_lower_thermosphere = dlog_lt;
    trace->log10_helium = dlog_he;
    trace->fairing_weight = fair;
    trace->density_uncorrected_kg_m3 = rho_uncorrected;
  }
  return out;
}

MetUtc met_utc_from_julian_date(double jd1, double jd2) {
  if (!std::isfinite(jd1) || !std::isfinite(jd2)) range_error("julian_date", jd1 + jd2, "finite values");
  // Split into whole days and fractions, shifted by half a day so that the
  // whole part is the (noon) Julian day number of the UTC calendar date.
  const double w1 = std::floor(jd1), w2 = std::floor(jd2);
  double f = (jd1 - w1) + (jd2 - w2) + 0.5;
  const double k = std::floor(f);
  f -= k;
  long long jdn = static_cast<long long>(w1) + static_cast<long long>(w2) + static_cast<long long>(k);
  double sec = f * 86400.0;
  if (sec >= 86400.0) {  // rounding of f just below 1
    sec = 0.0;
    ++jdn;
  }
  // Fliegel & Van Flandern inverse.
  long long L = jdn + 68569;
  const long long N = 4 * L / 146097;
  L = L - (146097 * N + 3) / 4;
  const long long I = 4000 * (L + 1) / 1461001;
  L = L - 1461 * I / 4 + 31;
  const long long J = 80 * L / 2447;
  L = J / 11;
  const long long Y = 100 * (N - 49) + I + L;
  return {static_cast<int>(Y), static_cast<int>(jdn - julian_day_number(Y, 1, 1) + 1), sec};
}

MetUtc met_utc_from_calendar(int year, int month, int day, int hour, int minute, double second) {
  const long long jdn = julian_day_number(year, month, day);
  return {year, static_cast<int>(jdn - julian_day_number(year, 1, 1) + 1), 3600.0 * hour + 60.0 * minute + second};
}

}  // namespace sixdof
