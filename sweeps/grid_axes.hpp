// The grid axes: every implementation choice a sweep can vary, in one table
// (name, accepted values, how a value applies to a scenario and its run
// settings, which run axis of flight_kind.hpp it moves, its store column and
// its command-line options). The spec reader, the variant expansion, the
// store's variant table, the summaries, the lane grouping, the report and
// the CLI all read this table, so a new axis is one entry here.
//
// A grid point holds one value per axis as text ("rk4", "0.01", "equations"):
// the text is what a spec or an option gives, what the store and the
// summaries record and what apply() parses; numbers are kept in their
// shortest round-trip form, so the text is exact.
#pragma once
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/scenario/flight_kind.hpp"
#include "core/scenario/simulation.hpp"

namespace sixdof::sweeps {

// The axes, in the table's order: the order of a spec's expansion (the last
// varies fastest, before the Monte-Carlo sample) and of the store's columns.
// New axes go at the end, so that a spec that does not vary them expands to
// the same variant indices as before.
enum class GridAxisId : std::size_t {
  Integrator,
  Step,
  Atmosphere,
  GravityDirection,
  Constants,
  RecordingLag,
  UpperAtmosphere,
  TrimDefinition,
  ControlLaw,
  InertiaRateTerm,
};
inline constexpr std::size_t kGridAxisCount = 10;

// How the store's variant table holds an axis's values.
enum class GridColumn { Text, Float64, Int32 };

struct GridAxis {
  GridAxisId id;
  const char* key;            // [grid] key, variant-table column, summary.csv column
  const char* label;          // report table header
  const char* words;          // what the axis chooses, for help texts
  const char* batch_option;   // sweep / mc list option ("--steps")
  const char* run_option;     // run / check / ic / trim / compare option ("--step"); nullptr: none
  GridColumn column;
  const char* units;          // the column's units attribute ("" for none)
  const char* default_value;  // the value of a spec or command that does not name the axis
  std::string (*accepted)();  // the accepted values, for help and error texts
  // std::invalid_argument naming the value and the accepted ones.
  void (*check)(const std::string& value);
  // Applies a checked value. Scenario: only the constants set changes it.
  void (*apply)(const std::string& value, Scenario& scenario, RunSettings& settings);
  // The run axis (flight_kind.hpp) a value other than the default moves:
  // the case's kind must honour it for the value to mean anything.
  RunAxis moves;
  // For an axis whose values move more than one run axis (an atmosphere
  // form with an above-86km suffix): which ones a value moves. nullptr: `moves`.
  std::vector<RunAxis> (*departs_on)(const std::string& value);
};

extern const std::array<GridAxis, kGridAxisCount> kGridAxes;
const GridAxis& grid_axis(GridAxisId id);

// One value per axis, in the table's order. Copies share one array of
// values until one of them is changed (a Monte-Carlo grid point's samples
// are thousands of copies: measured, 1.1 kB a variant more without it).
class GridPoint {
 public:
  using Values = std::array<std::string, kGridAxisCount>;
  GridPoint();  // every axis at its default
  const Values& values() const { return *values_; }
  const std::string& operator[](GridAxisId id) const { return (*values_)[static_cast<std::size_t>(id)]; }
  const std::string& operator[](std::size_t k) const { return (*values_)[k]; }
  std::string& operator[](GridAxisId id) { return own()[static_cast<std::size_t>(id)]; }
  std::string& operator[](std::size_t k) { return own()[k]; }
  bool operator==(const GridPoint& o) const { return values_ == o.values_ || *values_ == *o.values_; }
  bool operator<(const GridPoint& o) const { return *values_ < *o.values_; }

 private:
  Values& own();  // this point's own copy, made on the first change of a shared one
  std::shared_ptr<Values> values_;
};

// The run axes a value of `axis` departs from the defaults on.
std::vector<RunAxis> departs_on(const GridAxis& axis, const std::string& value);

// "" when the case's kind honours every run axis `value` moves; else why
// not ("the coefficient-body flight of case atmos-09 does not use its trim_definition").
std::string unhonoured(const Scenario& scenario, const GridAxis& axis, const std::string& value);

// Checks every value (std::invalid_argument naming the first bad one) and
// applies them in the table's order.
void apply_grid_point(const GridPoint& point, Scenario& scenario, RunSettings& settings);
// The settings of one run (run, check, ic, trim, compare; the Python
// module's run()): the axes that have a run option, checked and applied in
// the table's order; the others (the constants set) stay at their defaults.
RunSettings run_settings(const GridPoint& point, bool stop_outside_tables);
// "rk4, 0.01, equations, full, si, 0, standard, ...": one value per axis.
std::string grid_point_text(const GridPoint& point, std::string_view separator = ",");

// The text of a number axis's value: shortest round-trip form.
std::string grid_number_text(double value);
// Its inverse, for any text grid_number_text writes (subnormals, inf and nan
// included: a damaged store's column reads back as such); std::invalid_argument
// for text that is not a number.
double grid_number(const std::string& text);
// A value as given (an option's "0.010") checked and in the grid's own
// text ("0.01"); std::invalid_argument naming it otherwise.
std::string canonical_value(const GridAxis& axis, const std::string& value);

}  // namespace sixdof::sweeps
