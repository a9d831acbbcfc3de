// sixdof explain (sweeps/explain.hpp, docs/explain.md): the attribution
// arithmetic against closed forms, and the paper's explanations of cases 9
// and 11 (NASA/TM-2015-218675) rediscovered from the data alone: explain is
// given the full candidate sweep and the SIM files, never the answer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "outputs/hdf5_store.hpp"
#include "reference/catalog.hpp"
#include "reference/nesc_csv.hpp"
#include "sweeps/explain.hpp"
#include "tests/support/catalog.hpp"

namespace sixdof {
namespace {

namespace fs = std::filesystem;

// Sums of a few squares: exact to a few ulps of 1.
constexpr double kArithmeticTol = 1e-14;

TEST(ExplainArithmetic, ClosedForms) {
  // d = +-1 alternating: RMS(d) = 1.
  const std::vector<double> d{1.0, -1.0, 1.0, -1.0};
  // delta = d/2: residual = RMS(d/2) = 0.5, fraction = 0.5.
  const sweeps::Attribution half = sweeps::attribute(d, std::vector<double>{0.5, -0.5, 0.5, -0.5});
  EXPECT_NEAR(half.rms_deviation, 1.0, kArithmeticTol);
  EXPECT_NEAR(half.residual, 0.5, kArithmeticTol);
  EXPECT_NEAR(half.fraction_explained, 0.5, kArithmeticTol);
  // delta = d: all of it; delta = -d: residual 2, fraction -1 (the sign is kept).
  EXPECT_EQ(sweeps::attribute(d, d).fraction_explained, 1.0);
  const sweeps::Attribution wrong = sweeps::attribute(d, std::vector<double>{-1.0, 1.0, -1.0, 1.0});
  EXPECT_NEAR(wrong.residual, 2.0, kArithmeticTol);
  EXPECT_NEAR(wrong.fraction_explained, -1.0, kArithmeticTol);
  // d = sin(t), delta = a sin(t) over whole periods: fraction = 1 - |1 - a|;
  // d = sin, delta = cos (orthogonal): residual = sqrt(2) RMS(d), fraction = 1 - sqrt(2).
  std::vector<double> s, s07, c;
  for (int i = 0; i < 400; ++i) {
    const double t = 2.0 * std::numbers::pi * i / 400.0;
    s.push_back(std::sin(t));
    s07.push_back(0.7 * std::sin(t));
    c.push_back(std::cos(t));
  }
  EXPECT_NEAR(sweeps::attribute(s, s07).fraction_explained, 0.7, 1e-12);
  EXPECT_NEAR(sweeps::attribute(s, c).fraction_explained, 1.0 - std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(std::isnan(sweeps::attribute(std::vector<double>{0.0, 0.0}, std::vector<double>{1.0, 1.0}).fraction_explained));
  EXPECT_THROW(sweeps::attribute(d, std::vector<double>{1.0}), std::invalid_argument);
}

TEST(ExplainArithmetic, PrintQuantum) {
  // Ten significant digits (SIM 02's precision): 1.234567891 has quantum
  // 1e-9, 2.5e3 printed with the same ten digits has 1e-6.
  const std::vector<double> v{1.234567891, 2.5e3};
  const double expected = std::sqrt((1e-18 + 1e-12) / 2.0);
  EXPECT_NEAR(sweeps::print_quantum_rms(v), expected, 1e-6 * expected);
  EXPECT_EQ(sweeps::print_quantum_rms(std::vector<double>{0.0, 0.0}), 0.0);
}

TEST(ExplainCsv, ColumnsQuotingAndSkippedCases) {
  sweeps::CaseExplanation c;
  c.case_id = "atmos-99";
  c.explained = true;
  sweeps::SimExplanation s;
  s.sim = "02";
  s.summary = "atmosphere table, 1000 m breakpoints (3 signals)";
  s.fraction_explained = 0.75;
  s.residual = 0.25;
  sweeps::SignalExplanation e;
  e.signal = "airDensity_slug_ft3";
  e.explanation = "say \"hi\", twice";
  e.fraction_explained = -0.5;  // clamped to 0 in the CSV
  e.residual = 1.5e-9;
  s.signals.push_back(e);
  c.sims.push_back(s);
  std::ostringstream o;
  sweeps::write_explain_csv(o, {c, sweeps::skipped_case("orbit-01", "one tool only")});
  EXPECT_EQ(o.str(),
            "case,sim,signal,explanation,fraction_explained,residual\n"
            "atmos-99,02,all,\"atmosphere table, 1000 m breakpoints (3 signals)\",0.75,0.25\n"
            "atmos-99,02,airDensity_slug_ft3,\"say \"\"hi\"\", twice\",0,1.5e-09\n"
            "orbit-01,-,-,skipped: one tool only,,\n");
}

TEST(ExplainH5, GroupsRoundTrip) {
  const fs::path file = fs::temp_directory_path() / ("explain_groups_" + std::to_string(::getpid()) + ".h5");
  H5Column words{"explanation", true, {"a, b", "", "gravity along geocentric radius"}, {}, ""};
  H5Column values{"residual", false, {}, {1.5, -0.0, std::nan("")}, "ft"};
  write_groups_h5(file, {{"format", "test"}}, {{"table", {words, values}}, {"series/atmos-09/02/x", {values}}});
  const H5Group t = read_group_h5(file, "table");
  ASSERT_EQ(t.columns.size(), 2u);
  EXPECT_EQ(t.columns[0].text, words.text);
  EXPECT_EQ(t.columns[1].numbers[0], 1.5);
  EXPECT_TRUE(std::signbit(t.columns[1].numbers[1]));
  EXPECT_TRUE(std::isnan(t.columns[1].numbers[2]));
  EXPECT_EQ(t.columns[1].units, "ft");
  EXPECT_EQ(read_group_h5(file, "series/atmos-09/02/x").columns.size(), 1u);
  EXPECT_THROW(read_group_h5(file, "nope"), OutputError);
  EXPECT_THROW(write_groups_h5(file, {}, {{"/abs", {}}}), std::invalid_argument);
  fs::remove(file);
}

// ---- the paper as a test ----------------------------------------------------

using sixdof::test::catalog;

const sweeps::SignalExplanation* find(const sweeps::CaseExplanation& e, const std::string& sim, const std::string& signal) {
  for (const auto& s : e.sims)
    if (s.sim == sim)
      for (const auto& sig : s.signals)
        if (sig.signal == signal) return &sig;
  return nullptr;
}

const sweeps::SimExplanation* find_sim(const sweeps::CaseExplanation& e, const std::string& sim) {
  for (const auto& s : e.sims)
    if (s.sim == sim) return &s;
  return nullptr;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class ExplainPaper : public ::testing::Test {
 protected:
  static sweeps::CaseExplanation explain(const std::string& id, double duration_s = 0.0) {
    Scenario s = catalog().find(id);
    if (duration_s > 0.0) s.duration_s = duration_s;
    const auto sims = reference::load_reference_sims(SIXDOF_TEST_DATA_DIR, *s.nesc_folder);
    return sweeps::explain_case(s, sims, SIXDOF_TEST_DATA_DIR);
  }
};

// Case 9: SIM 1's density came from a table with 1000 m breakpoints, SIM 2's
// from a table with a first breakpoint at 1000 m then 500 m steps, and SIM 2
// records its forces one frame (0.01 s) late.
TEST_F(ExplainPaper, Case9TablesAndLateForces) {
  const sweeps::CaseExplanation e = explain("atmos-09");
  ASSERT_TRUE(e.explained) << e.note;

  const auto* rho1 = find(e, "01", "airDensity_slug_ft3");
  ASSERT_NE(rho1, nullptr);
  EXPECT_TRUE(rho1->named);
  EXPECT_EQ(rho1->explanation, "atmosphere table, 1000 m breakpoints");

  const auto* rho2 = find(e, "02", "airDensity_slug_ft3");
  ASSERT_NE(rho2, nullptr);
  EXPECT_TRUE(rho2->named);
  EXPECT_EQ(rho2->explanation, "atmosphere table, 1000 m then 500 m breakpoints");

  for (const char* force : {"aero_bodyForce_lbf_X", "aero_bodyForce_lbf_Z"}) {
    const auto* f2 = find(e, "02", force);
    ASSERT_NE(f2, nullptr) << force;
    EXPECT_TRUE(f2->named) << force << ": " << f2->explanation;
    EXPECT_TRUE(contains(f2->explanation, "atmosphere table, 1000 m then 500 m breakpoints")) << f2->explanation;
    EXPECT_TRUE(contains(f2->explanation, "recording lag 0.01 s")) << f2->explanation;
  }
  // Control: the tools that agree with sixdof's equations are not given a table.
  for (const char* other : {"04", "05", "06"})
    EXPECT_FALSE(contains(find_sim(e, other)->summary, "atmosphere table")) << other << ": " << find_sim(e, other)->summary;
  // The per-SIM summaries lead with the table (it explains most signals).
  EXPECT_EQ(find_sim(e, "01")->summary.rfind("atmosphere table, 1000 m breakpoints (", 0), 0u) << find_sim(e, "01")->summary;
  EXPECT_EQ(find_sim(e, "02")->summary.rfind("atmosphere table, 1000 m then 500 m breakpoints (", 0), 0u)
      << find_sim(e, "02")->summary;
}

// Case 11: SIM 2's gravity vector lies along the geocentric radius (0.18 deg
// from the J2 vector at Kitty Hawk), which rolls its trim solution; SIM 2
// also trims to zero inertial body rate. The trim fixes the whole flight, so
// the first 30 s of the 180 s case carry the signature (and keep the test
// short). sixdof's trim holds the wings level, so SIM 2's -0.17 deg roll at
// t0 itself is not reproduced (docs/explain.md); the signals the deflected
// gravity steers are. SIM 5's gas constant is its English sea-level constants.
TEST_F(ExplainPaper, Case11GeocentricGravityAndZeroRateTrim) {
  const sweeps::CaseExplanation e = explain("atmos-11", 30.0);
  ASSERT_TRUE(e.explained) << e.note;
  const auto* sim2 = find_sim(e, "02");
  ASSERT_NE(sim2, nullptr);
  EXPECT_TRUE(contains(sim2->summary, "gravity along geocentric radius")) << sim2->summary;
  std::size_t named = 0;
  std::string list;
  for (const auto& sig : sim2->signals)
    if (sig.named && contains(sig.explanation, "gravity along geocentric radius")) {
      ++named;
      list += sig.signal + " ";
    }
  // At least three independent signals (the rule names a combination only
  // where it removes half of the deviation's RMS).
  EXPECT_GE(named, 3u) << sim2->summary << "\nnamed: " << list;
  // Control: the tools that used the full J2 vector are not given it.
  for (const char* other : {"04", "05"}) {
    const auto* s = find_sim(e, other);
    ASSERT_NE(s, nullptr);
    EXPECT_FALSE(contains(s->summary, "gravity along geocentric radius")) << other << ": " << s->summary;
  }
  // SIM 5's atmosphere is the rounded English sea-level set (docs/results.md,
  // F-16 cases): found on its speed of sound and density; SIM 4, whose gas
  // constant is nearer the standard's (-8.6e-7 against -2.3e-6), is not given it.
  for (const char* signal : {"speedOfSound_ft_s", "airDensity_slug_ft3"}) {
    const auto* s5 = find(e, "05", signal);
    ASSERT_NE(s5, nullptr) << signal;
    EXPECT_TRUE(s5->named && contains(s5->explanation, "English sea-level constants")) << signal << ": " << s5->explanation;
    const auto* s4 = find(e, "04", signal);
    ASSERT_NE(s4, nullptr) << signal;
    EXPECT_FALSE(s4->named && contains(s4->explanation, "English sea-level constants")) << signal << ": " << s4->explanation;
  }
}

// Case 17: SIM 04/05 record zero density above 86 km and their pitch rate
// grows as J^-1/2 in the stage-2 burn (docs/case17.md, found by hand from the
// records); explain must name both choices for both SIMs on its own, from
// their sampled records (first and last samples) and SIM 06's full one.
TEST(ExplainRocket, Case17SimFourAndFiveVacuumAboveEightySixKmAndHalfJdotOmega) {
  const Scenario& s = catalog().find("atmos-17");
  const auto sims = reference::load_reference_sims(SIXDOF_TEST_DATA_DIR, *s.nesc_folder, true);
  const sweeps::CaseExplanation e = sweeps::explain_case(s, sims, SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(e.explained) << e.note;
  for (const char* id : {"04", "05"}) {
    const auto* sim = find_sim(e, id);
    ASSERT_NE(sim, nullptr) << id;
    EXPECT_TRUE(contains(sim->summary, "no atmosphere above 86 km (vacuum)")) << id << ": " << sim->summary;
    EXPECT_TRUE(contains(sim->summary, "inertia-rate term -1/2 J-dot omega")) << id << ": " << sim->summary;
  }
  // Control: SIM 06's records keep T and a at their 86 km values (isothermal), not vacuum.
  const auto* sim6 = find_sim(e, "06");
  ASSERT_NE(sim6, nullptr);
  EXPECT_FALSE(contains(sim6->summary, "vacuum")) << sim6->summary;
}

}  // namespace
}  // namespace sixdof
