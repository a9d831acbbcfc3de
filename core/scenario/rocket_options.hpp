// The case-17 modelling choices the tools differed on (docs/case17.md), as
// run settings: selectable from the CLI (--inertia-rate-term) and swept.
#pragma once
#include <string>
#include <string_view>

namespace sixdof {

enum class InertiaRateTerm { Omitted, Half, Full };
// How the aero moment about the MRC reaches the CM (sweep variants of docs/case17.md):
// Transfer (the README's cross product), None (moments used as if about the CM),
// ReversedArm (the arm with the wrong sign: M_mrc + r_(mrc->cm) x F).
enum class MomentTransfer { Transfer, None, ReversedArm };

struct RocketOptions {
  InertiaRateTerm inertia_rate = InertiaRateTerm::Omitted;
  MomentTransfer moment_transfer = MomentTransfer::Transfer;
  // Shift every event by this much [s] (the continuity test of the event handling).
  double event_shift_s = 0.0;
};

inline constexpr InertiaRateTerm kInertiaRateTerms[] = {InertiaRateTerm::Omitted, InertiaRateTerm::Half,
                                                       InertiaRateTerm::Full};
// "omitted" | "half" | "full"; std::invalid_argument otherwise.
InertiaRateTerm inertia_rate_term_from_name(std::string_view name);
const char* inertia_rate_term_name(InertiaRateTerm k);
// Every name, "a | b | c" (help and error texts).
std::string inertia_rate_term_names();

}  // namespace sixdof
