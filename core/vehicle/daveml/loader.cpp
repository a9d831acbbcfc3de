// DAVE-ML reader and compiler: XML (pugixml) -> Model::Impl.
//
// Passes: read variableDefs, breakpointDefs, top-level griddedTableDefs,
// functions and checkData; apply overrides; classify each variable's source
// (DAVEML.md §2.3); collect dependencies; sort topologically (cycles are
// errors); assign slots; compile MathML and table lookups into the flat
// program; relocate literal and temporary operands into their final slots.
// The pugixml document lives only for the duration of load.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <unordered_map>

#include <pugixml.hpp>

#include "core/vehicle/daveml/program.hpp"

namespace sixdof::daveml {

namespace {

namespace fs = std::filesystem;
using Node = pugi::xml_node;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Symbolic operands used while compiling; relocated once the number of
// literals and temporaries is known.
constexpr std::int32_t kLitBase = 1 << 28;
constexpr std::int32_t kTempBase = 1 << 29;

// Elements are matched by local name whatever their namespace prefix (P1).
std::string_view local_name(Node n) {
  std::string_view s = n.name();
  const auto colon = s.find(':');
  return colon == std::string_view::npos ? s : s.substr(colon + 1);
}

bool is_element(Node n, std::string_view ln) { return n.type() == pugi::node_element && local_name(n) == ln; }

Node child_element(Node n, std::string_view ln) {
  for (Node c : n.children())
    if (is_element(c, ln)) return c;
  return {};
}

std::vector<Node> element_children(Node n) {
  std::vector<Node> out;
  for (Node c : n.children())
    if (c.type() == pugi::node_element) out.push_back(c);
  return out;
}

std::string_view trim(std::string_view s) {
  const char* ws = " \t\r\n\f\v";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

// Text content from the text nodes only: comments inside dataTable (P3) are
// dropped by the parser and the pieces around them are joined by a space.
std::string text_of(Node n) {
  std::string s;
  for (Node c : n.children()) {
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      if (!s.empty()) s += ' ';
      s += c.value();
    }
  }
  return s;
}

// One decimal number, C-locale, optional leading '+', nothing else but
// surrounding whitespace.
bool parse_number(std::string_view s, double& out) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) return false;
  }
  if (s.empty()) return false;
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (ec != std::errc{} || ptr != s.data() + s.size()) return false;
  // from_chars also reads "nan" and "inf": no number of a model file is
  // either (MathML spells them <notanumber/> and <infinity/>).
  if (!std::isfinite(v)) return false;
  out = v;
  return true;
}

// Numbers separated by commas and/or whitespace; empty tokens (a trailing
// comma, P3) are ignored. Returns the first bad token, if any.
std::optional<std::string> parse_number_list(std::string_view s, std::vector<double>& out) {
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ',' || std::isspace(static_cast<unsigned char>(s[i])))) ++i;
    std::size_t j = i;
    while (j < s.size() && s[j] != ',' && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) {
      double v;
      if (!parse_number(s.substr(i, j - i), v)) return std::string(s.substr(i, j - i));
      out.push_back(v);
    }
    i = j;
  }
  return std::nullopt;
}

// MathML cn with base != 10: digits 0-9a-z, optional fraction.
bool parse_in_base(std::string_view s, int base, double& out) {
  s = trim(s);
  bool neg = false;
  if (!s.empty() && (s.front() == '-' || s.front() == '+')) {
    neg = s.front() == '-';
    s.remove_prefix(1);
  }
  if (s.empty()) return false;
  double v = 0.0, scale = 0.0;
  bool any = false;
  for (char ch : s) {
    if (ch == '.') {
      if (scale != 0.0) return false;
      scale = 1.0;
      continue;
    }
    int d = -1;
    if (ch >= '0' && ch <= '9') d = ch - '0';
    else if (ch >= 'a' && ch <= 'z') d = ch - 'a' + 10;
    else if (ch >= 'A' && ch <= 'Z') d = ch - 'A' + 10;
    if (d < 0 || d >= base) return false;
    any = true;
    if (scale == 0.0) {
      v = v * base + d;
    } else {
      scale /= base;
      v += d * scale;
    }
  }
  if (!any) return false;
  out = neg ? -v : v;
  return true;
}

std::string quoted_id(Node n) {
  for (const char* a : {"varID", "bpID", "gtID", "utID", "name"}) {
    const pugi::xml_attribute at = n.attribute(a);
    if (at) return std::string(" ") + a + "=\"" + at.value() + "\"";
  }
  return {};
}

enum class Source { Input, Constant, Calculated, FunctionOutput };
enum class Extrap { Neither, Min, Max, Both };

struct Var {
  Node node;
  std::string varID, name, units;
  int file_index = 0;
  pugi::xml_attribute initial_attr;
  std::optional<double> initial;  // parsed or overridden
  std::optional<double> min_value, max_value;
  Node math_expr;  // the single expression under calculation/math, if any
  bool flag_input = false, flag_output = false, std_aiaa = false;
  int function = -1;  // function producing this variable
  Source source = Source::Input;
  std::vector<int> deps;
  bool referenced = false;
  int slot = -1;
};

struct FuncInput {
  Node node;
  int var = -1;
  std::optional<double> min, max;
  Extrap extrap = Extrap::Neither;
  Interp interp = Interp::Linear;
  std::vector<double> bp;
};

struct Function {
  Node node;
  std::string name;
  std::vector<FuncInput> inputs;
  int output = -1;
  std::vector<double> data;
};

struct GridTable {
  Node node;
  std::vector<std::string> bp_ids;
  std::vector<double> data;
};

class Loader {
 public:
  Loader(const fs::path& file, const LoadOptions& options) : file_(file), fname_(file.string()), options_(options) {}

  std::shared_ptr<const Model::Impl> run() {
    read_file();
    const Node root = doc_.document_element();
    if (local_name(root) != "DAVEfunc") fail(root, "expected root element <DAVEfunc>");
    impl_ = std::make_shared<Model::Impl>();
    impl_->file = file_;
    if (Node h = child_element(root, "fileHeader")) impl_->name = h.attribute("name").value();

    for (Node c : root.children())
      if (is_element(c, "variableDef")) read_variable(c);
    for (Node c : root.children())
      if (is_element(c, "breakpointDef")) read_breakpoints(c);
    for (Node c : root.children())
      if (is_element(c, "griddedTableDef")) {
        const std::string id(trim(c.attribute("gtID").value()));
        if (id.empty()) fail(c, "missing gtID (required on a top-level griddedTableDef)");
        if (gts_.count(id)) fail(c, "duplicate gtID '" + id + "'");
        gts_.emplace(id, read_gridded_table(c));
      }
    for (Node c : root.children())
      if (is_element(c, "function")) read_function(c);
    for (Node c : root.children())
      if (is_element(c, "checkData")) read_check_data(c);

    apply_overrides();
    classify();
    collect_dependencies();
    const std::vector<int> order = topological_order();
    assign_slots(order);
    compile(order);
    finish();
    return impl_;
  }

 private:
  // ---- diagnostics -------------------------------------------------------

  int line_of(Node n) const {
    const std::ptrdiff_t off = n ? n.offset_debug() : -1;
    if (off < 0) return 0;
    return static_cast<int>(std::upper_bound(line_starts_.begin(), line_starts_.end(), static_cast<std::size_t>(off)) -
                            line_starts_.begin());
  }

  [[noreturn]] void fail(Node n, const std::string& what) const {
    std::string msg = fname_;
    if (const int line = line_of(n); line > 0) msg += ":" + std::to_string(line);
    msg += ": ";
    if (n && n.type() == pugi::node_element) msg += "<" + std::string(n.name()) + quoted_id(n) + ">: ";
    if (!context_.empty()) msg += context_ + ": ";
    throw ModelError(msg + what);
  }

  [[noreturn]] void fail_file(const std::string& what) const { throw ModelError(fname_ + ": " + what); }

  double number_attr(Node n, const char* attr) const {
    double v;
    const char* s = n.attribute(attr).value();
    if (!parse_number(s, v)) fail(n, std::string(attr) + " '" + s + "' is not a number");
    return v;
  }

  std::optional<double> optional_number_attr(Node n, const char* attr) const {
    if (!n.attribute(attr)) return std::nullopt;
    return number_attr(n, attr);
  }

  std::vector<double> number_list(Node n, const char* what) const {
    std::vector<double> v;
    if (auto bad = parse_number_list(text_of(n), v)) fail(n, std::string(what) + " contains '" + *bad + "', not a number");
    return v;
  }

  int var_index(Node at, std::string_view id, const char* role) const {
    const auto it = var_index_.find(std::string(trim(id)));
    if (it == var_index_.end())
      fail(at, std::string(role) + (*role ? " refers to " : "") + "undefined variable '" + std::string(trim(id)) + "'");
    return it->second;
  }

  // ---- reading -----------------------------------------------------------

  void read_file() {
    std::ifstream in(file_, std::ios::binary);
    if (!in) fail_file("cannot open DAVE-ML file");
    std::ostringstream ss;
    ss << in.rdbuf();
    buffer_ = ss.str();
    line_starts_.push_back(0);
    for (std::size_t i = 0; i < buffer_.size(); ++i)
      if (buffer_[i] == '\n') line_starts_.push_back(i + 1);
    // parse_default never loads the external DTD (P1); comments are dropped.
    const pugi::xml_parse_result r = doc_.load_buffer(buffer_.data(), buffer_.size(), pugi::parse_default);
    if (!r) {
      const int line = static_cast<int>(std::upper_bound(line_starts_.begin(), line_starts_.end(),
                                                         static_cast<std::size_t>(std::max<std::ptrdiff_t>(r.offset, 0))) -
                                        line_starts_.begin());
      throw ModelError(fname_ + ":" + std::to_string(line) + ": not a well-formed XML document: " + r.description());
    }
    if (!doc_.document_element()) fail_file("not a DAVE-ML document: no root element");
  }

  void read_variable(Node n) {
    Var v;
    v.node = n;
    v.varID = std::string(trim(n.attribute("varID").value()));
    if (v.varID.empty()) fail(n, "missing varID");
    if (var_index_.count(v.varID)) fail(n, "duplicate varID '" + v.varID + "'");
    v.name = n.attribute("name") ? n.attribute("name").value() : v.varID;
    v.units = trim(n.attribute("units").value());
    v.file_index = static_cast<int>(vars_.size());
    v.initial_attr = n.attribute("initialValue");
    v.min_value = optional_number_attr(n, "minValue");
    v.max_value = optional_number_attr(n, "maxValue");
    for (Node c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      const std::string_view ln = local_name(c);
      if (ln == "calculation") {
        const Node math = child_element(c, "math");
        if (!math) fail(c, "expected a <math> element");
        const std::vector<Node> e = element_children(math);
        if (e.size() != 1) fail(math, "expected exactly one MathML expression, found " + std::to_string(e.size()));
        v.math_expr = e[0];
      } else if (ln == "isInput" || ln == "isControl" || ln == "isDisturbance") {
        v.flag_input = true;
      } else if (ln == "isOutput") {
        v.flag_output = true;
      } else if (ln == "isStdAIAA") {
        v.std_aiaa = true;
      }
      // description, provenance, isState, isStateDeriv, uncertainty: no effect
      // on nominal evaluation.
    }
    var_index_.emplace(v.varID, static_cast<int>(vars_.size()));
    vars_.push_back(std::move(v));
  }

  void read_breakpoints(Node n) {
    const std::string id(trim(n.attribute("bpID").value()));
    if (id.empty()) fail(n, "missing bpID");
    if (bps_.count(id)) fail(n, "duplicate bpID '" + id + "'");
    const Node vals = child_element(n, "bpVals");
    if (!vals) fail(n, "expected a <bpVals> element");
    std::vector<double> v = number_list(vals, "bpVals");
    check_breakpoints(vals, v, "breakpointDef '" + id + "'");
    bps_.emplace(id, std::move(v));
  }

  void check_breakpoints(Node at, const std::vector<double>& v, const std::string& what) const {
    if (v.empty()) fail(at, what + ": no breakpoint values");
    for (std::size_t i = 1; i < v.size(); ++i)
      if (!(v[i] > v[i - 1]))
        fail(at, what + ": breakpoints must be strictly increasing (value " + std::to_string(i) +
                     " is not above value " + std::to_string(i - 1) + ")");
  }

  // griddedTableDef, or the deprecated griddedTable (same children).
  GridTable read_gridded_table(Node n) const {
    GridTable t;
    t.node = n;
    const Node refs = child_element(n, "breakpointRefs");
    if (!refs) fail(n, "expected a <breakpointRefs> element");
    std::size_t expected = 1;
    std::string shape;
    for (Node r : refs.children()) {
      if (!is_element(r, "bpRef")) continue;
      const std::string id(trim(r.attribute("bpID").value()));
      const auto it = bps_.find(id);
      if (it == bps_.end()) fail(r, "refers to undefined breakpointDef '" + id + "'");
      t.bp_ids.push_back(id);
      expected *= it->second.size();
      shape += (shape.empty() ? "" : " x ") + id + "(" + std::to_string(it->second.size()) + ")";
    }
    if (t.bp_ids.empty()) fail(refs, "expected at least one <bpRef>");
    const Node data = child_element(n, "dataTable");
    if (!data) fail(n, "expected a <dataTable> element");
    t.data = number_list(data, "dataTable");
    if (t.data.size() != expected)
      fail(data, std::string(local_name(n)) + " '" + n.attribute("gtID").value() + "': dataTable has " +
                     std::to_string(t.data.size()) + " values but breakpoints " + shape + " require " +
                     std::to_string(expected));
    return t;
  }

  static std::optional<Extrap> parse_extrap(std::string_view s) {
    if (s.empty() || s == "neither") return Extrap::Neither;
    if (s == "min") return Extrap::Min;
    if (s == "max") return Extrap::Max;
    if (s == "both") return Extrap::Both;
    return std::nullopt;
  }

  void read_interp_attrs(Node n, FuncInput& in) const {
    const std::string_view ex = trim(n.attribute("extrapolate").value());
    const auto e = parse_extrap(ex);
    if (!e) fail(n, "extrapolate='" + std::string(ex) + "' (expected neither, min, max or both)");
    in.extrap = *e;
    const std::string_view ip = trim(n.attribute("interpolate").value());
    if (ip.empty() || ip == "linear") in.interp = Interp::Linear;
    else if (ip == "discrete") in.interp = Interp::Discrete;
    else if (ip == "floor") in.interp = Interp::Floor;
    else if (ip == "ceiling") in.interp = Interp::Ceiling;
    else if (ip == "quadraticSpline" || ip == "cubicSpline")
      fail(n, "interpolate='" + std::string(ip) + "' is not supported (linear, discrete, floor, ceiling are)");
    else
      fail(n, "interpolate='" + std::string(ip) +
                  "' (expected linear, discrete, floor, ceiling, quadraticSpline or cubicSpline)");
  }

  void set_function_output(Function& f, Node ref) {
    const int v = var_index(ref, ref.attribute("varID").value(), "dependent variable reference");
    if (vars_[static_cast<std::size_t>(v)].function >= 0)
      fail(ref, "variable '" + vars_[static_cast<std::size_t>(v)].varID + "' is already the output of function '" +
                    functions_[static_cast<std::size_t>(vars_[static_cast<std::size_t>(v)].function)].name + "'");
    vars_[static_cast<std::size_t>(v)].function = static_cast<int>(functions_.size());
    f.output = v;
  }

  void read_function(Node n) {
    Function f;
    f.node = n;
    f.name = n.attribute("name").value();
    std::vector<Node> ivr, ivp;
    Node dvr, dvp, defn;
    for (Node c : n.children()) {
      if (c.type() != pugi::node_element) continue;
      const std::string_view ln = local_name(c);
      if (ln == "independentVarRef") ivr.push_back(c);
      else if (ln == "independentVarPts") ivp.push_back(c);
      else if (ln == "dependentVarRef") dvr = c;
      else if (ln == "dependentVarPts") dvp = c;
      else if (ln == "functionDefn") defn = c;
    }
    if (!ivp.empty() || dvp) {
      // Simple form: breakpoints and values inline.
      if (!ivr.empty() || dvr || defn) fail(n, "mixes the simple (independentVarPts) and table-reference forms");
      if (ivp.empty() || !dvp) fail(n, "expected independentVarPts followed by dependentVarPts");
      std::size_t expected = 1;
      for (Node p : ivp) {
        FuncInput in;
        in.node = p;
        in.var = var_index(p, p.attribute("varID").value(), "independentVarPts");
        read_interp_attrs(p, in);
        in.bp = number_list(p, "independentVarPts");
        check_breakpoints(p, in.bp, "independentVarPts");
        expected *= in.bp.size();
        f.inputs.push_back(std::move(in));
      }
      f.data = number_list(dvp, "dependentVarPts");
      if (f.data.size() != expected)
        fail(dvp, "dependentVarPts has " + std::to_string(f.data.size()) + " values but the independentVarPts require " +
                      std::to_string(expected));
      set_function_output(f, dvp);
    } else {
      if (ivr.empty()) fail(n, "expected independentVarRef elements (or independentVarPts)");
      if (!dvr) fail(n, "expected a <dependentVarRef> element");
      if (!defn) fail(n, "expected a <functionDefn> element");
      GridTable t;
      if (Node r = child_element(defn, "griddedTableRef")) {
        const std::string id(trim(r.attribute("gtID").value()));
        const auto it = gts_.find(id);
        if (it == gts_.end()) fail(r, "refers to undefined griddedTableDef '" + id + "'");
        t = it->second;
      } else if (Node d = child_element(defn, "griddedTableDef")) {
        t = read_gridded_table(d);
      } else if (Node g = child_element(defn, "griddedTable")) {  // deprecated pre-1.5b3 form
        t = read_gridded_table(g);
      } else {
        for (const char* u : {"ungriddedTableRef", "ungriddedTableDef", "ungriddedTable"})
          if (Node un = child_element(defn, u)) fail(un, "ungridded tables are not supported (no NESC model uses them)");
        fail(defn, "expected griddedTableRef, griddedTableDef or griddedTable");
      }
      if (t.bp_ids.size() != ivr.size())
        fail(n, "has " + std::to_string(ivr.size()) + " independentVarRef but its table has " +
                    std::to_string(t.bp_ids.size()) + " breakpointRefs");
      for (std::size_t d = 0; d < ivr.size(); ++d) {
        const Node r = ivr[d];
        FuncInput in;
        in.node = r;
        in.var = var_index(r, r.attribute("varID").value(), "independentVarRef");
        in.min = optional_number_attr(r, "min");
        in.max = optional_number_attr(r, "max");
        read_interp_attrs(r, in);
        in.bp = bps_.at(t.bp_ids[d]);
        f.inputs.push_back(std::move(in));
      }
      f.data = std::move(t.data);
      set_function_output(f, dvr);
    }
    if (f.inputs.size() > static_cast<std::size_t>(kMaxTableDims))
      fail(n, "tables with more than " + std::to_string(kMaxTableDims) + " dimensions are not supported");
    functions_.push_back(std::move(f));
  }

  void read_signals(Node section, std::vector<CheckSignal>& out) const {
    for (Node s : section.children()) {
      if (!is_element(s, "signal")) continue;
      CheckSignal cs;
      cs.line = line_of(s);
      cs.name = trim(text_of(child_element(s, "signalName")));
      cs.units = trim(text_of(child_element(s, "signalUnits")));
      Node id = child_element(s, "varID");
      if (!id) id = child_element(s, "signalID");  // pre-2.0 RC2 spelling
      cs.varID = trim(text_of(id));
      if (cs.name.empty() && cs.varID.empty()) fail(s, "expected signalName or varID");
      const Node val = child_element(s, "signalValue");
      if (!val) fail(s, "expected a <signalValue> element");
      const std::string vs = text_of(val);
      if (!parse_number(vs, cs.value)) fail(val, "signalValue '" + std::string(trim(vs)) + "' is not a number");
      if (const Node tol = child_element(s, "tol")) {
        const std::string ts = text_of(tol);
        if (!parse_number(ts, cs.tol)) fail(tol, "tol '" + std::string(trim(ts)) + "' is not a number");
        cs.has_tol = true;
      }
      out.push_back(std::move(cs));
    }
  }

  void read_check_data(Node n) {
    for (Node s : n.children()) {
      if (!is_element(s, "staticShot")) continue;
      StaticShot shot;
      shot.name = s.attribute("name").value();
      shot.line = line_of(s);
      if (Node c = child_element(s, "checkInputs")) read_signals(c, shot.inputs);
      if (Node c = child_element(s, "internalValues")) read_signals(c, shot.internals);
      const Node out = child_element(s, "checkOutputs");
      if (!out) fail(s, "expected a <checkOutputs> element");
      read_signals(out, shot.outputs);  // a missing tol falls back to 1e-6 relative
      impl_->shots.push_back(std::move(shot));
    }
  }

  // ---- analysis ----------------------------------------------------------

  int find_var(std::string_view key) const {
    if (const auto it = var_index_.find(std::string(key)); it != var_index_.end()) return it->second;
    for (std::size_t i = 0; i < vars_.size(); ++i)
      if (vars_[i].name == key) return static_cast<int>(i);
    return -1;
  }

  void apply_overrides() {
    for (const auto& [key, value] : options_.overrides) {
      const int i = find_var(key);
      if (i < 0) fail_file("override: no variable with varID or name '" + key + "'");
      Var& v = vars_[static_cast<std::size_t>(i)];
      if (v.math_expr || v.function >= 0)
        fail(v.node, "override: variable '" + v.varID + "' is computed (" +
                         (v.function >= 0 ? "output of a function" : "has a calculation") +
                         "); only constants and input defaults can be overridden");
      v.initial = value;
    }
    for (Var& v : vars_)
      if (!v.initial && v.initial_attr) {
        double x;
        if (!parse_number(v.initial_attr.value(), x))
          fail(v.node, std::string("initialValue '") + v.initial_attr.value() + "' of variable '" + v.varID +
                           "' is not a number");
        v.initial = x;
      }
  }

  // Where each value comes from, DAVEML.md §2.3 rules 1-5.
  void classify() {
    for (Var& v : vars_) {
      if (v.function >= 0) {
        const Function& f = functions_[static_cast<std::size_t>(v.function)];
        if (v.math_expr) fail(v.node, "has a calculation and is also the output of function '" + f.name + "'");
        if (v.flag_input) fail(v.node, "is flagged as an input but is the output of function '" + f.name + "'");
        v.source = Source::FunctionOutput;
      } else if (v.math_expr) {
        if (v.flag_input) fail(v.node, "is flagged as an input but has a calculation");
        v.source = Source::Calculated;
      } else if (v.flag_input) {
        v.source = Source::Input;
      } else if (v.initial) {
        v.source = Source::Constant;
      } else {
        v.source = Source::Input;  // no source at all: an (unflagged) input, P8
      }
    }
  }

  void collect_ci(Node n, std::vector<int>& deps) {
    if (is_element(n, "ci")) {
      const int i = var_index(n, text_of(n), "");
      deps.push_back(i);
      vars_[static_cast<std::size_t>(i)].referenced = true;
      return;
    }
    for (Node c : n.children())
      if (c.type() == pugi::node_element) collect_ci(c, deps);
  }

  void collect_dependencies() {
    for (Var& v : vars_) {
      if (v.source == Source::Calculated) {
        context_ = "in the calculation of variable '" + v.varID + "'";
        std::vector<int> deps;
        collect_ci(v.math_expr, deps);
        context_.clear();
        v.deps = std::move(deps);
      }
    }
    for (const Function& f : functions_) {
      Var& out = vars_[static_cast<std::size_t>(f.output)];
      for (const FuncInput& in : f.inputs) {
        out.deps.push_back(in.var);
        vars_[static_cast<std::size_t>(in.var)].referenced = true;
      }
    }
    for (Var& v : vars_) {
      std::sort(v.deps.begin(), v.deps.end());
      v.deps.erase(std::unique(v.deps.begin(), v.deps.end()), v.deps.end());
    }
  }

  // Depth-first, visiting in file order, so the result keeps file order where
  // the dependencies allow it (P5).
  std::vector<int> topological_order() const {
    std::vector<int> order, state(vars_.size(), 0), path;
    order.reserve(vars_.size());
    // Explicit stack of (variable, next dependency index) to survive long chains.
    for (std::size_t start = 0; start < vars_.size(); ++start) {
      if (state[start]) continue;
      std::vector<std::pair<int, std::size_t>> stack{{static_cast<int>(start), 0}};
      state[start] = 1;
      path.assign(1, static_cast<int>(start));
      while (!stack.empty()) {
        auto& [v, next] = stack.back();
        const Var& var = vars_[static_cast<std::size_t>(v)];
        if (next < var.deps.size()) {
          const int d = var.deps[next++];
          if (state[static_cast<std::size_t>(d)] == 1) {
            std::string cycle;
            const auto it = std::find(path.begin(), path.end(), d);
            for (auto p = it; p != path.end(); ++p) cycle += vars_[static_cast<std::size_t>(*p)].varID + " -> ";
            cycle += vars_[static_cast<std::size_t>(d)].varID;
            fail(vars_[static_cast<std::size_t>(d)].node, "dependency cycle: " + cycle);
          }
          if (state[static_cast<std::size_t>(d)] == 0) {
            state[static_cast<std::size_t>(d)] = 1;
            path.push_back(d);
            stack.emplace_back(d, 0);
          }
        } else {
          state[static_cast<std::size_t>(v)] = 2;
          order.push_back(v);
          path.pop_back();
          stack.pop_back();
        }
      }
    }
    return order;
  }

  void assign_slots(const std::vector<int>& order) {
    int next = 0;
    for (Var& v : vars_)
      if (v.source == Source::Input) v.slot = next++;
    for (int i : order) {
      Var& v = vars_[static_cast<std::size_t>(i)];
      if (v.source == Source::Calculated || v.source == Source::FunctionOutput) v.slot = next++;
    }
    impl_->const_begin = next;
    for (Var& v : vars_)
      if (v.source == Source::Constant) v.slot = next++;
  }

  // ---- code generation ---------------------------------------------------

  void emit(Op op, std::int32_t dst, std::int32_t a, std::int32_t b) { impl_->code.push_back({op, dst, a, b}); }

  std::int32_t literal(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const auto [it, added] = literal_index_.emplace(bits, static_cast<std::int32_t>(literals_.size()));
    if (added) literals_.push_back(x);
    return kLitBase + it->second;
  }

  std::int32_t temp() {
    const std::int32_t t = kTempBase + temp_top_++;
    max_temps_ = std::max(max_temps_, temp_top_);
    return t;
  }

  std::int32_t place(std::int32_t slot, std::int32_t hint) {
    if (hint < 0 || hint == slot) return slot;
    emit(Op::Copy, hint, slot, slot);
    return hint;
  }

  double cn_value(Node n) const {
    std::vector<std::string> parts(1);
    for (Node c : n.children()) {
      if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) parts.back() += c.value();
      else if (is_element(c, "sep")) parts.emplace_back();
      else if (c.type() == pugi::node_element) fail(c, "unexpected element inside <cn>");
    }
    const std::string_view type = trim(n.attribute("type").value());
    int base = 10;
    if (n.attribute("base")) {
      base = n.attribute("base").as_int(0);
      if (base < 2 || base > 36) fail(n, std::string("base='") + n.attribute("base").value() + "' (expected 2..36)");
    }
    auto number = [&](const std::string& s) {
      double v;
      const bool ok = base == 10 ? parse_number(s, v) : parse_in_base(s, base, v);
      if (!ok) fail(n, "'" + std::string(trim(s)) + "' is not a number");
      return v;
    };
    auto need_parts = [&](std::size_t k) {
      if (parts.size() != k)
        fail(n, "type='" + std::string(type) + "' needs " + std::to_string(k) + " part(s) separated by <sep/>");
    };
    if (type.empty() || type == "real" || type == "integer" || type == "double") {
      need_parts(1);
      const double v = number(parts[0]);
      if (type == "integer" && std::floor(v) != v) fail(n, "type='integer' but '" + std::string(trim(parts[0])) + "'");
      return v;
    }
    if (type == "e-notation") {
      need_parts(2);
      double v;
      const std::string s = std::string(trim(parts[0])) + "e" + std::string(trim(parts[1]));
      if (base != 10 || !parse_number(s, v)) fail(n, "e-notation '" + s + "' is not a number");
      return v;
    }
    if (type == "rational") {
      need_parts(2);
      return number(parts[0]) / number(parts[1]);
    }
    if (type == "constant") {
      need_parts(1);
      const std::string_view s = trim(parts[0]);
      if (s == "\u03C0" || s == "pi") return std::numbers::pi;
      if (s == "\u2147" || s == "\u2107") return std::numbers::e;
      if (s == "\u221E") return kInf;
      fail(n, "unknown constant '" + std::string(s) + "'");
    }
    fail(n, "type='" + std::string(type) + "' is not supported (real, integer, e-notation, rational, constant are)");
  }

  static std::optional<double> named_constant(std::string_view ln) {
    if (ln == "pi") return std::numbers::pi;
    if (ln == "exponentiale") return std::numbers::e;
    if (ln == "eulergamma") return std::numbers::egamma;
    if (ln == "true") return 1.0;
    if (ln == "false") return 0.0;
    if (ln == "notanumber") return kNaN;
    if (ln == "infinity") return kInf;
    return std::nullopt;
  }

  // Emits code for expression n; the result is in the returned slot, which is
  // hint when hint >= 0.
  std::int32_t expr(Node n, std::int32_t hint) {
    const std::string_view ln = local_name(n);
    if (ln == "ci") return place(vars_[static_cast<std::size_t>(var_index(n, text_of(n), ""))].slot, hint);
    if (ln == "cn") return place(literal(cn_value(n)), hint);
    if (const auto k = named_constant(ln)) {
      if (!element_children(n).empty()) fail(n, "constant element must be empty");
      return place(literal(*k), hint);
    }
    if (ln == "apply") return apply(n, hint);
    if (ln == "piecewise") return piecewise(n, hint);
    if (ln == "semantics") {  // annotated expression: the first child is the content
      const std::vector<Node> e = element_children(n);
      if (e.empty()) fail(n, "empty <semantics>");
      return expr(e[0], hint);
    }
    fail(n, "unsupported MathML element <" + std::string(ln) + "> (expected apply, ci, cn, piecewise or a constant)");
  }

  std::int32_t piecewise(Node n, std::int32_t hint) {
    const std::int32_t r = hint >= 0 ? hint : temp();
    const int mark = temp_top_;
    std::vector<std::size_t> to_end;
    bool otherwise = false, any = false;
    for (Node c : element_children(n)) {
      const std::vector<Node> e = element_children(c);
      if (otherwise) fail(c, "<otherwise> must be the last child of <piecewise>");
      if (is_element(c, "piece")) {
        // DAVE-ML/MathML order: value first, condition second (P9).
        if (e.size() != 2) fail(c, "expected two children (value, then condition), found " + std::to_string(e.size()));
        const std::int32_t cond = expr(e[1], -1);
        const std::size_t jf = impl_->code.size();
        emit(Op::JumpIfFalse, 0, cond, cond);
        temp_top_ = mark;
        expr(e[0], r);
        temp_top_ = mark;
        to_end.push_back(impl_->code.size());
        emit(Op::Jump, 0, 0, 0);
        impl_->code[jf].dst = static_cast<std::int32_t>(impl_->code.size());
      } else if (is_element(c, "otherwise")) {
        if (e.size() != 1) fail(c, "expected one child, found " + std::to_string(e.size()));
        expr(e[0], r);
        temp_top_ = mark;
        otherwise = true;
      } else {
        fail(c, "unexpected element in <piecewise> (expected piece or otherwise)");
      }
      any = true;
    }
    if (!any) fail(n, "empty <piecewise>");
    // No true condition and no otherwise: undefined by MathML; NaN makes it visible.
    if (!otherwise) emit(Op::Copy, r, literal(kNaN), literal(kNaN));
    for (std::size_t j : to_end) impl_->code[j].dst = static_cast<std::int32_t>(impl_->code.size());
    return r;
  }

  enum class Kind { Nary, Unary, Binary, Minus, Relation, Logical, Not, Root, Log };
  struct OpSpec {
    Kind kind;
    Op op;
  };

  static std::optional<OpSpec> op_spec(std::string_view ln) {
    static const std::unordered_map<std::string_view, OpSpec> table = {
        {"plus", {Kind::Nary, Op::Add}},      {"times", {Kind::Nary, Op::Mul}},
        {"min", {Kind::Nary, Op::Min}},       {"max", {Kind::Nary, Op::Max}},
        {"minus", {Kind::Minus, Op::Sub}},    {"divide", {Kind::Binary, Op::Div}},
        {"power", {Kind::Binary, Op::Pow}},   {"rem", {Kind::Binary, Op::Rem}},
        {"quotient", {Kind::Binary, Op::Quotient}},
        {"abs", {Kind::Unary, Op::Abs}},      {"sqrt", {Kind::Unary, Op::Sqrt}},
        {"exp", {Kind::Unary, Op::Exp}},      {"ln", {Kind::Unary, Op::Ln}},
        {"floor", {Kind::Unary, Op::Floor}},  {"ceiling", {Kind::Unary, Op::Ceil}},
        {"sin", {Kind::Unary, Op::Sin}},      {"cos", {Kind::Unary, Op::Cos}},
        {"tan", {Kind::Unary, Op::Tan}},      {"sec", {Kind::Unary, Op::Sec}},
        {"csc", {Kind::Unary, Op::Csc}},      {"cot", {Kind::Unary, Op::Cot}},
        {"sinh", {Kind::Unary, Op::Sinh}},    {"cosh", {Kind::Unary, Op::Cosh}},
        {"tanh", {Kind::Unary, Op::Tanh}},    {"sech", {Kind::Unary, Op::Sech}},
        {"csch", {Kind::Unary, Op::Csch}},    {"coth", {Kind::Unary, Op::Coth}},
        {"arcsin", {Kind::Unary, Op::Asin}},  {"arccos", {Kind::Unary, Op::Acos}},
        {"arctan", {Kind::Unary, Op::Atan}},  {"arcsec", {Kind::Unary, Op::Asec}},
        {"arccsc", {Kind::Unary, Op::Acsc}},  {"arccot", {Kind::Unary, Op::Acot}},
        {"arcsinh", {Kind::Unary, Op::Asinh}}, {"arccosh", {Kind::Unary, Op::Acosh}},
        {"arctanh", {Kind::Unary, Op::Atanh}},
        {"eq", {Kind::Relation, Op::Eq}},     {"neq", {Kind::Relation, Op::Neq}},
        {"lt", {Kind::Relation, Op::Lt}},     {"leq", {Kind::Relation, Op::Leq}},
        {"gt", {Kind::Relation, Op::Gt}},     {"geq", {Kind::Relation, Op::Geq}},
        {"and", {Kind::Logical, Op::And}},    {"or", {Kind::Logical, Op::Or}},
        {"xor", {Kind::Logical, Op::Xor}},    {"not", {Kind::Not, Op::Not}},
        {"root", {Kind::Root, Op::Root}},     {"log", {Kind::Log, Op::LogBase}},
    };
    const auto it = table.find(ln);
    if (it == table.end()) return std::nullopt;
    return it->second;
  }

  // The single expression inside a qualifier such as <degree> or <logbase>.
  std::int32_t qualifier(Node q) {
    const std::vector<Node> e = element_children(q);
    if (e.size() != 1) fail(q, "expected exactly one expression");
    return expr(e[0], -1);
  }

  std::int32_t apply(Node n, std::int32_t hint) {
    const std::vector<Node> e = element_children(n);
    if (e.empty()) fail(n, "empty <apply>");
    const Node opn = e[0];
    const std::string_view ln = local_name(opn);
    std::vector<Node> args;
    Node degree, logbase;
    for (std::size_t i = 1; i < e.size(); ++i) {
      const std::string_view an = local_name(e[i]);
      if (an == "degree") degree = e[i];
      else if (an == "logbase") logbase = e[i];
      else if (an == "bvar" || an == "lowlimit" || an == "uplimit" || an == "condition" || an == "domainofapplication")
        fail(e[i], "MathML qualifier <" + std::string(an) + "> is not supported");
      else args.push_back(e[i]);
    }
    auto arity = [&](std::size_t lo, std::size_t hi) {
      if (args.size() < lo || args.size() > hi) {
        const std::string want = lo == hi ? std::to_string(lo)
                                 : hi == SIZE_MAX ? "at least " + std::to_string(lo)
                                                  : std::to_string(lo) + " or " + std::to_string(hi);
        fail(opn, "<" + std::string(ln) + "> takes " + want + " argument(s), found " + std::to_string(args.size()));
      }
    };
    // DAVE-ML house style <apply><piecewise>...</piecewise></apply> (§3).
    if (ln == "piecewise") {
      arity(0, 0);
      return piecewise(opn, hint);
    }
    std::optional<OpSpec> spec;
    if (ln == "csymbol") {
      const std::string raw = text_of(opn);
      const std::string_view text = trim(raw);
      const std::string_view url = trim(opn.attribute("definitionURL").value());
      const bool url_ok = url.empty() || (url.size() >= 6 && url.substr(url.size() - 6) == "#atan2");
      if (text != "atan2" || !url_ok)
        fail(opn, "unsupported csymbol '" + std::string(text) + "' (only the DAVE-ML atan2 extension is defined)");
      spec = OpSpec{Kind::Binary, Op::Atan2};
    } else {
      spec = op_spec(ln);
      if (!spec) fail(opn, "unsupported MathML operator <" + std::string(ln) + ">");
    }
    if (degree && spec->kind != Kind::Root) fail(degree, "<degree> is only valid with <root>");
    if (logbase && spec->kind != Kind::Log) fail(logbase, "<logbase> is only valid with <log>");

    const std::int32_t r = hint >= 0 ? hint : temp();
    const int mark = temp_top_;  // argument temporaries live above r
    switch (spec->kind) {
      case Kind::Nary: {
        arity(1, SIZE_MAX);
        std::vector<std::int32_t> s;
        for (Node a : args) s.push_back(expr(a, -1));
        if (s.size() == 1) emit(Op::Copy, r, s[0], s[0]);
        else emit(spec->op, r, s[0], s[1]);
        for (std::size_t i = 2; i < s.size(); ++i) emit(spec->op, r, r, s[i]);
        break;
      }
      case Kind::Unary: {
        arity(1, 1);
        const std::int32_t a = expr(args[0], -1);
        emit(spec->op, r, a, a);
        break;
      }
      case Kind::Binary: {
        arity(2, 2);
        const std::int32_t a = expr(args[0], -1);
        const std::int32_t b = expr(args[1], -1);
        emit(spec->op, r, a, b);
        break;
      }
      case Kind::Minus: {
        arity(1, 2);
        const std::int32_t a = expr(args[0], -1);
        if (args.size() == 1) {
          emit(Op::Neg, r, a, a);
        } else {
          const std::int32_t b = expr(args[1], -1);
          emit(Op::Sub, r, a, b);
        }
        break;
      }
      case Kind::Relation: {
        // MathML chains a < b < c as (a < b) and (b < c); neq is binary.
        arity(2, spec->op == Op::Neq ? 2 : SIZE_MAX);
        std::vector<std::int32_t> s;
        for (Node a : args) s.push_back(expr(a, -1));
        emit(spec->op, r, s[0], s[1]);
        if (s.size() > 2) {
          const std::int32_t t = temp();
          for (std::size_t i = 2; i < s.size(); ++i) {
            emit(spec->op, t, s[i - 1], s[i]);
            emit(Op::And, r, r, t);
          }
        }
        break;
      }
      case Kind::Logical: {
        arity(1, SIZE_MAX);
        std::vector<std::int32_t> s;
        for (Node a : args) s.push_back(expr(a, -1));
        if (s.size() == 1) emit(Op::Or, r, s[0], s[0]);  // truth value of the argument
        else emit(spec->op, r, s[0], s[1]);
        for (std::size_t i = 2; i < s.size(); ++i) emit(spec->op, r, r, s[i]);
        break;
      }
      case Kind::Not: {
        arity(1, 1);
        const std::int32_t a = expr(args[0], -1);
        emit(Op::Not, r, a, a);
        break;
      }
      case Kind::Root: {
        arity(1, 1);
        const std::int32_t a = expr(args[0], -1);
        if (!degree) {
          emit(Op::Sqrt, r, a, a);
        } else {
          const std::int32_t d = qualifier(degree);
          emit(Op::Root, r, a, d);
        }
        break;
      }
      case Kind::Log: {
        arity(1, 1);
        const std::int32_t a = expr(args[0], -1);
        if (!logbase) {
          emit(Op::Log10, r, a, a);  // MathML default base is 10
        } else {
          const std::int32_t b = qualifier(logbase);
          emit(Op::LogBase, r, a, b);
        }
        break;
      }
    }
    temp_top_ = mark;
    return r;
  }

  // minValue/maxValue: max first, then min, for every consumer (P11).
  void emit_limits(const Var& v) {
    if (v.min_value) emit(Op::Max, v.slot, v.slot, literal(*v.min_value));
    if (v.max_value) emit(Op::Min, v.slot, v.slot, literal(*v.max_value));
  }

  void emit_table(const Function& f, const Var& out) {
    Table t;
    t.dim_begin = static_cast<std::int32_t>(impl_->dims.size());
    t.n_dims = static_cast<std::int32_t>(f.inputs.size());
    t.data_offset = static_cast<std::int32_t>(impl_->table_data.size());
    std::int32_t stride = 1;  // last breakpoint varies fastest (P2)
    std::vector<TableDim> dims(f.inputs.size());
    for (std::size_t k = f.inputs.size(); k-- > 0;) {
      const FuncInput& in = f.inputs[k];
      TableDim& d = dims[k];
      d.input_slot = vars_[static_cast<std::size_t>(in.var)].slot;
      d.bp_offset = static_cast<std::int32_t>(impl_->breakpoints.size());
      d.n = static_cast<std::int32_t>(in.bp.size());
      d.stride = stride;
      stride *= d.n;
      d.interp = in.interp;
      d.min_attr = in.min.value_or(-kInf);
      d.max_attr = in.max.value_or(kInf);
      // Extrapolation only exists for linear interpolation (§2.9).
      const bool linear = in.interp == Interp::Linear;
      const bool below = linear && (in.extrap == Extrap::Min || in.extrap == Extrap::Both);
      const bool above = linear && (in.extrap == Extrap::Max || in.extrap == Extrap::Both);
      d.hold_lo = below ? -kInf : in.bp.front();
      d.hold_hi = above ? kInf : in.bp.back();
      impl_->breakpoints.insert(impl_->breakpoints.end(), in.bp.begin(), in.bp.end());
    }
    impl_->dims.insert(impl_->dims.end(), dims.begin(), dims.end());
    impl_->table_data.insert(impl_->table_data.end(), f.data.begin(), f.data.end());
    emit(Op::Table, out.slot, static_cast<std::int32_t>(impl_->tables.size()), 0);
    impl_->tables.push_back(t);
  }

  void compile(const std::vector<int>& order) {
    // Inputs are limited first so every consumer sees the limited value.
    for (const Var& v : vars_)
      if (v.source == Source::Input) emit_limits(v);
    for (int i : order) {
      const Var& v = vars_[static_cast<std::size_t>(i)];
      if (v.source == Source::Calculated) {
        context_ = "in the calculation of variable '" + v.varID + "'";
        temp_top_ = 0;
        expr(v.math_expr, v.slot);
        context_.clear();
        emit_limits(v);
      } else if (v.source == Source::FunctionOutput) {
        emit_table(functions_[static_cast<std::size_t>(v.function)], v);
        emit_limits(v);
      }
    }
  }

  void finish() {
    Model::Impl& m = *impl_;
    const std::int32_t n_vars = static_cast<std::int32_t>(vars_.size());
    const std::int32_t lit_begin = n_vars;
    m.lit_end = lit_begin + static_cast<std::int32_t>(literals_.size());
    const std::int32_t temp_begin = m.lit_end;
    auto reloc = [&](std::int32_t& s) {
      if (s >= kTempBase) s = temp_begin + (s - kTempBase);
      else if (s >= kLitBase) s = lit_begin + (s - kLitBase);
    };
    for (Instr& in : m.code) {
      switch (in.op) {
        case Op::Jump: break;
        case Op::JumpIfFalse: reloc(in.a); in.b = in.a; break;
        case Op::Table: reloc(in.dst); break;
        default: reloc(in.dst); reloc(in.a); reloc(in.b); break;
      }
    }

    m.init_ws.assign(static_cast<std::size_t>(temp_begin + max_temps_), 0.0);
    if (options_.stop_outside_tables) {  // two slots after the temporaries: which table input, its value
      m.excursion_slot = static_cast<std::int32_t>(m.init_ws.size());
      m.init_ws.resize(m.init_ws.size() + 2, 0.0);
    }
    m.vars.resize(vars_.size());
    for (const Var& v : vars_) {
      VarInfo& info = m.vars[static_cast<std::size_t>(v.slot)];
      info.varID = v.varID;
      info.name = v.name;
      info.units = v.units;
      info.file_index = v.file_index;
      info.input = v.source == Source::Input;
      info.output = v.flag_output || ((v.source == Source::Calculated || v.source == Source::FunctionOutput) &&
                                      !v.referenced);
      info.std_aiaa = v.std_aiaa;
      double x = v.initial.value_or(0.0);
      if (v.source == Source::Constant) {  // limits on a constant apply once, here
        if (v.min_value) x = std::max(x, *v.min_value);
        if (v.max_value) x = std::min(x, *v.max_value);
      }
      m.init_ws[static_cast<std::size_t>(v.slot)] = x;
    }
    std::copy(literals_.begin(), literals_.end(), m.init_ws.begin() + lit_begin);
    for (const Var& v : vars_) {  // file order
      if (m.vars[static_cast<std::size_t>(v.slot)].input) m.input_slots.push_back(v.slot);
      if (m.vars[static_cast<std::size_t>(v.slot)].output) m.output_slots.push_back(v.slot);
    }
  }

  fs::path file_;
  std::string fname_;
  const LoadOptions& options_;
  std::string buffer_;
  std::vector<std::size_t> line_starts_;
  pugi::xml_document doc_;
  std::shared_ptr<Model::Impl> impl_;

  std::vector<Var> vars_;
  std::unordered_map<std::string, int> var_index_;
  std::unordered_map<std::string, std::vector<double>> bps_;
  std::unordered_map<std::string, GridTable> gts_;
  std::vector<Function> functions_;

  std::string context_;  // appended to error messages while compiling a calculation
  std::vector<double> literals_;
  std::unordered_map<std::uint64_t, std::int32_t> literal_index_;
  int temp_top_ = 0, max_temps_ = 0;
};

}  // namespace

std::shared_ptr<const Model::Impl> load_impl(const std::filesystem::path& file, const LoadOptions& options) {
  return Loader(file, options).run();
}

}  // namespace sixdof::daveml
