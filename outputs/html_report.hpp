// A self-contained HTML report (docs/report.md): one file that opens offline,
// with the plots as inline SVG made here and a small inline script of our
// own for zoom and pan. No network, no external files, no charting library.
//
// This header only renders; what goes into the report (cases, SIMs, the
// consensus, explanation rows, Monte-Carlo bands, sensitivity) is gathered
// by the caller (cli/report_commands.cpp). Values are plotted in the unit the
// caller gives; the renderer converts nothing.
//
// Plots: each line is decimated to at most 2 points (the min and the max, in
// time order) per horizontal bucket of the plot area (kPlotBuckets buckets),
// so the extremes of a long record survive and the page stays small.
// Coordinates are written as integers on a 0..10000 grid over the data
// range (resolution 1e-4 of the range). The page's script draws the axes
// from the current view, zooms with the mouse wheel around the cursor
// (shift: time axis only), pans by dragging, resets on double-click, sets
// data-rendered="1" on each plot it has drawn and writes any script error
// into the element #js-errors (data-count), so a dumped DOM shows both.
#pragma once
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace sixdof::report {

constexpr int kPlotBuckets = 400;

struct Line {
  std::string label;
  std::vector<double> x, y;  // equal length; non-finite y breaks the line
  std::string color;         // CSS colour
  double width = 1.2;        // stroke width [px]
  bool dashed = false;
};

struct Band {  // shaded region low(x)..high(x)
  std::string label;
  std::vector<double> x, low, high;
  std::string color;  // fill, drawn with opacity
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<Band> bands;  // drawn first
  std::vector<Line> lines;
};

// Horizontal bars with confidence whiskers, one row per label and one bar per
// group (e.g. first-order index and SRC^2), on a 0..1 axis (shares).
struct BarGroup {
  std::string name, color;
  std::vector<double> value, low, high;  // one per label; NaN = not available
};
struct Bars {
  std::string title, note;
  std::vector<std::string> labels;
  std::vector<BarGroup> groups;
};

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct Paragraph {
  std::string text;  // plain text (escaped)
};

using Block = std::variant<Paragraph, Table, Plot, Bars>;

struct Section {
  std::string id;     // HTML anchor: letters, digits, '-', '_' (others replaced)
  std::string title;  // e.g. "atmos-09 Eastward cannonball"
  std::vector<Block> blocks;
};

struct Report {
  std::string title;
  std::vector<Paragraph> intro;
  std::vector<Section> sections;
};

// The whole page.
std::string render_html(const Report& report);
// Writes render_html(report) to `file` atomically (temp + rename); throws
// OutputError naming the file on an I/O failure.
void write_html_report(const std::filesystem::path& file, const Report& report);

// The decimation used for every line, exposed for tests: indices of the
// samples kept (increasing) when x is split into `buckets` equal ranges of
// [x.front(), x.back()] and each keeps its min and max y (non-finite y are
// kept, so gaps stay visible).
std::vector<std::size_t> decimate_min_max(const std::vector<double>& x, const std::vector<double>& y, int buckets);

// Colour for SIM "01".."06" (and a fallback cycle), sixdof's colour.
std::string sim_color(const std::string& sim);
inline constexpr const char* kOursColor = "#000000";

}  // namespace sixdof::report
