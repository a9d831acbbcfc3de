// Regression tests for the reader faults found by fuzzing and by the
// sanitizer runs (docs/reliability.md lists each with its finding): every
// input here used to crash, hang, read out of bounds or hit undefined
// behaviour, and must now be one typed error naming the file.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdint>

#include "batch/batch_runner.hpp"
#include "batch/batch_store.hpp"
#include "core/integrators/steppers.hpp"
#include "core/vehicle/daveml/model.hpp"
#include "reference/catalog.hpp"
#include "sweeps/variant_spec.hpp"
#include "tests/reliability/reliability_support.hpp"
#include "tests/support/catalog.hpp"

using namespace sixdof;
using namespace sixdof::reliability;

namespace {

using sixdof::test::catalog;

// A store of two variants of one case, made directly (no simulation).
fs::path tiny_store(const fs::path& dir) {
  const fs::path f = dir / "tiny.h5";
  batch::StoreHeader h{"0", "test", "tiny", "cases = [\"c\"]\n", 1, {}, ""};
  std::vector<batch::VariantRow> rows(2);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].index = i;
    rows[i].case_id = "c";
    rows[i].grid[sweeps::GridAxisId::Step] = "0.01";
  }
  rows[1].grid[sweeps::GridAxisId::Integrator] = "euler";
  std::vector<batch::CaseLayout> cases{{"c", {"altitudeMsl_ft"}, {"ft"}, {0.0, 1.0}}};
  batch::BatchStore s = batch::BatchStore::create(f, h, rows, cases);
  TimeHistory th;
  th.names = {"altitudeMsl_ft"};
  th.units = {"ft"};
  th.time_s = {0.0, 1.0};
  th.columns = {{1.0, 2.0}};
  for (std::size_t c = 0; c < s.chunks().size(); ++c)
    s.store_chunk(c, std::vector<batch::VariantOutcome>(s.chunks()[c].variants.size(),
                                                        batch::VariantOutcome{&th, batch::VariantStatus::Ok, "ok"}));
  s.finalize(batch::RunAttributes{});
  return f;
}

// Replaces a 1-D dataset by one of `values` (int64).
void replace_dataset(const fs::path& file, const char* path, const std::vector<std::int64_t>& values) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5Ldelete(f, path, H5P_DEFAULT);
  const hsize_t n = values.size();
  const hid_t sp = H5Screate_simple(1, &n, nullptr);
  const hid_t d = H5Dcreate2(f, path, H5T_NATIVE_INT64, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Dclose(d);
  H5Sclose(sp);
  H5Fclose(f);
}

template <class F>
void expect_store_error(F&& f, const fs::path& file, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "accepted";
  } catch (const batch::StoreError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(ReaderRegressions, StoreWithInconsistentDatasetsIsRefused) {
  const fs::path d = scratch("store_regress");
  {
    // A row index pointing beyond the case's data (was: out-of-bounds read).
    const fs::path f = tiny_store(d);
    replace_dataset(f, "results/cases/c/variant", {0, 5});
    expect_store_error([&] { batch::read_case_data(f, "c"); }, f, "row names variant 5, the store has 2");
    expect_store_error([&] { batch::write_monte_carlo_statistics(f, d / "x.csv"); }, f, "row names variant 5");
  }
  {
    // Per-variant datasets of different lengths (was: out-of-bounds read).
    const fs::path f = tiny_store(d);
    replace_dataset(f, "results/variants/sample", {-1});
    expect_store_error([&] { batch::read_variants(f); }, f, "differ in length");
  }
  {
    // A status that is none of pending, ok, failed (was: an invalid enum value).
    const fs::path f = tiny_store(d);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    const hid_t h = H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t ds = H5Dopen2(h, "results/variants/status", H5P_DEFAULT);
    const hid_t type = H5Dget_type(ds);  // the enum: bytes written as they are, no conversion
    const std::int8_t st[2] = {1, 7};
    H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, st);
    H5Tclose(type);
    H5Dclose(ds);
    H5Fclose(h);
    expect_store_error([&] { batch::read_variants(f); }, f, "status 7");
  }
  {
    // A variant's row beyond its case's signal rows (was: a write outside the dataset on --resume).
    const fs::path f = tiny_store(d);
    replace_dataset(f, "results/variants/row", {0, 9});
    expect_store_error([&] { batch::read_variants(f); }, f, "row 9 outside");
  }
  {
    // A variant listed without a row in its case (was: read past the end).
    const fs::path f = tiny_store(d);
    replace_dataset(f, "results/cases/c/variant", {0, 0});
    expect_store_error([&] { batch::read_variant_history(f, 1); }, f, "variant 1 has no row in case c");
  }
  fs::remove_all(d);
}

TEST(ReaderRegressions, SpecValuesThatDoNotConvertAreRefused) {
  // Each of these was a null dereference or a float-to-integer conversion
  // outside the target's range (undefined behaviour, UBSan).
  const fs::path d = scratch("spec_regress");
  const char* specs[][2] = {
      {"cases = [\"atmos-01\"]\nmonte_carlo = 5\n", "'monte_carlo' must be a table"},
      {"cases = [\"atmos-01\"]\nerror_control = []\n", "'error_control' must be a table"},
      {"cases = [\"atmos-01\"]\n[grid]\nrecording_lag_frames = [1e300]\n", "whole number of integration frames, 0..1000000"},
      {"cases = [\"atmos-01\"]\n[monte_carlo]\nsamples = -1e300\nseed = 1\n", "monte_carlo.samples must be a whole number"},
      {"cases = [\"atmos-01\"]\n[monte_carlo]\nsamples = 1\nseed = 1e300\n", "monte_carlo.seed must be a whole number"},
      {"cases = [\"atmos-01\"]\n[monte_carlo]\nsamples = 0.5\nseed = 1\n", "monte_carlo.samples must be a whole number"},
  };
  for (const auto& [text, needle] : specs) {
    SCOPED_TRACE(text);
    write_text(d / "s.toml", text);
    try {
      sweeps::read_variant_spec(d / "s.toml", catalog(), SIXDOF_TEST_DATA_DIR);
      ADD_FAILURE() << "accepted";
    } catch (const sweeps::SpecError& e) {
      EXPECT_NE(std::string(e.what()).find((d / "s.toml").string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  }
  fs::remove_all(d);
}

TEST(ReaderRegressions, AdaptiveStepWithNonFiniteErrorEstimateTerminates) {
  // A derivative that is NaN makes the error estimate NaN and the proposed
  // step NaN; "h < min_step" is false for NaN, so the controller used to
  // retry forever. It must give up with StepRejectedBelowMinimum.
  using X = Eigen::Matrix<double, 1, 1>;
  auto f = [](double, const X&, X& dx) { dx(0) = std::nan(""); };
  auto project = [](X&) {};
  DormandPrince54Stepper<X> st;
  X x;
  x(0) = 1.0;
  double t = 0.0, h = 0.1;
  EXPECT_THROW(advance_adaptive(st, f, project, t, x, 1.0, ErrorControl{}, h), StepRejectedBelowMinimum);
  EXPECT_EQ(t, 0.0);
}

TEST(ReaderRegressions, TableExcursionIsReportedOnlyWhenAsked) {
  // The same model file: held at the last breakpoint by default (DAVE-ML
  // semantics, checkData unaffected), a TableRangeError naming the input,
  // its value and the breakpoint range with stop_outside_tables.
  const fs::path file = kFixtures / "reliability" / "fault_table_aero.dml";
  const daveml::Model hold = daveml::Model::load(file);
  std::vector<double> ws = hold.make_workspace();
  ws[static_cast<std::size_t>(hold.require("mach"))] = 1.0;
  hold.evaluate(ws);
  EXPECT_EQ(ws[static_cast<std::size_t>(hold.require("CD"))], 0.1);

  daveml::LoadOptions strict;
  strict.stop_outside_tables = true;
  const daveml::Model stop = daveml::Model::load(file, strict);
  std::vector<double> w2 = stop.make_workspace();
  w2[static_cast<std::size_t>(stop.require("mach"))] = 1.5;
  EXPECT_NO_THROW(stop.evaluate(w2));  // inside [1.25, 2]
  for (double mach : {1.0, 2.5}) {
    w2[static_cast<std::size_t>(stop.require("mach"))] = mach;
    try {
      stop.evaluate(w2);
      ADD_FAILURE() << "Mach " << mach << " accepted";
    } catch (const daveml::TableRangeError& e) {
      EXPECT_NE(std::string(e.what()).find(file.string() + ": table input mach = " + (mach < 2 ? "1" : "2.5")),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("outside its breakpoints [1.25, 2]"), std::string::npos) << e.what();
    }
  }
  // Back inside: the report is per evaluation, not sticky.
  w2[static_cast<std::size_t>(stop.require("mach"))] = 1.5;
  EXPECT_NO_THROW(stop.evaluate(w2));
}
