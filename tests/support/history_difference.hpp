// How far one recorded history is from another, relative to the scale of
// what each signal measures: the lane contract's measure (core/lanes/).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include "core/recording/time_history.hpp"

namespace sixdof::test {

// The vector a NESC signal is a component of ("eiPosition_ft" of
// "eiPosition_ft_X"), or the signal itself.
inline std::string vector_of(const std::string& name) {
  if (name == "latitude_deg" || name == "longitude_deg") return "geodetic position angle";
  const std::size_t u = name.rfind('_');
  if (u == std::string::npos) return name;
  static const std::set<std::string> kComponents{"X", "Y", "Z", "Roll", "Pitch", "Yaw", "L", "M", "N"};
  return kComponents.count(name.substr(u + 1)) ? name.substr(0, u) : name;
}

// Worst difference of a lane's history from the scalar one, relative to the
// scale of what each signal measures: the largest magnitude over the run of
// any component of its vector (a component that is zero but for rounding,
// such as the north position of an equatorial flight, is judged against the
// vector's size, not against its own rounding noise). Names and times must
// match exactly.
struct HistoryDifference {
  double relative = 0.0;
  std::string where;
};
inline HistoryDifference history_difference(const TimeHistory& a, const TimeHistory& b) {
  HistoryDifference d;
  if (a.names != b.names || a.time_s != b.time_s || a.columns.size() != b.columns.size()) {
    d.relative = std::numeric_limits<double>::infinity();
    d.where = "signal names, record times or column counts differ";
    return d;
  }
  std::map<std::string, double> scales;
  // Latitude and longitude locate the position: their scale is the angle
  // whose arc is the Earth's radius (1 rad), as the position vector's is that radius.
  scales["geodetic position angle"] = 180.0 / std::numbers::pi;
  for (std::size_t k = 0; k < b.columns.size(); ++k)
    for (double v : b.columns[k]) scales[vector_of(b.names[k])] = std::max(scales[vector_of(b.names[k])], std::abs(v));
  for (std::size_t k = 0; k < a.columns.size(); ++k) {
    const double scale = scales[vector_of(b.names[k])];
    for (std::size_t i = 0; i < a.columns[k].size(); ++i) {
      const double x = a.columns[k][i], y = b.columns[k][i];
      if (std::isnan(x) && std::isnan(y)) continue;  // rows after a failure
      const double diff = std::abs(x - y);
      const double rel = diff == 0.0 ? 0.0 : scale > 0.0 ? diff / scale : std::numeric_limits<double>::infinity();
      if (!(rel <= d.relative)) {
        d.relative = std::isnan(rel) ? std::numeric_limits<double>::infinity() : rel;
        std::ostringstream w;
        w << a.names[k] << " at t = " << a.time_s[i] << ": " << a.columns[k][i] << " vs " << b.columns[k][i]
          << " (scale " << scale << ")";
        d.where = w.str();
      }
    }
  }
  return d;
}

}  // namespace sixdof::test
