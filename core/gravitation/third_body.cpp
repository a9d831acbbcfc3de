#include "core/gravitation/third_body.hpp"

#include <erfa.h>
#include <erfam.h>

namespace sixdof {

Vector3 ErfaEphemeris::r_ES_I(const JulianDate& tdb) const {
  double pvh[2][3], pvb[2][3];
  // Status +1 only warns that the date is outside 1900-2100; not the case here.
  eraEpv00(tdb.jd1, tdb.jd2, pvh, pvb);
  // pvh: heliocentric Earth [au]; the Sun from the Earth is its negative.
  return -ERFA_DAU * Vector3(pvh[0][0], pvh[0][1], pvh[0][2]);
}

Vector3 ErfaEphemeris::r_EM_I(const JulianDate& tdb) const {
  double pv[2][3];
  eraMoon98(tdb.jd1, tdb.jd2, pv);  // geocentric Moon [au], GCRS
  return ERFA_DAU * Vector3(pv[0][0], pv[0][1], pv[0][2]);
}

SunMoonPositions sun_moon_positions(const Ephemeris& ephemeris, const TimeScales& time, double t_s) {
  const JulianDate tdb = time.tdb(t_s);
  return SunMoonPositions{ephemeris.r_ES_I(tdb), ephemeris.r_EM_I(tdb)};
}

InterpolatedEphemeris::InterpolatedEphemeris(std::shared_ptr<const Ephemeris> ephemeris, const TimeScales& time,
                                             const ChebyshevSettings& settings)
    : positions_(settings, [eph = std::move(ephemeris), time](double t_s) {
        const SunMoonPositions p = sun_moon_positions(*eph, time, t_s);
        return ChebyshevSegments<6>::Sample{p.r_ES_I.x(), p.r_ES_I.y(), p.r_ES_I.z(),
                                            p.r_EM_I.x(), p.r_EM_I.y(), p.r_EM_I.z()};
      }) {}

SunMoonPositions InterpolatedEphemeris::at(double t_s) {
  const ChebyshevSegments<6>::Sample v = positions_(t_s);
  return SunMoonPositions{Vector3(v[0], v[1], v[2]), Vector3(v[3], v[4], v[5])};
}

Vector3 third_body_acceleration_I(const Vector3& r_EB_I, const Vector3& r_EP_I, double mu_P) {
  const Vector3 d = r_EP_I - r_EB_I;
  const double dn = d.norm(), pn = r_EP_I.norm();
  return mu_P * (d / (dn * dn * dn) - r_EP_I / (pn * pn * pn));
}

}  // namespace sixdof
