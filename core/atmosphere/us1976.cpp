#include "core/atmosphere/us1976.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace sixdof {
namespace us1976 {
namespace {

struct Layer {
  double h_base_m;     // geopotential base height H_b (m')
  double lapse_K_m;    // L_b (K/m')
};
// Table 4 of the standard: base geopotential heights and molecular-scale
// temperature gradients of the seven layers up to 84.852 km'.
constexpr std::array<Layer, 7> kLayers{{{0.0, -0.0065},
                                        {11000.0, 0.0},
                                        {20000.0, 0.0010},
                                        {32000.0, 0.0028},
                                        {47000.0, 0.0},
                                        {51000.0, -0.0028},
                                        {71000.0, -0.0020}}};
constexpr double kT0_K = 288.15;
constexpr double kP0_Pa = 101325.0;
constexpr double kGMR = kG0_m_s2 * kM0_kg_kmol / kRstar_J_kmolK;  // K/m'

struct Base {
  double T_K;
  double p_Pa;
};

double layer_pressure(const Layer& L, const Base& b, double H) {
  const double dH = H - L.h_base_m;
  if (L.lapse_K_m == 0.0) return b.p_Pa * std::exp(-kGMR * dH / b.T_K);  // eq. 33b
  return b.p_Pa * std::pow(b.T_K / (b.T_K + L.lapse_K_m * dH), kGMR / L.lapse_K_m);  // eq. 33a
}

// Base temperature and pressure of every layer, from T0 and P0 by the equations
// themselves (so the model is continuous at the layer boundaries).
std::array<Base, 7> make_bases() {
  std::array<Base, 7> b{};
  b[0] = {kT0_K, kP0_Pa};
  for (std::size_t i = 1; i < kLayers.size(); ++i) {
    const Layer& L = kLayers[i - 1];
    const double H = kLayers[i].h_base_m;
    b[i].T_K = b[i - 1].T_K + L.lapse_K_m * (H - L.h_base_m);
    b[i].p_Pa = layer_pressure(L, b[i - 1], H);
  }
  return b;
}
const std::array<Base, 7> kBases = make_bases();

}  // namespace

double geopotential_from_geometric_m(double z_m) { return kR0_m * z_m / (kR0_m + z_m); }  // eq. 18

AtmosphereState equations(double z_m) {
  if (!(z_m >= kMinAltitude_m && z_m <= kMaxAltitude_m)) {
    std::ostringstream m;
    m << "altitude " << z_m << " m is outside the US 1976 model range [" << kMinAltitude_m << ", "
      << kMaxAltitude_m << "] m";
    throw AtmosphereRangeError(m.str());
  }
  if (z_m > kLowerTopAltitude_m) return upper_equations(z_m);
  const double H = geopotential_from_geometric_m(z_m);
  std::size_t i = kLayers.size() - 1;
  while (i > 0 && H < kLayers[i].h_base_m) --i;
  const Layer& L = kLayers[i];
  const double T = kBases[i].T_K + L.lapse_K_m * (H - L.h_base_m);  // eq. 23
  const double p = layer_pressure(L, kBases[i], H);
  const double rho = p * kM0_kg_kmol / (kRstar_J_kmolK * T);          // eq. 42
  const double a = std::sqrt(kGamma * kRstar_J_kmolK * T / kM0_kg_kmol);  // eq. 50
  return {T, p, rho, a};
}

}  // namespace us1976

Atmosphere Atmosphere::equations() { return Atmosphere{}; }

Atmosphere Atmosphere::table(std::vector<double> breakpoints_m) {
  if (breakpoints_m.size() < 2) throw std::invalid_argument("atmosphere table needs at least two breakpoints");
  for (std::size_t i = 1; i < breakpoints_m.size(); ++i)
    if (!(breakpoints_m[i] > breakpoints_m[i - 1]))
      throw std::invalid_argument("atmosphere table breakpoints must be strictly increasing");
  Atmosphere atm;
  atm.form_ = Form::Table;
  atm.z_m_ = std::move(breakpoints_m);
  atm.states_.reserve(atm.z_m_.size());
  for (double z : atm.z_m_) atm.states_.push_back(us1976::equations(z));
  return atm;
}

Atmosphere Atmosphere::table_uniform(double step_m) {
  if (!(step_m > 0.0)) throw std::invalid_argument("atmosphere table step must be positive");
  std::vector<double> z;
  for (double h = 0.0; h < us1976::kLowerTopAltitude_m; h += step_m) z.push_back(h);
  for (double h = us1976::kLowerTopAltitude_m; h < us1976::kMaxAltitude_m; h += step_m) z.push_back(h);
  z.push_back(us1976::kMaxAltitude_m);
  return table(std::move(z));
}

Atmosphere Atmosphere::with_above_86km(Above86km above) const {
  Atmosphere a = *this;
  a.above_ = above;
  return a;
}

AtmosphereState Atmosphere::at(double h_m) const {
  if (h_m > us1976::kLowerTopAltitude_m && above_ != Above86km::Standard && h_m <= us1976::kMaxAltitude_m) {
    if (above_ == Above86km::Vacuum) return {0.0, 0.0, 0.0, 0.0};
    // Isothermal continuation of the top layer (eq. 33b with L = 0 from 86 km).
    const AtmosphereState top = us1976::equations(us1976::kLowerTopAltitude_m);
    const double dH = us1976::geopotential_from_geometric_m(h_m) -
                      us1976::geopotential_from_geometric_m(us1976::kLowerTopAltitude_m);
    constexpr double kGMR = us1976::kG0_m_s2 * us1976::kM0_kg_kmol / us1976::kRstar_J_kmolK;
    const double f = std::exp(-kGMR * dH / top.temperature_K);
    return {top.temperature_K, top.pressure_Pa * f, top.density_kg_m3 * f, top.speed_of_sound_m_s};
  }
  if (form_ == Form::Equations) return us1976::equations(h_m);
  return tabulated(h_m);
}

AtmosphereState Atmosphere::tabulated(double h_m) const {
  if (!(h_m >= z_m_.front() && h_m <= z_m_.back())) {
    std::ostringstream m;
    m << "altitude " << h_m << " m is outside the atmosphere table [" << z_m_.front() << ", " << z_m_.back()
      << "] m";
    throw AtmosphereRangeError(m.str());
  }
  const auto it = std::upper_bound(z_m_.begin(), z_m_.end(), h_m);
  const std::size_t hi = std::min<std::size_t>(static_cast<std::size_t>(it - z_m_.begin()), z_m_.size() - 1);
  const std::size_t lo = hi - 1;
  const double w = (h_m - z_m_[lo]) / (z_m_[hi] - z_m_[lo]);
  const AtmosphereState& a = states_[lo];
  const AtmosphereState& b = states_[hi];
  auto lerp = [w](double x, double y) { return x + w * (y - x); };
  return {lerp(a.temperature_K, b.temperature_K), lerp(a.pressure_Pa, b.pressure_Pa),
          lerp(a.density_kg_m3, b.density_kg_m3), lerp(a.speed_of_sound_m_s, b.speed_of_sound_m_s)};
}

std::string Atmosphere::description() const {
  std::ostringstream s;
  if (form_ == Form::Equations) s << "US 1976 equations";
  else s << "US 1976 table, " << z_m_.size() << " breakpoints " << z_m_.front() << ".." << z_m_.back() << " m";
  if (above_ == Above86km::Vacuum) s << ", vacuum above 86 km";
  if (above_ == Above86km::Isothermal) s << ", isothermal above 86 km";
  return s.str();
}

}  // namespace sixdof
