// U.S. Standard Atmosphere 1976 above 86 km (NOAA-S/T 76-1562, section 1.3;
// equation numbers are the standard's).
//
// Temperature: kinetic temperature T(z) in four segments (table 5): isothermal
// 86-91 km, elliptical 91-110 km (eq. 27), linear 110-120 km (eq. 29),
// exponential approach to T_inf = 1000 K above 120 km (eq. 31).
//
// Composition: for each species i the vertical number-density equation
//   d ln n_i/dz = -(1/T) dT/dz - f_i(z) - v_i/(D_i + K)
// with, for O, O2, Ar, He (eq. 36-38, below 115 km with eddy mixing K):
//   f_i = g/(R* T) * D_i/(D_i + K) * (M_i + M K/D_i + alpha_i R* (dT/dz)/g)
// and above 115 km (K = 0) f_i = g/(R* T) (M_i + alpha_i R* (dT/dz)/g);
// D_i = a_i (T/273.15)^b_i / n (eq. 8), where n is n(N2) for O and O2 and
// n(N2)+n(O)+n(O2) for Ar and He, and M is M0 below 100 km and the mean
// molecular weight of those same species above (the standard's
// simplification that makes the system integrable species by species).
// N2 (eq. 32): f = M g/(R* T) with M = M0 below 100 km, M_N2 above.
// The flux term v_i/(D_i+K) is eq. 37: Q_i (z-U_i)^2 exp(-W_i (z-U_i)^3),
// plus q (u-z)^2 exp(-w (u-z)^3) for O below u = 97 km.
// H (eq. 39), from 150 km: n_H(z) = [n_H(500) + int_z^500 (phi/D_H)(T/T_500)^(1+alpha)
//   exp(G(z')) dz'] (T_500/T)^(1+alpha) exp(-G(z)), G(z) = int_500^z M_H g/(R* T) dz;
// zero below 150 km (the standard's tables start H there; its contribution to
// density at 150 km is ~1e-7 relative).
//
// Numerics: the equations are integrated once, by the classical RK4 method
// with a 100 m step from 86 km to 1000 km, over a state of ln n for the five
// diffusing species plus the two H integrals; every boundary of a piecewise
// definition (91, 95, 97, 100, 110, 115, 120, 150, 500 km) is a node, and the
// piecewise choices inside a step are those of the step's interval. A query
// between nodes takes one RK4 step of the needed length from the node below,
// so the result is continuous in z and equals the stored node value at the
// nodes. Local error of one step ~ (h/H_scale)^5 with H_scale >= 5 km: < 1e-8.
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "core/atmosphere/us1976.hpp"

namespace sixdof::us1976 {
namespace {

constexpr double kBoltzmann_J_K = 1.380622e-23;  // table 2
constexpr double kAvogadro_1_kmol = 6.022169e26; // table 2
constexpr double kZ7_m = 86000.0;
constexpr double kT7_K = 186.8673;               // kinetic T at 86 km (table 5)
constexpr double kNodeStep_m = 100.0;

enum Species { N2 = 0, O, O2, Ar, He, H, kSpecies };
constexpr std::array<double, kSpecies> kM{28.0134, 15.9994, 31.9988, 39.948, 4.0026, 1.00797};  // kg/kmol, table 3
// Number densities at 86 km (N2..He, table 9 / appendix A) and H at 500 km [1/m^3].
constexpr std::array<double, 5> kN86{1.129794e20, 8.6e16, 3.030898e19, 1.351400e18, 7.58173e14};
constexpr double kNH500 = 8.0e10;
constexpr double kPhiH = 7.2e11;  // 1/(m^2 s), vertical flux of H
// Diffusion coefficients a_i [1/(m s)], b_i, thermal diffusion alpha_i (table 6), index O..H.
constexpr std::array<double, kSpecies> kA{0.0, 6.986e20, 4.863e20, 4.487e20, 1.700e21, 3.305e21};
constexpr std::array<double, kSpecies> kB{0.0, 0.750, 0.750, 0.870, 0.691, 0.500};
constexpr std::array<double, kSpecies> kAlpha{0.0, 0.0, 0.0, 0.0, -0.40, -0.25};
// Flux coefficients (table 7), SI: Q, W in 1/m^3, U in m; O also q, u, w.
constexpr std::array<double, kSpecies> kQ{0.0, -5.809644e-13, 1.366212e-13, 9.434079e-14, -2.457369e-13, 0.0};
constexpr std::array<double, kSpecies> kU{0.0, 56903.11, 86000.0, 86000.0, 86000.0, 0.0};
constexpr std::array<double, kSpecies> kW{0.0, 2.706240e-14, 8.333333e-14, 8.333333e-14, 6.666667e-13, 0.0};
constexpr double kqO = -3.416248e-12, kuO = 97000.0, kwO = 5.008765e-13;

double gravity_m_s2(double z) { return kG0_m_s2 * (kR0_m / (kR0_m + z)) * (kR0_m / (kR0_m + z)); }

// Eddy-diffusion coefficient K [m^2/s] (eq. 7a-c); `region` selects the branch.
double eddy(double z, double region) {
  constexpr double K7 = 120.0;
  if (region < 95000.0) return K7;
  if (region < 115000.0) {
    const double d = z - 95000.0;
    return K7 * std::exp(1.0 - 4.0e8 / (4.0e8 - d * d));
  }
  return 0.0;
}

constexpr int kState = 7;  // ln n N2..He, G150 = int_150^z tau_H, I = int_150^z (phi/D_H)(T/T500)^(1+a) e^G150
using Y = std::array<double, kState>;

double T500_K() {
  static const double t = upper_kinetic_temperature_K(500000.0);
  return t;
}

// dY/dz at z; piecewise choices by `region` (a point inside the current step).
Y derivative(double z, double region, const Y& y) {
  double dT = 0.0;
  const double T = upper_kinetic_temperature_K(z, &dT);
  const double g = gravity_m_s2(z);
  const double K = eddy(z, region);
  std::array<double, 5> n{};
  for (int i = 0; i < 5; ++i) n[i] = std::exp(y[i]);
  const bool below100 = region < 100000.0;
  const bool below115 = region < 115000.0;
  Y d{};
  d[N2] = -dT / T - (below100 ? kM0_kg_kmol : kM[N2]) * g / (kRstar_J_kmolK * T);
  for (int i = O; i <= He; ++i) {
    const int top = (i == O || i == O2) ? N2 : O2;  // species that make up n in D_i
    double sum_n = 0.0, sum_nm = 0.0;
    for (int j = N2; j <= top; ++j) {
      sum_n += n[j];
      sum_nm += n[j] * kM[j];
    }
    const double M = below100 ? kM0_kg_kmol : sum_nm / sum_n;
    const double thermal = kAlpha[i] * kRstar_J_kmolK * dT / g;
    double f;
    if (below115) {
      const double D = kA[i] * std::pow(T / 273.15, kB[i]) / sum_n;
      f = g / (kRstar_J_kmolK * T) * D * (kM[i] + M * K / D + thermal) / (D + K);
    } else {
      f = g / (kRstar_J_kmolK * T) * (kM[i] + thermal);
    }
    const double a = z - kU[i];
    double flux = kQ[i] * a * a * std::exp(-kW[i] * a * a * a);
    if (i == O && region < kuO) {
      const double b = kuO - z;
      flux += kqO * b * b * std::exp(-kwO * b * b * b);
    }
    d[i] = -dT / T - f - flux;
  }
  if (region >= 150000.0) {
    d[5] = kM[H] * g / (kRstar_J_kmolK * T);
    if (region < 500000.0) {
      double sum_n = 0.0;
      for (int j = N2; j <= He; ++j) sum_n += n[j];
      const double D = kA[H] * std::pow(T / 273.15, kB[H]) / sum_n;
      d[6] = kPhiH / D * std::pow(T / T500_K(), 1.0 + kAlpha[H]) * std::exp(y[5]);
    }
  }
  return d;
}

Y rk4(double z0, const Y& y0, double h) {
  const double region = z0 + 0.5 * kNodeStep_m;
  auto axpy = [](const Y& y, const Y& k, double c) {
    Y r;
    for (int i = 0; i < kState; ++i) r[i] = y[i] + c * k[i];
    return r;
  };
  const Y k1 = derivative(z0, region, y0);
  const Y k2 = derivative(z0 + 0.5 * h, region, axpy(y0, k1, 0.5 * h));
  const Y k3 = derivative(z0 + 0.5 * h, region, axpy(y0, k2, 0.5 * h));
  const Y k4 = derivative(z0 + h, region, axpy(y0, k3, h));
  Y y;
  for (int i = 0; i < kState; ++i) y[i] = y0[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
  return y;
}

struct Profile {
  std::vector<Y> nodes;  // at kZ7_m + k * kNodeStep_m
  double G500 = 0.0, I500 = 0.0;
};

Profile make_profile() {
  Profile p;
  const int count = static_cast<int>(std::lround((kMaxAltitude_m - kZ7_m) / kNodeStep_m)) + 1;
  p.nodes.resize(static_cast<std::size_t>(count));
  Y y{};
  for (int i = 0; i < 5; ++i) y[i] = std::log(kN86[i]);
  p.nodes[0] = y;
  for (int k = 1; k < count; ++k) {
    y = rk4(kZ7_m + (k - 1) * kNodeStep_m, y, kNodeStep_m);
    p.nodes[static_cast<std::size_t>(k)] = y;
  }
  const Y& y500 = p.nodes[static_cast<std::size_t>(std::lround((500000.0 - kZ7_m) / kNodeStep_m))];
  p.G500 = y500[5];
  p.I500 = y500[6];
  return p;
}

const Profile& profile() {
  static const Profile p = make_profile();  // immutable after first use, shared read-only
  return p;
}

void check_range(double z_m) {
  if (!(z_m > kLowerTopAltitude_m && z_m <= kMaxAltitude_m)) {
    std::ostringstream m;
    m << "altitude " << z_m << " m is outside the US 1976 upper atmosphere (" << kLowerTopAltitude_m << ", "
      << kMaxAltitude_m << "] m";
    throw AtmosphereRangeError(m.str());
  }
}

}  // namespace

double upper_kinetic_temperature_K(double z, double* dT_dz) {
  constexpr double Z8 = 91000.0, Z9 = 110000.0, Z10 = 120000.0;
  constexpr double Tc = 263.1905, A = -76.3232, a = -19942.9;  // eq. 27 (a in m)
  constexpr double T9 = 240.0, LK9 = 0.012, T10 = 360.0, Tinf = 1000.0;
  constexpr double lambda = LK9 / (Tinf - T10);  // 1/m, eq. 31
  double T, d;
  if (z <= Z8) {
    T = kT7_K;
    d = 0.0;
  } else if (z <= Z9) {
    const double b = (z - Z8) / a;
    const double s = std::sqrt(1.0 - b * b);
    T = Tc + A * s;
    d = -A / a * b / s;
  } else if (z <= Z10) {
    T = T9 + LK9 * (z - Z9);
    d = LK9;
  } else {
    const double xi = (z - Z10) * (kR0_m + Z10) / (kR0_m + z);
    const double e = (Tinf - T10) * std::exp(-lambda * xi);
    T = Tinf - e;
    d = lambda * e * ((kR0_m + Z10) / (kR0_m + z)) * ((kR0_m + Z10) / (kR0_m + z));
  }
  if (dT_dz) *dT_dz = d;
  return T;
}

UpperComposition upper_composition(double z_m) {
  check_range(z_m);
  const Profile& p = profile();
  const double s = (z_m - kZ7_m) / kNodeStep_m;
  std::size_t k = static_cast<std::size_t>(std::floor(s));
  if (k >= p.nodes.size() - 1) k = p.nodes.size() - 2;
  const double z0 = kZ7_m + static_cast<double>(k) * kNodeStep_m;
  if (z_m - z0 <= 0.0 && k > 0) --k;  // stay in the interval (z_k, z_k+1]
  const double zk = kZ7_m + static_cast<double>(k) * kNodeStep_m;
  const Y y = rk4(zk, p.nodes[k], z_m - zk);
  UpperComposition c{};
  c.T_K = upper_kinetic_temperature_K(z_m);
  for (int i = 0; i < 5; ++i) c.n_m3[i] = std::exp(y[i]);
  if (z_m - zk > 0.0 && zk + 0.5 * kNodeStep_m >= 150000.0) {
    const double T500 = T500_K();
    const double S = std::exp(-p.G500) * (p.I500 - y[6]);
    c.n_m3[H] = (kNH500 + S) * std::pow(T500 / c.T_K, 1.0 + kAlpha[H]) * std::exp(-(y[5] - p.G500));
  }
  return c;
}

AtmosphereState upper_equations(double z_m) {
  const UpperComposition c = upper_composition(z_m);
  double n = 0.0, nm = 0.0;
  for (int i = 0; i < kSpecies; ++i) {
    n += c.n_m3[i];
    nm += c.n_m3[i] * kM[i];
  }
  return {c.T_K, n * kBoltzmann_J_K * c.T_K, nm / kAvogadro_1_kmol, std::numeric_limits<double>::quiet_NaN()};
}

}  // namespace sixdof::us1976
