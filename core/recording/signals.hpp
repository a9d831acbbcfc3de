// The S-119 / NESC signals sixdof records, with the reference files' exact
// column names and English units (every signal any published SIM file has for
// cases 1-10). Conversion from the SI observation happens here, at the edge.
#pragma once
#include "core/recording/time_history.hpp"

namespace sixdof {

struct Observation;

TimeHistory make_nesc_atmospheric_history();
void record_nesc_atmospheric(TimeHistory& history, const Observation& o);

}  // namespace sixdof
