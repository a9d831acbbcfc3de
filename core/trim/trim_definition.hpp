// The three definitions of "straight and level" that the NESC tools trimmed
// the F-16 to (NASA/TM-2015-218675 F-16 cases; CASES.md case 11 t0 rates).
// A named value so that a sweep can select it (RunSettings::trim_definition).
#pragma once
#include <string>
#include <string_view>

namespace sixdof {

enum class TrimDefinition {
  // w_IB_B = 0: the body does not rotate in inertial space at t0 (SIM 2).
  ZeroInertialRate,
  // w_IB_B = Earth rate in body axes + the pitch rate that keeps the nose on
  // the curved horizon (transport rate about body y only; SIM 4).
  FollowEarthCurvaturePitch,
  // w_NB_B = 0: all three rates hold the attitude fixed in the local NED
  // frame, which turns at Earth rate + transport rate (SIM 5).
  HoldLocalLevel,
};

inline constexpr TrimDefinition kTrimDefinitions[] = {TrimDefinition::ZeroInertialRate,
                                                     TrimDefinition::FollowEarthCurvaturePitch,
                                                     TrimDefinition::HoldLocalLevel};

// "zero-inertial-rate", "follow-earth-curvature-pitch", "hold-local-level".
std::string_view trim_definition_name(TrimDefinition d);
// Every name, "a | b | c" (help and error texts).
std::string trim_definition_names();
// Inverse of trim_definition_name; std::invalid_argument naming the value otherwise.
TrimDefinition trim_definition_from_name(std::string_view name);

}  // namespace sixdof
