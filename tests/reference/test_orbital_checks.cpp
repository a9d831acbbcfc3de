// The independent checks of the orbital cases (reference/orbital_checks.hpp):
// each passes on sixdof's run of the cases that exercise it, and each fails
// when the run (or the reference) is wrong by a small, known amount.
#include <gtest/gtest.h>

#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "../support/catalog.hpp"
#include "../support/shell.hpp"
#include "core/scenario/orbital_definition.hpp"
#include "core/scenario/run.hpp"
#include "reference/orbital_checks.hpp"

namespace fs = std::filesystem;
using namespace sixdof;
using sixdof::test::catalog;

namespace {

RunSettings case_settings() {
  RunSettings s;
  s.step_from_scenario = true;
  return s;
}

RunResult run(const Scenario& s) { return run_scenario(s, case_settings(), SIXDOF_TEST_DATA_DIR); }

// The case with its definition changed by `edit`.
template <class Edit>
Scenario edited(const std::string& id, Edit edit) {
  Scenario s = catalog().find(id);
  auto d = std::make_shared<OrbitalDefinition>(s.orbital());
  edit(*d);
  s.kind = Orbital{d};
  return s;
}

reference::CaseChecks checks_of(const Scenario& s, const RunResult& r, const fs::path& data = SIXDOF_TEST_DATA_DIR) {
  return reference::check_orbital_case(s, r, case_settings(), data);
}

// The checks of case `s` on runs of `model` (at the case's step and at the
// refined one): how a simulation whose model differs from the definition
// looks to them.
reference::CaseChecks checks_of_model(const Scenario& s, const Scenario& model) {
  RunSettings fixed = case_settings();
  fixed.step_from_scenario = false;
  fixed.step_s = s.default_step_s;
  return reference::check_orbital_case(
      s, run_scenario(model, fixed, SIXDOF_TEST_DATA_DIR),
      run_scenario(model, reference::refined_settings(fixed), SIXDOF_TEST_DATA_DIR), fixed, SIXDOF_TEST_DATA_DIR);
}

const reference::IndependentCheck* find(const reference::CaseChecks& c, const std::string& name) {
  const auto it = std::find_if(c.checks.begin(), c.checks.end(), [&](const auto& k) { return k.name == name; });
  return it == c.checks.end() ? nullptr : &*it;
}

void scale_column(TimeHistory& h, const std::string& name, double factor) {
  const long k = h.find(name);
  ASSERT_GE(k, 0) << name;
  for (double& v : h.columns[static_cast<std::size_t>(k)]) v *= factor;
}

}  // namespace

// One case per kind of check; every check of each passes, and the cases
// name the checks they carry (a check that silently stops applying fails).
TEST(OrbitalChecks, EveryCheckPassesOnTheCasesThatExerciseIt) {
  struct Expect {
    const char* id;
    std::vector<std::string> checks;
  };
  const std::vector<Expect> cases = {
      {"orbit-01", {"logged planetary constants", "Kepler closed form"}},
      {"orbit-02", {"Kepler closed form", "torque-free rotation: angular momentum", "torque-free rotation: kinetic energy"}},
      {"orbit-03B", {"JEOD end state: position", "JEOD end state: velocity", "JEOD end state: attitude"}},
      {"orbit-06A", {"energy budget"}},
      {"orbit-06C", {"Kepler closed form", "plane change: impulsive estimate", "JEOD end state: position"}},
      {"orbit-09B", {"JEOD end state: attitude", "JEOD end state: body rate", "torque-free rotation: angular momentum"}},
      {"orbit-10A", {"gravity-gradient libration period", "JEOD end state: position"}},
  };
  for (const Expect& e : cases) {
    const Scenario& s = catalog().find(e.id);
    const reference::CaseChecks c = checks_of(s, run(s));
    EXPECT_TRUE(c.error.empty()) << e.id << ": " << c.error;
    for (const std::string& name : e.checks) EXPECT_NE(find(c, name), nullptr) << e.id << " lacks " << name;
    for (const auto& k : c.checks) {
      EXPECT_TRUE(k.passed()) << e.id << " " << k.name << ": " << k.value << " > " << k.tolerance << " " << k.unit;
      EXPECT_TRUE(std::isfinite(k.tolerance)) << e.id << " " << k.name;
      EXPECT_FALSE(k.tolerance_source.empty()) << e.id << " " << k.name;
    }
  }
}

// The unchecked effects are listed, not hidden: 3A has no check of its
// orbit in the 4x4 field (no JEOD row), 9D none of its pulses themselves,
// 10C none of its rotation.
TEST(OrbitalChecks, UncheckedEffectsAreListed) {
  const auto unchecked = [](const char* id) {
    const Scenario& s = catalog().find(id);
    return checks_of(s, run(s)).unchecked_effects;
  };
  EXPECT_EQ(unchecked("orbit-03A"), std::vector<std::string>{"the orbit in the spherical-harmonic field"});
  EXPECT_EQ(unchecked("orbit-09D"),
            (std::vector<std::string>{"the force pulses themselves", "the torque pulses themselves"}));
  EXPECT_TRUE(unchecked("orbit-02").empty());
  // 10C's JEOD row judges its orbit; its rotation (JEOD starts it at another
  // rate) and the elliptic orbit's libration are not judged.
  EXPECT_EQ(unchecked("orbit-10C"), std::vector<std::string>{"the rotation under the gravity-gradient torque"});
}

// GM off by 1e-9 in the run moves the orbit by ~0.3 m along track in 8 h,
// 5000 x the Kepler tolerance; the other checks are not affected.
TEST(OrbitalChecks, KeplerFailsForAWrongGravitationalParameter) {
  const Scenario& s = catalog().find("orbit-02");
  const Scenario wrong = edited("orbit-02", [](OrbitalDefinition& d) { d.gm_m3_s2 *= 1.0 + 1e-9; });
  const reference::CaseChecks c = checks_of_model(s, wrong);
  const auto* k = find(c, "Kepler closed form");
  ASSERT_NE(k, nullptr);
  EXPECT_FALSE(k->passed()) << k->value << " <= " << k->tolerance;
  EXPECT_GT(k->value, 0.05);
}

// A torque of 1e-6 N m for 100 s (1e-4 N m s of angular impulse) the case
// does not have: the angular-momentum check sees it.
TEST(OrbitalChecks, TorqueFreeRotationFailsForAnUndefinedTorque) {
  const Scenario& s = catalog().find("orbit-02");
  const Scenario wrong = edited("orbit-02", [](OrbitalDefinition& d) {
    d.pulses.push_back(BodyPulse{BodyPulse::Kind::Torque, 600.0, 700.0, Vector3(1e-6, 0.0, 0.0)});
  });
  const reference::CaseChecks c = checks_of_model(s, wrong);
  const auto* k = find(c, "torque-free rotation: angular momentum");
  ASSERT_NE(k, nullptr);
  EXPECT_FALSE(k->passed()) << k->value << " <= " << k->tolerance;
}

// Recorded drag 1 % larger than the drag that moved the orbit: the energy
// budget no longer closes.
TEST(OrbitalChecks, EnergyBudgetFailsWhenTheRecordedPerturbationIsNotTheIntegratedOne) {
  const Scenario& s = catalog().find("orbit-06A");
  RunSettings fixed = case_settings();
  fixed.step_from_scenario = false;
  fixed.step_s = s.default_step_s;
  RunResult r = run_scenario(s, fixed, SIXDOF_TEST_DATA_DIR);
  RunResult fine = run_scenario(s, reference::refined_settings(fixed), SIXDOF_TEST_DATA_DIR);
  ASSERT_TRUE(r.ok && fine.ok) << r.status;
  for (TimeHistory* h : {&r.history, &fine.history})
    for (const char* axis : {"X", "Y", "Z"}) {
      const auto a = static_cast<std::size_t>(h->find(std::string("eiAccel_m_s2_") + axis));
      const auto g = static_cast<std::size_t>(h->find(std::string("eiGravitation_m_s2_") + axis));
      for (std::size_t i = 0; i < h->rows(); ++i)
        h->columns[a][i] = h->columns[g][i] + 1.01 * (h->columns[a][i] - h->columns[g][i]);
    }
  const reference::CaseChecks c = reference::check_orbital_case(s, r, fine, fixed, SIXDOF_TEST_DATA_DIR);
  const auto* k = find(c, "energy budget");
  ASSERT_NE(k, nullptr);
  EXPECT_FALSE(k->passed()) << k->value << " <= " << k->tolerance;
}

// A run recorded every 10 s is measured itself: with GM 3 % off the orbit
// period and so the libration period differ by 1.5 %, three times the bound.
TEST(OrbitalChecks, LibrationPeriodFailsForAWrongOrbitPeriod) {
  Scenario s = catalog().find("orbit-10A");
  s.record_interval_s = 10.0;
  Scenario wrong = edited("orbit-10A", [](OrbitalDefinition& d) { d.gm_m3_s2 *= 1.03; });
  wrong.record_interval_s = 10.0;
  const reference::CaseChecks c = checks_of(s, run(wrong)), right = checks_of(s, run(s));
  const auto* k = find(c, "gravity-gradient libration period");
  const auto* good = find(right, "gravity-gradient libration period");
  ASSERT_NE(k, nullptr);
  ASSERT_NE(good, nullptr);
  EXPECT_FALSE(k->passed()) << k->value << " <= " << k->tolerance;
  EXPECT_TRUE(good->passed()) << good->value << " > " << good->tolerance;
}

// A logged constant that is not the definition's, or that changes during
// the run, fails by far more than 4 ulp.
TEST(OrbitalChecks, LoggedConstantsFailWhenOneDiffers) {
  const Scenario& s = catalog().find("orbit-01");
  RunResult r = run(s);
  ASSERT_TRUE(r.ok);
  scale_column(r.history, "polar_radius_m", 1.0 + 1e-14);
  const reference::CaseChecks c = checks_of(s, r);
  const auto* k = find(c, "logged planetary constants");
  ASSERT_NE(k, nullptr);
  EXPECT_FALSE(k->passed()) << k->value;
  EXPECT_NE(k->quantity.find("polar_radius_m"), std::string::npos) << k->quantity;
}

// The JEOD comparison against a JEOD file whose 9A end position is 1 mm off
// (a data directory of links to the real one, with that file rewritten).
TEST(OrbitalChecks, JeodEndStateFailsAgainstAShiftedRow) {
  const fs::path data = fs::temp_directory_path() / ("sixdof_jeod_shift_" + std::to_string(::getpid()));
  fs::remove_all(data);
  fs::create_directories(data / "orbital");
  for (const auto& e : fs::directory_iterator(SIXDOF_TEST_DATA_DIR))
    if (e.path().filename() != "orbital") fs::create_symlink(e.path(), data / e.path().filename());
  std::ifstream in(fs::path(SIXDOF_TEST_DATA_DIR) / "orbital" / "jeod_SIM_dyncomp_val_states.csv");
  std::ofstream out(data / "orbital" / "jeod_SIM_dyncomp_val_states.csv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("9A,28800", 0) == 0) {  // run,time,x,...: x + 1 mm
      std::stringstream ss(line);
      std::string id, t, x, rest;
      std::getline(ss, id, ',');
      std::getline(ss, t, ',');
      std::getline(ss, x, ',');
      std::getline(ss, rest);
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g", std::stod(x) + 1e-3);
      line = id + "," + t + "," + buf + "," + rest;
    }
    out << line << "\n";
  }
  out.close();
  const Scenario& s = catalog().find("orbit-09A");
  const RunResult r = run(s);
  const reference::CaseChecks real = checks_of(s, r);
  const auto* good = find(real, "JEOD end state: position");
  const reference::CaseChecks shifted = checks_of(s, r, data);
  const auto* bad = find(shifted, "JEOD end state: position");
  ASSERT_NE(good, nullptr);
  ASSERT_NE(bad, nullptr) << shifted.error;
  EXPECT_TRUE(good->passed()) << good->value << " > " << good->tolerance;
  EXPECT_FALSE(bad->passed()) << bad->value << " <= " << bad->tolerance;
  fs::remove_all(data);
}

TEST(OrbitalChecks, MissingJeodFileIsAnErrorNamingIt) {
  EXPECT_THROW(
      {
        try {
          reference::read_jeod_end_states("/nonexistent/data");
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("jeod_SIM_dyncomp_val_states.csv"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
}

TEST(OrbitalChecks, CsvHasOneRowPerCheckWithItsVerdict) {
  const Scenario& s = catalog().find("orbit-02");
  const reference::CaseChecks c = checks_of(s, run(s));
  std::ostringstream csv;
  reference::write_independent_checks_csv(csv, {c});
  std::istringstream lines(csv.str());
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "case,check,quantity,value,tolerance,unit,verdict,tolerance_source,note");
  std::size_t rows = 0;
  while (std::getline(lines, line)) {
    ++rows;
    EXPECT_EQ(line.rfind("orbit-02,", 0), 0u) << line;
    EXPECT_NE(line.find(",pass,"), std::string::npos) << line;
  }
  EXPECT_EQ(rows, c.checks.size() + c.unchecked_effects.size());
}

// `check CASE...` names cases (atmospheric and orbital together), writes
// checks.csv, and -q prints only the final summary lines.
TEST(OrbitalChecks, CheckCommandGivesVerdictsForNamedCases) {
  const fs::path out = fs::temp_directory_path() / ("sixdof_check_named_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const test::Outcome o = test::run_cli("check orbit-02 atmos-09 --require-inside -q --data " +
                                        std::string(SIXDOF_TEST_DATA_DIR) + " -o " + out.string());
  EXPECT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("independent checks of 1 orbital case(s): 3 pass, 0 fail"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("Case atmos-09"), std::string::npos) << "-q prints no table:\n" << o.output;
  EXPECT_TRUE(fs::exists(out / "checks.csv"));
  EXPECT_TRUE(fs::exists(out / "summary.csv"));
  EXPECT_NE(test::slurp(out / "checks.csv").find("orbit-02,Kepler closed form,"), std::string::npos);
  fs::remove_all(out);
}
