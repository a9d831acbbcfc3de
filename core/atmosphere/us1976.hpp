// U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562), lower part, 0-86 km
// geometric (-5 km allowed below sea level, as the standard's tables start
// there). Two forms, as the NESC tools used them:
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
inline constexpr double kMaxAltitude_m = 86000.0;
double geopotential_from_geometric_m(double z_m);
// The standard's equations at geometric altitude z.
AtmosphereState equations(double z_m);
}  // namespace us1976

class Atmosphere {
 public:
  enum class Form { Equations, Table };
  static Atmosphere equations();
  // Breakpoints in geometric metres, strictly increasing, inside the model range.
  static Atmosphere table(std::vector<double> breakpoints_m);
  // The NESC-style tables: every step_m from 0 to 86 km.
  static Atmosphere table_uniform(double step_m);

  AtmosphereState at(double h_geometric_m) const;
  Form form() const { return form_; }
  std::string description() const;

 private:
  Form form_ = Form::Equations;
  std::vector<double> z_m_;
  std::vector<AtmosphereState> states_;
};

}  // namespace sixdof
