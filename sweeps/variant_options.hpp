// The named implementation choices a run or a sweep selects, parsed from their
// text names (CLI options now, variant spec files later). Each parser throws
// std::invalid_argument naming the bad value and the accepted ones.
#pragma once
#include <string>

#include "core/scenario/simulation.hpp"

namespace sixdof::sweeps {

// "equations" | "table-1000m" | "table-<step>m" (uniform breakpoints from 0 to 86 km)
Atmosphere parse_atmosphere_form(const std::string& text);
// "full" (J2 vector, deflected from the geocentric radius) | "geocentric" (magnitude along -r)
GravityDirection parse_gravity_direction(const std::string& text);
std::string gravity_direction_name(GravityDirection d);

// Describes the settings in one line, e.g. "rk4, step 0.005 s, US 1976 equations, gravity full".
std::string describe(const RunSettings& settings);

}  // namespace sixdof::sweeps
