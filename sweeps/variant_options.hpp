// The named implementation choices a run or a sweep selects, parsed from their
// text names (CLI options now, variant spec files later). Each parser throws
// std::invalid_argument naming the bad value and the accepted ones.
#pragma once
#include <string>

#include "core/scenario/simulation.hpp"

namespace sixdof::sweeps {

// "equations" | "table-1000m" | "table-<step>m" (uniform breakpoints from 0 to 86 km),
// each optionally followed by "+english-sea-level" (the rounded English sea-level
// constants) and then "+vacuum-above-86km" / "+isothermal-above-86km".
Atmosphere parse_atmosphere_form(const std::string& text);
// "full" (J2 vector, deflected from the geocentric radius) | "geocentric" (magnitude along -r)
GravityDirection parse_gravity_direction(const std::string& text);
std::string gravity_direction_name(GravityDirection d);
// Every name, "full | geocentric" (help and error texts).
std::string gravity_direction_names();

// "step" (sampled every integration step, the default) | "continuous" | a
// frame in seconds (e.g. "0.01"): sets RunSettings::control_law_continuous and
// control_frame_s. std::invalid_argument for anything else.
void apply_control_law_timing(const std::string& text, RunSettings& settings);
std::string control_law_timing_name(const RunSettings& settings);

// Describes the settings in one line, e.g. "rk4, step 0.005 s, US 1976 equations, gravity full".
std::string describe(const RunSettings& settings);

}  // namespace sixdof::sweeps
