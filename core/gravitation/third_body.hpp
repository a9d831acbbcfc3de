// Third-body (Sun, Moon) point-mass perturbations in the Earth-centred
// inertial frame, with the ephemeris as an interface.
//
// Acceleration of the vehicle relative to the Earth's centre due to body P
// (direct minus indirect term; the Earth is accelerated by P as well):
//   a = GM_P [ (r_EP - r_EB)/|r_EP - r_EB|^3 - r_EP/|r_EP|^3 ]
// (Montenbruck & Gill, Satellite Orbits, 2000, eq. 3.37.)
//
// Ephemeris: positions of the Sun and the Moon from the Earth's centre,
// J2000/ICRS axes [m], at a TDB instant. ErfaEphemeris uses ERFA's analytic
// series: eraEpv00 (Earth from VSOP2000 fitted to DE405: a few km, i.e.
// ~3e-8 of the Sun's distance) and eraMoon98 (Meeus's truncation of
// ELP-2000/82: a few arcseconds, ~10 km, ~2.5e-5 of the Moon's distance).
// The NESC/JEOD runs used JPL DE405 (ORBITAL_CASES.md §1.6). The error in the
// perturbation scales with the relative position error times the tidal term
// (2 GM r / d^3: 5e-7 m/s^2 Sun, 1.2e-6 m/s^2 Moon at LEO): ~2e-14 m/s^2 for
// the Sun and ~3e-11 m/s^2 for the Moon, i.e. ~1e-5 m and ~1e-2 m of position
// over 8 h (1/2 a t^2). The ERFA series are referred to ICRS axes; J2000 mean
// equator differs by the frame bias (23 mas = 1.1e-7 rad), a negligible
// rotation of the perturbation.
// A JPL-file implementation of Ephemeris can be plugged in unchanged.
//
// InterpolatedEphemeris: the Sun and the Moon at t seconds after a run's
// epoch from a lazily built Chebyshev cache of an Ephemeris (both bodies; the
// orbital cases use 1 h segments of degree 8). The error bound, derived from
// the segment length and the degree, and the effect on an 8 h end state are
// tested in tests/orbital/test_time_model_cache.cpp. One instance per flight.
#pragma once
#include <memory>

#include "core/earth/orientation.hpp"
#include "core/math/chebyshev.hpp"
#include "core/math/types.hpp"

namespace sixdof {

class Ephemeris {
 public:
  virtual ~Ephemeris() = default;
  virtual Vector3 r_ES_I(const JulianDate& tdb) const = 0;  // Earth centre -> Sun [m]
  virtual Vector3 r_EM_I(const JulianDate& tdb) const = 0;  // Earth centre -> Moon [m]
};

class ErfaEphemeris final : public Ephemeris {
 public:
  Vector3 r_ES_I(const JulianDate& tdb) const override;
  Vector3 r_EM_I(const JulianDate& tdb) const override;
};

// Earth centre -> Sun and -> Moon [m], J2000/ICRS axes, at one instant.
struct SunMoonPositions {
  Vector3 r_ES_I, r_EM_I;
};
SunMoonPositions sun_moon_positions(const Ephemeris& ephemeris, const TimeScales& time, double t_s);

class InterpolatedEphemeris {
 public:
  // Shares the (immutable, thread-safe) ephemeris; the cache itself is not.
  InterpolatedEphemeris(std::shared_ptr<const Ephemeris> ephemeris, const TimeScales& time,
                        const ChebyshevSettings& settings);
  SunMoonPositions at(double t_s);

 private:
  ChebyshevSegments<6> positions_;  // Sun xyz, Moon xyz [m]
};

Vector3 third_body_acceleration_I(const Vector3& r_EB_I, const Vector3& r_EP_I, double mu_P_m3_s2);

}  // namespace sixdof
