// Batches under MPI (batch/mpi_batch.hpp, batch/shards.hpp): shards absorbed
// into the store (no MPI needed), and with mpirun: the same store and summary
// CSVs as a single process, check-style runs gathered on
// rank 0, and a rank killed midway whose stored variants survive into the
// --resume (3 ranks, or a single process) that completes the batch.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "../support/shell.hpp"
#include "batch/batch_runner.hpp"
#include "batch/batch_store.hpp"
#include "batch/shards.hpp"
#include "reference/catalog.hpp"
#include "sweeps/variant_spec.hpp"
#include "tests/support/catalog.hpp"
#include "tests/support/store.hpp"

using namespace sixdof;
namespace fs = std::filesystem;

namespace {

using sixdof::test::catalog;

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("sixdof_mpi_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

using sixdof::test::slurp;

using sixdof::test::Outcome;
constexpr auto shell = &sixdof::test::run_shell;

// Why the MPI tests cannot run here, or empty if they can.
std::string mpi_unavailable() {
#ifndef SIXDOF_HAVE_MPI
  return "sixdof was built without MPI (install libopenmpi-dev and openmpi-bin, then reconfigure)";
#else
  if (shell("mpirun --version").exit_code != 0) return "no mpirun on PATH (install openmpi-bin)";
  return {};
#endif
}

// mpirun with N ranks; as root it needs --allow-run-as-root, on this 2-core
// machine more ranks than cores need --oversubscribe, and --bind-to none
// lets a rank use any free core (by default Open MPI pins each of 2 ranks
// to one core, however busy that core is).
std::string mpirun(int ranks, const std::string& env = {}) {
  std::string cmd = "mpirun -np " + std::to_string(ranks) + " --oversubscribe --bind-to none";
  if (::geteuid() == 0) cmd += " --allow-run-as-root";
  if (!env.empty()) cmd = env + " " + cmd + " -x " + env.substr(0, env.find('='));
  return cmd + " " + SIXDOF_BINARY + " ";
}

const std::string kDirs = std::string(" --data ") + SIXDOF_TEST_DATA_DIR + " --cases " + SIXDOF_TEST_CASES_DIR;

// Two cheap cases of different cost (a dropped sphere; the sphere with drag
// and wind), dispersed: a few dozen variants.
const char* kSpec = R"(name = "mpi-test"
cases = ["atmos-01", "atmos-09"]
[grid]
integrator = ["rk4"]
step_s = [STEP]
[monte_carlo]
samples = SAMPLES
seed = 7
[[monte_carlo.dispersion]]
parameter = "initial.velocity_ned_ft_s.E"
distribution = "normal"
sigma = 5.0
[[monte_carlo.dispersion]]
parameter = "initial.altitude_msl_ft"
distribution = "uniform"
low = -100.0
high = 100.0
)";

fs::path write_spec(const fs::path& dir, int samples, const std::string& step_s = "0.02") {
  std::string s = kSpec;
  s.replace(s.find("SAMPLES"), 7, std::to_string(samples));
  s.replace(s.find("STEP"), 4, step_s);
  std::ofstream(dir / "mc.toml") << s;
  return dir / "mc.toml";
}

batch::BatchOptions single_process() {
  batch::BatchOptions o;
  o.threads = 2;
  o.quiet = true;
  return o;
}

}  // namespace

TEST(Shards, AbsorbCopiesFinishedVariantsPendingInTheStore) {
  const fs::path d = temp_dir("absorb");
  batch::StoreHeader h{"v", "r", "test", "spec text", 1, {}, ""};
  std::vector<batch::VariantRow> rows(4);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].index = i;
    rows[i].case_id = "case-a";
    rows[i].grid[sweeps::GridAxisId::Step] = "0.1";
  }
  // 2^17 record times: one variant per chunk (batch::rows_per_chunk), so
  // that the store and the shard each hold some of the chunks.
  const std::size_t T = 131072;
  ASSERT_EQ(batch::rows_per_chunk(T, rows.size()), 1u);
  std::vector<double> time(T);
  for (std::size_t k = 0; k < T; ++k) time[k] = static_cast<double>(k);
  const std::vector<batch::CaseLayout> layout{{"case-a", {"x_m", "y_m"}, {"m", "m"}, time}};
  auto history = [&](double base) {
    TimeHistory t;
    t.names = {"x_m", "y_m"};
    t.units = {"m", "m"};
    t.time_s = time;
    t.columns.assign(2, std::vector<double>(T));
    for (std::size_t k = 0; k < T; ++k) {
      t.columns[0][k] = base + static_cast<double>(k);
      t.columns[1][k] = -base - static_cast<double>(k);
    }
    return t;
  };
  auto outcome = [](const TimeHistory& t, batch::VariantStatus s, const char* message) {
    return std::vector<batch::VariantOutcome>{{&t, s, message}};
  };
  const TimeHistory h10 = history(10.0), h99 = history(99.0), h20 = history(20.0), h30 = history(30.0);
  batch::BatchStore store = batch::BatchStore::create(d / "s.h5", h, rows, layout);
  ASSERT_EQ(store.chunks().size(), 4u);
  store.store_chunk(0, outcome(h10, batch::VariantStatus::Ok, "ok"));
  {
    batch::BatchStore shard = store.create_shard(batch::shard_path(d / "s.h5", 1));
    shard.store_chunk(0, outcome(h99, batch::VariantStatus::Ok, "ok"));  // done in the store already: must not be copied
    shard.store_chunk(1, outcome(h20, batch::VariantStatus::Ok, "ok"));
    shard.store_chunk(2, outcome(h30, batch::VariantStatus::Failed, "diverged"));
  }
  EXPECT_EQ(batch::find_shards(d / "s.h5"), std::vector<fs::path>{d / "s.rank1.h5"});
  EXPECT_EQ(batch::absorb_shards(store, d / "s.h5"), 2u);
  EXPECT_TRUE(batch::find_shards(d / "s.h5").empty());
  EXPECT_FALSE(fs::exists(batch::journal_path(batch::shard_path(d / "s.h5", 1))));
  EXPECT_EQ(store.statuses(), (std::vector<batch::VariantStatus>{batch::VariantStatus::Ok, batch::VariantStatus::Ok,
                                                                  batch::VariantStatus::Failed,
                                                                  batch::VariantStatus::Pending}));
  // A shard of another batch is refused with its name.
  {
    batch::StoreHeader other = h;
    other.spec_toml = "another spec";
    batch::BatchStore::create(d / "o.h5", other, rows, layout).create_shard(d / "o.rank1.h5");
    try {
      store.absorb(d / "o.rank1.h5");
      ADD_FAILURE() << "absorbed a shard of another batch";
    } catch (const batch::StoreError& e) {
      EXPECT_NE(std::string(e.what()).find("o.rank1.h5"), std::string::npos) << e.what();
    }
  }
  store.finalize(batch::RunAttributes{});
  for (int v : {0, 1, 2}) {
    const TimeHistory expect = history(v == 0 ? 10.0 : 10.0 * (v + 1));
    EXPECT_EQ(batch::read_variant_history(d / "s.h5", static_cast<std::size_t>(v)).columns, expect.columns) << v;
  }
  EXPECT_EQ(batch::read_variants(d / "s.h5")[2].message, "diverged");
  fs::remove_all(d);
}

TEST(MpiBatch, RanksGiveTheSingleProcessStoreAndSummaries) {
  if (const std::string why = mpi_unavailable(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = temp_dir("equal");
  const fs::path spec = write_spec(d, 16, "0.005");  // 32 variants
  batch::run_batch(sweeps::read_variant_spec(spec, catalog(), SIXDOF_TEST_DATA_DIR), catalog(), SIXDOF_TEST_DATA_DIR, d / "one.h5",
                   single_process());
  for (int ranks : {2}) {  // 3 ranks: the resume in KilledRankLeavesItsVariantsAndResumeCompletes
    const fs::path out = d / ("mpi" + std::to_string(ranks) + ".h5");
    const Outcome o = shell(mpirun(ranks) + "mc " + spec.string() + " -o " + out.string() + " --threads 1 -q" + kDirs);
    ASSERT_EQ(o.exit_code, 0) << o.output;
    // The other ranks did part of the work: rank 0 takes one variant at a
    // time, and 32 variants at 0.005 s steps are ~0.3 s of work, against the
    // ~1 ms a rank needs for its first request once rank 0 says go.
    EXPECT_NE(o.output.find("of them on the other MPI ranks"), std::string::npos) << o.output;
    std::string diff;
    EXPECT_TRUE(batch::results_equal(d / "one.h5", out, &diff)) << ranks << " ranks: " << diff;
    const std::string stem = (d / ("mpi" + std::to_string(ranks))).string();
    EXPECT_EQ(slurp(stem + ".summary.csv"), slurp(d / "one.summary.csv")) << ranks << " ranks";
    EXPECT_EQ(slurp(stem + ".stats.csv"), slurp(d / "one.stats.csv")) << ranks << " ranks";
    EXPECT_TRUE(batch::find_shards(out).empty()) << "shards left after a complete batch";
  }
  fs::remove_all(d);
}

TEST(MpiBatch, CasesSharedAcrossRanksWriteTheSingleProcessOutputs) {
  if (const std::string why = mpi_unavailable(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = temp_dir("cases");
  const std::string args = "compare atmos-01 atmos-02 atmos-09 atmos-10 -q" + kDirs + " -o ";
  const Outcome one = shell(std::string(SIXDOF_BINARY) + " " + args + (d / "one").string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const Outcome two = shell(mpirun(2) + args + (d / "two").string());
  ASSERT_EQ(two.exit_code, 0) << two.output;
  // The summary printed once, the same but for the wall time.
  const auto without_wall_time = [](const std::string& text) {
    return std::regex_replace(text, std::regex("[0-9.]+ s wall"), "<t> s wall");
  };
  EXPECT_EQ(without_wall_time(two.output), without_wall_time(one.output));
  for (const char* f : {"summary.csv", "atmos-01.csv", "atmos-02.csv", "atmos-09.csv", "atmos-10.csv"}) {
    ASSERT_TRUE(fs::exists(d / "two" / f)) << f;
    EXPECT_EQ(slurp(d / "two" / f), slurp(d / "one" / f)) << f;
  }
  fs::remove_all(d);
}

TEST(MpiBatch, KilledRankLeavesItsVariantsAndResumeCompletes) {
  if (const std::string why = mpi_unavailable(); !why.empty()) GTEST_SKIP() << why;
  const fs::path d = temp_dir("kill");
  const fs::path spec = write_spec(d, 12);  // 24 variants
  const auto s = sweeps::read_variant_spec(spec, catalog(), SIXDOF_TEST_DATA_DIR);
  batch::run_batch(s, catalog(), SIXDOF_TEST_DATA_DIR, d / "clean.h5", single_process());
  // Two killed runs, one resumed under mpirun, one by a single process.
  for (const bool resume_under_mpi : {true, false}) {
    const fs::path out = d / (resume_under_mpi ? "killed_mpi.h5" : "killed_single.h5");
    // Rank 0 only dispenses; rank 1 takes one chunk (8 variants), stores it,
    // closes its shard and dies (SIGKILL); mpirun then stops the job.
    const Outcome o = shell(mpirun(2, "SIXDOF_TEST_KILL_RANK1_AFTER=1") + "mc " + spec.string() +
                            " -o " + out.string() + " --threads 1 -q" + kDirs);
    ASSERT_NE(o.exit_code, 0) << "the job survived its rank 1:\n" << o.output;
    ASSERT_TRUE(fs::exists(batch::shard_path(out, 1))) << o.output;
    const std::size_t kept = test::stored_variants(batch::shard_path(out, 1));
    EXPECT_EQ(kept, 8u);
    const std::size_t in_store = test::stored_variants(out);  // rank 0 only dispensed
    ASSERT_LT(in_store + kept, 24u) << "the batch finished before rank 1 died; the test did not test";
    if (resume_under_mpi) {
      // Rank 0 absorbs the shard; three ranks share the rest.
      const Outcome r =
          shell(mpirun(3) + "mc " + spec.string() + " -o " + out.string() + " --resume --threads 1 -q" + kDirs);
      ASSERT_EQ(r.exit_code, 0) << r.output;
      EXPECT_NE(r.output.find("24 variants (" + std::to_string(24 - in_store - kept) + " run now)"), std::string::npos)
          << "rank 1's variants were run again:\n" << r.output;
    } else {
      batch::BatchOptions resume = single_process();
      resume.resume = true;
      const batch::BatchReport r = batch::run_batch(s, catalog(), SIXDOF_TEST_DATA_DIR, out, resume);
      EXPECT_EQ(r.ran, 24u - in_store - kept) << "rank 1's variants were run again";
    }
    std::string diff;
    EXPECT_TRUE(batch::results_equal(out, d / "clean.h5", &diff)) << diff;
    const std::string stem = (d / out.stem()).string();
    EXPECT_EQ(slurp(stem + ".summary.csv"), slurp(d / "clean.summary.csv"));
    EXPECT_EQ(slurp(stem + ".stats.csv"), slurp(d / "clean.stats.csv"));
    EXPECT_TRUE(batch::find_shards(out).empty());
  }
  fs::remove_all(d);
}
