// Internal: the compiled form of a DAVE-ML model (Model::Impl) shared by the
// loader (loader.cpp, which builds it) and the evaluator (model.cpp).
//
// Workspace layout (slots are indices into one contiguous array of doubles):
//   [0, n_vars)               variables: inputs, then computed (dependency
//                             order), then constants
//   [lit_begin, lit_end)      MathML literals (cn, pi, limits ...)
//   [lit_end, ws_size)        temporaries of the expression code
// Constant variables and literals form one block [const_begin, lit_end) that
// evaluate() restores from init_ws, so a caller cannot corrupt them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/vehicle/daveml/model.hpp"

namespace sixdof::daveml {

// Three-address instructions: ws[dst] = op(ws[a], ws[b]).
enum class Op : std::uint8_t {
  Copy,
  Neg, Add, Sub, Mul, Div, Pow, Root,  // Root: degree-b root of a
  Abs, Sqrt, Exp, Ln, Log10, LogBase,  // LogBase: log of a in base b
  Floor, Ceil, Rem, Quotient, Min, Max,
  Sin, Cos, Tan, Sec, Csc, Cot,
  Sinh, Cosh, Tanh, Sech, Csch, Coth,
  Asin, Acos, Atan, Asec, Acsc, Acot,
  Asinh, Acosh, Atanh, Atan2,  // Atan2: a = y, b = x
  Eq, Neq, Lt, Leq, Gt, Geq,   // 1.0 or 0.0
  And, Or, Xor, Not,           // operand true if != 0
  // Everything from here on is handled before the operand loads in execute().
  JumpIfFalse,                 // if ws[a] == 0: pc = dst
  Jump,                        // pc = dst
  Table,                       // ws[dst] = lookup(tables[a])
};

struct Instr {
  Op op;
  std::int32_t dst;
  std::int32_t a;
  std::int32_t b;
  bool operator==(const Instr&) const = default;
};

enum class Interp : std::uint8_t { Linear, Discrete, Floor, Ceiling };

// One dimension of a gridded table lookup (DAVEML.md §2.9).
struct TableDim {
  std::int32_t input_slot;
  std::int32_t bp_offset;  // into Impl::breakpoints
  std::int32_t n;          // number of breakpoints
  std::int32_t stride;     // elements of data per index step (last dim: 1)
  Interp interp;
  // Applied in this order: independentVarRef@min, @max, then the hold at the
  // first/last breakpoint unless extrapolation is allowed on that side
  // (+-inf when not applicable).
  double min_attr, max_attr, hold_lo, hold_hi;
  bool operator==(const TableDim&) const = default;
};

struct Table {
  std::int32_t dim_begin;  // into Impl::dims
  std::int32_t n_dims;
  std::int32_t data_offset;  // into Impl::table_data
  bool operator==(const Table&) const = default;
};

inline constexpr int kMaxTableDims = 12;

struct VarInfo {
  std::string varID, name, units;
  int file_index = 0;  // position among the variableDefs of the file
  bool input = false, output = false, std_aiaa = false;
};

struct CheckSignal {
  std::string name;   // signalName (empty if given by varID)
  std::string units;  // signalUnits
  std::string varID;  // varID / signalID (empty if given by name)
  double value = 0.0;
  double tol = 0.0;
  bool has_tol = false;
  int line = 0;
};

struct StaticShot {
  std::string name;
  int line = 0;
  std::vector<CheckSignal> inputs, internals, outputs;
};

struct Model::Impl {
  std::filesystem::path file;
  std::string name;

  std::vector<VarInfo> vars;  // index = slot
  std::vector<int> input_slots, output_slots;
  std::vector<double> init_ws;  // full initial workspace image
  int const_begin = 0, lit_end = 0;

  std::vector<Instr> code;
  std::vector<Table> tables;
  std::vector<TableDim> dims;
  std::vector<double> breakpoints, table_data;

  std::vector<StaticShot> shots;

  // LoadOptions::stop_outside_tables: ws[excursion_slot] = 1 + the dims index
  // of the first table input found outside its breakpoints on a side without
  // extrapolation, ws[excursion_slot + 1] = that input's value; -1: not checked.
  std::int32_t excursion_slot = -1;
};

// Runs the program on ws (ws.size() >= init_ws.size()).
void execute(const Model::Impl& m, double* ws);

// Builds the compiled model (loader.cpp).
std::shared_ptr<const Model::Impl> load_impl(const std::filesystem::path& file,
                                             const LoadOptions& options);

}  // namespace sixdof::daveml
