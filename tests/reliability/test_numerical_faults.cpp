// Numerical faults in a batch (issue 10, point 4): a variant whose state
// becomes non-finite, whose model leaves a table's range, or whose step
// controller fails is stopped with a status naming the signal and the time;
// the batch goes on and the summary lists every variant.
//
// The faulty variants are the case-9 cannonball flown with two fixture aero
// models (tests/fixtures/reliability): one whose drag overflows once the
// sphere slows below Mach 1.25, one whose drag table covers Mach 1.25..2 only
// (no extrapolation). Case 9 is launched at Mach 1.27 and decelerates, so both
// faults happen mid-flight, after records have been made.
#include <gtest/gtest.h>

#include <regex>

#include "batch/batch_store.hpp"
#include "tests/reliability/reliability_support.hpp"

using namespace sixdof;
using namespace sixdof::reliability;

namespace {

// "failed at t = 3.21 s: ..." -> 3.21 (-1 if the message has no time).
double failure_time(const std::string& message) {
  std::smatch m;
  if (!std::regex_search(message, m, std::regex("failed at t = ([0-9.eE+-]+) s"))) return -1.0;
  return std::stod(m[1]);
}

}  // namespace

TEST(ReliabilityNumerical, FaultyVariantsAreStoppedNamedAndTheBatchGoesOn) {
  const fs::path root = scratch("numerical");
  const fs::path data = data_dir_with_fixtures(root);
  const fs::path catalog = root / "cases";
  derived_case(catalog, "atmos-09", "atmos-09");
  derived_case(catalog, "atmos-09", "fault-nonfinite", "reliability/fault_nonfinite_aero.dml");
  derived_case(catalog, "atmos-09", "fault-table", "reliability/fault_table_aero.dml");
  write_text(root / "faults.toml",
             "name = \"faults\"\ncases = [\"atmos-09\", \"fault-nonfinite\", \"fault-table\"]\n"
             "stop_outside_tables = true\n"
             "[grid]\nintegrator = [\"rk4\", \"dp54\"]\nstep_s = [0.01]\n");
  const fs::path store = root / "faults.h5";
  const Outcome o = run_cli("sweep " + (root / "faults.toml").string() + " -q -o " + store.string() + " --data " +
                            data.string() + " --cases " + catalog.string());
  EXPECT_EQ(o.exit_code, 1) << "failed variants, nothing lost: exit 1\n" << o.output;
  EXPECT_NE(o.output.find("6 variants"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("2 ok, 4 failed"), std::string::npos) << o.output;

  const std::vector<batch::StoredVariant> vs = batch::read_variants(store);
  ASSERT_EQ(vs.size(), 6u);
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const batch::StoredVariant& v = vs[i];
    SCOPED_TRACE(v.row.case_id + " " + v.row.grid[sweeps::GridAxisId::Integrator] + ": " + v.message);
    if (v.row.case_id == "atmos-09") {
      EXPECT_EQ(v.status, batch::VariantStatus::Ok);
      continue;
    }
    EXPECT_EQ(v.status, batch::VariantStatus::Failed);
    // Mid-flight: after t = 0 and before the end (30 s); the records made
    // before the fault are kept in the store.
    const double t = failure_time(v.message);
    EXPECT_GT(t, 0.0);
    EXPECT_LT(t, 30.0);
    const TimeHistory h = batch::read_variant_history(store, i);
    EXPECT_GE(h.rows(), 2u) << "records before the fault are kept";
    if (h.rows() > 0) {
      EXPECT_LE(h.time_s.back(), t + 1e-9);
    }
    if (v.row.case_id == "fault-table") {
      EXPECT_NE(v.message.find("fault_table_aero.dml: table input mach = "), std::string::npos);
      EXPECT_NE(v.message.find("outside its breakpoints [1.25, 2]"), std::string::npos);
    } else if (v.row.grid[sweeps::GridAxisId::Integrator] == "rk4") {
      // The fixed step names the component at the step that overflowed.
      EXPECT_TRUE(std::regex_search(v.message, std::regex("state component v_EB_I\\.[xyz] became (NaN|[+-]Inf)")));
    } else {
      // The adaptive one rejects the non-finite step until the step
      // controller gives up, and says so.
      EXPECT_NE(v.message.find("step controller failed: adaptive step"), std::string::npos);
    }
  }

  // The summary lists every variant with its status and message.
  const std::string summary = read_text(root / "faults.summary.csv");
  EXPECT_EQ(count(summary, "\n"), 7) << summary;
  EXPECT_EQ(count(summary, ",failed,failed at t = "), 4) << summary;
  EXPECT_EQ(count(summary, ",ok,ok"), 2) << summary;
  EXPECT_EQ(count(summary, "table input mach"), 2) << summary;
  fs::remove_all(root);
}

TEST(ReliabilityNumerical, StepControllerFailureIsAStatusNotAHang) {
  // A tolerance (just above the 100-epsilon floor sweeps::validate keeps)
  // that no step above the minimum (0.009 s) can meet: the controller
  // shrinks the step below it at once and the variant fails at t = 0 with
  // that reason, the step in a readable form; the fixed-step variant of the
  // same batch is unaffected. (Tolerances below the floor are refused before
  // anything runs: StoreFaults.SampleCountsAndTolerancesBeyondTheMachineAreRefusedAtValidation.)
  const fs::path root = scratch("stepcontrol");
  write_text(root / "tight.toml",
             "cases = [\"atmos-09\"]\n[grid]\nintegrator = [\"rk4\", \"rkf78\"]\nstep_s = [0.01]\n"
             "[error_control]\nrtol = 3e-14\natol = 1e-300\nmin_step_s = 0.009\nmax_step_s = 0.01\n");
  const Outcome o =
      run_cli("sweep " + (root / "tight.toml").string() + " -q -o " + (root / "t.h5").string() + " --data " + kData.string());
  EXPECT_EQ(o.exit_code, 1) << o.output;
  const auto vs = batch::read_variants(root / "t.h5");
  ASSERT_EQ(vs.size(), 2u);
  EXPECT_EQ(vs[0].status, batch::VariantStatus::Ok) << vs[0].message;
  EXPECT_EQ(vs[1].status, batch::VariantStatus::Failed);
  EXPECT_EQ(vs[1].message, "failed at t = 0 s: step controller failed: adaptive step 0.002 s fell below the minimum 0.009 s");
  fs::remove_all(root);
}
