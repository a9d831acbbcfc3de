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
// from the current view. The mouse wheel scrolls the page as anywhere else;
// Ctrl/Cmd + wheel (or a pinch) zooms a plot around the cursor, and so does
// the plain wheel after a click on the plot (until the pointer leaves it or
// Escape); shift zooms the time axis only; drag pans; double-click resets.
// The view never leaves the data's extent (zooming out stops at the whole
// plot, panning at its edges) and never gets narrower than kMinViewFraction
// of it (below that the 1e-4 grid shows as steps). The script sets
// data-rendered="1" on each plot it has drawn and writes any script error
// into the element #js-errors (data-count), so a dumped DOM shows both.
#pragma once
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace sixdof::report {

constexpr int kPlotBuckets = 400;
// Narrowest view, as a fraction of the data range per axis: 20 grid steps.
constexpr double kMinViewFraction = 1.0 / 500.0;

struct Line {
  std::string label;
  std::vector<double> x, y;  // equal length; non-finite y breaks the line
  std::string color;         // CSS colour
  double width = 1.2;        // stroke width [px]
  std::string dash;          // SVG stroke-dasharray ("5 3"); empty: solid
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
  // > 0: the y axis is logarithmic and shows |y|, values below log_floor
  // (e.g. the resolution floor) drawn at it; bands are not drawn then.
  double log_floor = 0.0;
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
  // Optional, per row: the section id the first cell links to, and a CSS
  // class for the row ("outside": a verdict outside the family, "baseline").
  std::vector<std::string> row_link, row_class;
};

struct Paragraph {
  std::string text;   // plain text (escaped)
  bool note = false;  // small print (a legend, a summary of what is not plotted)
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
inline constexpr const char* kOursDash = "6 3";

// The k-th of many series (a sweep's variants): Tableau 10's colours (a
// fixed qualitative palette, distinguishable by most colour-blind readers
// except pairs its authors name), then the same colours with the next dash
// pattern, so 10 x kSeriesDashes series are told apart before any repeats.
inline constexpr int kSeriesColors = 10, kSeriesDashes = 4;
std::string series_color(std::size_t k);
std::string series_dash(std::size_t k);  // "" for the first 10

// A number for the reader: `significant` digits, "" for NaN.
std::string format_number(double v, int significant = 4);

}  // namespace sixdof::report
