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
  const JulianDate ut1 = time_.ut1(t_s);
  double m[3][3];
  eraPmat76(tt.jd1, tt.jd2, m);
  s.P = from_erfa(m);
  eraNut80(tt.jd1, tt.jd2, &s.dpsi_rad, &s.deps_rad);
  s.mean_obliquity_rad = eraObl80(tt.jd1, tt.jd2);
  eraNumat(s.mean_obliquity_rad, s.dpsi_rad, s.deps_rad, m);
  s.N = from_erfa(m);
  s.gmst_rad = eraGmst82(ut1.jd1, ut1.jd2);
  s.equation_of_equinoxes_rad = s.dpsi_rad * std::cos(s.mean_obliquity_rad);
  s.gast_rad = eraAnp(s.gmst_rad + s.equation_of_equinoxes_rad);
  const double c = std::cos(s.gast_rad), sn = std::sin(s.gast_rad);
  Matrix3 R3;
  R3 << c, sn, 0.0, -sn, c, 0.0, 0.0, 0.0, 1.0;
  s.R_EI = R3 * s.N * s.P;
  return s;
}

}  // namespace sixdof
