#include "batch/case_runs_store.hpp"

#include <cmath>

#include "batch/batch_store.hpp"

namespace sixdof::batch {

std::vector<double> record_times_s(const Scenario& s, std::size_t stride) {
  std::vector<double> t;
  const long n = std::lround(s.duration_s / s.record_interval_s);
  for (long k = 0; k <= n; k += static_cast<long>(stride)) t.push_back(static_cast<double>(k) * s.record_interval_s);
  return t;
}

void write_case_runs_store(const std::filesystem::path& file, const std::vector<CaseRun>& runs,
                           const sweeps::GridPoint& grid, const std::string& sixdof_version,
                           const std::string& git_revision, const std::string& description) {
  StoreHeader header;
  header.sixdof_version = sixdof_version;
  header.git_revision = git_revision;
  header.spec_name = "check";
  header.kind = "check";  // what the report tells a check's cases from a sweep by
  header.spec_toml = description;
  std::vector<VariantRow> rows;
  std::vector<CaseLayout> layouts;
  for (const CaseRun& run : runs) {
    const Scenario& s = *run.scenario;
    VariantRow row;
    row.case_id = s.id;
    row.index = rows.size();
    row.grid = grid;
    row.grid[sweeps::GridAxisId::Step] =
        sweeps::grid_number_text(run.settings.step_from_scenario ? s.default_step_s : run.settings.step_s);
    rows.push_back(row);
    const TimeHistory& h = run.result.history;
    layouts.push_back(CaseLayout{s.id, h.names, h.units, record_times_s(s), 1});
  }
  BatchStore store = BatchStore::create(file, header, rows, layouts);
  for (std::size_t c = 0; c < store.chunks().size(); ++c) {
    const CaseRun& run = runs.at(store.chunks()[c].variants.at(0));
    store.store_chunk(c, {VariantOutcome{&run.result.history, run.result.ok ? VariantStatus::Ok : VariantStatus::Failed,
                                         run.result.status}});
  }
  store.finalize(RunAttributes{});
}

}  // namespace sixdof::batch
