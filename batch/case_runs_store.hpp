// The cases of one `sixdof check` (or `compare`) as a single store in the
// batch layout (batch_store.hpp, docs/batch.md): one variant per case, so
// that `export`, `report` and h5py read it as they read a sweep's.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "batch/case_runner.hpp"
#include "sweeps/grid_axes.hpp"

namespace sixdof::batch {

// Writes the finished store `file` (through the store's own crash-safe
// protocol), every case at the grid point `grid` (the run's settings as a
// variant spec words them; "0", the case's own step, is recorded as that
// step). A case that recorded nothing is stored with its status and
// message and no signals. StoreError naming the file on failure.
void write_case_runs_store(const std::filesystem::path& file, const std::vector<CaseRun>& runs,
                           const sweeps::GridPoint& grid, const std::string& sixdof_version,
                           const std::string& git_revision, const std::string& description);

// The record times of a case: every record_interval_s up to duration_s,
// every stride-th of them.
std::vector<double> record_times_s(const Scenario& scenario, std::size_t stride = 1);

}  // namespace sixdof::batch
