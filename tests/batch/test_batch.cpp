// The batch engine: counter-based sampling, spec parsing, determinism across
// thread counts, re-running one sample alone, failures stored per variant,
// recording lag, the workbook constants set, and crash safety (SIGKILL
// midway, then --resume gives the same store as an uninterrupted run).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <sstream>

#include "batch/batch_runner.hpp"
#include "batch/batch_store.hpp"
#include "core/math/units.hpp"
#include "core/scenario/run.hpp"
#include "reference/catalog.hpp"
#include "sweeps/philox.hpp"
#include "sweeps/variant_spec.hpp"
#include "tests/support/catalog.hpp"

using namespace sixdof;
namespace fs = std::filesystem;

namespace {

using sixdof::test::catalog;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sixdof_batch_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path write_file(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

const char* kMcSpec = R"(name = "test-mc"
cases = ["atmos-09"]
[grid]
integrator = ["rk4"]
step_s = [0.01]
[monte_carlo]
samples = SAMPLES
seed = 42
[[monte_carlo.dispersion]]
parameter = "initial.velocity_ned_ft_s.E"
distribution = "normal"
sigma = 5.0
[[monte_carlo.dispersion]]
parameter = "aero.CD"
distribution = "uniform"
low = -0.01
high = 0.01
)";

std::string mc_spec(int samples, const std::string& step = "0.01") {
  std::string s = kMcSpec;
  s.replace(s.find("SAMPLES"), 7, std::to_string(samples));
  s.replace(s.find("0.01]"), 4, step);
  return s;
}

batch::BatchOptions quiet(int threads) {
  batch::BatchOptions o;
  o.threads = threads;
  o.quiet = true;
  return o;
}

}  // namespace

TEST(Philox, KnownAnswers) {
  // Random123 kat_vectors for philox4x32-10.
  using sweeps::philox4x32_10;
  EXPECT_EQ(philox4x32_10({0, 0, 0, 0}, {0, 0}), (sweeps::PhiloxCounter{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}));
  EXPECT_EQ(philox4x32_10({~0u, ~0u, ~0u, ~0u}, {~0u, ~0u}),
            (sweeps::PhiloxCounter{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}));
  EXPECT_EQ(philox4x32_10({0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}, {0xa4093822, 0x299f31d0}),
            (sweeps::PhiloxCounter{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}));
}

TEST(Dispersions, MomentsAndBounds) {
  sweeps::VariantSpec spec;
  spec.seed = 7;
  spec.dispersions = {{"a", sweeps::Dispersion::Kind::Normal, 2.0},
                      {"b", sweeps::Dispersion::Kind::Uniform, 0.0, -1.0, 3.0},
                      {"c", sweeps::Dispersion::Kind::TruncatedNormal, 1.0, 0.0, 0.0, 1.5}};
  const int n = 20000;
  double sum = 0.0, sum2 = 0.0, umin = 1e9, umax = -1e9, tmax = 0.0;
  for (int k = 0; k < n; ++k) {
    const double a = sweeps::draw_delta(spec, 0, k);
    sum += a;
    sum2 += a * a;
    const double b = sweeps::draw_delta(spec, 1, k);
    umin = std::min(umin, b);
    umax = std::max(umax, b);
    tmax = std::max(tmax, std::abs(sweeps::draw_delta(spec, 2, k)));
  }
  // Sample mean of N(0, 2^2): standard error 2/sqrt(n) = 0.014; 5 sigma = 0.071.
  EXPECT_NEAR(sum / n, 0.0, 0.071);
  // Sample variance: standard error sigma^2 sqrt(2/(n-1)) = 0.04; 5 sigma = 0.2.
  EXPECT_NEAR(sum2 / n, 4.0, 0.2);
  EXPECT_GE(umin, -1.0);
  EXPECT_LE(umax, 3.0);
  EXPECT_LT(umin, -0.99);  // 20000 draws reach within 1/1000 of both ends (fails with p ~ 2e-9)
  EXPECT_GT(umax, 2.99);
  EXPECT_LE(tmax, 1.5);
  // The same (seed, sample, stream) always gives the same number.
  EXPECT_EQ(sweeps::draw_delta(spec, 0, 123), sweeps::draw_delta(spec, 0, 123));
  EXPECT_NE(sweeps::draw_delta(spec, 0, 123), sweeps::draw_delta(spec, 0, 124));
}

TEST(VariantSpec, BadSpecsAreOneClearError) {
  const fs::path d = temp_dir("spec");
  auto expect_error = [&](const std::string& text, const std::string& needle) {
    const fs::path f = write_file(d, "bad.toml", text);
    try {
      sweeps::read_variant_spec(f, catalog(), SIXDOF_TEST_DATA_DIR);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const sweeps::SpecError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.toml"), std::string::npos) << e.what();
    }
  };
  expect_error("cases = [\"atmos-09\"]\n[grid]\nintegrater = [\"rk4\"]\n", "unknown key 'integrater'");
  expect_error("cases = [\"atmos-99\"]\n", "unknown case id 'atmos-99'");
  expect_error("cases = [\"atmos-09\"]\n[grid]\nintegrator = [\"rk5\"]\n", "unknown integrator 'rk5'");
  expect_error("cases = [\"atmos-09\"]\n[monte_carlo]\nsamples = 3\nseed = 1\n[[monte_carlo.dispersion]]\n"
               "parameter = \"initial.speed\"\ndistribution = \"normal\"\nsigma = 1.0\n",
               "unknown dispersion parameter 'initial.speed'");
  expect_error("cases = [\"atmos-09\"\n", "not valid TOML");
  fs::remove_all(d);
}

TEST(VariantSpec, ExpansionOrderIsTheCartesianGrid) {
  const fs::path d = temp_dir("expand");
  const fs::path f = write_file(d, "s.toml",
                                "cases = [\"atmos-01\", \"atmos-09\"]\n[grid]\nintegrator = [\"euler\", \"rk4\"]\n"
                                "step_s = [0.1, 0.01]\n");
  const auto v = sweeps::expand(sweeps::read_variant_spec(f, catalog(), SIXDOF_TEST_DATA_DIR));
  ASSERT_EQ(v.size(), 8u);
  EXPECT_EQ(v[0].case_id, "atmos-01");
  EXPECT_EQ(v[1].grid[sweeps::GridAxisId::Step], "0.01");
  EXPECT_EQ(v[2].grid[sweeps::GridAxisId::Integrator], "rk4");
  EXPECT_EQ(v[4].case_id, "atmos-09");
  fs::remove_all(d);
}

// Every initial-condition dispersion is drawn in the unit its name carries
// and lands in the scenario in SI. Regression: the delta was once scaled by a
// unit read before it was set (an order-of-evaluation slip that g++ hid and
// clang exposed), so ft/s and degrees went in as m/s and radians.
TEST(VariantSpec, InitialConditionDeltasAreConvertedFromTheNamedUnit) {
  const Scenario& nominal = catalog().find("atmos-09");
  struct Named {
    const char* parameter;
    double unit_to_si;
    double (*pick)(const InitialConditions&);
  };
  const Named named[] = {
      {"initial.altitude_msl_ft", units::kFtToM, [](const InitialConditions& i) { return i.position.h_m; }},
      {"initial.latitude_deg", units::kDegToRad, [](const InitialConditions& i) { return i.position.lat_rad; }},
      {"initial.longitude_deg", units::kDegToRad, [](const InitialConditions& i) { return i.position.lon_rad; }},
      {"initial.velocity_ned_ft_s.N", units::kFtToM, [](const InitialConditions& i) { return i.v_EB_N_m_s.x(); }},
      {"initial.velocity_ned_ft_s.E", units::kFtToM, [](const InitialConditions& i) { return i.v_EB_N_m_s.y(); }},
      {"initial.velocity_ned_ft_s.D", units::kFtToM, [](const InitialConditions& i) { return i.v_EB_N_m_s.z(); }},
      {"initial.body_rate_deg_s.p", units::kDegToRad, [](const InitialConditions& i) { return i.w_B_rad_s.x(); }},
      {"initial.body_rate_deg_s.q", units::kDegToRad, [](const InitialConditions& i) { return i.w_B_rad_s.y(); }},
      {"initial.body_rate_deg_s.r", units::kDegToRad, [](const InitialConditions& i) { return i.w_B_rad_s.z(); }},
      {"initial.euler_deg.roll", units::kDegToRad, [](const InitialConditions& i) { return i.attitude_BN.roll_rad; }},
      {"initial.euler_deg.pitch", units::kDegToRad, [](const InitialConditions& i) { return i.attitude_BN.pitch_rad; }},
      {"initial.euler_deg.yaw", units::kDegToRad, [](const InitialConditions& i) { return i.attitude_BN.yaw_rad; }},
  };
  for (const Named& n : named) {
    sweeps::VariantSpec spec;
    spec.name = "units";
    spec.cases = {"atmos-09"};
    spec.samples = 1;
    spec.seed = 7;
    sweeps::Dispersion d;
    d.parameter = n.parameter;
    d.sigma = 3.0;
    spec.dispersions = {d};
    sweeps::validate(spec, catalog(), SIXDOF_TEST_DATA_DIR);
    const sweeps::Variant v = sweeps::expand(spec).at(0);
    ASSERT_NE(v.deltas.at(0), 0.0) << n.parameter;
    const Scenario s = sweeps::materialize(spec, v, nominal, SIXDOF_TEST_DATA_DIR).first;
    // One addition of a converted delta: exact to the rounding of that sum.
    const double expected = n.pick(nominal.initial) + v.deltas[0] * n.unit_to_si;
    EXPECT_DOUBLE_EQ(n.pick(s.initial), expected) << n.parameter << " delta " << v.deltas[0];
  }
}

TEST(ConstantsSet, SpreadsheetReproducesTheWorkbookEciState) {
  // CASES.md case 1: workbook ECI X = 20955646.995080002 ft, Y-velocity
  // 1528.1094637639699 ft/s (computed with 3.28084 ft/m and 0.004178073 deg/s).
  Scenario s = catalog().find("atmos-01");
  sweeps::apply_constants_set(s, sweeps::ConstantsSet::Spreadsheet);
  const Vehicle v = load_vehicle(s, SIXDOF_TEST_DATA_DIR);
  const State13 x = AtmosphericFlight(s, v, RunSettings{}).initial_state();
  // 17 printed digits of a ~2e7 ft value: resolution 4e-9 ft; our arithmetic adds a few ulps.
  EXPECT_NEAR(x(0) * units::kMToFt, 20955646.995080002, 1e-8);
  EXPECT_NEAR(x(4) * units::kMToFt, 1528.1094637639699, 1e-11);
}

TEST(Batch, SameStoreForOneAndTwoThreadsAndAloneSample) {
  const fs::path d = temp_dir("threads");
  const fs::path spec_file = write_file(d, "mc.toml", mc_spec(12));
  const sweeps::VariantSpec spec = sweeps::read_variant_spec(spec_file, catalog(), SIXDOF_TEST_DATA_DIR);
  batch::run_batch(spec, catalog(), SIXDOF_TEST_DATA_DIR, d / "one.h5", quiet(1));
  batch::run_batch(spec, catalog(), SIXDOF_TEST_DATA_DIR, d / "two.h5", quiet(2));
  std::string diff;
  EXPECT_TRUE(batch::results_equal(d / "one.h5", d / "two.h5", &diff)) << diff;
  // Sample 7 re-run alone gives the same numbers as in the full run.
  batch::BatchOptions alone = quiet(2);
  alone.sample = 7;
  batch::run_batch(spec, catalog(), SIXDOF_TEST_DATA_DIR, d / "alone.h5", alone);
  const TimeHistory a = batch::read_variant_history(d / "one.h5", 7);
  const TimeHistory b = batch::read_variant_history(d / "alone.h5", 0);
  ASSERT_EQ(a.names, b.names);
  EXPECT_EQ(a.columns, b.columns);
  EXPECT_EQ(batch::read_variants(d / "alone.h5")[0].row.deltas, batch::read_variants(d / "one.h5")[7].row.deltas);
  fs::remove_all(d);
}

TEST(Batch, AFailingVariantIsStoredAndTheOthersGoOn) {
  const fs::path d = temp_dir("fail");
  // The 1000 m table starts at 0 m: case 9 launched from below it fails at once.
  const fs::path f = write_file(d, "s.toml",
                                "cases = [\"atmos-09\"]\n[grid]\nintegrator = [\"rk4\"]\nstep_s = [0.01]\n"
                                "atmosphere = [\"equations\", \"table-1000m\"]\n[monte_carlo]\nsamples = 2\nseed = 1\n"
                                "[[monte_carlo.dispersion]]\nparameter = \"initial.altitude_msl_ft\"\n"
                                "distribution = \"uniform\"\nlow = -20.0\nhigh = -10.0\n");
  const auto spec = sweeps::read_variant_spec(f, catalog(), SIXDOF_TEST_DATA_DIR);
  const batch::BatchReport r = batch::run_batch(spec, catalog(), SIXDOF_TEST_DATA_DIR, d / "s.h5", quiet(2));
  EXPECT_EQ(r.variants, 4u);
  EXPECT_EQ(r.failed, 2u);
  const auto vs = batch::read_variants(d / "s.h5");
  for (const auto& v : vs) {
    if (v.row.grid[sweeps::GridAxisId::Atmosphere] == "equations") {
      EXPECT_EQ(v.status, batch::VariantStatus::Ok);
    } else {
      EXPECT_EQ(v.status, batch::VariantStatus::Failed);
      EXPECT_NE(v.message.find("outside the atmosphere table"), std::string::npos) << v.message;
    }
  }
  fs::remove_all(d);
}

TEST(Batch, RecordingLagShiftsTheRecordByItsFrames) {
  // With the step equal to the record interval, a lag of one frame records
  // at t_k what the unlagged run recorded at t_(k-1).
  Scenario s = catalog().find("atmos-09");
  RunSettings rs;
  rs.step_s = 0.1;
  rs.step_from_scenario = false;
  const RunResult a = run_scenario(s, rs, SIXDOF_TEST_DATA_DIR);
  rs.recording_lag_steps = 1;
  const RunResult b = run_scenario(s, rs, SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(a.ok && b.ok);
  const auto k = static_cast<std::size_t>(a.history.find("altitudeMsl_ft"));
  EXPECT_EQ(b.history.time_s, a.history.time_s);
  EXPECT_EQ(b.history.columns[k][0], a.history.columns[k][0]);
  for (std::size_t i = 1; i < a.history.rows(); ++i) ASSERT_EQ(b.history.columns[k][i], a.history.columns[k][i - 1]);
}

TEST(Batch, KilledMidwayThenResumedEqualsUninterrupted) {
  const fs::path d = temp_dir("kill");
  // Big enough (about 3 s of integration with lane packs on the 2-core CI
  // machine; the step, not the sample count, sets the work, so the store
  // stays small) that the first progress line (after 1 s) comes well before the end.
  const int samples = 1500;
  const fs::path spec = write_file(d, "mc.toml", mc_spec(samples, "0.005"));
  const std::string out = (d / "killed.h5").string();
  std::vector<std::string> args{SIXDOF_BINARY, "mc", spec.string(), "-o", out, "--threads", "2",
                                "--data", SIXDOF_TEST_DATA_DIR, "--cases", SIXDOF_TEST_CASES_DIR};
  // Run the batch as a child; kill it with SIGKILL once it reports stored variants.
  int pipefd[2];
  ASSERT_EQ(pipe(pipefd), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    dup2(pipefd[1], 2);
    close(pipefd[0]);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(SIXDOF_BINARY, argv.data());  // the batch itself is the child that gets killed
    _exit(127);
  }
  close(pipefd[1]);
  FILE* err = fdopen(pipefd[0], "r");
  char line[512];
  long stored = 0;
  while (std::fgets(line, sizeof line, err)) {
    long total = 0;
    if (std::sscanf(line, "stored %ld/%ld", &stored, &total) == 2 && stored > 0 && stored < total) break;
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  std::fclose(err);
  ASSERT_GT(stored, 0) << "the child never reported progress";
  // The killed store opens and holds what was finished before the kill.
  const auto before = batch::read_variants(d / "killed.h5");
  const auto done = std::count_if(before.begin(), before.end(),
                                  [](const batch::StoredVariant& v) { return v.status != batch::VariantStatus::Pending; });
  EXPECT_GE(done, stored);
  ASSERT_LT(done, samples) << "the batch finished before it was killed; the test did not test";
  // Resume, and compare with an uninterrupted run.
  const auto s = sweeps::read_variant_spec(spec, catalog(), SIXDOF_TEST_DATA_DIR);
  batch::BatchOptions resume = quiet(2);
  resume.resume = true;
  const batch::BatchReport r = batch::run_batch(s, catalog(), SIXDOF_TEST_DATA_DIR, d / "killed.h5", resume);
  EXPECT_EQ(r.ran, static_cast<std::size_t>(samples - done));
  batch::run_batch(s, catalog(), SIXDOF_TEST_DATA_DIR, d / "clean.h5", quiet(2));
  std::string diff;
  EXPECT_TRUE(batch::results_equal(d / "killed.h5", d / "clean.h5", &diff)) << diff;
  fs::remove_all(d);
}

// BatchOptions::cancel (the Python module's Ctrl-C): set before the batch
// starts, no chunk runs; run_batch throws BatchCancelled naming the store,
// which stays resumable and then equals an uninterrupted run.
TEST(Batch, CancelledLeavesAResumableStore) {
  const fs::path d = temp_dir("cancel");
  const auto s = sweeps::read_variant_spec(write_file(d, "mc.toml", mc_spec(20)), catalog(), SIXDOF_TEST_DATA_DIR);
  std::atomic<bool> cancel{true};
  batch::BatchOptions o = quiet(2);
  o.cancel = &cancel;
  try {
    batch::run_batch(s, catalog(), SIXDOF_TEST_DATA_DIR, d / "cancelled.h5", o);
    FAIL() << "a cancelled batch returned";
  } catch (const batch::BatchCancelled& e) {
    EXPECT_NE(std::string(e.what()).find("cancelled.h5: interrupted with 0 of 20 variants stored"), std::string::npos)
        << e.what();
  }
  const auto stored = batch::read_variants(d / "cancelled.h5");
  ASSERT_EQ(stored.size(), 20u);
  EXPECT_FALSE(batch::StoreReader(d / "cancelled.h5").complete());
  batch::BatchOptions resume = quiet(2);
  resume.resume = true;
  EXPECT_EQ(batch::run_batch(s, catalog(), SIXDOF_TEST_DATA_DIR, d / "cancelled.h5", resume).ok, 20u);
  batch::run_batch(s, catalog(), SIXDOF_TEST_DATA_DIR, d / "clean.h5", quiet(2));
  std::string diff;
  EXPECT_TRUE(batch::results_equal(d / "cancelled.h5", d / "clean.h5", &diff)) << diff;
  fs::remove_all(d);
}

// The record options on every other kind of flight (case 9 above is the
// coefficient-aero body): the F-16, the rocket and an orbital case each
// keep two of their signals at 5 x their record interval, bit for bit the
// full run's values.
TEST(Batch, RecordOptionsDoTheSameForEveryKindOfFlight) {
  const fs::path d = temp_dir("record_kinds");
  for (const char* id : {"atmos-13p1", "atmos-17", "orbit-07C"}) {
    SCOPED_TRACE(id);
    const std::string base = "name = \"record\"\ncases = [\"" + std::string(id) + "\"]\n";
    const fs::path full = d / (std::string(id) + ".full.h5"), thin_store = d / (std::string(id) + ".thin.h5");
    batch::run_batch(sweeps::read_variant_spec(write_file(d, "full.toml", base), catalog(), SIXDOF_TEST_DATA_DIR),
                     catalog(), SIXDOF_TEST_DATA_DIR, full, quiet(2));
    const batch::CaseData a = batch::read_case_data(full, id);
    ASSERT_GE(a.layout.signals.size(), 2u);
    const std::vector<std::string> kept{a.layout.signals.front(), a.layout.signals.back()};  // name order
    std::ostringstream thin;
    thin << "record = [\"" << kept[1] << "\", \"" << kept[0] << "\"]\nrecord_interval_s = "
         << 5.0 * catalog().find(id).record_interval_s << "\n" << base;
    batch::run_batch(sweeps::read_variant_spec(write_file(d, "thin.toml", thin.str()), catalog(), SIXDOF_TEST_DATA_DIR),
                     catalog(), SIXDOF_TEST_DATA_DIR, thin_store, quiet(2));
    const batch::CaseData b = batch::read_case_data(thin_store, id);
    EXPECT_EQ(b.layout.signals, kept);
    const std::size_t Ta = a.layout.time_s.size(), Tb = b.layout.time_s.size();
    ASSERT_EQ(Tb, (Ta - 1) / 5 + 1);
    for (std::size_t t = 0; t < Tb; ++t) {
      ASSERT_EQ(b.layout.time_s[t], a.layout.time_s[5 * t]);
      ASSERT_EQ(b.values[0][t], a.values[0][5 * t]);
      ASSERT_EQ(b.values[1][t], a.values[a.layout.signals.size() - 1][5 * t]);
    }
  }
  fs::remove_all(d);
}

TEST(Batch, RecordOptionsKeepTheNamedSignalsAtTheCoarserInterval) {
  const fs::path d = temp_dir("record");
  const std::string base = std::string(kMcSpec).replace(std::string(kMcSpec).find("SAMPLES"), 7, "12");
  const fs::path full = write_file(d, "full.toml", base);
  const fs::path thin =
      write_file(d, "thin.toml", "record = [\"mach\", \"altitudeMsl_ft\"]\nrecord_interval_s = 0.5\n" + base);
  batch::run_batch(sweeps::read_variant_spec(full, catalog(), SIXDOF_TEST_DATA_DIR), catalog(), SIXDOF_TEST_DATA_DIR,
                   d / "full.h5", quiet(2));
  batch::run_batch(sweeps::read_variant_spec(thin, catalog(), SIXDOF_TEST_DATA_DIR), catalog(), SIXDOF_TEST_DATA_DIR,
                   d / "thin.h5", quiet(2));
  const batch::CaseData a = batch::read_case_data(d / "full.h5", "atmos-09"), b = batch::read_case_data(d / "thin.h5", "atmos-09");
  EXPECT_EQ(b.layout.signals, (std::vector<std::string>{"altitudeMsl_ft", "mach"}));  // the store's name order
  const std::size_t Ta = a.layout.time_s.size(), Tb = b.layout.time_s.size();
  ASSERT_EQ(Tb, (Ta - 1) / 5 + 1);  // case 9 records every 0.1 s
  for (std::size_t t = 0; t < Tb; ++t) ASSERT_EQ(b.layout.time_s[t], a.layout.time_s[5 * t]);
  ASSERT_EQ(a.variant_of_row, b.variant_of_row);
  for (std::size_t kb = 0; kb < 2; ++kb) {
    const auto ka = static_cast<std::size_t>(
        std::find(a.layout.signals.begin(), a.layout.signals.end(), b.layout.signals[kb]) - a.layout.signals.begin());
    for (std::size_t row = 0; row < a.variant_of_row.size(); ++row)
      for (std::size_t t = 0; t < Tb; ++t)
        ASSERT_EQ(b.values[kb][row * Tb + t], a.values[ka][row * Ta + 5 * t]) << b.layout.signals[kb] << " row " << row;
  }
  // 2 of 37 signals at a fifth of the records: 1/92 of the data; the file also
  // holds the variant table and the layout, the same in both.
  EXPECT_LT(fs::file_size(d / "thin.h5") * 10, fs::file_size(d / "full.h5"));
  // An interval that is not a whole number of the case's, a signal the case does not record.
  const fs::path odd = write_file(d, "odd.toml", "record_interval_s = 0.25\n" + base);
  EXPECT_THROW(
      try { sweeps::read_variant_spec(odd, catalog(), SIXDOF_TEST_DATA_DIR); } catch (const sweeps::SpecError& e) {
        EXPECT_NE(std::string(e.what()).find("record_interval_s = 0.25 is not a whole multiple of case atmos-09's record interval 0.1 s"),
                  std::string::npos) << e.what();
        throw;
      },
      sweeps::SpecError);
  const fs::path unknown = write_file(d, "unknown.toml", "record = [\"machh\"]\n" + base);
  EXPECT_THROW(
      try {
        batch::run_batch(sweeps::read_variant_spec(unknown, catalog(), SIXDOF_TEST_DATA_DIR), catalog(), SIXDOF_TEST_DATA_DIR,
                         d / "unknown.h5", quiet(2));
      } catch (const sweeps::SpecError& e) {
        EXPECT_NE(std::string(e.what()).find("record: case atmos-09 records no signal 'machh' (it records "), std::string::npos)
            << e.what();
        throw;
      },
      sweeps::SpecError);
  fs::remove_all(d);
}
