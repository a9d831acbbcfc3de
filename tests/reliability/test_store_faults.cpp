// The batch store under the faults of issue 18 (docs/reliability.md,
// "Batch store"): a kill at every instant of the write protocol
// (batch/fault_points.hpp), a second writer, another spec's store in the
// way, a pending variant exported, a full disk, limits. Each fault ends
// with a store equal to an uninterrupted run (batch::results_equal and the
// same summaries) once the user does what the message says.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "batch/batch_store.hpp"
#include "batch/store_lock.hpp"
#include "tests/reliability/reliability_support.hpp"
#include "tests/support/store.hpp"

using namespace sixdof;
using namespace sixdof::reliability;

namespace {

// What the shell that run_cli goes through reports for a child killed by SIGKILL.
constexpr int kKilled = 128 + SIGKILL;

// 40 samples of case 9: five chunks of 8 variants, about 0.2 s of work.
std::string spec_text(int samples = 40) {
  return "name = \"faults\"\ncases = [\"atmos-09\"]\n[grid]\nintegrator = [\"rk4\"]\nstep_s = [0.01]\n"
         "[monte_carlo]\nsamples = " +
         std::to_string(samples) +
         "\nseed = 5\n[[monte_carlo.dispersion]]\nparameter = \"initial.velocity_ned_ft_s.E\"\n"
         "distribution = \"normal\"\nsigma = 10.0\n";
}

std::string mc(const fs::path& spec, const fs::path& out, const std::string& extra = "") {
  return "mc " + spec.string() + " -o " + out.string() + " --threads 2 -q --data " + kData.string() + " --cases " +
         kCases.string() + " " + extra;
}

// Only the store and its summaries are left, nothing of the protocol.
void expect_no_leftovers(const fs::path& out) {
  for (const char* suffix : {".journal", ".assembling", ".creating", ".lock"})
    EXPECT_FALSE(fs::exists(out.string() + suffix)) << out.string() + suffix;
}

void expect_equal_to_clean(const fs::path& out, const fs::path& clean) {
  std::string diff;
  EXPECT_TRUE(batch::results_equal(out, clean, &diff)) << diff;
  const fs::path stem = out.parent_path() / out.stem(), clean_stem = clean.parent_path() / clean.stem();
  EXPECT_EQ(read_text(stem.string() + ".summary.csv"), read_text(clean_stem.string() + ".summary.csv"));
  EXPECT_EQ(read_text(stem.string() + ".stats.csv"), read_text(clean_stem.string() + ".stats.csv"));
  expect_no_leftovers(out);
}

}  // namespace

TEST(StoreFaults, KilledAtEveryPointOfTheWriteProtocolThenResumedEqualsUninterrupted) {
  const fs::path d = scratch("store_kill");
  write_text(d / "mc.toml", spec_text());
  ASSERT_EQ(run_cli(mc(d / "mc.toml", d / "clean.h5")).exit_code, 0);
  struct Point {
    const char* name;
    int passage;
    std::size_t stored_at_least, stored_at_most;  // variants the killed store holds
  };
  const Point points[] = {
      {"journal-created", 1, 0, 0},  // no store under its name yet
      {"record-torn", 3, 16, 16},    // two whole records; the third's half is cut off on resume
      {"chunk-stored", 2, 16, 16},
      {"assembling", 1, 40, 40},     // the finished store half written under its temporary name
      {"renamed", 1, 40, 40},        // finished store in place, the journal not yet removed
      {"summaries", 1, 40, 40},      // finished store, no summaries
  };
  for (const Point& p : points) {
    SCOPED_TRACE(p.name);
    const fs::path out = d / (std::string(p.name) + ".h5");
    const Outcome killed = run_cli(mc(d / "mc.toml", out), "SIXDOF_TEST_KILL_AT=" + std::string(p.name) + ":" +
                                                                std::to_string(p.passage));
    ASSERT_EQ(killed.exit_code, kKilled) << "not killed:\n" << killed.output;
    if (p.stored_at_most == 0) {
      EXPECT_FALSE(fs::exists(out)) << "a half-created store has the store's name";
    } else {
      // The killed store opens and holds exactly what its journal says, messages included.
      const auto variants = batch::read_variants(out);
      const std::size_t n = test::stored_variants(out);
      EXPECT_GE(n, p.stored_at_least);
      EXPECT_LE(n, p.stored_at_most);
      for (const auto& v : variants)
        if (v.status != batch::VariantStatus::Pending) EXPECT_EQ(v.message, "ok");
    }
    const Outcome resumed = run_cli(mc(d / "mc.toml", out, "--resume"));
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    expect_equal_to_clean(out, d / "clean.h5");
  }
  fs::remove_all(d);
}

TEST(StoreFaults, ASecondWriterIsRefusedBeforeItTouchesTheStore) {
  const fs::path d = scratch("store_second");
  write_text(d / "mc.toml", spec_text());
  ASSERT_EQ(run_cli(mc(d / "mc.toml", d / "s.h5")).exit_code, 0);
  const std::string before = read_text(d / "s.h5");
  {
    const batch::StoreLock held(d / "s.h5");  // as a running batch holds it
    for (const char* extra : {"", "--resume", "--force"}) {
      SCOPED_TRACE(extra);
      expect_one_clear_error(run_cli(mc(d / "mc.toml", d / "s.h5", extra)), 2,
                             {(d / "s.h5").string(), "in use by another sixdof process (pid "});
      EXPECT_EQ(read_text(d / "s.h5"), before);
    }
  }
  // Released (the holder ended): the store is usable again.
  EXPECT_EQ(run_cli(mc(d / "mc.toml", d / "s.h5", "--resume")).exit_code, 0);
  EXPECT_FALSE(fs::exists(d / "s.h5.lock"));
  fs::remove_all(d);
}

TEST(StoreFaults, AStoreOfAnotherSpecOrAnUnfinishedRunIsNotReplacedWithoutForce) {
  const fs::path d = scratch("store_force");
  write_text(d / "a.toml", spec_text(40));
  write_text(d / "b.toml", spec_text(24));
  ASSERT_EQ(run_cli(mc(d / "a.toml", d / "s.h5")).exit_code, 0);
  const std::string a = read_text(d / "s.h5");
  expect_one_clear_error(run_cli(mc(d / "b.toml", d / "s.h5")), 2,
                         {(d / "s.h5").string(), "holds the results of another spec; --force replaces it"});
  EXPECT_EQ(read_text(d / "s.h5"), a);
  write_text(d / "not_a_store.h5", "time,x\n0,1\n");
  expect_one_clear_error(run_cli(mc(d / "a.toml", d / "not_a_store.h5")), 2, {"not_a_store.h5", "--force replaces it"});
  EXPECT_EQ(read_text(d / "not_a_store.h5"), "time,x\n0,1\n");
  // An unfinished run of the same spec: --resume finishes it, --force starts over.
  ASSERT_EQ(run_cli(mc(d / "a.toml", d / "u.h5"), "SIXDOF_TEST_KILL_AT=chunk-stored:1").exit_code, kKilled);
  expect_one_clear_error(run_cli(mc(d / "a.toml", d / "u.h5")), 2,
                         {(d / "u.h5").string(), "holds an unfinished run of this spec (8 of 40 variants stored)",
                          "--resume finishes it, --force starts over"});
  EXPECT_EQ(test::stored_variants(d / "u.h5"), 8u);
  ASSERT_EQ(run_cli(mc(d / "b.toml", d / "s.h5", "--force")).exit_code, 0);
  EXPECT_EQ(batch::read_variants(d / "s.h5").size(), 24u);
  fs::remove_all(d);
}

TEST(StoreFaults, APendingVariantCannotBeExported) {
  const fs::path d = scratch("store_pending");
  write_text(d / "mc.toml", spec_text());
  ASSERT_EQ(run_cli(mc(d / "mc.toml", d / "k.h5"), "SIXDOF_TEST_KILL_AT=chunk-stored:1").exit_code, kKilled);
  // One chunk (8 variants) stored, the other 32 pending.
  const auto variants = batch::read_variants(d / "k.h5");
  ASSERT_EQ(test::stored_variants(d / "k.h5"), 8u);
  std::size_t done = 0, pending = 0;
  while (variants[done].status == batch::VariantStatus::Pending) ++done;
  while (variants[pending].status != batch::VariantStatus::Pending) ++pending;
  const std::string v_done = std::to_string(done), v_pending = std::to_string(pending);
  EXPECT_EQ(run_cli("export " + (d / "k.h5").string() + " --variant " + v_done + " -o " + (d / "done.csv").string()).exit_code, 0);
  EXPECT_TRUE(fs::exists(d / "done.csv"));
  expect_one_clear_error(
      run_cli("export " + (d / "k.h5").string() + " --variant " + v_pending + " -o " + (d / "pending.csv").string()), 2,
      {(d / "k.h5").string(), "variant " + v_pending + " has not run"});
  EXPECT_FALSE(fs::exists(d / "pending.csv"));
  fs::remove_all(d);
}

TEST(StoreFaults, AFullDiskIsOneLineWithTheOsReasonAndLosesNothing) {
  const fs::path d = scratch("store_full");
  write_text(d / "mc.toml", spec_text());
  ASSERT_EQ(run_cli(mc(d / "mc.toml", d / "clean.h5")).exit_code, 0);
  const fs::path mnt = d / "small";
  fs::create_directories(mnt);
  // A 1 MiB file system: the journal of 40 variants (about 2 MB) does not fit.
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=1m") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root): " << std::strerror(errno);
  {
    struct Unmount {
      fs::path at;
      ~Unmount() { ::umount(at.c_str()); }
    } unmount{mnt};
    const Outcome full = run_cli(mc(d / "mc.toml", mnt / "s.h5"));
    expect_one_clear_error(full, 2, {(mnt / "s.h5").string(), "No space left on device"});
    const std::size_t kept = test::stored_variants(mnt / "s.h5");
    EXPECT_GT(kept, 0u) << "nothing of what fitted was kept";
    // Room again: --resume runs only the rest and gives the uninterrupted store.
    ASSERT_EQ(::mount("tmpfs", mnt.c_str(), "tmpfs", MS_REMOUNT, "size=16m"), 0) << std::strerror(errno);
    const Outcome resumed = run_cli(mc(d / "mc.toml", mnt / "s.h5", "--resume"));
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("(" + std::to_string(40 - kept) + " run now)"), std::string::npos) << resumed.output;
    expect_equal_to_clean(mnt / "s.h5", d / "clean.h5");
  }
  fs::remove_all(d);
}

TEST(StoreFaults, AStorePathThatCannotBeWrittenIsRefusedBeforeAnyVariantRuns) {
  const fs::path d = scratch("store_path");
  write_text(d / "mc.toml", spec_text());
  expect_one_clear_error(run_cli(mc(d / "mc.toml", d / "no" / "such" / "s.h5")), 2,
                         {(d / "no" / "such" / "s.h5").string(), "does not exist"});
  fs::create_directories(d / "dir.h5");
  expect_one_clear_error(run_cli(mc(d / "mc.toml", d / "dir.h5")), 2, {(d / "dir.h5").string(), "is a directory"});
  fs::remove_all(d);
}

TEST(StoreFaults, SampleCountsAndTolerancesBeyondTheMachineAreRefusedAtValidation) {
  const fs::path d = scratch("store_limits");
  write_text(d / "big.toml", spec_text(1000000000));
  expect_one_clear_error(run_cli(mc(d / "big.toml", d / "big.h5")), 2,
                         {(d / "big.toml").string(), "the spec makes 1e+09 variants; this machine holds at most"});
  EXPECT_FALSE(fs::exists(d / "big.h5"));
  write_text(d / "tol.toml",
             "name = \"tol\"\ncases = [\"atmos-01\"]\n[grid]\nintegrator = [\"dp54\"]\nstep_s = [0.01]\n"
             "[error_control]\nrtol = 1e-300\natol = 1e-300\n");
  expect_one_clear_error(
      run_cli("sweep " + (d / "tol.toml").string() + " -o " + (d / "tol.h5").string() + " -q --data " + kData.string()),
      2, {(d / "tol.toml").string(), "rtol = 1e-300 is below what doubles resolve", "2.22045e-14"});
  fs::remove_all(d);
}

TEST(StoreFaults, AVariantFailingBeforeItsFirstRecordDoesNotStopItsCaseOrTheBatch) {
  // Step 0.03 s does not divide the record interval (0.1 s): the first grid
  // point of each case fails before recording; the store's layout comes from
  // the next one, and every case runs.
  const fs::path d = scratch("store_first_fails");
  write_text(d / "g.toml", "name = \"g\"\ncases = [\"atmos-09\", \"atmos-01\"]\n[grid]\nintegrator = [\"rk4\"]\n"
                           "step_s = [0.03, 0.01]\n");
  const Outcome o = run_cli("sweep " + (d / "g.toml").string() + " -o " + (d / "g.h5").string() + " -q --data " +
                            kData.string() + " --cases " + kCases.string());
  EXPECT_EQ(o.exit_code, 1) << o.output;  // some variants failed
  EXPECT_NE(o.output.find("4 variants (4 run now), 2 ok, 2 failed"), std::string::npos) << o.output;
  const auto v = batch::read_variants(d / "g.h5");
  ASSERT_EQ(v.size(), 4u);
  for (std::size_t i : {0u, 2u}) {
    EXPECT_EQ(v[i].status, batch::VariantStatus::Failed);
    EXPECT_EQ(v[i].message, "step 0.03 s does not divide the record interval 0.1 s");
  }
  for (std::size_t i : {1u, 3u}) {
    EXPECT_EQ(v[i].status, batch::VariantStatus::Ok);
    EXPECT_GT(batch::read_variant_history(d / "g.h5", i).rows(), 100u);
  }
  fs::remove_all(d);
}
