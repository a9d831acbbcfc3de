// DAVE-ML 2.0 (ANSI/AIAA S-119) model reader and compiler.
//
// Model::load parses a .dml file (pugixml, the DTD is never fetched), resolves
// every variableDef in dependency order and compiles the MathML calculations,
// gridded-table functions and minValue/maxValue limits into one immutable flat
// program over a workspace of doubles. A Model is a cheap handle to that
// shared, read-only program: copy it freely and evaluate it from many threads
// at once, each thread with its own workspace (make_workspace()).
//
// Evaluation protocol:
//   std::vector<double> ws = model.make_workspace();  // inputs at their defaults
//   ws[model.require("trueAirspeed")] = 300.0;          // in the model's units
//   model.evaluate(ws);                                  // no allocation, no lookups
//   double cl = ws[model.require("totalCoefficientOfLift")];
//
// Values inside the model are in the units the file declares (DAVE-ML units are
// labels, never converted); unit_to_si() converts at the boundary. Semantics
// follow /work/shared/nesc/models/DAVEML.md (section numbers below refer to it).
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sixdof::daveml {

// Any problem with a model file or its use. Messages from the loader read
// "<file>:<line>: <element ...>: <what was expected>".
struct ModelError : std::runtime_error {
  explicit ModelError(const std::string& what) : std::runtime_error(what) {}
};

// An unknown or unconvertible units string (unit_to_si).
struct UnitError : ModelError {
  explicit UnitError(const std::string& what) : ModelError(what) {}
};

struct LoadOptions {
  // Replace a variable's initialValue before compiling, matched by varID (or
  // by name if no varID matches), e.g. {"CD", 0.0}. Valid for constants and
  // inputs (for an input it is the default value); an unknown variable or one
  // that is computed (calculation or function output) is a ModelError.
  std::vector<std::pair<std::string, double>> overrides;
  // DAVE-ML holds a table input at its first/last breakpoint unless the file
  // allows extrapolation (DAVEML.md §2.9). With this set, evaluate() throws
  // TableRangeError instead when an input lies outside the breakpoints on a
  // side without extrapolation: the table no longer describes that state
  // (a variant leaving the model's data is stopped, not silently held).
  bool stop_outside_tables = false;
};

// A table input outside its breakpoints (LoadOptions::stop_outside_tables).
struct TableRangeError : ModelError {
  explicit TableRangeError(const std::string& what) : ModelError(what) {}
};

class Model {
 public:
  // An empty model (no variables; evaluate() does nothing) so that Model can
  // be a member that is assigned later.
  Model();
  // Copies share the compiled program. No move operations on purpose: a
  // "moved-from" Model stays a valid handle.
  Model(const Model&) = default;
  Model& operator=(const Model&) = default;
  ~Model() = default;

  static Model load(const std::filesystem::path& file, const LoadOptions& options = {});

  const std::string& name() const;  // fileHeader@name (empty if absent)
  const std::filesystem::path& file() const;

  // Variables occupy slots [0, variable_count()) of the workspace.
  int variable_count() const;
  std::size_t workspace_size() const;

  // Slot by varID, or by name attribute if no varID matches (first in file
  // order); -1 if absent.
  int find(std::string_view varID_or_name) const;
  // As find, but throws ModelError naming the file and the missing variable.
  int require(std::string_view varID_or_name) const;

  const std::string& varID(int slot) const;
  const std::string& var_name(int slot) const;  // variableDef@name
  const std::string& units(int slot) const;
  bool is_input(int slot) const;   // isInput/isControl/isDisturbance, or no source at all
  bool is_output(int slot) const;  // isOutput, or computed and not used inside the model
  bool is_std_aiaa(int slot) const;
  std::span<const int> inputs() const;   // slots, file order
  std::span<const int> outputs() const;  // slots, file order

  // Sized to workspace_size(); inputs hold their initialValue (0 if none),
  // every other variable its constant or initial value.
  std::vector<double> make_workspace() const;

  // Computes every non-input variable from the inputs the caller has written.
  // Inputs with minValue/maxValue are limited in place. ws must come from
  // make_workspace() (or be at least workspace_size() long; otherwise
  // std::invalid_argument). Thread-safe for distinct workspaces.
  void evaluate(std::span<double> ws) const;

  // checkData: each staticShot is run from a fresh workspace with its
  // checkInputs set (by signalName among the inputs, units must match exactly;
  // no unit conversion, DAVEML.md §2.10/P15). checkOutputs are compared with
  // the absolute tol; internalValues (by varID) with 1e-6*max(1,|expected|).
  struct ShotResult {
    std::string shot;    // staticShot@name
    std::string signal;  // signalName (checkOutputs) or varID (internalValues)
    double expected = 0.0;
    double actual = 0.0;
    double tolerance = 0.0;
    bool pass = false;
    bool internal_value = false;  // from internalValues rather than checkOutputs
  };
  // Throws ModelError if a check signal does not resolve or its units differ.
  std::vector<ShotResult> run_check_data() const;
  std::size_t static_shot_count() const;

  struct Impl;  // defined in program.hpp (internal)

 private:
  friend class LaneProgram;
  explicit Model(std::shared_ptr<const Impl> impl);
  const Impl& checked(int slot) const;
  std::shared_ptr<const Impl> impl_;
};

// W models compiled from one file whose programs differ only in the values of
// constants and input defaults (Monte-Carlo overrides such as aero.CD),
// evaluated together over one structure-of-arrays workspace:
// ws[slot * W + lane]. Each instruction runs over the W lanes with the scalar
// evaluator's arithmetic (one definition, apply_op in model.cpp), so each lane
// is bit-identical to Model::evaluate of its own model. When the lanes of a
// conditional (piecewise) disagree, that evaluation finishes lane by lane with
// the scalar evaluator, in scratch space at the end of the workspace.
class LaneProgram {
 public:
  LaneProgram() = default;
  // Throws ModelError naming the files if the programs differ (other file,
  // other computed structure) or lanes is empty.
  explicit LaneProgram(std::span<const Model> lanes);

  int lanes() const { return lanes_; }
  const Model& model(int lane) const { return models_[static_cast<std::size_t>(lane)]; }
  // (W + 1) * workspace_size() doubles: the W lanes, then one lane of scratch;
  // every lane's slots hold that lane's make_workspace() values.
  std::vector<double> make_workspace() const;
  // Every lane of Model::evaluate at once. Thread-safe for distinct workspaces.
  void evaluate(std::span<double> ws) const;

 private:
  std::vector<Model> models_;
  int lanes_ = 0;
  std::vector<double> init_ws_;  // SoA image of the lanes' initial workspaces
};

// Units at the model boundary: si = value * scale + offset.
struct UnitToSi {
  double scale = 1.0;
  double offset = 0.0;
};

// One variable of a model seen from SI code: its slot and unit conversion,
// bound once at load so that nothing is looked up while stepping. An unbound
// port (slot -1) ignores writes and reads 0.
struct Port {
  int slot = -1;
  double scale = 1.0;  // SI = model value * scale + offset
  double offset = 0.0;
  bool bound() const { return slot >= 0; }
  void write_si(std::span<double> ws, double si) const {
    if (slot >= 0) ws[static_cast<std::size_t>(slot)] = (si - offset) / scale;
  }
  double read_si(std::span<const double> ws) const {
    return slot >= 0 ? ws[static_cast<std::size_t>(slot)] * scale + offset : 0.0;
  }
  // The same on ws[slot * stride]: stride 1 is a scalar workspace; lane l of a
  // LaneProgram workspace is (ws + l, W).
  void write_si(double* ws, std::size_t stride, double si) const {
    if (slot >= 0) ws[static_cast<std::size_t>(slot) * stride] = (si - offset) / scale;
  }
  double read_si(const double* ws, std::size_t stride) const {
    return slot >= 0 ? ws[static_cast<std::size_t>(slot) * stride] * scale + offset : 0.0;
  }
};
// Binds by varID or name; `required` throws ModelError naming the file and variable.
Port bind_port(const Model& model, std::string_view varID_or_name, bool required);

// Parses a DAVE-ML units string by the S-119 convention (concatenated symbols,
// trailing digit = power, '_' = per, leading '_' = "per ..."), e.g. "ft_s2",
// "slugft2", "ftlbf", "_rad", plus the irregular strings of the NESC files
// ("kgm" = kg*m^2, "nim_h", "lb" = lbf, "s_r", "ft_d"). Angles convert to rad,
// temperatures to K. Throws UnitError naming the unit if it is not understood.
UnitToSi unit_to_si(std::string_view units);
// unit_to_si of a variable's units; the UnitError names the file and the variable.
UnitToSi variable_unit_to_si(const Model& model, int slot);

}  // namespace sixdof::daveml
