#include "core/atmosphere/us1976.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/math/units.hpp"

namespace sixdof {
namespace us1976 {
namespace {

struct Layer {
  double h_base_m;     // geopotential base height H_b (m')
  double lapse_K_m;    // L_b (K/m')
};
constexpr std::array<Layer, 7> kLayers = [] {
  std::array<Layer, 7> layers{};
  for (std::size_t i = 0; i < layers.size(); ++i) layers[i] = {kLayerBase_m[i], kLayerLapse_K_m[i]};
  return layers;
}();

double layer_pressure(const Layer& L, double T_base_K, double p_base_Pa, double gmr_K_m, double H) {
  const double dH = H - L.h_base_m;
  if (L.lapse_K_m == 0.0) return p_base_Pa * std::exp(-gmr_K_m * dH / T_base_K);  // eq. 33b
  return p_base_Pa * std::pow(T_base_K / (T_base_K + L.lapse_K_m * dH), gmr_K_m / L.lapse_K_m);  // eq. 33a
}

const LayerBases kStandardBases = make_layer_bases(kStandardConstants);

}  // namespace

double gmr_K_m(const SeaLevelConstants& c) { return c.g0_m_s2 * c.M0_kg_kmol / c.Rstar_J_kmolK; }

double geopotential_from_geometric_m(double z_m) { return kR0_m * z_m / (kR0_m + z_m); }  // eq. 18

SeaLevelConstants english_sea_level_constants() {
  using namespace units;
  constexpr double p0_lbf_ft2 = 2116.22, rho0_slug_ft3 = 0.0023769, T0_R = 518.67, g0_ft_s2 = 32.17405;
  constexpr double R_ft2_s2R = p0_lbf_ft2 / (rho0_slug_ft3 * T0_R);
  // M0 kept, R* = R M0: rho = p M0 / (R* T) is then p / (R T).
  const double R_J_kgK = R_ft2_s2R * kFtToM * kFtToM * kRankinePerKelvin;
  return {T0_R / kRankinePerKelvin, p0_lbf_ft2 * kLbfPerFt2ToPa, R_J_kgK * kM0_kg_kmol, kM0_kg_kmol, g0_ft_s2 * kFtToM};
}

LayerBases make_layer_bases(const SeaLevelConstants& c) {
  LayerBases b{};
  b.c = c;
  b.T_K[0] = c.T0_K;
  b.p_Pa[0] = c.p0_Pa;
  const double gmr = gmr_K_m(c);
  for (std::size_t i = 1; i < kLayers.size(); ++i) {
    const Layer& L = kLayers[i - 1];
    const double H = kLayers[i].h_base_m;
    b.T_K[i] = b.T_K[i - 1] + L.lapse_K_m * (H - L.h_base_m);
    b.p_Pa[i] = layer_pressure(L, b.T_K[i - 1], b.p_Pa[i - 1], gmr, H);
  }
  return b;
}

AtmosphereState lower_equations(double z_m, const LayerBases& b) {
  if (!(z_m >= kMinAltitude_m && z_m <= kLowerTopAltitude_m)) {
    std::ostringstream m;
    m << "altitude " << z_m << " m is outside the US 1976 hydrostatic range [" << kMinAltitude_m << ", "
      << kLowerTopAltitude_m << "] m";
    throw AtmosphereRangeError(m.str());
  }
  const SeaLevelConstants& c = b.c;
  const double H = geopotential_from_geometric_m(z_m);
  std::size_t i = kLayers.size() - 1;
  while (i > 0 && H < kLayers[i].h_base_m) --i;
  const Layer& L = kLayers[i];
  const double T = b.T_K[i] + L.lapse_K_m * (H - L.h_base_m);  // eq. 23
  const double p = layer_pressure(L, b.T_K[i], b.p_Pa[i], gmr_K_m(c), H);
  const double rho = p * c.M0_kg_kmol / (c.Rstar_J_kmolK * T);          // eq. 42
  const double a = std::sqrt(kGamma * c.Rstar_J_kmolK * T / c.M0_kg_kmol);  // eq. 50
  return {T, p, rho, a};
}

AtmosphereState equations(double z_m) {
  if (!(z_m >= kMinAltitude_m && z_m <= kMaxAltitude_m)) {
    std::ostringstream m;
    m << "altitude " << z_m << " m is outside the US 1976 model range [" << kMinAltitude_m << ", "
      << kMaxAltitude_m << "] m";
    throw AtmosphereRangeError(m.str());
  }
  if (z_m > kLowerTopAltitude_m) return upper_equations(z_m);
  return lower_equations(z_m, kStandardBases);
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
  atm.fill_table();
  return atm;
}

void Atmosphere::fill_table() {
  states_.clear();
  states_.reserve(z_m_.size());
  for (double z : z_m_) states_.push_back(exact(z));
}

AtmosphereState Atmosphere::exact(double h_m) const {
  if (sea_level_ == SeaLevelSet::Standard || h_m > us1976::kLowerTopAltitude_m || h_m < us1976::kMinAltitude_m)
    return us1976::equations(h_m);
  return us1976::lower_equations(h_m, bases_);
}

Atmosphere Atmosphere::with_sea_level(SeaLevelSet set) const {
  Atmosphere a = *this;
  a.sea_level_ = set;
  a.bases_ = us1976::make_layer_bases(set == SeaLevelSet::Standard ? us1976::kStandardConstants
                                                                   : us1976::english_sea_level_constants());
  if (a.form_ == Form::Table) a.fill_table();
  return a;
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

AtmosphereState AtmospherePerturbation::apply(AtmosphereState s) const {
  if (s.temperature_K > 0.0 && temperature_offset_K != 0.0) {
    const double T = s.temperature_K + temperature_offset_K;
    if (!(T > 0.0)) throw std::invalid_argument("atmosphere temperature offset leaves a temperature <= 0 K");
    s.density_kg_m3 *= s.temperature_K / T;
    s.speed_of_sound_m_s *= std::sqrt(T / s.temperature_K);
    s.temperature_K = T;
  }
  s.density_kg_m3 *= density_factor;
  return s;
}

Atmosphere Atmosphere::with_perturbation(const AtmospherePerturbation& p) const {
  if (!(p.density_factor > 0.0) || !std::isfinite(p.density_factor) || !std::isfinite(p.temperature_offset_K))
    throw std::invalid_argument("atmosphere perturbation: density_factor must be positive, temperature_offset_K finite");
  Atmosphere a = *this;
  a.perturbation_ = p;
  return a;
}

AtmosphereState Atmosphere::at(double h_m) const {
  if (perturbation_.nominal()) return unperturbed(h_m);
  return perturbation_.apply(unperturbed(h_m));
}

AtmosphereState Atmosphere::unperturbed(double h_m) const {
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
  if (form_ == Form::Equations) return exact(h_m);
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
  if (sea_level_ == SeaLevelSet::EnglishHandbook)
    s << ", English sea-level constants (2116.22 lbf/ft2, 0.0023769 slug/ft3, 518.67 R, 32.17405 ft/s2)";
  if (perturbation_.temperature_offset_K != 0.0) s << ", temperature offset " << perturbation_.temperature_offset_K << " K";
  if (perturbation_.density_factor != 1.0) s << ", density factor " << perturbation_.density_factor;
  return s.str();
}

}  // namespace sixdof
