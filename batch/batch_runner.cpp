#include "batch/batch_runner.hpp"

#include <tbb/concurrent_queue.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <future>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "batch/batch_store.hpp"
#include "batch/case_runs_store.hpp"
#include "batch/fault_points.hpp"
#include "batch/lane_packs.hpp"
#include "batch/progress.hpp"
#include "batch/shards.hpp"
#include "batch/statistics.hpp"
#include "batch/store_lock.hpp"
#include "core/scenario/run.hpp"
#include "io/atomic_file.hpp"
#include "io/csv.hpp"
#include "reference/catalog.hpp"
#include "reference/comparison.hpp"
#include "reference/nesc_csv.hpp"

namespace sixdof::batch {
namespace fs = std::filesystem;
namespace {

struct Finished {
  std::size_t index = 0;
  RunResult result;
};

// lanes: an eligible variant runs through the lane kernels (run_alone).
Finished run_one(const sweeps::VariantSpec& spec, const sweeps::Variant& v, const reference::Catalog& catalog,
                 const fs::path& data_dir, bool lanes) {
  Finished f;
  f.index = v.index;
  // No exception crosses the task boundary: any failure is the variant's status.
  try {
    auto [scenario, settings] = sweeps::materialize(spec, v, catalog.find(v.case_id), data_dir);
    f.result = run_alone(scenario, settings, data_dir, lanes);
  } catch (const std::exception& e) {
    f.result.ok = false;
    f.result.status = e.what();
  }
  return f;
}

std::string host_name() {
  char buf[256] = {};
  return gethostname(buf, sizeof buf - 1) == 0 ? buf : "?";
}

// The grid point as one text (a map key, and the stats CSV's grid field).
std::string grid_key(const VariantRow& r) { return sweeps::grid_point_text(r.grid); }

// The record times of one signal that a statistics task holds at once.
constexpr std::size_t kStatisticsBytes = 32u << 20;

// The store's directory must exist and be writable before any variant runs.
void check_store_path(const fs::path& store_file) {
  const fs::path dir = store_file.parent_path().empty() ? fs::path(".") : store_file.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw StoreError(store_file.string() + ": the directory " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw StoreError(store_file.string() + ": cannot write in " + dir.string() + ": " + std::strerror(errno));
  if (fs::exists(store_file, ec) && fs::is_directory(store_file, ec))
    throw StoreError(store_file.string() + ": is a directory");
}

// A batch never silently replaces a file it did not make for this spec.
void refuse_overwrite(const fs::path& store_file, const sweeps::VariantSpec& spec) {
  std::optional<StoreReader> existing;
  try {
    existing.emplace(store_file);
  } catch (const StoreError& e) {
    throw StoreError(store_file.string() + ": exists and is not a store this sixdof can continue (" + e.what() +
                     "); --force replaces it");
  }
  if (existing->spec_toml() != spec.source_text)
    throw StoreError(store_file.string() + ": holds the results of another spec; --force replaces it");
  if (!existing->complete()) {
    std::size_t done = 0;
    const auto vs = existing->variants();
    for (const StoredVariant& v : vs) done += v.status != VariantStatus::Pending;
    throw StoreError(store_file.string() + ": holds an unfinished run of this spec (" + std::to_string(done) + " of " +
                     std::to_string(vs.size()) + " variants stored); --resume finishes it, --force starts over");
  }
}

bool missing_or_older(const fs::path& file, const fs::path& than) {
  std::error_code ec;
  const auto t = fs::last_write_time(file, ec);
  return ec || t < fs::last_write_time(than);
}

// The layout (signal names, record grid) of each case comes from running a
// variant of it: the first of each grid point until one records (a grid
// point may fail before its first record, e.g. a step that does not divide
// the record interval). Those runs are results like any other.
std::vector<CaseLayout> probe_layouts(const sweeps::VariantSpec& spec, const std::vector<sweeps::Variant>& variants,
                                      const reference::Catalog& catalog, const fs::path& data_dir, bool lanes_on,
                                      std::map<std::size_t, RunResult>& probes) {
  std::vector<CaseLayout> layouts;
  for (const std::string& id : spec.cases) {
    std::set<std::string> grid_points_tried;
    std::optional<CaseLayout> layout;
    for (const sweeps::Variant& v : variants) {
      if (v.case_id != id || !grid_points_tried.insert(grid_key(v)).second) continue;
      Finished f = run_one(spec, v, catalog, data_dir, lanes_on);
      const bool recorded = !f.result.history.names.empty();
      if (recorded) layout = CaseLayout{id, f.result.history.names, f.result.history.units, {}};
      probes.emplace(v.index, std::move(f.result));
      if (recorded) break;
    }
    if (grid_points_tried.empty()) continue;  // no variant of this case (--sample of another)
    // A case whose models cannot even be loaded records no signals: its
    // variants are stored with their status and message only, and the
    // other cases of the batch still run.
    if (!layout) layout = CaseLayout{id, {}, {}, {}};
    if (!spec.record.empty() && !layout->signals.empty()) {
      CaseLayout kept{id, {}, {}, {}};
      for (const std::string& name : spec.record) {
        const auto at = std::find(layout->signals.begin(), layout->signals.end(), name);
        if (at == layout->signals.end()) {
          std::string all;
          for (const std::string& n : layout->signals) all += (all.empty() ? "" : ", ") + n;
          throw sweeps::SpecError("record: case " + id + " records no signal '" + name + "' (it records " + all + ")");
        }
        kept.signals.push_back(name);
        kept.units.push_back(layout->units[static_cast<std::size_t>(at - layout->signals.begin())]);
      }
      layout = std::move(kept);
    }
    const Scenario& s = catalog.find(id);
    layout->record_stride = sweeps::record_stride(spec, s);
    layout->time_s = record_times_s(s, layout->record_stride);
    layouts.push_back(std::move(*layout));
  }
  return layouts;
}

// A chunk's results, compressed, on their way to the writer.
struct EncodedChunk {
  std::size_t position = 0;
  std::vector<unsigned char> bytes;
  std::size_t variants = 0, failed = 0;
};

}  // namespace

void require_batch_kind(const sweeps::VariantSpec& spec, const std::string& command) {
  if (command == "mc" && spec.samples <= 0)
    throw std::invalid_argument("mc: the spec has no [monte_carlo] section with samples > 0");
  if (command == "sweep" && spec.samples > 0)
    throw std::invalid_argument("sweep: the spec has a [monte_carlo] section; use 'sixdof mc'");
}

BatchReport run_batch(const sweeps::VariantSpec& spec, const reference::Catalog& catalog, const fs::path& data_dir,
                      const fs::path& store_file, const BatchOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  // Lanes: packs of options.lanes, and the eligible variants that run alone
  // through the same kernels (lane_packs.hpp); off with --no-lanes (lanes 1)
  // and with stop_outside_tables (the packs have no per-lane excursion slot).
  const bool lanes_on = options.lanes >= 2 && !spec.stop_outside_tables;
  std::vector<sweeps::Variant> variants = sweeps::expand(spec);
  if (options.sample) {
    if (*options.sample < 0 || *options.sample >= spec.samples)
      throw sweeps::SpecError("--sample " + std::to_string(*options.sample) + ": the spec has samples 0.." +
                              std::to_string(spec.samples - 1));
    std::vector<sweeps::Variant> only;
    for (sweeps::Variant& v : variants)
      if (v.sample == *options.sample) {
        v.index = only.size();
        only.push_back(std::move(v));
      }
    variants = std::move(only);
  }
  const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));

  check_store_path(store_file);
  const StoreLock lock(store_file);  // before anything reads or writes the store
  BatchReport report;
  report.variants = variants.size();
  report.store = store_file;
  const fs::path stem = store_file.parent_path() / store_file.stem();
  report.summary_csv = stem.string() + ".summary.csv";
  if (spec.samples > 0) report.stats_csv = stem.string() + ".stats.csv";
  Progress progress(variants.size(), 0, options.quiet);
  auto write_summaries = [&](const StoreReader& reader) {
    const std::string summary = variant_summary_csv(reader, data_dir, catalog, &progress);
    const std::string stats = spec.samples > 0 ? monte_carlo_statistics_csv(reader, &progress) : std::string();
    return std::pair{summary, stats};
  };
  auto save_summaries = [&](const std::pair<std::string, std::string>& texts) {
    fault_point("summaries");
    io::write_file_atomically(report.summary_csv, texts.first, "summary");  // one error naming the file on a full disk
    if (!report.stats_csv.empty()) io::write_file_atomically(report.stats_csv, texts.second, "summary");
  };

  std::optional<BatchStore> store;
  std::map<std::size_t, RunResult> probes;
  if (options.resume && fs::exists(store_file) && BatchStore::is_complete(store_file)) {
    // Finished: only the summaries may be missing (a kill or a full disk
    // after the store was renamed into place): regenerated when missing or
    // older than the store.
    const StoreReader reader(store_file);
    if (reader.spec_toml() != spec.source_text)
      throw StoreError(store_file.string() + ": the store was made from a different spec; --resume needs the same spec file");
    // A kill between the rename and the journal's removal leaves it behind.
    for (const fs::path& stale : {journal_path(store_file), fs::path(store_file.string() + ".assembling")}) fs::remove(stale);
    if (missing_or_older(report.summary_csv, store_file) ||
        (!report.stats_csv.empty() && missing_or_older(report.stats_csv, store_file)))
      save_summaries(write_summaries(reader));
    for (const StoredVariant& v : reader.variants()) {
      report.ok += v.status == VariantStatus::Ok;
      report.failed += v.status == VariantStatus::Failed;
    }
    report.wall_s = seconds();
    return report;
  }
  if (options.resume && fs::exists(store_file)) {
    store.emplace(BatchStore::open_for_resume(store_file, spec.source_text));
    absorb_shards(*store, store_file);  // what the ranks of an interrupted MPI run finished
    if (store->statuses().size() != variants.size())
      throw StoreError(store_file.string() + ": variant count differs from the spec");
  } else {
    if (fs::exists(store_file) && !options.force) refuse_overwrite(store_file, spec);
    const std::vector<CaseLayout> layouts = probe_layouts(spec, variants, catalog, data_dir, lanes_on, probes);
    StoreHeader header{options.sixdof_version, options.git_revision, spec.name, spec.source_text, spec.seed, {}, ""};
    for (const sweeps::Dispersion& d : spec.dispersions) header.dispersion_parameters.push_back(d.parameter);
    std::map<std::string, std::vector<double>> nominals_of_case;
    for (const std::string& id : spec.cases)
      for (const sweeps::Dispersion& d : spec.dispersions)
        nominals_of_case[id].push_back(sweeps::nominal_value(d.parameter, catalog.find(id), data_dir));
    std::vector<VariantRow> rows;
    for (const sweeps::Variant& v : variants) {
      rows.push_back(v);
      rows.back().nominals = nominals_of_case[v.case_id];
    }
    remove_shards(store_file);
    store.emplace(BatchStore::create(store_file, header, rows, layouts));
  }

  const std::vector<std::size_t> pending = store->pending_chunks();
  std::size_t done = 0, failed = 0;
  for (VariantStatus s : store->statuses()) {
    done += s != VariantStatus::Pending;
    failed += s == VariantStatus::Failed;
  }
  const std::size_t done_before = done;
  progress.start(variants.size(), done);

  // One writer appends the chunks to the journal; the workers compress them.
  tbb::concurrent_bounded_queue<std::shared_ptr<EncodedChunk>> queue;
  queue.set_capacity(2 * threads + 2);
  std::exception_ptr writer_error;
  std::atomic<bool> writer_failed{false};
  std::thread writer([&] {
    try {
      for (;;) {
        std::shared_ptr<EncodedChunk> e;
        queue.pop(e);
        if (!e) break;
        store->commit_chunk(e->position, e->bytes);
        fault_point("chunk-stored");
        done += e->variants;
        failed += e->failed;
        progress.stored(done, failed);
      }
    } catch (...) {
      writer_error = std::current_exception();
      writer_failed = true;
      // Drain so that producers never block on a full queue.
      std::shared_ptr<EncodedChunk> e;
      do queue.pop(e); while (e);
    }
  });

  // A chunk's variants: eligible ones in lane packs (lane_packs.hpp), the rest alone.
  std::atomic<std::size_t> in_lane_packs{0};
  const int lanes = lanes_on ? options.lanes : 0;
  const auto cancelled = [&] { return options.cancel && options.cancel->load(); };
  auto run_chunk = [&](std::size_t position) {
    if (writer_failed || cancelled()) return;
    const StoreChunk& chunk = store->chunks()[position];
    std::vector<RunResult> results(chunk.variants.size());
    std::map<std::size_t, std::size_t> slot;
    for (std::size_t j = 0; j < chunk.variants.size(); ++j) slot[chunk.variants[j]] = j;
    const std::vector<std::vector<std::size_t>> units = plan_work_units(variants, chunk.variants, catalog, lanes);
    tbb::parallel_for(std::size_t{0}, units.size(), [&](std::size_t u) {
      const std::vector<std::size_t>& unit = units[u];
      // A layout probe is reused where its variant runs alone anyway; in a
      // pack it runs again (the same bits: lane_packs.hpp), so that it
      // does not leave its pack a lane short.
      if (auto p = probes.find(unit.front()); unit.size() == 1 && p != probes.end()) {
        results[slot.at(unit.front())] = std::move(p->second);
        return;
      }
      std::optional<std::vector<RunResult>> pack;
      if (unit.size() > 1) pack = run_lane_pack(spec, variants, unit, catalog, data_dir);
      if (pack) in_lane_packs += unit.size();
      for (std::size_t k = 0; k < unit.size(); ++k)
        results[slot.at(unit[k])] = pack ? std::move((*pack)[k])
                                         : run_one(spec, variants[unit[k]], catalog, data_dir, lanes_on).result;
    });
    auto e = std::make_shared<EncodedChunk>();
    e->position = position;
    e->variants = results.size();
    std::vector<VariantOutcome> outcomes;
    for (const RunResult& r : results) {
      outcomes.push_back({&r.history, r.ok ? VariantStatus::Ok : VariantStatus::Failed, r.status});
      e->failed += !r.ok;
    }
    e->bytes = store->encode_chunk(position, outcomes);
    queue.push(std::move(e));
  };
  if (options.partition) {
    options.partition->run(*store, pending, run_chunk);
  } else {
    tbb::parallel_for(std::size_t{0}, pending.size(), [&](std::size_t k) { run_chunk(pending[k]); });
  }
  queue.push(nullptr);
  writer.join();
  if (writer_error) std::rethrow_exception(writer_error);
  progress.finish();
  if (cancelled() && done < variants.size())
    throw BatchCancelled(store_file.string() + ": interrupted with " + std::to_string(done) + " of " +
                         std::to_string(variants.size()) + " variants stored; resume finishes it");
  if (options.partition && !options.partition->finish(store, done, failed)) return {};

  report.variants_s = seconds();
  report.ran = done - done_before;
  report.failed = failed;
  report.in_lane_packs = in_lane_packs;
  report.ok = done - failed;
  // The store is assembled (an I/O-bound copy of the journal's chunks) in
  // a thread of its own while the statistics and summaries (CPU-bound) are
  // computed from the journal; it takes its /run attributes when they are
  // done, so that the stored wall time covers them.
  std::optional<StoreReader> reader(std::in_place, store_file);  // before the assembly renames anything
  std::promise<RunAttributes> run_attributes;
  std::shared_future<RunAttributes> run_known = run_attributes.get_future().share();
  std::exception_ptr assembly_error;
  std::thread assembler([&] {
    try {
      store->finalize([&] { return run_known.get(); },
                      [&](std::size_t k, std::size_t n) {
                        if (k == n) progress.phase("store assembled: chunk", k, n);
                      });
    } catch (...) {
      assembly_error = std::current_exception();
    }
  });
  std::pair<std::string, std::string> summaries;
  try {
    summaries = write_summaries(*reader);
  } catch (...) {
    run_attributes.set_exception(std::current_exception());
    assembler.join();
    throw;
  }
  reader.reset();
  report.summaries_s = seconds() - report.variants_s;
  run_attributes.set_value({threads, seconds(), host_name(), report.ran});
  assembler.join();
  if (assembly_error) std::rethrow_exception(assembly_error);
  report.assembly_s = seconds() - report.variants_s - report.summaries_s;
  save_summaries(summaries);
  report.wall_s = seconds();
  return report;
}

std::string variant_summary_csv(const StoreReader& store, const fs::path& data_dir, const reference::Catalog& catalog,
                                Progress* progress) {
  const std::vector<StoredVariant> variants = store.variants();
  const std::vector<std::string> params = store.dispersion_parameters();
  // Final-state columns, when the case records them (NESC names).
  static const char* kFinal[] = {"altitudeMsl_ft", "latitude_deg", "longitude_deg", "feVelocity_ft_s_X",
                                 "feVelocity_ft_s_Y", "feVelocity_ft_s_Z", "eulerAngle_deg_Roll",
                                 "eulerAngle_deg_Pitch", "eulerAngle_deg_Yaw"};
  std::vector<std::string> lines(variants.size());
  const std::vector<std::string> ids = store.case_ids();
  for (std::size_t c = 0; c < ids.size(); ++c) {
    const std::string& id = ids[c];
    if (progress) progress->phase("summary: case", c, ids.size());
    const CaseRows rows = store.case_rows(id);
    const std::size_t T = rows.layout.time_s.size();
    // The final record of each final-state signal, for every row at once.
    std::vector<std::vector<double>> finals(std::size(kFinal));
    tbb::parallel_for(std::size_t{0}, std::size(kFinal), [&](std::size_t k) {
      const auto& names = rows.layout.signals;
      if (T > 0 && std::find(names.begin(), names.end(), kFinal[k]) != names.end())
        finals[k] = store.column(id, {kFinal[k]}, T - 1).front();
    });
    const Scenario& s = catalog.find(id);
    std::vector<std::pair<std::string, TimeHistory>> sims;
    if (s.nesc_folder) sims = reference::load_reference_sims(data_dir, *s.nesc_folder);
    tbb::parallel_for(std::size_t{0}, rows.variant_of_row.size(), [&](std::size_t row) {
      const auto vi = static_cast<std::size_t>(rows.variant_of_row[row]);
      std::ostringstream o;
      o.precision(17);
      for (const auto& f : finals) o << "," << (f.empty() ? std::nan("") : f[row]);
      // Monte-Carlo samples are dispersed on purpose: comparing each with the
      // NESC family says little and costs ~10 ms a sample, so only grid
      // variants are compared.
      if (!sims.empty() && variants[vi].status == VariantStatus::Ok && variants[vi].row.sample < 0) {
        const reference::CaseComparison cmp = reference::compare_case(id, store.history(vi), sims);
        const reference::SignalComparison* w = cmp.worst();
        o << "," << cmp.count(reference::SignalComparison::Verdict::Inside) << ","
          << cmp.count(reference::SignalComparison::Verdict::Outside) << "," << (w ? w->signal : std::string()) << ","
          << (w ? w->nearest_dev / w->tolerance : 0.0);
      } else {
        o << ",,,,";
      }
      lines[vi] = o.str();
    });
  }
  if (progress) progress->phase("summary: case", ids.size(), ids.size());
  std::ostringstream out;
  out.precision(17);
  out << "variant,case";
  for (const sweeps::GridAxis& axis : sweeps::kGridAxes) out << "," << axis.key;
  out << ",sample";
  for (const std::string& p : params) out << ",delta:" << p;
  out << ",status,message";
  for (const char* name : kFinal) out << ",final_" << name;
  out << ",signals_inside,signals_outside,worst_signal,worst_deviation_over_tolerance\n";
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const VariantRow& r = variants[i].row;
    std::string msg = variants[i].message;
    std::replace(msg.begin(), msg.end(), ',', ';');
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    out << i << "," << r.case_id;
    for (const std::string& value : r.grid.values()) out << "," << io::csv_field(value);  // "table:0,1000,..." holds commas
    out << "," << r.sample;
    for (double dlt : r.deltas) out << "," << dlt;
    out << "," << to_string(variants[i].status) << "," << msg << lines[i] << "\n";
  }
  return out.str();
}

std::string monte_carlo_statistics_csv(const StoreReader& store, Progress* progress) {
  const std::vector<StoredVariant> variants = store.variants();
  std::ostringstream out;
  out.precision(17);
  out << "case,grid,signal,unit,time_s,samples,mean,std,p01,p50,p99\n";
  const std::vector<std::string> ids = store.case_ids();
  for (const std::string& id : ids) {
    const CaseRows d = store.case_rows(id);
    const std::size_t T = d.layout.time_s.size(), signals = d.layout.signals.size();
    std::map<std::string, std::vector<std::size_t>> rows_of_grid;
    for (std::size_t row = 0; row < d.variant_of_row.size(); ++row) {
      const StoredVariant& v = variants[static_cast<std::size_t>(d.variant_of_row[row])];
      if (v.row.sample >= 0 && v.status == VariantStatus::Ok) rows_of_grid[grid_key(v.row)].push_back(row);
    }
    if (rows_of_grid.empty()) continue;
    // In parallel over signals (each task holds one signal, rows x T); the
    // text is put together in the fixed order case, grid, signal, time.
    std::vector<std::string> grid_texts;  // the grid key as one CSV field
    for (const auto& [grid, rows] : rows_of_grid) {
      grid_texts.push_back(grid);
      std::replace(grid_texts.back().begin(), grid_texts.back().end(), ',', ' ');
    }
    std::vector<std::vector<std::string>> text(signals, std::vector<std::string>(rows_of_grid.size()));
    std::atomic<std::size_t> finished{0};
    // Each task holds record times of one signal, time-major, at most
    // kStatisticsBytes at once: with more samples than that holds for all
    // times, the chunks are read once per block of times (memory bounded,
    // time growing) rather than memory growing with the sample count.
    const std::size_t R = d.variant_of_row.size();
    const std::size_t block = std::clamp<std::size_t>(kStatisticsBytes / (sizeof(double) * std::max<std::size_t>(R, 1)), 1, T);
    tbb::parallel_for(std::size_t{0}, signals, [&](std::size_t k) {
      std::vector<std::ostringstream> o(rows_of_grid.size());
      for (auto& stream : o) stream.precision(17);
      for (std::size_t t0 = 0; t0 < T; t0 += block) {
        const std::size_t t1 = std::min(T, t0 + block);
        const std::vector<double> by_time = store.signal_columns(id, d.layout.signals[k], t0, t1);
        std::size_t g = 0;
        for (const auto& [grid, rows] : rows_of_grid) {
          const std::string& grid_text = grid_texts[g];
          std::vector<double> x(rows.size());
          for (std::size_t t = t0; t < t1; ++t) {
            const double* at_t = by_time.data() + (t - t0) * R;
            for (std::size_t i = 0; i < rows.size(); ++i) x[i] = at_t[rows[i]];
            const SampleStatistics st = sample_statistics(x);
            o[g] << id << "," << grid_text << "," << d.layout.signals[k] << "," << d.layout.units[k] << ","
                 << d.layout.time_s[t] << "," << rows.size() << "," << st.mean << "," << st.std << ","
                 << st.p01_p50_p99[0] << "," << st.p01_p50_p99[1] << "," << st.p01_p50_p99[2] << "\n";
          }
          ++g;
        }
      }
      for (std::size_t g = 0; g < o.size(); ++g) text[k][g] = o[g].str();
      if (progress) progress->phase("statistics: signal", ++finished, signals);
    });
    for (std::size_t g = 0; g < rows_of_grid.size(); ++g)
      for (std::size_t k = 0; k < signals; ++k) out << text[k][g];
  }
  return out.str();
}

void write_variant_summary(const fs::path& store, const fs::path& data_dir, const reference::Catalog& catalog,
                           const fs::path& csv) {
  io::write_file_atomically(csv, variant_summary_csv(StoreReader(store), data_dir, catalog, nullptr), "summary");
}

void write_monte_carlo_statistics(const fs::path& store, const fs::path& csv) {
  io::write_file_atomically(csv, monte_carlo_statistics_csv(StoreReader(store), nullptr), "summary");
}

}  // namespace sixdof::batch
