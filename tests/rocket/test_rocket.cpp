// Case 17, the two-stage rocket: events landed on exactly and continuously,
// and the run against the SIM 04/05 end points with the model choices those
// tools made (docs/case17.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "core/recording/signals.hpp"
#include "core/scenario/rocket_flight.hpp"
#include "core/scenario/run.hpp"
#include "sweeps/variant_options.hpp"
#include "reference/catalog.hpp"
#include "reference/nesc_csv.hpp"

using namespace sixdof;

namespace {

Scenario case17(double duration_s = 0.0) {
  Scenario s = reference::load_scenario(std::filesystem::path(SIXDOF_TEST_CASES_DIR) / "atmos-17.toml");
  if (duration_s > 0.0) s.duration_s = duration_s;
  return s;
}

TwoStageRocket load_rocket(const Scenario& s) {
  const std::filesystem::path m = std::filesystem::path(SIXDOF_TEST_DATA_DIR) / "models";
  return TwoStageRocket::load(m / s.aero_model, m / s.inertia_model, m / s.rocket().propulsion_model);
}

double last(const TimeHistory& h, const char* name) { return h.columns[static_cast<std::size_t>(h.find(name))].back(); }

}  // namespace

TEST(Rocket, ReaderAndEventTimesInClosedForm) {
  const Scenario s = case17();
  ASSERT_TRUE(std::holds_alternative<Rocket>(s.kind));
  const TwoStageRocket rocket = load_rocket(s);
  RocketFlight f(s, rocket, RunSettings{});
  // t_bo = propellant / (T / (Isp g0)), g0 = 9.8066 as in twostage_prop.dml.
  const double t_bo1 = 180000.0 / (17.0e6 / (360.0 * 9.8066));
  const double t_bo2 = t_bo1 + 96.79 + 80000.0 / (5.0e6 / (390.0 * 9.8066));
  EXPECT_DOUBLE_EQ(f.event_times()[0], 0.0);
  EXPECT_NEAR(f.event_times()[1], t_bo1, 1e-12 * t_bo1);
  EXPECT_NEAR(f.event_times()[2], t_bo1 + 96.79, 1e-12 * t_bo2);
  EXPECT_NEAR(f.event_times()[3], t_bo2, 1e-12 * t_bo2);
  EXPECT_NEAR(f.next_event_after(1.0), t_bo1, 1e-12 * t_bo1);
}

TEST(Rocket, CaseFileCopiesTheModelsPropulsionNumbers) {
  // The case file's [propulsion] numbers are the models' (thrust and Isp are
  // set into the propulsion model from them, the propellant masses are the
  // inertia model's): the nominal file must agree with the unmodified DMLs,
  // to rounding (1e-12 relative).
  const Scenario s = case17();
  const RocketDefinition& d = s.rocket();
  const TwoStageRocket rocket = load_rocket(s);  // the DMLs as published, no overrides
  TwoStageWorkspace ws = rocket.make_workspace();
  const PropulsionOutput p1 = rocket.propulsion(true, false, ws), p2 = rocket.propulsion(false, true, ws);
  EXPECT_NEAR(p1.thrust_N, d.stage1.thrust_N, 1e-12 * d.stage1.thrust_N);
  EXPECT_NEAR(p2.thrust_N, d.stage2.thrust_N, 1e-12 * d.stage2.thrust_N);
  EXPECT_NEAR(p1.mass_flow_kg_s, d.stage1.thrust_N / (d.stage1.isp_s * d.g0_for_mass_flow_m_s2), 1e-12 * p1.mass_flow_kg_s);
  EXPECT_NEAR(p2.mass_flow_kg_s, d.stage2.thrust_N / (d.stage2.isp_s * d.g0_for_mass_flow_m_s2), 1e-12 * p2.mass_flow_kg_s);
  EXPECT_NEAR(rocket.capacity_kg(1), d.stage1.propellant_kg, 1e-12 * d.stage1.propellant_kg);
  EXPECT_NEAR(rocket.capacity_kg(2), d.stage2.propellant_kg, 1e-12 * d.stage2.propellant_kg);
}

TEST(Rocket, MovingAnEventByAFractionOfAStepChangesTheResultContinuously) {
  // Run past stage-1 burnout (37.38 s) with the events shifted by 0, 0.2 h and
  // 0.4 h. A loop that only noticed the cut-off at the next step boundary would
  // give the same answer for shifts inside one step (a staircase); landing on
  // the event makes the change proportional to the shift. Linearity to 5 % is
  // the second-order remainder of a 0.4 h = 2 ms perturbation in a 40 s run.
  const Scenario s = case17(40.0);
  const TwoStageRocket rocket = load_rocket(s);
  RunSettings settings;
  auto altitude_after = [&](double shift) {
    RocketOptions o;
    o.event_shift_s = shift;
    RocketFlight f(s, rocket, settings, o);
    const RunResult r = run_flight(f, s.duration_s, s.record_interval_s, settings, make_nesc_atmospheric_history());
    EXPECT_TRUE(r.ok) << r.status;
    return last(r.history, "altitudeMsl_ft");
  };
  const double h = settings.step_s;
  const double a0 = altitude_after(0.0), a1 = altitude_after(0.2 * h), a2 = altitude_after(0.4 * h);
  const double d1 = a1 - a0, d2 = a2 - a0;
  EXPECT_NE(d1, 0.0);
  EXPECT_NEAR(d2 / d1, 2.0, 0.1) << "d1 = " << d1 << " ft, d2 = " << d2 << " ft";
}

TEST(Rocket, Case17RunsTo200sWithTheStandardAtmosphere) {
  const Scenario s = case17();
  const RunResult r = simulate_rocket(s, RunSettings{}, SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(r.ok) << r.status;
  ASSERT_EQ(r.history.rows(), 2001u);
  // Above 86 km the standard defines no speed of sound: the recorder carries NaN.
  EXPECT_TRUE(std::isnan(last(r.history, "speedOfSound_ft_s")));
  EXPECT_GT(last(r.history, "airDensity_slug_ft3"), 0.0);
  EXPECT_GT(last(r.history, "altitudeMsl_ft"), 700000.0);
}

TEST(Rocket, WithSim45ModelChoicesItLandsOnTheirEndPoints) {
  // SIM 04/05 record zero density above 86 km and their pitch rate grows as
  // J^-1/2 during the stage-2 burn (docs/case17.md). With those two choices
  // ours must be, at 200 s, no farther from the nearer of them than they are
  // from each other (the family rule of docs/comparison.md at that instant),
  // in altitude; in longitude the downrange distance R*dlon may be up to twice
  // that altitude spread (the trajectory is ~22 deg from horizontal at 200 s,
  // so a path-length error moves downrange about 2.5x more than altitude).
  // Selected as a user does (--atmosphere equations+vacuum-above-86km
  // --inertia-rate-term half), through the one entry point the CLI uses.
  const Scenario s = case17();
  RunSettings settings;
  settings.atmosphere = sweeps::parse_atmosphere_form("equations+vacuum-above-86km");
  ASSERT_EQ(settings.atmosphere.above_86km(), Above86km::Vacuum);
  settings.rocket.inertia_rate = inertia_rate_term_from_name("half");
  const RunResult r = run_scenario(s, settings, SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(r.ok) << r.status;
  const auto sims = reference::load_reference_sims(SIXDOF_TEST_DATA_DIR, *s.nesc_folder, true);
  const TimeHistory* s4 = nullptr;
  const TimeHistory* s5 = nullptr;
  for (const auto& [sim, h] : sims) {
    if (sim == "04") s4 = &h;
    if (sim == "05") s5 = &h;
  }
  if (!s4 || !s5) GTEST_SKIP() << "SIM 04/05 sampled files absent";
  const double alt = last(r.history, "altitudeMsl_ft"), lon = last(r.history, "longitude_deg");
  const double alt4 = last(*s4, "altitudeMsl_ft"), alt5 = last(*s5, "altitudeMsl_ft");
  const double lon4 = last(*s4, "longitude_deg"), lon5 = last(*s5, "longitude_deg");
  const double spread_ft = std::abs(alt4 - alt5);
  EXPECT_LE(std::min(std::abs(alt - alt4), std::abs(alt - alt5)), spread_ft);
  const double ft_per_deg = 6378137.0 / 0.3048 * 3.14159265358979323846 / 180.0;
  EXPECT_LE(std::min(std::abs(lon - lon4), std::abs(lon - lon5)) * ft_per_deg, 2.0 * spread_ft);
}

TEST(Rocket, ChoiceNamesAreCheckedAndNamed) {
  EXPECT_THROW(inertia_rate_term_from_name("quarter"), std::invalid_argument);
  EXPECT_EQ(sweeps::parse_atmosphere_form("table-1000m+isothermal-above-86km").above_86km(), Above86km::Isothermal);
  try {
    sweeps::parse_atmosphere_form("equations+vacuum");
    FAIL() << "an unknown suffix must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("equations+vacuum"), std::string::npos) << e.what();
  }
}
