// The HTML report: the renderer's pieces (decimation, escaping, no network
// references), the family series it plots (the same family compare_case
// judges against), and the whole page in headless Chromium: it loads with
// no script error and every plot of every case is drawn.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../support/shell.hpp"
#include "outputs/html_report.hpp"
#include "reference/comparison.hpp"

namespace fs = std::filesystem;
using namespace sixdof;

namespace {

using sixdof::test::Outcome;
constexpr auto run = &sixdof::test::run_shell;

using sixdof::test::slurp;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t k = text.find(what); k != std::string::npos; k = text.find(what, k + what.size())) ++n;
  return n;
}

TimeHistory series(const std::vector<double>& t, const std::vector<double>& x) {
  TimeHistory th;
  th.names = {"altitudeMsl_ft"};
  th.units = {"ft"};
  th.time_s = t;
  th.columns = {x};
  return th;
}

const std::string kBin = SIXDOF_BINARY;
const std::string kData = std::string(" --data ") + SIXDOF_TEST_DATA_DIR;
const std::string kFixtures = std::string(SIXDOF_TEST_FIXTURES_DIR) + "/report";
const char* const kChromium = "/usr/bin/chromium";
using sixdof::test::fresh_temp_dir;

}  // namespace

TEST(Report, DecimationKeepsEveryBucketsExtremes) {
  const std::size_t n = 100001;
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = 0.001 * static_cast<double>(i);
    y[i] = std::sin(x[i]) + (i == 54321 ? 5.0 : 0.0);  // one spike must survive
  }
  y[700] = std::nan("");  // a gap must survive
  const std::vector<std::size_t> keep = report::decimate_min_max(x, y, 100);
  EXPECT_LE(keep.size(), 2u * 100u + 1u);  // min and max per bucket, plus the gap
  EXPECT_TRUE(std::is_sorted(keep.begin(), keep.end()));
  EXPECT_NE(std::find(keep.begin(), keep.end(), 54321u), keep.end());
  EXPECT_NE(std::find(keep.begin(), keep.end(), 700u), keep.end());
  // Each bucket's max is kept: the decimated max over the bucket equals the true one.
  for (int b = 0; b < 100; ++b) {
    double true_max = -1e300, kept_max = -1e300;
    for (std::size_t i = 0; i < n; ++i) {
      const long bi = std::min<long>(99, static_cast<long>(x[i] / x.back() * 100));
      if (bi == b && std::isfinite(y[i])) true_max = std::max(true_max, y[i]);
    }
    for (std::size_t i : keep) {
      const long bi = std::min<long>(99, static_cast<long>(x[i] / x.back() * 100));
      if (bi == b && std::isfinite(y[i])) kept_max = std::max(kept_max, y[i]);
    }
    EXPECT_EQ(kept_max, true_max) << b;
  }
  // Short records are kept whole.
  EXPECT_EQ(report::decimate_min_max({0, 1, 2}, {3, 4, 5}, 100).size(), 3u);
}

TEST(Report, FamilySeriesIsTheFamilyCompareCaseJudges) {
  const std::vector<double> t{0.0, 0.1, 0.2, 0.3};
  std::vector<std::pair<std::string, TimeHistory>> sims{
      {"01", series(t, {0.0, 1.0, 2.0, 3.0})},
      {"02", series(t, {0.0, 1.001, 2.001, 3.001})},
      {"03", series(t, {0.0, 0.999, 1.998, 2.997})},
      {"04", series(t, {0.0, 2.0, 4.0, 6.0})}};  // far from the others: outside the family
  const reference::FamilySeries f = reference::family_series("altitudeMsl_ft", sims);
  ASSERT_EQ(f.time_s, t);
  ASSERT_EQ(f.sims, (std::vector<std::string>{"01", "02", "03", "04"}));
  // Median of four values: the mean of the middle two.
  EXPECT_DOUBLE_EQ(f.median[2], 0.5 * (2.0 + 2.001));
  const reference::CaseComparison cc = reference::compare_case("x", series(t, {0.0, 1.0, 2.0, 3.0}), sims);
  ASSERT_EQ(cc.signals.size(), 1u);
  for (std::size_t j = 0; j < 4; ++j) {
    EXPECT_EQ(f.agreeing[j], cc.signals[0].sims[j].agreeing) << j;
    EXPECT_EQ(f.dev_from_median[j], cc.signals[0].sims[j].dev_from_median) << j;
  }
  EXPECT_FALSE(f.agreeing[3]);
  EXPECT_DOUBLE_EQ(f.grid_interval_s, 0.1);
  // No SIM publishes the signal: an empty family, not an error.
  EXPECT_TRUE(reference::family_series("mach", sims).time_s.empty());
}

TEST(Report, PageIsSelfContainedAndEscaped) {
  report::Report r;
  r.title = "t <&>";
  report::Section s;
  s.id = "atmos 09";
  s.title = "case <b>";
  report::Plot p;
  p.title = "alt";
  p.lines.push_back({"SIM <1>", {0, 1, 2}, {1, 2, 3}, "#123456", 1.0, ""});
  s.blocks.push_back(p);
  s.blocks.push_back(report::Table{"cap", {"a"}, {{"x<y"}}, {}, {}});
  r.sections.push_back(s);
  const std::string html = report::render_html(r);
  EXPECT_EQ(html.find("<b>"), std::string::npos);
  EXPECT_NE(html.find("case &lt;b&gt;"), std::string::npos);
  EXPECT_NE(html.find("x&lt;y"), std::string::npos);
  EXPECT_NE(html.find("id=\"atmos_09\""), std::string::npos);
  // Nothing is fetched at view time: no external script, style, image or link.
  // (The SVG namespace URI in the script is an identifier, not a fetch.)
  std::string rest = html;
  for (std::size_t k; (k = rest.find("http://www.w3.org/2000/svg")) != std::string::npos;) rest.erase(k, 26);
  EXPECT_EQ(rest.find("http://"), std::string::npos);
  EXPECT_EQ(rest.find("https://"), std::string::npos);
  EXPECT_EQ(rest.find(" src="), std::string::npos);
  EXPECT_EQ(rest.find("<link"), std::string::npos);
  EXPECT_EQ(rest.find("@import"), std::string::npos);
}

TEST(Report, BadInputIsOneClearError) {
  const fs::path dir = fs::temp_directory_path() / ("sixdof_report_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream(dir / "explain.csv") << "case,sim,signal\natmos-09,01,x\n";
  }
  Outcome o = run(kBin + " report " + (dir / "explain.csv").string() + " -o " + (dir / "r").string() + kData);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find((dir / "explain.csv").string() + ":1: header"), std::string::npos) << o.output;
  o = run(kBin + " report " + (dir / "nothing.h5").string() + " -o " + (dir / "r").string() + kData);
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("no such file"), std::string::npos) << o.output;
  o = run(kBin + " sensitivity " + (dir / "nothing.h5").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  fs::remove_all(dir);
}

// End to end: three case runs, a hand-written explanation table and a small
// Monte-Carlo store, rendered and loaded in headless Chromium.
TEST(Report, RendersInHeadlessChromium) {
  const char* chromium = kChromium;
  if (!fs::exists(chromium)) GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs it)";
  const fs::path dir = fresh_temp_dir("report");
  Outcome o = run(kBin + " run atmos-01 atmos-09 atmos-11 -q -o " + (dir / "out").string() + kData);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  o = run(kBin + " mc " + kFixtures + "/mc.toml -q --threads 2 -o " + (dir / "mc.h5").string() + kData);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  // The sampled deltas are in the store (/results/variants/dispersed/), so
  // the summary lists them.
  EXPECT_NE(slurp(dir / "mc.summary.csv").find(",delta:initial.euler_deg.yaw,"), std::string::npos);

  // Sensitivity of the store. A sphere's flight does not depend on its yaw:
  // that input's effect on the altitude must be nil (its SRC interval covers
  // 0), while the yaw angle itself is the initial yaw plus a history that
  // does not depend on it, so all of its variance is due to that input.
  o = run(kBin + " sensitivity " + (dir / "mc.h5").string() +
          " --signals altitudeMsl_ft,eulerAngle_deg_Yaw,feVelocity_ft_s_X --resamples 100 -o " + (dir / "sens.csv").string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string sens = slurp(dir / "sens.csv");
  ASSERT_EQ(sens.rfind("case,grid,signal,unit,time_s,samples,mean,var,r2,r2_low,r2_high,measure,parameter,"
                       "first_order,first_order_low,first_order_high,src,src_low,src_high\n", 0), 0u);
  EXPECT_EQ(count(sens, "\n"), 1u + 3u * 4u * 3u);  // 3 signals x 4 default times x 3 dispersed inputs
  {
    std::istringstream lines(sens);
    std::string line;
    std::getline(lines, line);
    while (std::getline(lines, line)) {
      std::vector<std::string> f;
      std::string cell;
      bool quoted = false;
      for (char c : line) {
        if (c == '"') quoted = !quoted;
        else if (c == ',' && !quoted) { f.push_back(cell); cell.clear(); }
        else cell += c;
      }
      f.push_back(cell);
      ASSERT_EQ(f.size(), 19u) << line;
      if (f[2] == "feVelocity_ft_s_X") {
        // The northward velocity of an eastward cannonball spreads only by
        // rounding (1e-14 ft/s): below the resolution floor, not apportioned.
        EXPECT_EQ(f[11], "none") << line;
        continue;
      }
      const double r2 = std::stod(f[8]);
      EXPECT_EQ(f[11], r2 >= 0.7 ? "src" : "first_order") << line;
      const double src = std::stod(f[16]), lo = std::stod(f[17]), hi = std::stod(f[18]);
      if (f[2] == "altitudeMsl_ft" && f[12] == "initial.euler_deg.yaw") {
        EXPECT_LE(lo, 0.0) << line;
        EXPECT_GE(hi, 0.0) << line;
      }
      if (f[2] == "eulerAngle_deg_Yaw" && f[12] == "initial.euler_deg.yaw") {
        // Case 9 flies along the equator, where the NED frame's transport does
        // not turn the yaw (sin(lat) = 0): the other inputs' share is rounding
        // (1e-18 here); 1e-9 is the relative resolution floor of docs/comparison.md.
        EXPECT_NEAR(src * src, 1.0, 1e-9) << line;
      }
    }
  }

  o = run(kBin + " report " + (dir / "out").string() + " " + kFixtures + "/explain.csv " + (dir / "mc.h5").string() +
          " --resamples 50 -o " + (dir / "report").string() + kData);
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const fs::path index = dir / "report" / "index.html";
  ASSERT_TRUE(fs::exists(index));
  const std::string html = slurp(index);
  EXPECT_NE(html.find("atmosphere table, 1000 m then 500 m breakpoints"), std::string::npos);
  EXPECT_NE(html.find("&lt;escaped&gt; &amp; &quot;quoted&quot;"), std::string::npos);

  const std::string flags = " --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking "
                            "--disable-component-update --disable-sync --user-data-dir=" +
                            (dir / "chrome-profile").string() + " --virtual-time-budget=10000";
  // One browser start does both: the DOM after the script ran (stdout) and a screenshot.
  const fs::path png = dir / "report.png";
  o = run(std::string(chromium) + flags + " --window-size=1400,3000 --screenshot=" + png.string() + " --dump-dom file://" +
          index.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const std::string& dom = o.output;
  // The page's own error box: no script error and no console.error.
  ASSERT_NE(dom.find("id=\"js-errors\" data-count=\"0\""), std::string::npos) << dom.substr(0, 2000);
  // Every plot was drawn by the script (data-rendered="1"), none is empty.
  const std::size_t plots = count(html, "<svg class=\"plot\"") + count(html, "<svg class=\"bars\"");
  EXPECT_GT(plots, 0u);
  EXPECT_EQ(count(dom, "data-rendered=\"1\""), plots);
  EXPECT_EQ(count(dom, "data-rendered=\"empty\""), 0u);
  EXPECT_NE(dom.find("data-plots=\"" + std::to_string(plots) + "\""), std::string::npos);
  // Every case section has rendered plots with axes the script drew.
  // (Split by hand: std::regex recurses per character and overflows the
  // stack on a page this size.)
  std::size_t sections = 0;
  const std::string open = "<section class=\"case\" id=\"";
  for (std::size_t at = dom.find(open); at != std::string::npos; at = dom.find(open, at + 1)) {
    const std::size_t id_end = dom.find('"', at + open.size());
    const std::size_t close = dom.find("</section>", at);
    ASSERT_NE(close, std::string::npos);
    const std::string id = dom.substr(at + open.size(), id_end - at - open.size());
    const std::string body = dom.substr(at, close - at);
    ++sections;
    if (id == "atmos-99" || id == "overview") continue;  // tables only
    EXPECT_GT(count(body, "data-rendered=\"1\""), 0u) << id;
    EXPECT_GT(count(body, "class=\"tick\""), 0u) << id;
  }
  EXPECT_EQ(sections, 6u);  // the overview, atmos-01, -09, -11, atmos-99 (table only), the MC store's case
  // The overview comes first and links to each case.
  EXPECT_LT(dom.find("id=\"overview\""), dom.find("id=\"atmos-01\""));
  EXPECT_NE(dom.find("<a href=\"#atmos-09\">atmos-09</a>"), std::string::npos);
  // Axes in quantity and unit, not raw names.
  EXPECT_NE(dom.find(">altitude MSL [ft]</text>"), std::string::npos);
  EXPECT_EQ(dom.find(">altitudeMsl_ft</text>"), std::string::npos);

  ASSERT_TRUE(fs::exists(png)) << o.output.substr(0, 2000);
  // Zoom, pan and reset, driven by synthetic events on the first plot (index.html#selftest).
  o = run(std::string(chromium) + flags + " --window-size=1400,1000 --dump-dom file://" + index.string() + "#selftest");
  ASSERT_EQ(o.exit_code, 0) << o.output.substr(0, 2000);
  EXPECT_NE(o.output.find("data-selftest=\"scrolls zoom axes pan bounded narrowest reset\""), std::string::npos)
      << o.output.substr(0, o.output.find("<h1>"));
  EXPECT_NE(o.output.find("id=\"js-errors\" data-count=\"0\""), std::string::npos);
  EXPECT_GT(fs::file_size(png), 50'000u);  // a blank 1400x3000 page compresses to a few KB
  if (const char* keep = std::getenv("SIXDOF_KEEP_REPORT_TEST")) {
    fs::copy_file(png, fs::path(keep) / "report.png", fs::copy_options::overwrite_existing);
    fs::copy_file(index, fs::path(keep) / "index.html", fs::copy_options::overwrite_existing);
  }
  fs::remove_all(dir);
}

// Real wheel input (trusted events over the DevTools protocol,
// tests/report/wheel_cdp.py): over a plot the plain wheel scrolls the page
// and leaves the plot's view alone; Ctrl + wheel zooms the plot and not the
// page; zooming out stops at the data's extent; after a click the plain
// wheel zooms.
TEST(Report, WheelScrollsThePageAndCtrlWheelZoomsWithinTheData) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs it)";
  const fs::path dir = fresh_temp_dir("wheel");
  report::Report r;
  r.title = "wheel";
  report::Section s;
  s.id = "c";
  s.title = "plots";
  for (int k = 0; k < 12; ++k) {  // a page several windows tall
    report::Plot p;
    p.title = "p" + std::to_string(k);
    p.x_label = "time [s]";
    p.y_label = "altitude MSL [ft]";
    std::vector<double> x, y;
    for (int i = 0; i <= 200; ++i) {
      x.push_back(0.1 * i);
      y.push_back(std::sin(0.1 * i + k));
    }
    p.lines.push_back({"l", x, y, "#4e79a7", 1.2, ""});
    s.blocks.push_back(p);
  }
  r.sections.push_back(s);
  const fs::path page = dir / "index.html";
  report::write_html_report(page, r);
  const Outcome o = run("/usr/bin/python3 " + std::string(SIXDOF_TEST_FIXTURES_DIR) + "/../report/wheel_cdp.py " +
                        kChromium + " " + page.string() + " " + (dir / "profile").string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  auto value = [&](const std::string& key) {
    const std::size_t at = o.output.find(key + "=");
    if (at == std::string::npos) return std::string("<missing " + key + ">");
    const std::size_t end = o.output.find('\n', at);
    return o.output.substr(at + key.size() + 1, end - at - key.size() - 1);
  };
  const std::string whole = "\"0 0 10000 10000\"";
  EXPECT_GT(std::stod(value("plain.scroll_after")), std::stod(value("plain.scroll_before"))) << o.output;
  EXPECT_EQ(value("plain.box_before"), whole) << o.output;
  EXPECT_EQ(value("plain.box_after"), whole) << o.output;
  EXPECT_EQ(value("ctrl.scroll_after"), value("ctrl.scroll_before")) << o.output;
  EXPECT_NE(value("ctrl.box"), whole) << o.output;
  EXPECT_NE(value("ctrl.box").find(" 8000 8000\""), std::string::npos) << o.output;  // one step of 0.8
  EXPECT_EQ(value("out.box"), whole) << o.output;  // 20 zoom-outs: never past the data
  EXPECT_EQ(value("clicked.active"), "true") << o.output;
  EXPECT_NE(value("clicked.box"), whole) << o.output;
  EXPECT_EQ(value("clicked.scroll_after"), value("clicked.scroll_before")) << o.output;
  EXPECT_EQ(value("errors"), "0") << o.output;
  fs::remove_all(dir);
}
