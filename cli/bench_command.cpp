// sixdof bench: the standard performance workloads (docs/performance.md).
// A benchmark program, not a test: it measures and prints, asserts nothing.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>
#include <tbb/global_control.h>
#include <unistd.h>

#include <fstream>

#include "batch/batch_runner.hpp"
#include "batch/case_runner.hpp"
#include "cli/commands.hpp"
#include "core/lanes/atmospheric_pack.hpp"
#include "core/scenario/run.hpp"
#include "reference/catalog.hpp"
#include "reference/data_dir.hpp"

namespace sixdof::cli {
namespace fs = std::filesystem;
namespace {

struct Measurement {
  std::string workload;
  double steps_per_s = 0.0;    // integration steps per second (all threads together)
  double threads = 1;
  double wall_s = 0.0;
  std::string note;
  double derivatives_per_s = 0.0;  // derivative evaluations per second (RK4: 4 per step, recording excluded)
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// One case run again and again on one thread for at least min_s.
Measurement scalar(const reference::Catalog& catalog, const fs::path& data, const std::string& id, double min_s) {
  Measurement m;
  m.workload = id + "-rk4-scalar";
  const Scenario& s = catalog.find(id);
  if (!s.runnable) {
    m.note = "not runnable yet";
    return m;
  }
  RunSettings rs;
  rs.step_s = s.category == "orbital" ? 1.0 : 0.01;  // 100 Hz atmospheric, 1 Hz orbital
  rs.step_from_scenario = false;
  const double steps_per_run = s.duration_s / rs.step_s;
  long runs = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (seconds_since(t0) < min_s || runs == 0) {
    const RunResult r = run_scenario(s, rs, data);
    if (!r.ok) {
      m.note = "failed: " + r.status;
      return m;
    }
    ++runs;
  }
  m.wall_s = seconds_since(t0);
  m.steps_per_s = runs * steps_per_run / m.wall_s;
  m.derivatives_per_s = 4.0 * m.steps_per_s;
  std::ostringstream n;
  n << runs << " runs of " << steps_per_run << " RK4 steps at " << rs.step_s << " s, recording included";
  m.note = n.str();
  return m;
}

// W Monte-Carlo samples of a sphere/brick case (velocity dispersed), as the
// batch engine materializes them, for the lane workloads.
struct Samples {
  std::vector<Scenario> scenarios;
  RunSettings settings;
};
Samples samples_of(const reference::Catalog& catalog, const fs::path& data, const std::string& id, int w,
                   double step_s) {
  sweeps::VariantSpec spec;
  spec.cases = {id};
  spec.steps_s = {step_s};
  spec.samples = w;
  spec.seed = 1;
  sweeps::Dispersion d;
  d.parameter = "initial.velocity_ned_ft_s.E";
  d.sigma = 10.0;
  spec.dispersions.push_back(d);
  Samples out;
  for (const sweeps::Variant& v : sweeps::expand(spec)) {
    auto [s, rs] = sweeps::materialize(spec, v, catalog.find(id), data);
    out.settings = resolved_settings(s, rs);
    out.scenarios.push_back(std::move(s));
  }
  return out;
}

// The scalar workload of the same case as lane packs of W: per pack, load
// the W vehicles and run them in lockstep (recording included), again and
// again on one thread for at least min_s.
Measurement lanes_run(const reference::Catalog& catalog, const fs::path& data, const std::string& id, int w,
                      double min_s) {
  Measurement m;
  m.workload = id + "-rk4-lanes";
  const Samples smp = samples_of(catalog, data, id, w, 0.01);
  const double steps_per_pack = w * catalog.find(id).duration_s / 0.01;
  long packs = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (seconds_since(t0) < min_s || packs == 0) {
    std::vector<Vehicle> vehicles;
    for (const Scenario& s : smp.scenarios) vehicles.push_back(load_vehicle(s, data));
    std::vector<const Scenario*> sp;
    std::vector<const Vehicle*> vp;
    for (std::size_t l = 0; l < vehicles.size(); ++l) {
      sp.push_back(&smp.scenarios[l]);
      vp.push_back(&vehicles[l]);
    }
    const std::vector<RunResult> r = lanes::simulate_pack(sp, vp, smp.settings);
    for (const RunResult& x : r)
      if (!x.ok) {
        m.note = "failed: " + x.status;
        return m;
      }
    ++packs;
  }
  m.wall_s = seconds_since(t0);
  m.steps_per_s = packs * steps_per_pack / m.wall_s;
  m.derivatives_per_s = 4.0 * m.steps_per_s;
  std::ostringstream n;
  n << packs << " packs of " << w << " lanes x " << steps_per_pack / w << " RK4 steps at 0.01 s, recording included";
  m.note = n.str();
  return m;
}

// One derivative evaluation of the case at its initial state, scalar
// (w = 1: AtmosphericFlight) or for a pack of w lanes; n evaluations timed.
Measurement derivative(const reference::Catalog& catalog, const fs::path& data, const std::string& id, int w,
                       long n) {
  Measurement m;
  m.workload = id + (w == 1 ? "-derivative-scalar" : "-derivative-lanes" + std::to_string(w));
  const Samples smp = samples_of(catalog, data, id, std::max(w, 1), 0.01);
  std::vector<Vehicle> vehicles;
  for (const Scenario& s : smp.scenarios) vehicles.push_back(load_vehicle(s, data));
  volatile double sink = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  if (w == 1) {
    AtmosphericFlight f(smp.scenarios[0], vehicles[0], smp.settings);
    const State13 x = f.initial_state();
    State13 d;
    for (long i = 0; i < n; ++i) f(0.0, x, d);
    sink = d(3);
  } else {
    std::vector<const Scenario*> sp;
    std::vector<const Vehicle*> vp;
    for (std::size_t l = 0; l < vehicles.size(); ++l) {
      sp.push_back(&smp.scenarios[l]);
      vp.push_back(&vehicles[l]);
    }
    sink = lanes::pack_derivatives(sp, vp, smp.settings, n).back()(3);
  }
  (void)sink;
  m.wall_s = seconds_since(t0);
  m.derivatives_per_s = static_cast<double>(n) * w / m.wall_s;
  std::ostringstream note;
  note << n << " evaluations" << (w > 1 ? " of the pack" : "") << ", " << std::setprecision(3)
       << 1e9 / m.derivatives_per_s << " ns per lane-derivative";
  m.note = note.str();
  return m;
}

Measurement batch_mc(const reference::Catalog& catalog, const fs::path& data, int samples, int threads, bool hdf5,
                     bool quiet) {
  Measurement m;
  std::ostringstream name;
  name << "atmos-09-mc" << samples << "-" << threads << "t" << (hdf5 ? "-hdf5" : "-memory");
  m.workload = name.str();
  m.threads = threads;
  std::ostringstream spec_text;
  spec_text << "name = \"bench\"\ncases = [\"atmos-09\"]\n[grid]\nintegrator = [\"rk4\"]\nstep_s = [0.01]\n"
            << "[monte_carlo]\nsamples = " << samples << "\nseed = 1\n[[monte_carlo.dispersion]]\n"
            << "parameter = \"initial.velocity_ned_ft_s.E\"\ndistribution = \"normal\"\nsigma = 10.0\n";
  const fs::path dir = fs::temp_directory_path() / ("sixdof_bench_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path spec_file = dir / "bench.toml";
  { std::ofstream(spec_file) << spec_text.str(); }
  const sweeps::VariantSpec spec = sweeps::read_variant_spec(spec_file, catalog, data);
  const double steps = samples * catalog.find("atmos-09").duration_s / 0.01;
  const auto t0 = std::chrono::steady_clock::now();
  if (hdf5) {
    batch::BatchOptions o;
    o.threads = threads;
    o.quiet = quiet;
    batch::run_batch(spec, catalog, data, dir / "bench.h5", o);
  } else {
    // The same variants through the executor without any store.
    const auto variants = sweeps::expand(spec);
    std::vector<Scenario> scenarios;
    std::vector<RunSettings> settings;
    for (const auto& v : variants) {
      auto [s, rs] = sweeps::materialize(spec, v, catalog.find(v.case_id), data);
      scenarios.push_back(std::move(s));
      settings.push_back(rs);
    }
    std::vector<const Scenario*> ptrs;
    for (const Scenario& s : scenarios) ptrs.push_back(&s);
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    batch::run_cases(ptrs, settings.front(), data);
  }
  m.wall_s = seconds_since(t0);
  m.steps_per_s = steps / m.wall_s;
  fs::remove_all(dir);
  std::ostringstream n;
  n << samples << " samples x " << steps / samples << " RK4 steps, " << (hdf5 ? "HDF5 store + summaries" : "no output");
  m.note = n.str();
  return m;
}

}  // namespace

int cmd_bench(const CommonOptions& opt, bool json, bool with_mc10k) {
  const reference::Catalog catalog = load_catalog(opt);
  const fs::path data = reference::resolve_data_dir(opt.data_dir, SIXDOF_DEFAULT_DATA_DIR);
  std::vector<Measurement> ms;
  for (const char* id : {"atmos-02", "atmos-09", "atmos-11", "orbit-03B"}) ms.push_back(scalar(catalog, data, id, 1.0));
  ms.push_back(lanes_run(catalog, data, "atmos-09", lanes::default_lanes(), 1.0));
  ms.push_back(derivative(catalog, data, "atmos-09", 1, 400000));
  for (int w : {2, 4, 8}) ms.push_back(derivative(catalog, data, "atmos-09", w, 400000 / w));
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  for (int t : {1, static_cast<int>(cores)}) {
    ms.push_back(batch_mc(catalog, data, 200, t, false, true));
    ms.push_back(batch_mc(catalog, data, 200, t, true, true));
  }
  if (with_mc10k) ms.push_back(batch_mc(catalog, data, 10000, static_cast<int>(cores), true, opt.quiet));
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  if (json) {
    std::cout << "{\"host\": \"" << host << "\", \"cores\": " << cores << ", \"lane_isa\": \""
              << lanes::lane_isa_name(lanes::best_lane_isa()) << "\", \"workloads\": [";
    for (std::size_t i = 0; i < ms.size(); ++i)
      std::cout << (i ? ", " : "") << "{\"name\": \"" << ms[i].workload << "\", \"steps_per_s\": " << ms[i].steps_per_s
                << ", \"derivatives_per_s\": " << ms[i].derivatives_per_s
                << ", \"threads\": " << ms[i].threads << ", \"wall_s\": " << ms[i].wall_s << ", \"note\": \""
                << ms[i].note << "\"}";
    std::cout << "]}\n";
    return 0;
  }
  std::cout << "host " << host << ", " << cores << " hardware threads, lane kernels "
            << lanes::lane_isa_name(lanes::best_lane_isa()) << "\n";
  for (const Measurement& m : ms)
    std::cout << std::left << std::setw(28) << m.workload << std::right << std::setw(14) << std::fixed
              << std::setprecision(0) << m.steps_per_s << " steps/s  (" << std::setprecision(1)
              << m.steps_per_s / m.threads << " per thread, " << std::setprecision(2) << m.wall_s << " s)  "
              << (m.derivatives_per_s > 0 ? std::to_string(std::lround(m.derivatives_per_s)) + " derivatives/s  " : "")
              << m.note << "\n";
  return 0;
}

}  // namespace sixdof::cli
