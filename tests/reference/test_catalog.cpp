// The scenario catalog: all 43 NESC definitions (plus case 14 and orbital
// case 1) are present, and runnable definitions convert to SI correctly.
#include <gtest/gtest.h>

#include <set>

#include "core/math/units.hpp"
#include "reference/catalog.hpp"
#include "tests/support/catalog.hpp"

using namespace sixdof;

namespace {
using sixdof::test::catalog;
}  // namespace

TEST(Catalog, EveryCaseIdOfTheCommandContractIsDefined) {
  std::set<std::string> expected;
  for (int i = 1; i <= 12; ++i) expected.insert((i < 10 ? "atmos-0" : "atmos-") + std::to_string(i));
  for (const char* id : {"atmos-13p1", "atmos-13p2", "atmos-13p3", "atmos-13p4", "atmos-14", "atmos-15", "atmos-16",
                         "atmos-17", "orbit-01", "orbit-02", "orbit-03A", "orbit-03B", "orbit-04", "orbit-05A",
                         "orbit-05B", "orbit-05C", "orbit-06A", "orbit-06B", "orbit-06C", "orbit-06D", "orbit-07A",
                         "orbit-07B", "orbit-07C", "orbit-07D", "orbit-08A", "orbit-08B", "orbit-09A", "orbit-09B",
                         "orbit-09C", "orbit-09D", "orbit-10A", "orbit-10B", "orbit-10C", "orbit-10D", "orbit-full"})
    expected.insert(id);
  std::set<std::string> found;
  int orbital = 0;
  for (const Scenario& s : catalog().all()) {
    found.insert(s.id);
    orbital += s.category == "orbital";
    EXPECT_FALSE(s.title.empty()) << s.id;
    EXPECT_FALSE(s.verifies.empty()) << s.id;
    EXPECT_GT(s.duration_s, 0.0) << s.id;
    if (!s.runnable) {
      EXPECT_FALSE(s.not_runnable_reason.empty()) << s.id;
    }
  }
  EXPECT_EQ(found, expected);
  EXPECT_EQ(orbital, 27);
  EXPECT_THROW(catalog().find("atmos-18"), reference::ScenarioError);
}

TEST(Catalog, CasesOneToTenRunAndConvertToSi) {
  for (int i = 1; i <= 10; ++i) {
    const std::string id = (i < 10 ? "atmos-0" : "atmos-") + std::to_string(i);
    EXPECT_TRUE(catalog().find(id).runnable) << id;
  }
  // Case 2: the SIMs start at 30000 ft (CASES.md conflict with the workbook's 0 ft).
  EXPECT_DOUBLE_EQ(catalog().find("atmos-02").initial.position.h_m, 30000.0 * units::kFtToM);
  // Case 8: east wind = 0.003 h_ft - 20 ft/s.
  const WindModel& w = catalog().find("atmos-08").wind;
  EXPECT_EQ(w.kind, WindModel::Kind::LinearShear);
  EXPECT_NEAR(w.velocity_N(30000.0 * units::kFtToM).y(), 70.0 * units::kFtToM, 1e-12);
  // Case 4: round, non-rotating, inverse-square.
  const Scenario& c4 = catalog().find("atmos-04");
  EXPECT_EQ(c4.earth.f, 0.0);
  EXPECT_EQ(c4.earth.omega_rad_s, 0.0);
  EXPECT_EQ(c4.gravitation, GravitationModel::InverseSquare);
  // Case 9: yaw 90 deg, launched east and up at 1000 ft/s each, rates relative to the Earth.
  const InitialConditions& ic9 = catalog().find("atmos-09").initial;
  EXPECT_NEAR(ic9.attitude_BN.yaw_rad, units::kPi / 2, 1e-15);
  EXPECT_EQ(ic9.rate_reference, BodyRateReference::Earth);
  EXPECT_NEAR(ic9.v_EB_N_m_s.z(), -1000.0 * units::kFtToM, 1e-12);
}

TEST(Catalog, EverySourceTextIsKept) {
  for (const Scenario& s : catalog().all()) EXPECT_NE(s.source_text.find("id = \"" + s.id + "\""), std::string::npos);
}

// read_scenario_text is load_scenario without the disk: the same scenario
// from the same text, and the name it is given is the one checked and quoted.
TEST(Catalog, ScenarioTextReadsAsItsFile) {
  for (const Scenario& f : catalog().all()) {
    const Scenario t = reference::read_scenario_text(f.file, f.source_text);
    EXPECT_EQ(t.id, f.id);
    EXPECT_EQ(t.file, f.file);
    EXPECT_EQ(t.kind.index(), f.kind.index()) << f.id;
    ASSERT_EQ(t.parameters.size(), f.parameters.size()) << f.id;
    for (std::size_t i = 0; i < t.parameters.size(); ++i) {
      EXPECT_EQ(t.parameters[i].name, f.parameters[i].name) << f.id;
      EXPECT_EQ(t.parameters[i].nominal, f.parameters[i].nominal) << f.id << " " << f.parameters[i].name;
    }
  }
  const Scenario& atmos01 = catalog().find("atmos-01");
  try {
    reference::read_scenario_text("/nonexistent/other.toml", atmos01.source_text);
    ADD_FAILURE() << "accepted an id that is not the file's name";
  } catch (const reference::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/other.toml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not match the file name"), std::string::npos) << e.what();
  }
}
