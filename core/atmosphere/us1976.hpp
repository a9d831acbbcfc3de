// U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), -5 km to 1000 km
// geometric (-5 km allowed below sea level, as the standard's tables start
// there). Up to 86 km: the hydrostatic layers of the molecular-scale
// temperature. Above 86 km (us1976_upper.cpp): the standard's kinetic
// temperature profile (eqs. 25-31) and the number densities of N2, O, O2, Ar,
// He (diffusion with eddy mixing and vertical flux, eqs. 32-38) and H (eq. 39),
// integrated from their 86 km (H: 500 km) values; p = n k T, rho = sum n_i M_i / N_A.
// The standard defines no speed of sound above 86 km: the state carries NaN there.
// Two forms, as the NESC tools used them:
//   AtmosphereForm::Equations  - the standard's hydrostatic equations per
//                                geopotential layer (eqs. 23, 33a/b, 42, 50);
//   AtmosphereForm::Table      - the same evaluated at chosen geometric-altitude
//                                breakpoints and interpolated linearly in T, p,
//                                rho and a (how tabular tools evaluate it).
// Above 80 km the standard's kinetic temperature differs from the molecular-
// scale temperature by M/M0 (<= 4.2e-4); this model reports the molecular-scale
// temperature there. Density and speed of sound are defined from it and are exact.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace sixdof {

struct AtmosphereState {
  double temperature_K;
  double pressure_Pa;
  double density_kg_m3;
  double speed_of_sound_m_s;
};

// Thrown when the altitude is outside the model's range; a batch records it
// as the variant's status ("table range exceeded").
struct AtmosphereRangeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

namespace us1976 {
inline constexpr double kR0_m = 6356766.0;            // effective Earth radius for geopotential
inline constexpr double kG0_m_s2 = 9.80665;
inline constexpr double kRstar_J_kmolK = 8314.32;     // gas constant as the 1976 standard defines it
inline constexpr double kM0_kg_kmol = 28.9644;
inline constexpr double kGamma = 1.4;
inline constexpr double kMinAltitude_m = -5000.0;
inline constexpr double kLowerTopAltitude_m = 86000.0;  // top of the hydrostatic (mixed) part
inline constexpr double kMaxAltitude_m = 1000000.0;
double geopotential_from_geometric_m(double z_m);

// Table 4 of the standard: base geopotential heights H_b [m'] and
// molecular-scale temperature gradients L_b [K/m'] of the seven layers up to 84.852 km'.
inline constexpr double kLayerBase_m[7] = {0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0};
inline constexpr double kLayerLapse_K_m[7] = {-0.0065, 0.0, 0.0010, 0.0028, 0.0, -0.0028, -0.0020};

// The constants of the hydrostatic part (0..86 km) that a tool may round: the
// sea-level temperature and pressure, the gas constant (as R* and M0, so that
// the standard's set keeps the standard's arithmetic bit for bit) and g0. The
// layers' lapse rates and base heights are the standard's in every set.
struct SeaLevelConstants {
  double T0_K;
  double p0_Pa;
  double Rstar_J_kmolK;
  double M0_kg_kmol;
  double g0_m_s2;
};
inline constexpr SeaLevelConstants kStandardConstants{288.15, 101325.0, kRstar_J_kmolK, kM0_kg_kmol, kG0_m_s2};
// English sea-level values as handbooks print them: p0 = 2116.22 lbf/ft^2,
// rho0 = 0.0023769 slug/ft^3, T0 = 518.67 R, g0 = 32.17405 ft/s^2, with the gas
// constant implied by them, R = p0 / (rho0 T0) = 1716.5591567 ft^2/(s^2 R)
// (standard: 1716.5630846, -2.29e-6 relative). SIM 05 of the NESC F-16 cases
// computed its atmosphere from exactly these (docs/results.md, "F-16 cases").
SeaLevelConstants english_sea_level_constants();

// Base temperature and pressure of the seven layers up to 84.852 km' for one
// constant set (from T0, p0 by the equations themselves: continuous bases).
struct LayerBases {
  SeaLevelConstants c;
  double T_K[7];
  double p_Pa[7];
};
LayerBases make_layer_bases(const SeaLevelConstants& c);
// g0 M0 / R* [K/m'], the hydrostatic exponent's factor.
double gmr_K_m(const SeaLevelConstants& c);
// The hydrostatic equations with the given bases, -5 km <= z <= 86 km
// (AtmosphereRangeError outside).
AtmosphereState lower_equations(double z_m, const LayerBases& bases);

// The standard's equations at geometric altitude z.
AtmosphereState equations(double z_m);
// The part above 86 km alone, for 86 km < z <= 1000 km (equations() calls it).
AtmosphereState upper_equations(double z_m);
// Kinetic temperature above 86 km (eqs. 25-31) and its gradient dT/dz [K/m].
double upper_kinetic_temperature_K(double z_m, double* dT_dz_K_m = nullptr);
// Number densities [1/m^3] of N2, O, O2, Ar, He, H above 86 km (table 4 order).
struct UpperComposition {
  double T_K;
  double n_m3[6];
};
UpperComposition upper_composition(double z_m);
}  // namespace us1976

// What sits above 86 km: the standard (default), nothing (tools whose
// atmosphere ends at 86 km and give zero density above, as SIM 04/05 of case 17
// record), or the 86 km molecular-scale temperature held constant with the
// hydrostatic pressure decay continued (as SIM 06 of case 17 records: T and a
// frozen at their 86 km values). A sweep variant; not used by cases 1-16.
enum class Above86km { Standard, Vacuum, Isothermal };

// Which sea-level constants the hydrostatic part (up to 86 km) uses: the
// standard's, or the rounded English handbook set (us1976::english_sea_level_constants).
// Above 86 km the standard's model is used in both (the difference at 86 km is
// the constants' ~1e-6 relative, far below what any case there resolves).
enum class SeaLevelSet { Standard, EnglishHandbook };

// A day that is not the standard one, for Monte-Carlo studies: the air is
// temperature_offset_K warmer at every altitude with the standard pressure
// profile kept (so density follows the gas law, rho T = const at a given
// pressure, and the speed of sound goes with sqrt(T)), then its density is
// scaled by density_factor. Nominal (1, 0): the model is untouched.
struct AtmospherePerturbation {
  double density_factor = 1.0;
  double temperature_offset_K = 0.0;
  bool nominal() const { return density_factor == 1.0 && temperature_offset_K == 0.0; }
  AtmosphereState apply(AtmosphereState s) const;
};

class Atmosphere {
 public:
  enum class Form { Equations, Table };
  static Atmosphere equations();
  // Breakpoints in geometric metres, strictly increasing, inside the model range.
  static Atmosphere table(std::vector<double> breakpoints_m);
  // The NESC-style tables: every step_m from 0 to 1000 km, plus 86 km itself
  // (so the breakpoints below 86 km are those of a table that ends there).
  static Atmosphere table_uniform(double step_m);
  // The same model with another treatment of the region above 86 km.
  Atmosphere with_above_86km(Above86km above) const;
  // The same model (form, breakpoints) with another sea-level constant set.
  Atmosphere with_sea_level(SeaLevelSet set) const;
  // The same model on a perturbed day (AtmospherePerturbation).
  Atmosphere with_perturbation(const AtmospherePerturbation& p) const;

  AtmosphereState at(double h_geometric_m) const;
  Form form() const { return form_; }
  Above86km above_86km() const { return above_; }
  SeaLevelSet sea_level() const { return sea_level_; }
  // The hydrostatic layers' bases and constants this model uses up to 86 km.
  const us1976::LayerBases& layer_bases() const { return bases_; }
  std::string description() const;

 private:
  AtmosphereState unperturbed(double h_m) const;
  AtmosphereState tabulated(double h_m) const;
  AtmosphereState exact(double h_m) const;  // the equations with this model's constants
  void fill_table();
  Form form_ = Form::Equations;
  Above86km above_ = Above86km::Standard;
  SeaLevelSet sea_level_ = SeaLevelSet::Standard;
  AtmospherePerturbation perturbation_;
  us1976::LayerBases bases_ = us1976::make_layer_bases(us1976::kStandardConstants);
  std::vector<double> z_m_;
  std::vector<AtmosphereState> states_;
};

}  // namespace sixdof
