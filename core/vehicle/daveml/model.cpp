// Model accessors, the evaluator (a switch over the flat instruction list) and
// the checkData runner. Nothing here allocates or looks up names per
// evaluation; all of that was resolved by the loader.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <type_traits>

#include "core/vehicle/daveml/program.hpp"

namespace sixdof::daveml {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const std::shared_ptr<const Model::Impl>& empty_impl() {
  static const std::shared_ptr<const Model::Impl> e = std::make_shared<const Model::Impl>();
  return e;
}

inline double truth(bool b) { return b ? 1.0 : 0.0; }

// n-th root that keeps the real root of a negative radicand for odd integer n.
double root(double x, double n) {
  if (n == 2.0) return std::sqrt(x);
  if (x < 0.0 && std::floor(n) == n && std::fmod(n, 2.0) != 0.0) return -std::pow(-x, 1.0 / n);
  return std::pow(x, 1.0 / n);
}

// Multilinear lookup with per-dimension interpolation modes (DAVEML.md §2.9).
// Reads ws[slot * kStride]: 1 for a scalar workspace, W for a lane of a
// structure-of-arrays workspace (LaneProgram: ws offset by the lane). A
// template so that the scalar instance compiles as it did before the lanes,
// inlined into execute().
template <std::size_t kStride>
// The scalar instance (kStride 1) also records the first input outside a held
// table range in the excursion slot (stop_outside_tables); a lane workspace
// has no excursion slot per lane, so packs never run with that option.
[[gnu::always_inline]] inline double lookup(const Model::Impl& m, const Table& t, double* ws) {
  std::array<double, kMaxTableDims> weight;
  std::array<std::int32_t, kMaxTableDims> step;
  std::int32_t base = t.data_offset;
  for (int d = 0; d < t.n_dims; ++d) {
    const TableDim& dim = m.dims[static_cast<std::size_t>(t.dim_begin + d)];
    double x = ws[static_cast<std::size_t>(dim.input_slot) * kStride];
    if (std::isnan(x)) return kNaN;
    if constexpr (kStride == 1) {
      if (m.excursion_slot >= 0 && ws[m.excursion_slot] == 0.0) {
        // Outside the breakpoints on a held side (hold_lo/hi are -+inf where extrapolation is allowed).
        const double* bp0 = m.breakpoints.data() + dim.bp_offset;
        if ((x < bp0[0] && dim.hold_lo > -kInf) || (x > bp0[dim.n - 1] && dim.hold_hi < kInf)) {
          ws[m.excursion_slot] = 1.0 + t.dim_begin + d;
          ws[m.excursion_slot + 1] = x;
        }
      }
    }
    x = std::max(x, dim.min_attr);
    x = std::min(x, dim.max_attr);
    x = std::max(x, dim.hold_lo);
    x = std::min(x, dim.hold_hi);
    const double* bp = m.breakpoints.data() + dim.bp_offset;
    if (dim.n == 1) {  // degenerate axis: a single value, nothing to interpolate
      weight[static_cast<std::size_t>(d)] = 0.0;
      step[static_cast<std::size_t>(d)] = 0;
      continue;
    }
    // Interval i with bp[i] <= x < bp[i+1]; x == last breakpoint takes the last
    // interval with weight 1 (P12); outside the range the end interval is used
    // (linear extrapolation where the holds above allowed it).
    std::int32_t i = static_cast<std::int32_t>(std::upper_bound(bp, bp + dim.n, x) - bp) - 1;
    i = std::clamp<std::int32_t>(i, 0, dim.n - 2);
    const double lo = bp[i], hi = bp[i + 1];
    double w = 0.0;
    switch (dim.interp) {
      case Interp::Linear: w = (x - lo) / (hi - lo); break;
      case Interp::Discrete: w = (x - lo) >= 0.5 * (hi - lo) ? 1.0 : 0.0; break;  // midpoint goes up (P19)
      case Interp::Floor: w = x >= hi ? 1.0 : 0.0; break;
      case Interp::Ceiling: w = x > lo ? 1.0 : 0.0; break;
    }
    weight[static_cast<std::size_t>(d)] = w;
    step[static_cast<std::size_t>(d)] = dim.stride;
    base += i * dim.stride;
  }
  const double* data = m.table_data.data();
  double acc = 0.0;
  const unsigned corners = 1u << t.n_dims;
  for (unsigned c = 0; c < corners; ++c) {
    double w = 1.0;
    std::int32_t off = base;
    for (int d = 0; d < t.n_dims; ++d) {
      const std::size_t du = static_cast<std::size_t>(d);
      if (c & (1u << d)) {
        w *= weight[du];
        off += step[du];
      } else {
        w *= 1.0 - weight[du];
      }
    }
    if (w != 0.0) acc += w * data[off];  // skipping w == 0 keeps exact breakpoint values exact
  }
  return acc;
}

// Cold path of evaluate(): names the table input, its value and the range.
[[noreturn]] void throw_table_excursion(const Model::Impl& m, std::span<const double> ws) {
  const auto k = static_cast<std::size_t>(ws[static_cast<std::size_t>(m.excursion_slot)]) - 1;
  const TableDim& dim = m.dims[k];
  const VarInfo& v = m.vars[static_cast<std::size_t>(dim.input_slot)];
  const double* bp = m.breakpoints.data() + dim.bp_offset;
  std::ostringstream o;
  o.precision(10);
  o << m.file.string() << ": table input " << v.varID << " = " << ws[static_cast<std::size_t>(m.excursion_slot) + 1]
    << " " << v.units << " is outside its breakpoints [" << bp[0] << ", " << bp[dim.n - 1]
    << "] and the table does not extrapolate there";
  throw TableRangeError(o.str());
}

// The value of one arithmetic/logic instruction: the single definition of the
// semantics, shared by the scalar and the lane evaluator (so each lane of a
// LaneProgram computes exactly what execute() computes).
// Always inlined: as a call per instruction the scalar evaluator would be
// about 20 % slower (callgrind, F-16 models).
[[gnu::always_inline]] inline double apply_op(Op op, double a, double b) {
  switch (op) {
    case Op::Copy: return a;
    case Op::Neg: return -a;
    case Op::Add: return a + b;
    case Op::Sub: return a - b;
    case Op::Mul: return a * b;
    case Op::Div: return a / b;
    case Op::Pow: return std::pow(a, b);
    case Op::Root: return root(a, b);
    case Op::Abs: return std::fabs(a);
    case Op::Sqrt: return std::sqrt(a);
    case Op::Exp: return std::exp(a);
    case Op::Ln: return std::log(a);
    case Op::Log10: return std::log10(a);
    case Op::LogBase: return std::log(a) / std::log(b);
    case Op::Floor: return std::floor(a);
    case Op::Ceil: return std::ceil(a);
    // MathML integer quotient/remainder, truncating toward zero (P10: the
    // NASA tool treats quotient as plain division; MathML does not).
    case Op::Rem: return std::fmod(a, b);
    case Op::Quotient: return std::trunc(a / b);
    // Written so that a NaN first operand propagates (limits must not hide NaN).
    case Op::Min: return b < a ? b : a;
    case Op::Max: return a < b ? b : a;
    case Op::Sin: return std::sin(a);
    case Op::Cos: return std::cos(a);
    case Op::Tan: return std::tan(a);
    case Op::Sec: return 1.0 / std::cos(a);
    case Op::Csc: return 1.0 / std::sin(a);
    case Op::Cot: return 1.0 / std::tan(a);
    case Op::Sinh: return std::sinh(a);
    case Op::Cosh: return std::cosh(a);
    case Op::Tanh: return std::tanh(a);
    case Op::Sech: return 1.0 / std::cosh(a);
    case Op::Csch: return 1.0 / std::sinh(a);
    case Op::Coth: return 1.0 / std::tanh(a);
    case Op::Asin: return std::asin(a);
    case Op::Acos: return std::acos(a);
    case Op::Atan: return std::atan(a);
    case Op::Asec: return std::acos(1.0 / a);
    case Op::Acsc: return std::asin(1.0 / a);
    case Op::Acot: return a == 0.0 ? std::numbers::pi / 2.0 : std::atan(1.0 / a);
    case Op::Asinh: return std::asinh(a);
    case Op::Acosh: return std::acosh(a);
    case Op::Atanh: return std::atanh(a);
    case Op::Atan2: return std::atan2(a, b);
    case Op::Eq: return truth(a == b);
    case Op::Neq: return truth(a != b);
    case Op::Lt: return truth(a < b);
    case Op::Leq: return truth(a <= b);
    case Op::Gt: return truth(a > b);
    case Op::Geq: return truth(a >= b);
    case Op::And: return truth(a != 0.0 && b != 0.0);
    case Op::Or: return truth(a != 0.0 || b != 0.0);
    case Op::Xor: return truth((a != 0.0) != (b != 0.0));
    case Op::Not: return truth(a == 0.0);
    default: return kNaN;  // control ops are handled by the callers
  }
}

}  // namespace

void execute(const Model::Impl& m, double* ws) {
  const Instr* code = m.code.data();
  const std::size_t n = m.code.size();
  std::size_t pc = 0;
  while (pc < n) {
    const Instr& in = code[pc++];
    // Control flow and table lookups do not take two slot operands.
    if (in.op >= Op::JumpIfFalse) {
      if (in.op == Op::Table)
        ws[in.dst] = lookup<1>(m, m.tables[static_cast<std::size_t>(in.a)], ws);
      else if (in.op == Op::Jump || ws[in.a] == 0.0)
        pc = static_cast<std::size_t>(in.dst);
      continue;
    }
    // Every other instruction has valid slots in a and b (unary ops: b == a).
    ws[in.dst] = apply_op(in.op, ws[in.a], ws[in.b]);
  }
}

Model::Model() : impl_(empty_impl()) {}
Model::Model(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}

Model Model::load(const std::filesystem::path& file, const LoadOptions& options) {
  return Model(load_impl(file, options));
}

const std::string& Model::name() const { return impl_->name; }
const std::filesystem::path& Model::file() const { return impl_->file; }
int Model::variable_count() const { return static_cast<int>(impl_->vars.size()); }
std::size_t Model::workspace_size() const { return impl_->init_ws.size(); }

int Model::find(std::string_view key) const {
  const auto& v = impl_->vars;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].varID == key) return static_cast<int>(i);
  // Names are not guaranteed unique (P4): the first in file order wins, and
  // slots are not in file order.
  int best = -1;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].name == key && (best < 0 || v[i].file_index < v[static_cast<std::size_t>(best)].file_index))
      best = static_cast<int>(i);
  return best;
}

int Model::require(std::string_view key) const {
  const int s = find(key);
  if (s < 0)
    throw ModelError(impl_->file.string() + ": no variable with varID or name '" + std::string(key) + "'");
  return s;
}

const Model::Impl& Model::checked(int slot) const {
  if (slot < 0 || slot >= variable_count())
    throw std::out_of_range(impl_->file.string() + ": variable slot " + std::to_string(slot) + " out of range");
  return *impl_;
}

const std::string& Model::varID(int slot) const { return checked(slot).vars[static_cast<std::size_t>(slot)].varID; }
const std::string& Model::var_name(int slot) const { return checked(slot).vars[static_cast<std::size_t>(slot)].name; }
const std::string& Model::units(int slot) const { return checked(slot).vars[static_cast<std::size_t>(slot)].units; }
bool Model::is_input(int slot) const { return checked(slot).vars[static_cast<std::size_t>(slot)].input; }
bool Model::is_output(int slot) const { return checked(slot).vars[static_cast<std::size_t>(slot)].output; }
bool Model::is_std_aiaa(int slot) const { return checked(slot).vars[static_cast<std::size_t>(slot)].std_aiaa; }
std::span<const int> Model::inputs() const { return impl_->input_slots; }
std::span<const int> Model::outputs() const { return impl_->output_slots; }

std::vector<double> Model::make_workspace() const { return impl_->init_ws; }

void Model::evaluate(std::span<double> ws) const {
  const Impl& m = *impl_;
  if (ws.size() < m.init_ws.size())
    throw std::invalid_argument(m.file.string() + ": workspace has " + std::to_string(ws.size()) +
                                " slots, model needs " + std::to_string(m.init_ws.size()));
  std::copy(m.init_ws.begin() + m.const_begin, m.init_ws.begin() + m.lit_end, ws.begin() + m.const_begin);
  if (m.excursion_slot < 0) {
    execute(m, ws.data());
    return;
  }
  ws[static_cast<std::size_t>(m.excursion_slot)] = 0.0;
  execute(m, ws.data());
  if (ws[static_cast<std::size_t>(m.excursion_slot)] != 0.0) throw_table_excursion(m, ws);
}

namespace {

bool same_program(const Model::Impl& a, const Model::Impl& b) {
  return a.file == b.file && a.code == b.code && a.tables == b.tables && a.dims == b.dims &&
         a.breakpoints == b.breakpoints && a.table_data == b.table_data && a.init_ws.size() == b.init_ws.size() &&
         a.const_begin == b.const_begin && a.lit_end == b.lit_end;
}

// Runs the program over W lanes of ws[slot * W + lane]. Returns false (at the
// first conditional whose lanes disagree) without finishing; the caller then
// evaluates lane by lane.
template <int W>
bool execute_lanes(const Model::Impl& m, double* ws) {
  const Instr* code = m.code.data();
  const std::size_t n = m.code.size();
  std::size_t pc = 0;
  while (pc < n) {
    const Instr& in = code[pc++];
    double* d = ws + static_cast<std::size_t>(in.dst) * W;
    if (in.op >= Op::JumpIfFalse) {
      if (in.op == Op::Table) {
        const Table& t = m.tables[static_cast<std::size_t>(in.a)];
        for (int l = 0; l < W; ++l) d[l] = lookup<W>(m, t, ws + l);
      } else if (in.op == Op::Jump) {
        pc = static_cast<std::size_t>(in.dst);
      } else {
        const double* c = ws + static_cast<std::size_t>(in.a) * W;
        const bool jump = c[0] == 0.0;
        for (int l = 1; l < W; ++l)
          if ((c[l] == 0.0) != jump) return false;
        if (jump) pc = static_cast<std::size_t>(in.dst);
      }
      continue;
    }
    const double* pa = ws + static_cast<std::size_t>(in.a) * W;
    const double* pb = ws + static_cast<std::size_t>(in.b) * W;
    // The common ops get a loop of their own (a constant op folds apply_op
    // into plain vectorisable arithmetic); the rest share one loop.
    auto each = [&](auto op) {
      for (int l = 0; l < W; ++l) d[l] = apply_op(op.value, pa[l], pb[l]);
    };
    switch (in.op) {
      case Op::Copy: each(std::integral_constant<Op, Op::Copy>{}); break;
      case Op::Neg: each(std::integral_constant<Op, Op::Neg>{}); break;
      case Op::Add: each(std::integral_constant<Op, Op::Add>{}); break;
      case Op::Sub: each(std::integral_constant<Op, Op::Sub>{}); break;
      case Op::Mul: each(std::integral_constant<Op, Op::Mul>{}); break;
      case Op::Div: each(std::integral_constant<Op, Op::Div>{}); break;
      case Op::Min: each(std::integral_constant<Op, Op::Min>{}); break;
      case Op::Max: each(std::integral_constant<Op, Op::Max>{}); break;
      default:
        for (int l = 0; l < W; ++l) d[l] = apply_op(in.op, pa[l], pb[l]);
        break;
    }
  }
  return true;
}

// Lane l alone through the scalar evaluator, in the scratch lane.
void execute_one_lane(const Model::Impl& m, double* ws, std::size_t lanes, std::size_t l, double* scratch) {
  const std::size_t n = m.init_ws.size();
  for (std::size_t k = 0; k < n; ++k) scratch[k] = ws[k * lanes + l];
  execute(m, scratch);
  for (std::size_t k = 0; k < n; ++k) ws[k * lanes + l] = scratch[k];
}

template <int W>
bool execute_lanes_dispatch(const Model::Impl& m, double* ws, int lanes) {
  if constexpr (W > 16) {
    return false;
  } else {
    return lanes == W ? execute_lanes<W>(m, ws) : execute_lanes_dispatch<W * 2>(m, ws, lanes);
  }
}

}  // namespace

LaneProgram::LaneProgram(std::span<const Model> lanes) : models_(lanes.begin(), lanes.end()) {
  if (models_.empty()) throw ModelError("LaneProgram: no lanes");
  lanes_ = static_cast<int>(models_.size());
  const Model::Impl& m0 = *models_.front().impl_;
  for (const Model& mi : models_)
    if (!same_program(m0, *mi.impl_))
      throw ModelError(mi.file().string() + ": not the same compiled program as " + m0.file.string() +
                       " (lanes may differ only in constant values)");
  const std::size_t n = m0.init_ws.size(), w = models_.size();
  init_ws_.resize(n * w);
  for (std::size_t l = 0; l < w; ++l)
    for (std::size_t k = 0; k < n; ++k) init_ws_[k * w + l] = models_[l].impl_->init_ws[k];
}

std::vector<double> LaneProgram::make_workspace() const {
  std::vector<double> ws = init_ws_;
  ws.resize(init_ws_.size() + (models_.empty() ? 0 : models_.front().workspace_size()), 0.0);
  return ws;
}

void LaneProgram::evaluate(std::span<double> ws) const {
  if (models_.empty()) return;
  const Model::Impl& m = *models_.front().impl_;
  const std::size_t n = m.init_ws.size(), w = models_.size();
  if (ws.size() < (w + 1) * n)
    throw std::invalid_argument(m.file.string() + ": lane workspace has " + std::to_string(ws.size()) +
                                " slots, needs " + std::to_string((w + 1) * n));
  const std::size_t begin = static_cast<std::size_t>(m.const_begin) * w, end = static_cast<std::size_t>(m.lit_end) * w;
  std::copy(init_ws_.begin() + static_cast<long>(begin), init_ws_.begin() + static_cast<long>(end),
            ws.begin() + static_cast<long>(begin));
  // Powers of two up to 16 run the unrolled evaluator; a diverging
  // conditional or another width runs lane by lane. Either way each lane is
  // what execute() gives (a partial lane run only wrote slots that the
  // scalar run recomputes from the inputs and constants).
  if (execute_lanes_dispatch<1>(m, ws.data(), lanes_)) return;
  double* scratch = ws.data() + w * n;
  for (std::size_t l = 0; l < w; ++l) execute_one_lane(m, ws.data(), w, l, scratch);
}

std::size_t Model::static_shot_count() const { return impl_->shots.size(); }

std::vector<Model::ShotResult> Model::run_check_data() const {
  const Impl& m = *impl_;
  const std::string file = m.file.string();
  auto where = [&](const StaticShot& shot, const CheckSignal& s) {
    return file + ":" + std::to_string(s.line) + ": <staticShot name=\"" + shot.name + "\"> signal '" +
           (s.name.empty() ? s.varID : s.name) + "'";
  };
  // Resolve a check signal: by varID if given, else by name, preferring
  // variables of the wanted role (P4: names need not be unique).
  auto resolve = [&](const StaticShot& shot, const CheckSignal& s, bool want_input, bool want_output) {
    int slot = -1;
    if (!s.varID.empty()) {
      for (std::size_t i = 0; i < m.vars.size() && slot < 0; ++i)
        if (m.vars[i].varID == s.varID) slot = static_cast<int>(i);
    } else {
      for (std::size_t i = 0; i < m.vars.size() && slot < 0; ++i) {
        const VarInfo& v = m.vars[i];
        if (v.name == s.name && (!want_input || v.input) && (!want_output || v.output)) slot = static_cast<int>(i);
      }
      if (slot < 0 && want_output)  // tolerate a check output that is not flagged as output
        for (std::size_t i = 0; i < m.vars.size() && slot < 0; ++i)
          if (m.vars[i].name == s.name) slot = static_cast<int>(i);
    }
    if (slot < 0)
      throw ModelError(where(shot, s) + ": no matching " +
                       std::string(want_input ? "input " : want_output ? "output " : "") + "variable");
    if (want_input && !m.vars[static_cast<std::size_t>(slot)].input)
      throw ModelError(where(shot, s) + ": check input is not an input of the model");
    const std::string& u = m.vars[static_cast<std::size_t>(slot)].units;
    if (!s.name.empty() && s.units != u)
      throw ModelError(where(shot, s) + ": signalUnits '" + s.units + "' differ from the variable's units '" + u +
                       "' (DAVE-ML does not convert units)");
    return static_cast<std::size_t>(slot);
  };

  std::vector<ShotResult> results;
  for (const StaticShot& shot : m.shots) {
    std::vector<double> ws = make_workspace();  // inputs back at their defaults
    for (const CheckSignal& s : shot.inputs) ws[resolve(shot, s, true, false)] = s.value;
    evaluate(ws);
    auto record = [&](const CheckSignal& s, std::size_t slot, double tol, bool internal) {
      const double actual = ws[slot];
      const bool both_nan = std::isnan(actual) && std::isnan(s.value);
      const bool pass = both_nan || std::fabs(actual - s.value) <= tol;
      results.push_back({shot.name, s.name.empty() ? s.varID : s.name, s.value, actual, tol, pass, internal});
    };
    for (const CheckSignal& s : shot.outputs) {
      const double tol = s.has_tol ? std::fabs(s.tol) : 1e-6 * std::max(1.0, std::fabs(s.value));
      record(s, resolve(shot, s, false, true), tol, false);
    }
    for (const CheckSignal& s : shot.internals)
      record(s, resolve(shot, s, false, false), 1e-6 * std::max(1.0, std::fabs(s.value)), true);
  }
  return results;
}

UnitToSi variable_unit_to_si(const Model& model, int slot) {
  try {
    return unit_to_si(model.units(slot));
  } catch (const UnitError& e) {
    throw UnitError(model.file().string() + ": variable " + model.varID(slot) + ": " + e.what());
  }
}

Port bind_port(const Model& model, std::string_view name, bool required) {
  Port p;
  p.slot = required ? model.require(name) : model.find(name);
  if (p.slot >= 0) {
    const UnitToSi u = variable_unit_to_si(model, p.slot);
    p.scale = u.scale;
    p.offset = u.offset;
  }
  return p;
}

}  // namespace sixdof::daveml
