// Axis labels from NESC S-119 signal names: "altitudeMsl_ft" -> "altitude
// MSL [ft]", "bodyAngularRateWrtEi_rad_s_Roll" -> "body roll rate wrt
// inertial [rad/s]". A name is <quantity>[_<unit tokens>][_<component>];
// the quantity's words come from a table of the names NESC and sixdof
// record, else from splitting the camelCase name; the unit tokens read as
// numerator then denominators ("slug_ft3" -> "slug/ft³").
#pragma once
#include <string>

namespace sixdof::report {

struct SignalLabel {
  std::string quantity;  // "altitude MSL"
  std::string unit;      // "ft"; empty for a dimensionless signal (mach)
  std::string axis() const { return unit.empty() ? quantity : quantity + " [" + unit + "]"; }
};

SignalLabel signal_label(const std::string& signal);
// signal_label(signal).axis(); "time" is "time [s]".
std::string axis_label(const std::string& signal);

}  // namespace sixdof::report
