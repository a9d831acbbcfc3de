// The definition of an orbital check case (NESC 2015 orbital set = JEOD
// SIM_dyncomp, ORBITAL_CASES.md), in SI, as reference/catalog_orbital.cpp
// reads it from reference/cases/orbit-*.toml. Held by Scenario::kind (Orbital).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/earth/orientation.hpp"
#include "core/math/chebyshev.hpp"
#include "core/math/euler_sequences.hpp"
#include "core/math/types.hpp"

namespace sixdof {

enum class OrbitalGravity { InverseSquare, SphericalHarmonics };
enum class OrbitalAtmosphere { Off, ConstantDensity, Met2 };
enum class OrbitalEphemeris { None, Erfa };
// How the time-only models (Earth orientation, Sun and Moon positions) are
// evaluated at each derivative: from a per-flight Chebyshev cache of their
// slow parts (GMST stays analytic; OrbitalDefinition::time_model_cache; the
// error bounds in tests/orbital/test_time_model_cache.cpp), or by ERFA
// directly every time (the reference the cache is tested against).
enum class OrbitalTimeModels { Interpolated, Direct };
// LvlhHeld: w_IB_B = (inertial rate of LVLH, body axes) + w_LB_B.
// Inertial: w_IB_B = R_BL w_IB_L, a given inertial rate (0 in 8A/9A/9C).
enum class OrbitalRateMode { LvlhHeld, Inertial };

// A body-fixed force [N] (through the CM) or torque [N m] over [start, end).
struct BodyPulse {
  enum class Kind { Force, Torque } kind = Kind::Force;
  double start_s = 0.0, end_s = 0.0;
  Vector3 vector_B = Vector3::Zero();
};

struct OrbitalDefinition {
  // Time and Earth (ORBITAL_CASES.md §1.2, §1.3)
  CalendarUtc epoch_utc;
  TimeScaleOffsets time_offsets;
  OrbitalTimeModels time_models = OrbitalTimeModels::Interpolated;  // [orbit] time_models
  // 1 h segments of degree 8: errors at the rounding level (~1e-15 rad,
  // Moon ~1e-6 m; the Sun at its direct series' own ~1 m rounding), while
  // building costs 9 direct evaluations an hour against 14,400 derivatives.
  ChebyshevSettings time_model_cache{3600.0, 8};
  double gm_m3_s2 = 0.0;
  double earth_rotation_rate_rad_s = 0.0;
  double equatorial_radius_m = 0.0;   // gravity-field reference radius and ellipsoid a
  double inverse_flattening = 0.0;    // ellipsoid for altitude and geodetic outputs
  double sun_gm_m3_s2 = 0.0, moon_gm_m3_s2 = 0.0;

  // Models
  OrbitalGravity gravity = OrbitalGravity::InverseSquare;
  int gravity_degree = 0;             // degree = order for SphericalHarmonics
  std::string gravity_field_file;     // relative to <data>/models/
  bool sun_gravity = false, moon_gravity = false;
  OrbitalEphemeris ephemeris = OrbitalEphemeris::None;
  OrbitalAtmosphere atmosphere = OrbitalAtmosphere::Off;
  double constant_density_kg_m3 = 0.0;
  double f107_sfu = 0.0, f107_average_sfu = 0.0, geomagnetic_ap = 0.0;
  bool atmosphere_corotates = true;
  bool drag = false;
  double drag_cd = 0.0, drag_area_m2 = 0.0;
  bool gravity_gradient_torque = false;

  // Vehicle
  std::string vehicle_name;
  std::string inertia_model;          // DAVE-ML, relative to <data>/models/ (overrides: Scenario::overrides)

  // Initial state (J2000) and attitude w.r.t. LVLH
  Vector3 r_EB_I_m = Vector3::Zero(), v_EB_I_m_s = Vector3::Zero();
  EulerAngles attitude_BL;
  EulerSequence attitude_sequence = EulerSequence::Yaw321;
  OrbitalRateMode rate_mode = OrbitalRateMode::LvlhHeld;
  Vector3 w_LB_B_rad_s = Vector3::Zero();  // LvlhHeld: body rate relative to LVLH, body axes
  Vector3 w_IB_L_rad_s = Vector3::Zero();  // Inertial: body rate w.r.t. inertial, LVLH axes

  std::vector<BodyPulse> pulses;
  EulerSequence output_euler_sequence = EulerSequence::Yaw321;
  double integration_step_s = 1.0;    // the case's default fixed step (see orbital_flight.hpp)
  std::vector<std::string> log_constants;  // case 1: planetary constants recorded as columns
};

}  // namespace sixdof
