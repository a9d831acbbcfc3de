// The assembled flight: initial state against the NESC SIM05 first rows
// (built from SI constants, CASES.md §0), and a run that fails keeps what it recorded.
#include <gtest/gtest.h>

#include "core/atmosphere/us1976.hpp"
#include "core/math/units.hpp"
#include "core/scenario/run.hpp"
#include "reference/catalog.hpp"
#include "tests/support/catalog.hpp"

using namespace sixdof;

namespace {
using sixdof::test::catalog;
}  // namespace

TEST(Simulation, InitialStateMatchesSim05FirstRow) {
  // CASES.md §0: case 1 SIM05 t0 eiPosition_ft_X = 2.0955646325459316E7, eiVelocity_ft_s_Y = 1528.1098290457676;
  // case 9 eiVelocity_ft_s_Y = 2525.9221945457675, pitch rate -0.004178074132240403 deg/s.
  // Both are printed to 17 significant digits: agreement to a few ulps is expected.
  {
    const Scenario& s = catalog().find("atmos-01");
    const Vehicle v = load_vehicle(s, SIXDOF_TEST_DATA_DIR);
    const State13 x = AtmosphericFlight(s, v, RunSettings{}).initial_state();
    EXPECT_NEAR(x(0) * units::kMToFt, 2.0955646325459316E7, 4e-9);
    EXPECT_NEAR(x(4) * units::kMToFt, 1528.1098290457676, 1e-12);
  }
  {
    const Scenario& s = catalog().find("atmos-09");
    const Vehicle v = load_vehicle(s, SIXDOF_TEST_DATA_DIR);
    const State13 x = AtmosphericFlight(s, v, RunSettings{}).initial_state();
    EXPECT_NEAR(x(3) * units::kMToFt, 1000.0, 1e-12);
    EXPECT_NEAR(x(4) * units::kMToFt, 2525.9221945457675, 1e-11);
    EXPECT_NEAR(x(11) * units::kRadToDeg, -0.004178074132240403, 1e-17);
  }
}

TEST(Simulation, FailureKeepsWhatWasRecorded) {
  // Case 9 thrown upward (1000 ft/s) from 50 m below the top of the US 1976
  // model (1000 km) leaves it within 0.2 s: the run must stop with a status
  // naming the cause and keep the samples before it.
  Scenario s = catalog().find("atmos-09");
  s.initial.position.h_m = 999950.0;
  const RunResult r = run_scenario(s, RunSettings{}, SIXDOF_TEST_DATA_DIR);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.status.find("outside the US 1976 model range"), std::string::npos) << r.status;
  EXPECT_GT(r.history.rows(), 1u);
  EXPECT_LT(r.history.rows(), 301u);
}

TEST(Simulation, AdaptiveAndFixedStepAgree) {
  // DP54 at rtol 1e-12 and RK4 at 5 ms are both far more accurate than the
  // family spread; they must agree to well within it (altitude after 30 s of
  // case 9, where the SIMs spread by 4 ft).
  const Scenario& s = catalog().find("atmos-09");
  RunSettings dp;
  dp.integrator = IntegratorKind::DormandPrince54;
  dp.error_control.rtol = dp.error_control.atol = 1e-12;
  const RunResult a = run_scenario(s, RunSettings{}, SIXDOF_TEST_DATA_DIR);
  const RunResult b = run_scenario(s, dp, SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(a.ok && b.ok);
  const auto k = static_cast<std::size_t>(a.history.find("altitudeMsl_ft"));
  EXPECT_NEAR(a.history.columns[k].back(), b.history.columns[k].back(), 1e-6);
}
