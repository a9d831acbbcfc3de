#include "core/scenario/orbital_flight.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/earth/lvlh.hpp"
#include "core/atmosphere/met.hpp"
#include "core/gravitation/gravitation.hpp"
#include "core/gravitation/gravity_coefficients.hpp"
#include "core/gravitation/gravity_gradient.hpp"
#include "core/recording/orbital_signals.hpp"

namespace sixdof {
namespace {

// MET 2.0 (core/atmosphere/met.hpp, docs/met.md) as JEOD ran it for the NESC
// orbital suite: the JEOD variant with the Sun from the UTC time (JEOD's MET
// computed the Sun internally, not from DE405: MET.md §8), geodetic altitude,
// latitude and east longitude on the case's ellipsoid, constant F10.7, its
// 162-day mean and Ap from the case file.
// MET is defined for 90-2500 km geodetic altitude only (MET.md §2, §4.11).
// Outside it: in a drag case the run stops with MetRangeError (a density
// there would be an invented model); in an output-only case (drag off, e.g.
// the 6C/6D burns climbing above 2500 km) airDensity_kg_m3 and
// ambientTemperature_dgK are recorded as NaN ("no model value"), never 0 and
// never extrapolated. docs/orbital.md, tests/orbital/test_orbital_met.cpp.
constexpr double kMetMinAltitude_m = 90e3;
constexpr double kMetMaxAltitude_m = 2500e3;

OrbitalSignalLayout layout_of(const OrbitalDefinition& d) {
  OrbitalSignalLayout L;
  L.density = d.atmosphere == OrbitalAtmosphere::ConstantDensity || d.atmosphere == OrbitalAtmosphere::Met2;
  L.temperature = d.atmosphere == OrbitalAtmosphere::Met2;
  L.constants = d.log_constants;
  L.euler_sequence = d.output_euler_sequence;
  return L;
}

PlanetaryConstants constants_of(const OrbitalDefinition& d) {
  return PlanetaryConstants{d.gm_m3_s2,           d.equatorial_radius_m,         d.inverse_flattening,
                            d.earth_rotation_rate_rad_s, d.equatorial_radius_m, d.sun_gm_m3_s2,
                            d.moon_gm_m3_s2};
}

}  // namespace

OrbitalModels load_orbital_models(const Scenario& scenario, const std::filesystem::path& data_dir) {
  const OrbitalDefinition& d = scenario.orbital();
  const std::filesystem::path models = data_dir / "models";
  OrbitalModels m;
  m.mass = load_mass_properties(models / d.inertia_model, scenario.overrides.inertia);
  if (d.gravity == OrbitalGravity::SphericalHarmonics)
    m.harmonics = std::make_shared<const SphericalHarmonicGravity>(read_gravity_coefficients(
        models / d.gravity_field_file, d.gravity_degree, d.gm_m3_s2, d.equatorial_radius_m));
  if (d.sun_gravity || d.moon_gravity) {
    if (d.ephemeris != OrbitalEphemeris::Erfa)
      throw std::invalid_argument("Sun or Moon gravitation needs an ephemeris (environment.ephemeris)");
    m.ephemeris = std::make_shared<const ErfaEphemeris>();
  }
  return m;
}

OrbitalFlight::OrbitalFlight(const OrbitalDefinition& def, const OrbitalModels& models,
                             std::optional<State13> given_initial_state)
    : given_initial_state_(std::move(given_initial_state)),
      def_(def),
      models_(models),
      orientation_(TimeScales(def.epoch_utc, def.time_offsets), def.earth_rotation_rate_rad_s),
      ellipsoid_{"wgs84-orbital", def.equatorial_radius_m, 1.0 / def.inverse_flattening,
                 def.earth_rotation_rate_rad_s} {
  inertia_inv_B_ = models.mass.inertia_B_kg_m2.inverse();
  if (def.time_models == OrbitalTimeModels::Interpolated) {
    cached_orientation_.emplace(orientation_, def.time_model_cache);
    if (models.ephemeris) cached_sun_moon_.emplace(models.ephemeris, orientation_.time(), def.time_model_cache);
  }
  if (def.drag && def.atmosphere == OrbitalAtmosphere::Off)
    throw std::invalid_argument("drag needs an atmosphere (environment.atmosphere is \"off\")");
}

State13 OrbitalFlight::initial_state() const {
  if (given_initial_state_) return *given_initial_state_;
  const Vector3& r = def_.r_EB_I_m;
  const Vector3& v = def_.v_EB_I_m_s;
  const Matrix3 R_LI = dcm_lvlh_from_inertial(r, v);
  const Matrix3 R_BL = dcm_from_euler(def_.attitude_sequence, def_.attitude_BL);
  const Matrix3 R_BI = R_BL * R_LI;
  const Vector3 w_IB_B = def_.rate_mode == OrbitalRateMode::LvlhHeld
                             ? Vector3(R_BI * lvlh_rate_I(r, v) + def_.w_LB_B_rad_s)
                             : Vector3(R_BL * def_.w_IB_L_rad_s);
  return pack_state(r, v, Quaternion(R_BI.transpose()).normalized(), w_IB_B);
}

OrbitalObservation OrbitalFlight::evaluate(double t, const State13& x, bool for_output) const {
  const OrbitalDefinition& d = def_;
  OrbitalObservation o;
  o.t_s = t;
  o.r_EB_I = StateView::r_EB_I(x);
  o.v_EB_I = StateView::v_EB_I(x);
  o.w_IB_B = StateView::w_IB_B(x);
  // Stage quaternions are not unit length; use the normalised rotation.
  o.R_BI = StateView::q_IB(x).normalized().toRotationMatrix().transpose();

  const bool needs_air = d.drag || (for_output && d.atmosphere != OrbitalAtmosphere::Off);
  const bool needs_earth = for_output || models_.harmonics || needs_air;
  if (needs_earth) {
    o.earth = earth_rotation(t);
    o.has_earth = true;
    o.r_EB_E = o.earth.R_EI * o.r_EB_I;
  }
  if (models_.harmonics) o.g_planet_I = o.earth.R_EI.transpose() * models_.harmonics->acceleration_E(o.r_EB_E);
  else o.g_planet_I = inverse_square_acceleration(o.r_EB_I, d.gm_m3_s2);

  if (models_.ephemeris) {
    const SunMoonPositions p = sun_moon(t);
    if (d.sun_gravity) o.a_third_body_I += third_body_acceleration_I(o.r_EB_I, p.r_ES_I, d.sun_gm_m3_s2);
    if (d.moon_gravity) o.a_third_body_I += third_body_acceleration_I(o.r_EB_I, p.r_EM_I, d.moon_gm_m3_s2);
  }

  if (for_output || needs_air) o.position = geodetic_from_ecef(ellipsoid_, o.r_EB_E);
  if (needs_air) {
    switch (d.atmosphere) {
      case OrbitalAtmosphere::ConstantDensity:
        o.density_kg_m3 = d.constant_density_kg_m3;
        o.has_atmosphere = true;
        break;
      case OrbitalAtmosphere::Met2: {
        const double h = o.position.h_m;
        if (!(h >= kMetMinAltitude_m && h <= kMetMaxAltitude_m)) {
          if (d.drag)
            throw MetRangeError("MET 2.0 drag: geodetic altitude " + std::to_string(h / 1e3) + " km at t = " +
                                std::to_string(t) + " s is outside MET's 90-2500 km");
          o.density_kg_m3 = std::numeric_limits<double>::quiet_NaN();
          o.temperature_K = std::numeric_limits<double>::quiet_NaN();
          o.has_atmosphere = false;
          break;
        }
        const MetState s = met2(met_inputs(t, o.position));
        o.density_kg_m3 = s.density_kg_m3;
        o.temperature_K = s.temperature_K;
        o.has_atmosphere = true;
        break;
      }
      case OrbitalAtmosphere::Off: break;
    }
  }
  const double m = models_.mass.mass_kg;
  if (d.drag) {
    // Air co-rotating with the Earth about the Earth-fixed z axis.
    const Vector3 w_IE_I = o.earth.R_EI.transpose() * orientation_.omega_IE_E();
    const Vector3 v_rel_I = d.atmosphere_corotates ? Vector3(o.v_EB_I - w_IE_I.cross(o.r_EB_I)) : o.v_EB_I;
    o.a_drag_I = -0.5 * o.density_kg_m3 * d.drag_cd * d.drag_area_m2 / m * v_rel_I.norm() * v_rel_I;
  }
  o.force_pulse_B_N = active_force_B_;
  if (d.gravity_gradient_torque)
    o.gg_torque_B_Nm = gravity_gradient_torque_B(o.R_BI * o.r_EB_I, models_.mass.inertia_B_kg_m2, d.gm_m3_s2);
  o.torque_B_Nm = o.gg_torque_B_Nm + active_torque_B_;
  o.a_EB_I = o.g_planet_I + o.a_third_body_I + o.a_drag_I + o.R_BI.transpose() * active_force_B_ / m;
  return o;
}

EarthRotation OrbitalFlight::earth_rotation(double t) const {
  return cached_orientation_ ? cached_orientation_->rotation(t) : orientation_.rotation(t);
}

SunMoonPositions OrbitalFlight::sun_moon(double t) const {
  return cached_sun_moon_ ? cached_sun_moon_->at(t) : sun_moon_positions(*models_.ephemeris, orientation_.time(), t);
}

void OrbitalFlight::operator()(double t, const State13& x, State13& dxdt) const {
  const OrbitalObservation o = evaluate(t, x, false);
  dxdt = rigid_body_derivative(x, o.a_EB_I, o.torque_B_Nm, models_.mass.inertia_B_kg_m2, inertia_inv_B_);
}

double OrbitalFlight::next_event_after(double t) const {
  double next = std::numeric_limits<double>::infinity();
  for (const BodyPulse& p : def_.pulses) {
    if (p.start_s > t && p.start_s < next) next = p.start_s;
    if (p.end_s > t && p.end_s < next) next = p.end_s;
  }
  return next;
}

void OrbitalFlight::apply_event(double t, State13&) {
  // The pulses active over [t, next edge): start <= t < end.
  active_force_B_.setZero();
  active_torque_B_.setZero();
  for (const BodyPulse& p : def_.pulses)
    if (p.start_s <= t && t < p.end_s) (p.kind == BodyPulse::Kind::Force ? active_force_B_ : active_torque_B_) += p.vector_B;
}

MetInputs OrbitalFlight::met_inputs(double t, const Geodetic& p) const {
  MetInputs in;
  in.altitude_m = p.h_m;
  in.geodetic_latitude_rad = p.lat_rad;
  in.longitude_rad = p.lon_rad;
  const JulianDate utc = orientation_.time().utc(t);
  const MetUtc u = met_utc_from_julian_date(utc.jd1, utc.jd2);
  in.year = u.year;
  in.day_of_year = u.day_of_year;
  in.utc_seconds = u.utc_seconds;
  in.f107_sfu = def_.f107_sfu;
  in.f107_average_sfu = def_.f107_average_sfu;
  in.ap = def_.geomagnetic_ap;
  in.geomagnetic_index = MetGeomagneticIndex::Ap;
  in.sun_source = MetSunSource::FromTime;
  in.variant = MetVariant::Jeod;
  return in;
}

bool OrbitalFlight::records_atmosphere() const { return layout_of(def_).density; }

TimeHistory OrbitalFlight::make_history() const { return make_orbital_history(layout_of(def_)); }

void OrbitalFlight::record(TimeHistory& h, double t, const State13& x) const {
  record_orbital(h, layout_of(def_), observe(t, x), def_.gm_m3_s2, constants_of(def_));
}

RunResult simulate_orbital(const Scenario& scenario, const RunSettings& settings,
                           const std::filesystem::path& data_dir) {
  const OrbitalDefinition& def = scenario.orbital();
  const OrbitalModels models = load_orbital_models(scenario, data_dir);
  OrbitalFlight flight(def, models,
                       scenario.given_initial ? std::optional<State13>(scenario.given_initial->x) : std::nullopt);
  return run_flight(flight, scenario.duration_s, scenario.record_interval_s, settings, flight.make_history());
}

}  // namespace sixdof
