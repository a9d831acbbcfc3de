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
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "batch/batch_runner.hpp"
#include "batch/case_runner.hpp"
#include "batch/lane_packs.hpp"
#include "sweeps/variant_spec.hpp"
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
  int threads = 1;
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
  spec.values(sweeps::GridAxisId::Step) = {sweeps::grid_number_text(step_s)};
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

// The case 9 Monte-Carlo of sweeps/examples/atmos-09-mc.toml with `samples`.
std::string case9_mc_spec(long samples) {
  std::ostringstream t;
  t << "name = \"bench-store\"\ncases = [\"atmos-09\"]\n[grid]\nintegrator = [\"rk4\"]\nstep_s = [0.01]\n"
    << "[monte_carlo]\nsamples = " << samples << "\nseed = 20150918\n"
    << "[[monte_carlo.dispersion]]\nparameter = \"initial.velocity_ned_ft_s.E\"\ndistribution = \"normal\"\nsigma = 10.0\n"
    << "[[monte_carlo.dispersion]]\nparameter = \"initial.velocity_ned_ft_s.D\"\ndistribution = \"normal\"\nsigma = 10.0\n"
    << "[[monte_carlo.dispersion]]\nparameter = \"initial.euler_deg.yaw\"\ndistribution = \"uniform\"\nlow = -2.0\nhigh = 2.0\n";
  return t.str();
}

struct StoreMeasurement {
  long samples = 0;
  double lanes_alone_s = 0, variants_s = 0, summaries_s = 0, assembly_s = 0, end_to_end_s = 0;
  double peak_mb = 0, store_mb = 0;
};

// The variants of the spec through the lane packs alone (batch/lane_packs.hpp),
// results dropped: what the physics costs without any store.
double lanes_alone_s(const sweeps::VariantSpec& spec, const reference::Catalog& catalog, const fs::path& data,
                     int threads) {
  const std::vector<sweeps::Variant> variants = sweeps::expand(spec);
  std::vector<std::size_t> all(variants.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  const auto units = batch::plan_work_units(variants, all, catalog, lanes::default_lanes());
  const auto t0 = std::chrono::steady_clock::now();
  tbb::parallel_for(std::size_t{0}, units.size(), [&](std::size_t u) {
    if (units[u].size() > 1 && batch::run_lane_pack(spec, variants, units[u], catalog, data)) return;
    for (std::size_t i : units[u]) {
      auto [s, rs] = sweeps::materialize(spec, variants[i], catalog.find(variants[i].case_id), data);
      batch::run_alone(s, rs, data, true);
    }
  });
  return seconds_since(t0);
}

// `sixdof mc` of the spec in a child process: its wall time, phases (from
// its report line), peak resident memory (wait4) and store size.
StoreMeasurement store_run(const CommonOptions& opt, const fs::path& data, const fs::path& dir, long samples,
                           int threads) {
  StoreMeasurement m;
  m.samples = samples;
  const fs::path spec = dir / ("mc" + std::to_string(samples) + ".toml"), store = dir / ("mc" + std::to_string(samples) + ".h5"),
                 out = dir / "out.txt";
  { std::ofstream(spec) << case9_mc_spec(samples); }
  std::vector<std::string> args{"/proc/self/exe", "mc", spec.string(), "-o", store.string(), "--threads",
                                std::to_string(threads), "-q", "--force", "--data", data.string()};
  if (opt.cases_dir) {
    args.push_back("--cases");
    args.push_back(*opt.cases_dir);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("bench: fork failed");
  if (pid == 0) {
    const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) ::dup2(fd, 1);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv("/proc/self/exe", argv.data());
    ::_exit(127);
  }
  int status = 0;
  struct rusage ru {};
  ::wait4(pid, &status, 0, &ru);
  m.end_to_end_s = seconds_since(t0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("bench: sixdof mc of " + spec.string() + " failed (see " + out.string() + ")");
  m.peak_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;
  m.store_mb = static_cast<double>(fs::file_size(store)) / 1e6;
  std::ifstream in(out);
  const std::string line((std::istreambuf_iterator<char>(in)), {});
  const auto at = line.find("(variants ");
  if (at != std::string::npos)
    std::sscanf(line.c_str() + at, "(variants %lf s, statistics and summaries %lf s, store assembly %lf s)", &m.variants_s,
                &m.summaries_s, &m.assembly_s);
  return m;
}

}  // namespace

int cmd_bench_store(const CommonOptions& opt, bool json) {
  const reference::Catalog catalog = load_catalog(opt);
  const fs::path data = reference::resolve_data_dir(opt.data_dir, SIXDOF_DEFAULT_DATA_DIR);
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const fs::path dir = fs::temp_directory_path() / ("sixdof_bench_store_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<StoreMeasurement> ms;
  for (long n : {1000L, 10000L}) {
    StoreMeasurement m = store_run(opt, data, dir, n, threads);
    std::ofstream(dir / "lanes.toml") << case9_mc_spec(n);
    m.lanes_alone_s = lanes_alone_s(sweeps::read_variant_spec(dir / "lanes.toml", catalog, data), catalog, data, threads);
    ms.push_back(m);
  }
  fs::remove_all(dir);
  char host[256] = {};
  gethostname(host, sizeof host - 1);
  if (json) {
    nlohmann::ordered_json store = nlohmann::ordered_json::array();
    for (const StoreMeasurement& m : ms)
      store.push_back({{"samples", m.samples}, {"lanes_alone_s", m.lanes_alone_s}, {"variants_s", m.variants_s},
                       {"summaries_s", m.summaries_s}, {"assembly_s", m.assembly_s}, {"end_to_end_s", m.end_to_end_s},
                       {"peak_mb", m.peak_mb}, {"store_mb", m.store_mb}});
    std::cout << nlohmann::ordered_json{{"host", std::string(host)}, {"threads", threads}, {"store", store}}.dump() << "\n";
    return 0;
  }
  std::cout << "host " << host << ", " << threads << " threads: case 9 Monte-Carlo (sweeps/examples/atmos-09-mc.toml)\n"
            << "samples  lanes alone  variants+journal  statistics+summaries  assembly  end to end  (x lanes)  peak MB  store MB\n";
  for (const StoreMeasurement& m : ms)
    std::cout << std::setw(7) << m.samples << std::fixed << std::setprecision(2) << std::setw(11) << m.lanes_alone_s
              << " s" << std::setw(16) << m.variants_s << " s" << std::setw(20) << m.summaries_s << " s" << std::setw(8)
              << m.assembly_s << " s" << std::setw(10) << m.end_to_end_s << " s" << std::setw(9)
              << m.end_to_end_s / m.lanes_alone_s << "x" << std::setprecision(0) << std::setw(9) << m.peak_mb
              << std::setw(10) << m.store_mb << "\n";
  return 0;
}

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
    nlohmann::ordered_json workloads = nlohmann::ordered_json::array();
    for (const Measurement& m : ms)
      workloads.push_back({{"name", m.workload}, {"steps_per_s", m.steps_per_s},
                           {"derivatives_per_s", m.derivatives_per_s}, {"threads", m.threads}, {"wall_s", m.wall_s},
                           {"note", m.note}});
    std::cout << nlohmann::ordered_json{{"host", std::string(host)}, {"cores", cores},
                                        {"lane_isa", std::string(lanes::lane_isa_name(lanes::best_lane_isa()))},
                                        {"workloads", workloads}}
                     .dump()
              << "\n";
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
