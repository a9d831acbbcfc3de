// Test hook for the write-protocol fault tests (tests/batch/test_store_faults.cpp,
// docs/reliability.md): with SIXDOF_TEST_KILL_AT="<point>:<n>" the process
// kills itself with SIGKILL the n-th time (from 1) it passes <point>. The
// points are the instants between the steps of the store's protocol:
//   journal-created   create(): the journal exists, the store not yet
//   record-torn       a journal record half written
//   chunk-stored      a chunk's record whole in the journal
//   assembling        finalize(): some chunks in "<store>.assembling"
//   renamed           finalize(): the finished store in place, journal still there
//   summaries         the store finished, the CSV summaries not yet written
// Without the variable, a point costs one branch on a cached flag.
#pragma once

namespace sixdof::batch {

void fault_point(const char* point);

}  // namespace sixdof::batch
