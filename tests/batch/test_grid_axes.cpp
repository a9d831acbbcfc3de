// The grid-axis table (sweeps/grid_axes.hpp): its defaults are the run
// settings' own, every axis refuses a bad value by name, a spec expands over
// every axis in the table's order, the store keeps every axis's column, and
// the command line offers every axis (as a spec would give it).
#include <gtest/gtest.h>

#include <set>

#include "batch/batch_store.hpp"
#include "sweeps/variant_spec.hpp"
#include "tests/support/catalog.hpp"
#include "tests/support/shell.hpp"

namespace sixdof {
namespace {

using sweeps::GridAxisId;
using sweeps::kGridAxes;
namespace fs = std::filesystem;

TEST(GridAxes, DefaultGridPointLeavesTheRunSettingsAsTheyAre) {
  RunSettings applied, plain;
  Scenario scenario = test::catalog().find("atmos-09");
  const double a_m = scenario.earth.a_m, mu = scenario.earth.mu_m3_s2;
  sweeps::apply_grid_point(sweeps::GridPoint{}, scenario, applied);
  EXPECT_EQ(applied.integrator, plain.integrator);
  EXPECT_EQ(applied.step_from_scenario, plain.step_from_scenario);
  EXPECT_EQ(applied.atmosphere.description(), plain.atmosphere.description());
  EXPECT_EQ(applied.gravity_direction, plain.gravity_direction);
  EXPECT_EQ(applied.recording_lag_steps, plain.recording_lag_steps);
  EXPECT_EQ(applied.trim_definition, plain.trim_definition);
  EXPECT_EQ(applied.control_law_continuous, plain.control_law_continuous);
  EXPECT_EQ(applied.control_frame_s, plain.control_frame_s);
  EXPECT_EQ(applied.rocket.inertia_rate, plain.rocket.inertia_rate);
  EXPECT_EQ(scenario.earth.a_m, a_m);
  EXPECT_EQ(scenario.earth.mu_m3_s2, mu);
}

TEST(GridAxes, TableIsInItsEnumOrderWithDistinctNamesAndEveryAxisRefusesABadValueByName) {
  std::set<std::string> keys, batch_options, run_options;
  for (std::size_t k = 0; k < kGridAxes.size(); ++k) {
    const sweeps::GridAxis& axis = kGridAxes[k];
    EXPECT_EQ(static_cast<std::size_t>(axis.id), k) << axis.key;
    EXPECT_TRUE(keys.insert(axis.key).second) << axis.key;
    EXPECT_TRUE(batch_options.insert(axis.batch_option).second) << axis.batch_option;
    if (axis.run_option) EXPECT_TRUE(run_options.insert(axis.run_option).second) << axis.run_option;
    EXPECT_NO_THROW(axis.check(axis.default_value)) << axis.key;
    EXPECT_TRUE(sweeps::departs_on(axis, axis.default_value).empty()) << axis.key;
    try {
      axis.check("no-such-value");
      ADD_FAILURE() << axis.key << " accepts no-such-value";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("'no-such-value'"), std::string::npos) << e.what();
    }
  }
}

TEST(GridAxes, SpecExpandsOverTheNewAxesInTheTablesOrder) {
  const fs::path dir = test::fresh_temp_dir("grid_axes_spec");
  std::ofstream(dir / "s.toml") << "cases = [\"atmos-17\"]\n[grid]\nupper_atmosphere = [\"standard\", \"vacuum\"]\n"
                                   "inertia_rate_term = [\"omitted\", \"half\", \"full\"]\nstep_s = [0.01]\n";
  const sweeps::VariantSpec spec = sweeps::read_variant_spec(dir / "s.toml", test::catalog(), SIXDOF_TEST_DATA_DIR);
  const std::vector<sweeps::Variant> v = sweeps::expand(spec);
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[0].grid[GridAxisId::UpperAtmosphere], "standard");
  EXPECT_EQ(v[1].grid[GridAxisId::InertiaRateTerm], "half");  // the later axis turns faster
  EXPECT_EQ(v[3].grid[GridAxisId::UpperAtmosphere], "vacuum");
  EXPECT_EQ(v[3].grid[GridAxisId::InertiaRateTerm], "omitted");
  const auto [s, rs] = sweeps::materialize(spec, v[5], test::catalog().find("atmos-17"), SIXDOF_TEST_DATA_DIR);
  EXPECT_EQ(rs.atmosphere.above_86km(), Above86km::Vacuum);
  EXPECT_EQ(rs.rocket.inertia_rate, InertiaRateTerm::Full);
  EXPECT_EQ(rs.step_s, 0.01);
  EXPECT_FALSE(rs.step_from_scenario);
  // The air above 86 km in one place only.
  std::ofstream(dir / "twice.toml") << "cases = [\"atmos-17\"]\n[grid]\natmosphere = [\"equations+vacuum-above-86km\"]\n"
                                       "upper_atmosphere = [\"isothermal\"]\n";
  EXPECT_THROW(sweeps::read_variant_spec(dir / "twice.toml", test::catalog(), SIXDOF_TEST_DATA_DIR), sweeps::SpecError);
  fs::remove_all(dir);
}

TEST(GridAxes, StoreKeepsEveryAxisColumnTyped) {
  const fs::path dir = test::fresh_temp_dir("grid_axes_store");
  std::vector<batch::VariantRow> rows(3);
  rows[0].case_id = rows[1].case_id = rows[2].case_id = "c";
  rows[1].index = 1;
  rows[2].index = 2;
  // What a damaged store's step column may read as: a subnormal (once
  // refused by std::stod's range check, fuzz_store's finding).
  rows[2].grid[GridAxisId::Step] = "5e-324";
  // A value other than the default on every axis of the second row.
  const char* values[] = {"dp54", "0.0025", "table-500m", "geocentric", "spreadsheet", "3", "isothermal",
                          "zero-inertial-rate", "0.02", "half"};
  static_assert(std::size(values) == sweeps::kGridAxisCount);
  for (std::size_t k = 0; k < sweeps::kGridAxisCount; ++k) rows[1].grid[k] = values[k];
  const std::vector<batch::CaseLayout> cases{{"c", {"altitudeMsl_ft"}, {"ft"}, {0.0, 1.0}}};
  const batch::StoreHeader header{"0", "test", "axes", "cases = [\"c\"]\n", 1, {}, ""};
  batch::BatchStore::create(dir / "s.h5", header, rows, cases).finalize(batch::RunAttributes{});
  const std::vector<batch::StoredVariant> back = batch::StoreReader(dir / "s.h5").variants();
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].row.grid, sweeps::GridPoint{});
  EXPECT_EQ(back[1].row.grid, rows[1].grid);
  EXPECT_EQ(back[2].row.grid, rows[2].grid);
  fs::remove_all(dir);
}

TEST(GridAxes, CommandLineOffersEveryAxisAndRefusesOneTheKindDoesNotUse) {
  const test::Outcome help = test::run_cli("sweep --help");
  const test::Outcome run_help = test::run_cli("run --help");
  for (const sweeps::GridAxis& axis : kGridAxes) {
    EXPECT_NE(help.output.find(axis.batch_option), std::string::npos) << axis.batch_option;
    if (axis.run_option) EXPECT_NE(run_help.output.find(axis.run_option), std::string::npos) << axis.run_option;
  }
  const fs::path dir = test::fresh_temp_dir("grid_axes_cli");
  const test::Outcome refused =
      test::run_cli("sweep --case atmos-09 --trim-definitions zero-inertial-rate -q -o " + (dir / "s.h5").string());
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("grid.trim_definition"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("atmos-09"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(dir / "s.h5"));
  // The run options likewise, before anything runs.
  const test::Outcome run_refused =
      test::run_cli("run atmos-09 --control-law continuous -o " + (dir / "run").string());
  EXPECT_EQ(run_refused.exit_code, 2) << run_refused.output;
  EXPECT_NE(run_refused.output.find("--control-law continuous: the "), std::string::npos) << run_refused.output;
  EXPECT_NE(run_refused.output.find("atmos-09"), std::string::npos) << run_refused.output;
  EXPECT_FALSE(fs::exists(dir / "run" / "atmos-09.csv"));
  // Two rocket variants that differ only by the new axis: two columns in the
  // summary, and the run moves.
  const test::Outcome ran =
      test::run_cli("sweep --case atmos-17 --inertia-rate-terms omitted,full -q -o " + (dir / "r.h5").string());
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
  const std::string summary = test::slurp(dir / "r.summary.csv");
  for (const sweeps::GridAxis& axis : kGridAxes)
    EXPECT_NE(summary.substr(0, summary.find('\n')).find(axis.key), std::string::npos) << axis.key;
  const batch::StoreReader store(dir / "r.h5");
  const std::vector<batch::StoredVariant> v = store.variants();
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[1].row.grid[GridAxisId::InertiaRateTerm], "full");
  const TimeHistory a = store.history(0), b = store.history(1);
  const long k = a.find("altitudeMsl_ft");
  ASSERT_GE(k, 0);
  EXPECT_NE(a.columns[static_cast<std::size_t>(k)].back(), b.columns[static_cast<std::size_t>(k)].back());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sixdof
