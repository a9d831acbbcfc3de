// A `sixdof check` directory as the report reads it: every case from the one
// store check.h5 (check writes no per-case .h5), the orbital cases'
// independent checks from checks.csv (their verdicts: they have no SIMs),
// and `export` of a case from that store.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/shell.hpp"
#include "batch/batch_store.hpp"
#include "outputs/report_model.hpp"
#include "reference/catalog.hpp"
#include "reference/nesc_csv.hpp"

namespace fs = std::filesystem;
using namespace sixdof;
using sixdof::test::fresh_temp_dir;
using sixdof::test::Outcome;
using sixdof::test::run_cli;
using sixdof::test::slurp;

namespace {

const std::string kData = SIXDOF_TEST_DATA_DIR;

const report::Table* table_captioned(const report::Section& s, const std::string& start) {
  for (const report::Block& b : s.blocks)
    if (const auto* t = std::get_if<report::Table>(&b); t && t->caption.rfind(start, 0) == 0) return t;
  return nullptr;
}

}  // namespace

TEST(ReportCheck, ReadsTheCheckStoreWithTheOrbitalChecksAndExportsItsCases) {
  const fs::path dir = fresh_temp_dir("report_check");
  const fs::path out = dir / "out";
  Outcome o = run_cli("check orbit-02 atmos-09 -q --data " + kData + " -o " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  for (const char* id : {"orbit-02", "atmos-09"}) {
    EXPECT_FALSE(fs::exists(out / (std::string(id) + ".h5"))) << id << ": check keeps every case in check.h5";
    EXPECT_TRUE(fs::exists(out / (std::string(id) + ".csv"))) << id;
    EXPECT_TRUE(fs::exists(out / (std::string(id) + ".ic.toml"))) << id;
  }
  for (const char* f : {"check.h5", "summary.csv", "checks.csv"}) EXPECT_TRUE(fs::exists(out / f)) << f;

  // What checks.csv says of orbit-02, to compare the report with.
  const std::vector<report::IndependentCheckRow> rows = report::read_checks_csv(out / "checks.csv");
  std::size_t pass = 0, fail = 0, unchecked = 0;
  for (const auto& r : rows) {
    ASSERT_EQ(r.case_id, "orbit-02");
    if (r.check == "not checked") ++unchecked;
    else if (r.verdict == "pass") ++pass;
    else ++fail;
  }
  ASSERT_GT(pass + fail, 0u);

  const reference::Catalog catalog = reference::Catalog::load(SIXDOF_TEST_CASES_DIR);
  const report::ReportInputs in = report::gather_report_inputs({out.string()}, catalog);
  EXPECT_TRUE(in.stores.empty()) << "check.h5 is read as the check's cases, not as a sweep";
  ASSERT_EQ(in.cases.size(), 2u);
  EXPECT_EQ(in.cases[0].case_id, "atmos-09");  // catalog order
  EXPECT_EQ(in.cases[1].case_id, "orbit-02");
  EXPECT_EQ(in.checks.size(), rows.size());
  for (const report::CaseRun& c : in.cases) {
    EXPECT_EQ(c.file, out / "check.h5");
    EXPECT_TRUE(c.variant.has_value());
    EXPECT_EQ(c.ours.rows(), reference::read_nesc_csv(out / (c.case_id + ".csv")).rows()) << c.case_id;
  }

  report::ReportOptions opt;
  opt.data_dir = fs::path(kData);
  opt.out_dir = dir;
  const report::Report rep = report::build_report(in, catalog, opt);
  ASSERT_EQ(rep.sections.size(), 3u);  // the overview, atmos-09, orbit-02
  const report::Table& ov = std::get<report::Table>(rep.sections[0].blocks.at(0));
  ASSERT_EQ(ov.rows.size(), 2u);
  EXPECT_EQ(ov.rows[0][0], "atmos-09");
  EXPECT_NE(ov.rows[0][2], "none");  // atmos-09 has SIMs: the family verdicts
  EXPECT_EQ(ov.rows[1][0], "orbit-02");
  EXPECT_EQ(ov.rows[1][1], catalog.find("orbit-02").title);
  EXPECT_EQ(ov.rows[1][2], "none: independent checks");
  EXPECT_EQ(ov.rows[1][3], std::to_string(pass) + " checks pass");
  EXPECT_EQ(ov.rows[1][4], std::to_string(fail) + " checks fail");
  EXPECT_EQ(ov.rows[1][6].rfind("check: ", 0), 0u) << ov.rows[1][6];
  EXPECT_NE(ov.rows[1][7], "-");

  const report::Section& atmos = rep.sections[1];
  EXPECT_EQ(atmos.id, "atmos-09");
  EXPECT_NE(table_captioned(atmos, "Comparison with the family"), nullptr);
  EXPECT_EQ(table_captioned(atmos, "Independent checks"), nullptr);
  const report::Section& orbit = rep.sections[2];
  EXPECT_EQ(orbit.id, "orbit-02");
  const report::Table* t = table_captioned(orbit, "Independent checks");
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(t->rows.size(), pass + fail);
  std::size_t k = 0;
  for (const auto& r : rows) {
    if (r.check == "not checked") continue;
    EXPECT_EQ(t->rows[k][0].rfind(r.check, 0), 0u) << t->rows[k][0];
    EXPECT_EQ(t->rows[k][5], r.verdict);
    EXPECT_EQ(t->rows[k][6], r.tolerance_source);
    ++k;
  }
  bool unchecked_line = false, source_line = false;
  for (const report::Block& b : orbit.blocks)
    if (const auto* p = std::get_if<report::Paragraph>(&b)) {
      unchecked_line |= p->text.rfind("Not checked: ", 0) == 0;
      source_line |= p->text.rfind("check.h5 variant ", 0) == 0 && p->text.find("status ok") != std::string::npos;
    }
  EXPECT_EQ(unchecked_line, unchecked > 0);
  EXPECT_TRUE(source_line);

  // The command renders the same directory.
  o = run_cli("report " + out.string() + " -o " + (dir / "r").string() + " --data " + kData);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string html = slurp(dir / "r" / "index.html");
  EXPECT_NE(html.find("id=\"orbit-02\""), std::string::npos);
  EXPECT_NE(html.find("id=\"atmos-09\""), std::string::npos);
  EXPECT_NE(html.find(std::to_string(pass) + " checks pass"), std::string::npos);

  // Each case exported from the store is its run CSV: the same numbers bit
  // for bit (both files print shortest round-trip digits), column by column
  // by name (the store keeps the signals in name order, the run CSV in the
  // recorder's).
  const std::vector<batch::StoredVariant> variants = batch::read_variants(out / "check.h5");
  ASSERT_EQ(variants.size(), 2u);
  for (std::size_t v = 0; v < variants.size(); ++v) {
    const fs::path csv = dir / ("v" + std::to_string(v) + ".csv");
    o = run_cli("export " + (out / "check.h5").string() + " --variant " + std::to_string(v) + " -o " + csv.string());
    ASSERT_EQ(o.exit_code, 0) << o.output;
    const TimeHistory exported = reference::read_nesc_csv(csv);
    const TimeHistory ran = reference::read_nesc_csv(out / (variants[v].row.case_id + ".csv"));
    ASSERT_EQ(exported.names.size(), ran.names.size()) << variants[v].row.case_id;
    EXPECT_EQ(exported.time_s, ran.time_s) << variants[v].row.case_id;
    for (std::size_t k = 0; k < ran.names.size(); ++k) {
      const long e = exported.find(ran.names[k]);
      ASSERT_GE(e, 0) << ran.names[k];
      EXPECT_EQ(exported.columns[static_cast<std::size_t>(e)], ran.columns[k]) << variants[v].row.case_id << " " << ran.names[k];
    }
  }
  fs::remove_all(dir);
}

TEST(ReportCheck, MalformedChecksFileNamesFileAndLine) {
  const fs::path dir = fresh_temp_dir("report_checks_bad");
  const fs::path f = dir / "checks.csv";
  std::ofstream(f) << "case,check,quantity,value,tolerance,unit,verdict,tolerance_source,note\n"
                      "orbit-02,Kepler closed form,position,1e-3,2e-3,m,pass,src,\n"
                      "orbit-02,Kepler closed form,position,abc,2e-3,m,pass,src,\n";
  try {
    report::read_checks_csv(f);
    ADD_FAILURE() << "accepted a value that is not a number";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(f.string() + ":3: 'abc' is not a number"), std::string::npos) << e.what();
  }
  std::ofstream(f) << "case,sim,signal\n";
  try {
    report::read_checks_csv(f);
    ADD_FAILURE() << "accepted another header";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(f.string() + ":1: not a sixdof checks file"), std::string::npos) << e.what();
  }
  // An overview row counts the checks and takes the worst by value / tolerance.
  report::OverviewRow r;
  r.case_id = "orbit-02";
  report::add_checks(r, {{"orbit-02", "a", "q", 1.0, 2.0, "m", "pass", "", ""},
                         {"orbit-02", "b", "q", 3.0, 2.0, "m", "fail", "", ""},
                         {"orbit-02", "not checked", "drag", std::nan(""), std::nan(""), "", "", "", ""},
                         {"orbit-03", "c", "q", 9.0, 1.0, "m", "fail", "", ""}});
  EXPECT_TRUE(r.has_checks);
  EXPECT_EQ(r.checks_passed, 1u);
  EXPECT_EQ(r.checks_failed, 1u);
  EXPECT_EQ(r.worst_check, "b");
  EXPECT_DOUBLE_EQ(r.worst_check_ratio, 1.5);
  fs::remove_all(dir);
}
