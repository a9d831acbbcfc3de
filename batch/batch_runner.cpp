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
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "batch/batch_store.hpp"
#include "batch/lane_packs.hpp"
#include "batch/progress.hpp"
#include "batch/shards.hpp"
#include "core/scenario/run.hpp"
#include "reference/catalog.hpp"
#include "reference/comparison.hpp"
#include "reference/nesc_csv.hpp"

namespace sixdof::batch {
namespace fs = std::filesystem;
namespace {

VariantRow row_of(const sweeps::Variant& v) {
  return {v.case_id, v.integrator, v.step_s, v.atmosphere, v.gravity_direction, v.constants,
          v.recording_lag_frames, v.sample, v.deltas};
}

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

// Writes text to file through "<file>.tmp" and a rename.
void write_text_atomically(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream o(tmp, std::ios::binary);
    o << text;
    o.flush();
    if (!o) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw StoreError(file.string() + ": cannot write (disk full or unwritable directory?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, file, ec);
  if (ec) throw StoreError(file.string() + ": cannot rename into place: " + ec.message());
}

std::string grid_key(const VariantRow& r) {
  std::ostringstream o;
  o << r.integrator << "," << r.step_s << "," << r.atmosphere << "," << r.gravity_direction << "," << r.constants
    << "," << r.recording_lag_frames;
  return o.str();
}

// Puts the order statistics that percentile() reads for p = 0.01, 0.5, 0.99
// (and their upper neighbours) in their sorted positions.
void sort_for_percentiles(std::vector<double>& x) {
  if (x.size() < 2) return;
  std::vector<std::size_t> wanted;
  for (double p : {0.01, 0.5, 0.99}) {
    const auto lo = static_cast<std::size_t>(std::floor((static_cast<double>(x.size()) - 1.0) * p));
    wanted.push_back(lo);
    if (lo + 1 < x.size()) wanted.push_back(lo + 1);
  }
  std::sort(wanted.begin(), wanted.end());
  // Increasing targets, each selected in the part not yet fixed, so earlier
  // placements stay where they are.
  std::size_t start = 0;
  for (std::size_t k : wanted) {
    if (k < start) continue;
    std::nth_element(x.begin() + static_cast<long>(start), x.begin() + static_cast<long>(k), x.end());
    start = k + 1;
  }
}

// Percentile by linear interpolation between order statistics (Hyndman & Fan type 7).
double percentile(std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::nan("");
  const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

BatchReport run_batch(const sweeps::VariantSpec& spec, const reference::Catalog& catalog, const fs::path& data_dir,
                      const fs::path& store_file, const BatchOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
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

  std::optional<BatchStore> store;
  std::vector<VariantStatus> status(variants.size(), VariantStatus::Pending);
  std::vector<Finished> probes;
  if (options.resume && fs::exists(store_file)) {
    if (BatchStore::is_complete(store_file)) throw StoreError(store_file.string() + ": already complete; nothing to resume");
    store.emplace(BatchStore::open_for_resume(store_file, spec.source_text));
    absorb_shards(*store, store_file);  // what the ranks of an interrupted MPI run finished
    status = store->statuses();
    if (status.size() != variants.size()) throw StoreError(store_file.string() + ": variant count differs from the spec");
  } else {
    // The layout (signal names, record grid) of each case comes from running
    // its first variant; that run is a result like any other.
    std::vector<CaseLayout> layouts;
    for (const std::string& id : spec.cases) {
      const auto first = std::find_if(variants.begin(), variants.end(),
                                      [&](const sweeps::Variant& v) { return v.case_id == id; });
      if (first == variants.end()) continue;
      Finished f = run_one(spec, *first, catalog, data_dir, lanes_on);
      const Scenario& s = catalog.find(id);
      // A case whose models cannot even be loaded records no signals: its
      // variants are stored with their status and message only, and the
      // other cases of the batch still run.
      CaseLayout layout{id, f.result.history.names, f.result.history.units, {}};
      const long n = std::lround(s.duration_s / s.record_interval_s);
      for (long k = 0; k <= n; ++k) layout.time_s.push_back(static_cast<double>(k) * s.record_interval_s);
      layouts.push_back(std::move(layout));
      probes.push_back(std::move(f));
    }
    StoreHeader header{options.sixdof_version, options.git_revision, spec.name, spec.source_text, spec.seed, {}};
    for (const sweeps::Dispersion& d : spec.dispersions) header.dispersion_parameters.push_back(d.parameter);
    std::vector<VariantRow> rows;
    for (const sweeps::Variant& v : variants) rows.push_back(row_of(v));
    remove_shards(store_file);
    store.emplace(BatchStore::create(store_file, header, rows, layouts));
    for (Finished& f : probes) {
      store->write_data(f.index, f.result.history);
      store->flush();
      status[f.index] = f.result.ok ? VariantStatus::Ok : VariantStatus::Failed;
      store->write_status(f.index, status[f.index], f.result.status);
    }
    store->flush();
  }

  std::vector<std::size_t> pending;
  std::size_t done = 0, failed = 0;
  for (std::size_t i = 0; i < status.size(); ++i) {
    if (status[i] == VariantStatus::Pending) pending.push_back(i);
    else ++done;
    failed += status[i] == VariantStatus::Failed;
  }
  Progress progress(variants.size(), done, options.quiet);

  // One writer: statuses become durable only after their data has been flushed.
  tbb::concurrent_bounded_queue<std::shared_ptr<Finished>> queue;
  queue.set_capacity(4 * threads + 8);
  std::exception_ptr writer_error;
  std::atomic<bool> writer_failed{false};
  std::thread writer([&] {
    std::vector<std::shared_ptr<Finished>> unflushed;
    auto last_flush = std::chrono::steady_clock::now();
    auto commit = [&] {
      store->flush();
      for (const auto& f : unflushed) {
        const VariantStatus s = f->result.ok ? VariantStatus::Ok : VariantStatus::Failed;
        store->write_status(f->index, s, f->result.status);
        ++done;
        failed += s == VariantStatus::Failed;
      }
      store->flush();
      unflushed.clear();
      last_flush = std::chrono::steady_clock::now();
      progress.stored(done, failed);
    };
    try {
      for (;;) {
        std::shared_ptr<Finished> f;
        queue.pop(f);
        if (!f) break;
        store->write_data(f->index, f->result.history);
        unflushed.push_back(std::move(f));
        const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_flush).count();
        if (unflushed.size() >= 256 || since >= 0.5) commit();
      }
      commit();
    } catch (...) {
      writer_error = std::current_exception();
      writer_failed = true;
      // Drain so that producers never block on a full queue.
      std::shared_ptr<Finished> f;
      do queue.pop(f); while (f);
    }
  });

  // Eligible variants run in lane packs (lane_packs.hpp), the rest alone.
  std::atomic<std::size_t> in_lane_packs{0};
  auto run_unit = [&](const std::vector<std::size_t>& unit) {
    if (writer_failed) return;
    std::optional<std::vector<RunResult>> pack;
    if (unit.size() > 1) pack = run_lane_pack(spec, variants, unit, catalog, data_dir);
    if (pack) in_lane_packs += unit.size();
    for (std::size_t j = 0; j < unit.size(); ++j) {
      const sweeps::Variant& v = variants[unit[j]];
      auto f = std::make_shared<Finished>(pack ? Finished{v.index, std::move((*pack)[j])}
                                               : run_one(spec, v, catalog, data_dir, lanes_on));
      queue.push(std::move(f));
    }
  };
  if (options.partition) {
    // Under MPI the dispenser hands out single variants (batch/mpi_batch.hpp):
    // they run on the scalar path.
    options.partition->run(*store, pending, [&](std::size_t i) { run_unit({i}); });
  } else {
    const std::vector<std::vector<std::size_t>> units = plan_work_units(variants, pending, catalog, lanes_on ? options.lanes : 0);
    tbb::parallel_for(std::size_t{0}, units.size(), [&](std::size_t k) { run_unit(units[k]); });
  }
  queue.push(nullptr);
  writer.join();
  if (writer_error) std::rethrow_exception(writer_error);
  progress.finish();
  if (options.partition && !options.partition->finish(store, done, failed)) return {};

  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ostringstream wall;
  wall << wall_s;
  store->finalize({{"threads", std::to_string(threads)}, {"wall_time_s", wall.str()}, {"host", host_name()},
                   {"variants_run_this_time", std::to_string(pending.size() + probes.size())}});

  BatchReport report;
  report.variants = variants.size();
  report.ran = pending.size() + probes.size();
  report.failed = failed;
  report.in_lane_packs = in_lane_packs;
  report.ok = done - failed;
  report.wall_s = wall_s;
  report.store = store_file;
  const fs::path stem = store_file.parent_path() / store_file.stem();
  report.summary_csv = stem.string() + ".summary.csv";
  write_variant_summary(store_file, data_dir, catalog, report.summary_csv);
  if (spec.samples > 0) {
    report.stats_csv = stem.string() + ".stats.csv";
    write_monte_carlo_statistics(store_file, report.stats_csv);
  }
  return report;
}

void write_variant_summary(const fs::path& store, const fs::path& data_dir, const reference::Catalog& catalog,
                           const fs::path& csv) {
  const std::vector<StoredVariant> variants = read_variants(store);
  const std::vector<std::string> params = read_dispersion_parameters(store);
  // Final-state columns, when the case records them (NESC names).
  static const char* kFinal[] = {"altitudeMsl_ft", "latitude_deg", "longitude_deg", "feVelocity_ft_s_X",
                                 "feVelocity_ft_s_Y", "feVelocity_ft_s_Z", "eulerAngle_deg_Roll",
                                 "eulerAngle_deg_Pitch", "eulerAngle_deg_Yaw"};
  std::vector<std::string> lines(variants.size());
  for (const std::string& id : read_case_ids(store)) {
    const CaseData d = read_case_data(store, id);
    const Scenario& s = catalog.find(id);
    std::vector<std::pair<std::string, TimeHistory>> sims;
    if (s.nesc_folder) sims = reference::load_reference_sims(data_dir, *s.nesc_folder);
    const std::size_t T = d.layout.time_s.size();
    tbb::parallel_for(std::size_t{0}, d.variant_of_row.size(), [&](std::size_t row) {
      const auto vi = static_cast<std::size_t>(d.variant_of_row[row]);
      TimeHistory h;
      h.names = d.layout.signals;
      h.units = d.layout.units;
      h.time_s = d.layout.time_s;
      for (const auto& v : d.values) h.columns.emplace_back(v.begin() + static_cast<long>(row * T), v.begin() + static_cast<long>((row + 1) * T));
      std::ostringstream o;
      o.precision(17);
      for (const char* name : kFinal) {
        const long k = h.find(name);
        o << "," << (k >= 0 ? h.columns[static_cast<std::size_t>(k)].back() : std::nan(""));
      }
      // Monte-Carlo samples are dispersed on purpose: comparing each with the
      // NESC family says little and costs ~10 ms a sample, so only grid
      // variants are compared.
      if (!sims.empty() && variants[vi].status == VariantStatus::Ok && variants[vi].row.sample < 0) {
        const reference::CaseComparison c = reference::compare_case(id, h, sims);
        double worst = 0.0;
        std::string worst_signal;
        for (const auto& sig : c.signals)
          if (sig.tolerance > 0.0 && sig.nearest_dev / sig.tolerance > worst) {
            worst = sig.nearest_dev / sig.tolerance;
            worst_signal = sig.signal;
          }
        o << "," << c.count(reference::SignalComparison::Verdict::Inside) << ","
          << c.count(reference::SignalComparison::Verdict::Outside) << "," << worst_signal << "," << worst;
      } else {
        o << ",,,,";
      }
      lines[vi] = o.str();
    });
  }
  std::ostringstream out;
  out.precision(17);
  out << "variant,case,integrator,step_s,atmosphere,gravity_direction,constants,recording_lag_frames,sample";
  for (const std::string& p : params) out << ",delta:" << p;
  out << ",status,message";
  for (const char* name : kFinal) out << ",final_" << name;
  out << ",signals_inside,signals_outside,worst_signal,worst_deviation_over_tolerance\n";
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const VariantRow& r = variants[i].row;
    std::string msg = variants[i].message;
    std::replace(msg.begin(), msg.end(), ',', ';');
    std::replace(msg.begin(), msg.end(), '\n', ' ');
    out << i << "," << r.case_id << "," << r.integrator << "," << r.step_s << "," << r.atmosphere << ","
        << r.gravity_direction << "," << r.constants << "," << r.recording_lag_frames << "," << r.sample;
    for (double dlt : r.deltas) out << "," << dlt;
    out << "," << to_string(variants[i].status) << "," << msg << lines[i] << "\n";
  }
  write_text_atomically(csv, out.str());
}

void write_monte_carlo_statistics(const fs::path& store, const fs::path& csv) {
  const std::vector<StoredVariant> variants = read_variants(store);
  std::ostringstream out;
  out.precision(17);
  out << "case,grid,signal,unit,time_s,samples,mean,std,p01,p50,p99\n";
  for (const std::string& id : read_case_ids(store)) {
    const CaseData d = read_case_data(store, id);
    const std::size_t T = d.layout.time_s.size();
    std::map<std::string, std::vector<std::size_t>> rows_of_grid;
    for (std::size_t row = 0; row < d.variant_of_row.size(); ++row) {
      const StoredVariant& v = variants[static_cast<std::size_t>(d.variant_of_row[row])];
      if (v.row.sample >= 0 && v.status == VariantStatus::Ok) rows_of_grid[grid_key(v.row)].push_back(row);
    }
    for (const auto& [grid, rows] : rows_of_grid) {
      std::string grid_text = grid;
      std::replace(grid_text.begin(), grid_text.end(), ',', ' ');
      for (std::size_t k = 0; k < d.layout.signals.size(); ++k) {
        std::vector<double> x(rows.size());
        for (std::size_t t = 0; t < T; ++t) {
          double sum = 0.0;
          for (std::size_t i = 0; i < rows.size(); ++i) {
            x[i] = d.values[k][rows[i] * T + t];
            sum += x[i];
          }
          const double n = static_cast<double>(rows.size());
          const double mean = sum / n;
          double ss = 0.0;
          for (double xi : x) ss += (xi - mean) * (xi - mean);
          // Only three order statistics are needed (and their neighbours):
          // partial selection instead of a full sort.
          sort_for_percentiles(x);
          out << id << "," << grid_text << "," << d.layout.signals[k] << "," << d.layout.units[k] << ","
              << d.layout.time_s[t] << "," << rows.size() << "," << mean << ","
              << (rows.size() > 1 ? std::sqrt(ss / (n - 1.0)) : 0.0) << "," << percentile(x, 0.01) << ","
              << percentile(x, 0.50) << "," << percentile(x, 0.99) << "\n";
        }
      }
    }
  }
  write_text_atomically(csv, out.str());
}

}  // namespace sixdof::batch
