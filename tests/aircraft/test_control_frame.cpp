// Timing of the aircraft control law (RunSettings::control_law_continuous,
// control_frame_s): sampled at the start of each control frame and held
// through the integrator's stages (default: one frame per integration step),
// or evaluated continuously. The effect on the NESC family is in
// tests/cases/test_f16_variants.cpp.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/scenario/aircraft_flight.hpp"
#include "core/scenario/run.hpp"
#include "reference/catalog.hpp"
#include "tests/support/catalog.hpp"

using namespace sixdof;

namespace {

using sixdof::test::catalog;

RunSettings continuous() {
  RunSettings s;
  s.control_law_continuous = true;
  return s;
}

// The derivative's pitch component: the body angular acceleration about y
// (state layout r, v, q, w: StateView).
constexpr int kQdot = 11;

}  // namespace

// Case 13.1 (SAS and autopilot on): the control law feeds back the pitch rate,
// so a state with another pitch rate gets another elevator, unless it is held.
TEST(ControlFrame, SampledAtTheFrameStartAndHeldUntilTheNextFrame) {
  const Scenario& sc = catalog().find("atmos-13p1");
  const AircraftModel model = load_aircraft_model(sc, SIXDOF_TEST_DATA_DIR);
  RunSettings sampled;  // default: the frame is the 5 ms step
  ASSERT_FALSE(sampled.control_law_continuous);
  AircraftFlight s(sc, model, sampled), c(sc, model, continuous());
  State13 x0 = s.initial_state();
  s.apply_event(0.0, x0);
  State13 xc = x0;
  c.apply_event(0.0, xc);
  State13 x1 = x0;
  x1(11) += 0.02;  // w_IB_B.y: +1.15 deg/s pitch rate

  State13 ds, dc;
  s.begin_step(0.0, x0);  // samples at x0
  s(0.0, x0, ds);
  c(0.0, x0, dc);
  EXPECT_EQ(ds, dc) << "at the sample itself the held outputs are the continuous ones";

  s(0.0025, x1, ds);  // a later stage of the same step: x0's elevator
  c(0.0025, x1, dc);  // x1's elevator
  EXPECT_NE(ds(kQdot), dc(kQdot));
  const double held = ds(kQdot);
  s.begin_step(0.0025, x1);  // not a frame start: no new sample
  s(0.0025, x1, ds);
  EXPECT_EQ(ds(kQdot), held);

  s.begin_step(0.005, x1);  // the next frame: sampled at x1
  s(0.005, x1, ds);
  c(0.005, x1, dc);
  EXPECT_EQ(ds, dc);
}

// Case 11 flies with SAS and autopilot off: the control outputs are the
// trim's constants, so sampling them changes nothing, bit for bit.
TEST(ControlFrame, UnaugmentedFlightIsTheSameSampledOrContinuous) {
  Scenario sc = catalog().find("atmos-11");
  sc.duration_s = 5.0;
  const RunResult a = run_scenario(sc, RunSettings{}, SIXDOF_TEST_DATA_DIR);
  const RunResult b = run_scenario(sc, continuous(), SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(a.ok && b.ok) << a.status << " " << b.status;
  EXPECT_EQ(a.history.columns, b.history.columns);
}

TEST(ControlFrame, FrameMustBeAWholeNumberOfStepsOfASingleStepIntegrator) {
  const Scenario& sc = catalog().find("atmos-13p1");
  const AircraftModel model = load_aircraft_model(sc, SIXDOF_TEST_DATA_DIR);
  RunSettings st;
  st.control_frame_s = 0.0075;  // 1.5 steps of 5 ms
  EXPECT_THROW(AircraftFlight(sc, model, st), std::invalid_argument);
  st.control_frame_s = 0.01;
  EXPECT_NO_THROW(AircraftFlight(sc, model, st));
  st.control_frame_s = -0.01;
  EXPECT_THROW(AircraftFlight(sc, model, st), std::invalid_argument);
  st.control_frame_s = 0.01;
  st.integrator = IntegratorKind::DormandPrince54;
  EXPECT_THROW(AircraftFlight(sc, model, st), std::invalid_argument);
  // The default with an adaptive or multistep scheme is continuous (documented), not an error.
  st.control_frame_s = 0.0;
  EXPECT_NO_THROW(AircraftFlight(sc, model, st));
  st.integrator = IntegratorKind::AdamsBashforthMoulton4;
  EXPECT_NO_THROW(AircraftFlight(sc, model, st));
}
