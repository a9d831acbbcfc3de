#include "core/earth/orientation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <erfa.h>
#include <erfam.h>

namespace sixdof {
namespace {

Matrix3 from_erfa(const double m[3][3]) {
  Matrix3 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = m[i][j];
  return R;
}

}  // namespace

TimeScales::TimeScales(const CalendarUtc& e, const TimeScaleOffsets& offsets) : offsets_(offsets) {
  const int status = eraDtf2d("UTC", e.year, e.month, e.day, e.hour, e.minute, e.second, &epoch_utc_.jd1,
                              &epoch_utc_.jd2);
  if (status < 0) {
    std::ostringstream m;
    m << "invalid UTC epoch " << e.year << "-" << e.month << "-" << e.day << " " << e.hour << ":" << e.minute << ":"
      << e.second << " (eraDtf2d status " << status << ")";
    throw std::invalid_argument(m.str());
  }
}

JulianDate TimeScales::shifted(double dt_s) const {
  // Keep jd1 the whole epoch day so that jd2 carries the fraction precisely.
  return JulianDate{epoch_utc_.jd1, epoch_utc_.jd2 + dt_s / ERFA_DAYSEC};
}

EarthOrientationState EarthOrientation::at(double t_s) const {
  EarthOrientationState s;
  const JulianDate tt = time_.tt(t_s);
  double m[3][3];
  eraPmat76(tt.jd1, tt.jd2, m);
  s.P = from_erfa(m);
  eraNut80(tt.jd1, tt.jd2, &s.dpsi_rad, &s.deps_rad);
  s.mean_obliquity_rad = eraObl80(tt.jd1, tt.jd2);
  eraNumat(s.mean_obliquity_rad, s.dpsi_rad, s.deps_rad, m);
  s.N = from_erfa(m);
  s.gmst_rad = gmst_rad(t_s);
  s.equation_of_equinoxes_rad = s.dpsi_rad * std::cos(s.mean_obliquity_rad);
  const EarthRotation r = compose(SlowPart{s.N * s.P, s.equation_of_equinoxes_rad}, s.gmst_rad);
  s.gast_rad = r.gast_rad;
  s.R_EI = r.R_EI;
  return s;
}

EarthOrientation::SlowPart EarthOrientation::slow_part(double t_s) const {
  const EarthOrientationState s = at(t_s);
  return SlowPart{s.N * s.P, s.equation_of_equinoxes_rad};
}

double EarthOrientation::gmst_rad(double t_s) const {
  const JulianDate ut1 = time_.ut1(t_s);
  return eraGmst82(ut1.jd1, ut1.jd2);
}

EarthRotation EarthOrientation::compose(const SlowPart& slow, double gmst_rad) {
  EarthRotation r;
  r.gast_rad = eraAnp(gmst_rad + slow.equation_of_equinoxes_rad);
  const double c = std::cos(r.gast_rad), sn = std::sin(r.gast_rad);
  Matrix3 R3;
  R3 << c, sn, 0.0, -sn, c, 0.0, 0.0, 0.0, 1.0;
  r.R_EI = R3 * slow.NP;
  return r;
}

EarthRotation EarthOrientation::rotation(double t_s) const {
  const EarthOrientationState s = at(t_s);
  return EarthRotation{s.R_EI, s.gast_rad};
}

InterpolatedEarthOrientation::InterpolatedEarthOrientation(const EarthOrientation& direct,
                                                           const ChebyshevSettings& settings)
    : direct_(direct), slow_(settings, [d = direct](double t_s) {
        const EarthOrientation::SlowPart s = d.slow_part(t_s);
        ChebyshevSegments<10>::Sample v;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) v[3 * i + j] = s.NP(i, j);
        v[9] = s.equation_of_equinoxes_rad;
        return v;
      }) {}

EarthRotation InterpolatedEarthOrientation::rotation(double t_s) {
  const ChebyshevSegments<10>::Sample v = slow_(t_s);
  EarthOrientation::SlowPart s;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.NP(i, j) = v[3 * i + j];
  s.equation_of_equinoxes_rad = v[9];
  return EarthOrientation::compose(s, direct_.gmst_rad(t_s));
}

}  // namespace sixdof
