#include "sweeps/variant_spec.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <map>
#include <mutex>
#include <sstream>

#include <unistd.h>

#include "core/integrators/steppers.hpp"
#include "core/math/units.hpp"
#include "core/vehicle/daveml/model.hpp"
#include "reference/catalog.hpp"
#include "reference/scenario_reader.hpp"
#include "sweeps/philox.hpp"
#include "sweeps/variant_options.hpp"

namespace sixdof::sweeps {
namespace {

using reference::ScenarioReader;

std::vector<std::string> string_list(const ScenarioReader& r, const toml::table& t, const char* key,
                                     const std::string& path, std::vector<std::string> dflt) {
  const toml::node* n = t.get(key);
  if (!n) return dflt;
  const toml::array* a = n->as_array();
  if (!a || a->empty()) r.fail(n, "'" + path + "' must be a non-empty array of strings");
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    if (!e.is_string()) r.fail(&e, "'" + path + "' must contain strings");
    out.push_back(e.as_string()->get());
  }
  return out;
}

std::vector<double> number_list(const ScenarioReader& r, const toml::table& t, const char* key,
                                const std::string& path, std::vector<double> dflt) {
  const toml::node* n = t.get(key);
  if (!n) return dflt;
  const toml::array* a = n->as_array();
  if (!a || a->empty()) r.fail(n, "'" + path + "' must be a non-empty array of numbers");
  std::vector<double> out;
  for (const toml::node& e : *a) {
    if (e.is_floating_point() && std::isfinite(e.as_floating_point()->get())) out.push_back(e.as_floating_point()->get());
    else if (e.is_integer()) out.push_back(static_cast<double>(e.as_integer()->get()));
    else r.fail(&e, "'" + path + "' must contain finite numbers");
  }
  return out;
}

// Scale of the workbook's foot: 3.28084 ft/m against the exact 1/0.3048.
constexpr double kSpreadsheetLengthScale = 3.28084 * units::kFtToM;
constexpr double kSpreadsheetOmega_rad_s = 0.004178073 * units::kDegToRad;

// A model constant a dispersion names ("aero.CD"): its role and varID.
struct ModelConstant {
  ModelRole role;
  std::string var_id;
};
std::optional<ModelConstant> model_constant_of(const std::string& p) {
  for (ModelRole role : kModelRoles) {
    const std::string prefix = std::string(model_role_prefix(role)) + ".";
    if (p.rfind(prefix, 0) == 0) return ModelConstant{role, p.substr(prefix.size())};
  }
  return std::nullopt;
}

// Nominal values of DAVE-ML constants as the file gives them, read once per
// (file, varID), the model loaded with the case's overrides of its other
// variables (some models compile only with them: the orbital sphere's inertia). The variable must be one a load can
// override (a constant or an input default): a second load with the override
// checks that, and names the file if not.
double model_constant(const std::filesystem::path& file, const std::string& var_id,
                      const std::vector<std::pair<std::string, double>>& case_overrides) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, std::string>, double> cache;
  std::lock_guard<std::mutex> lock(mutex);
  const auto key = std::make_pair(file.string(), var_id);
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  // The file's own value: the case's overrides of other variables only (the
  // cache is per file, shared by every case that uses it).
  daveml::LoadOptions options;
  for (const auto& o : case_overrides)
    if (o.first != var_id) options.overrides.push_back(o);
  const daveml::Model m = daveml::Model::load(file, options);
  const std::vector<double> ws = m.make_workspace();
  const double v = ws[static_cast<std::size_t>(m.require(var_id))];
  options.overrides.emplace_back(var_id, v);
  daveml::Model::load(file, options);
  cache.emplace(key, v);
  return v;
}

// Why a model constant cannot be dispersed in this case, or "" when it can.
std::string model_constant_refusal(const Scenario& s, const ModelConstant& c) {
  const std::string prefix(model_role_prefix(c.role));
  if (c.var_id.empty()) return "needs a varID after '" + prefix + ".'";
  if (model_file(s, c.role).empty()) return "this kind of flight has no " + prefix + " model";
  return set_by_scenario(s, c.role, c.var_id);
}

// "" when the case's flight uses the scenario number `name`; else the error.
std::string scenario_number_refusal(const Scenario& s, const std::string& name) {
  const ScenarioParameter* p = reference::find_parameter(s, name);
  if (p && p->refused.empty()) return "";
  std::ostringstream m;
  if (p) {
    m << "dispersion parameter '" << name << "' for case " << s.id << " cannot be dispersed: " << p->refused;
    return m.str();
  }
  m << "unknown dispersion parameter '" << name << "' for case " << s.id << ": not a number its "
    << kind_name(s.kind) << " flight reads; it reads:";
  for (const ScenarioParameter& q : s.parameters)
    if (q.refused.empty()) m << " " << q.name;
  m << "; and the constants of its models as";
  for (ModelRole role : kModelRoles)
    if (!model_file(s, role).empty()) m << " " << model_role_prefix(role) << ".<varID>";
  return m.str();
}

// A grid value other than the default on an axis the case's kind does not honour.
void check_axis(const Scenario& s, const GridAxis& axis, const std::string& value) {
  if (const std::string why = unhonoured(s, axis, value); !why.empty())
    throw SpecError("grid." + std::string(axis.key) + " = \"" + value + "\": " + why);
}

}  // namespace

ConstantsSet parse_constants_set(const std::string& text) {
  if (text == "si") return ConstantsSet::Si;
  if (text == "spreadsheet") return ConstantsSet::Spreadsheet;
  throw SpecError("constants set '" + text + "': expected 'si' or 'spreadsheet'");
}

std::string constants_set_name(ConstantsSet c) { return c == ConstantsSet::Si ? "si" : "spreadsheet"; }

void apply_constants_set(Scenario& s, ConstantsSet set) {
  if (set == ConstantsSet::Si) return;
  // A tool working in feet with the workbook's constants has an Earth whose
  // size, in metres, is larger by 3.28084 * 0.3048; GM scales with length^3.
  s.earth.a_m *= kSpreadsheetLengthScale;
  s.earth.mu_m3_s2 *= kSpreadsheetLengthScale * kSpreadsheetLengthScale * kSpreadsheetLengthScale;
  if (s.earth.omega_rad_s != 0.0) s.earth.omega_rad_s = kSpreadsheetOmega_rad_s;
}

void validate(const VariantSpec& spec, const reference::Catalog& catalog, const std::filesystem::path& data_dir) {
  if (spec.cases.empty()) throw SpecError("the spec names no case");
  for (const std::string& id : spec.cases) {
    const Scenario& s = catalog.find(id);
    if (!s.runnable) throw SpecError("case " + id + " is not runnable yet: " + s.not_runnable_reason);
  }
  for (const GridAxis& axis : kGridAxes) {
    if (spec.values(axis.id).empty()) throw SpecError(std::string("grid.") + axis.key + " holds no value");
    for (const std::string& v : spec.values(axis.id)) {
      try {
        axis.check(v);
      } catch (const std::invalid_argument& e) {
        throw SpecError(std::string("grid.") + axis.key + ": " + e.what());
      }
    }
  }
  const ErrorControl& ec = spec.error_control;
  for (double v : {ec.rtol, ec.atol, ec.min_step_s, ec.max_step_s})
    if (!(v > 0.0 && std::isfinite(v))) throw SpecError("error_control values must be positive and finite");
  if (!(ec.max_step_s > ec.min_step_s)) throw SpecError("error_control.max_step_s must exceed min_step_s");
  if (ec.rtol < kMinRelativeTolerance) {
    std::ostringstream m;
    m << "error_control.rtol = " << ec.rtol << " is below what doubles resolve (the limit is 100 machine epsilons, "
      << kMinRelativeTolerance << "): an adaptive step could never meet it";
    throw SpecError(m.str());
  }
  // Every variant is held in memory while the batch runs (its row, status
  // and message: kBytesPerVariant, measured, docs/batch.md); the batch may
  // use at most a quarter of the machine's memory for them.
  double variants = static_cast<double>(std::max<long>(spec.samples, 1)) * static_cast<double>(spec.cases.size());
  for (const auto& values : spec.grid) variants *= static_cast<double>(values.size());
  if (const double limit = max_variants_for_this_machine(); variants > limit) {
    std::ostringstream m;
    m.precision(3);
    m << "the spec makes " << variants << " variants; this machine holds at most " << limit
      << " (a quarter of its memory at " << kBytesPerVariant << " bytes a variant): split the batch";
    throw SpecError(m.str());
  }
  // The air above 86 km in one place: a form's suffix or the upper_atmosphere axis.
  const bool suffix_given = std::any_of(
      spec.values(GridAxisId::Atmosphere).begin(), spec.values(GridAxisId::Atmosphere).end(),
      [](const std::string& a) { return parse_atmosphere_form(a).above_86km() != Above86km::Standard; });
  const auto& upper = spec.values(GridAxisId::UpperAtmosphere);
  if (suffix_given && std::any_of(upper.begin(), upper.end(), [](const std::string& u) { return u != "standard"; }))
    throw SpecError("grid.atmosphere has an above-86km suffix and grid.upper_atmosphere a value: give the air above 86 km in one of them");
  if (spec.record_interval_s != 0.0) {
    if (!(spec.record_interval_s > 0.0 && std::isfinite(spec.record_interval_s)))
      throw SpecError("record_interval_s must be positive");
    for (const std::string& id : spec.cases)
      if (record_stride(spec, catalog.find(id)) == 0) {
        std::ostringstream m;
        m << "record_interval_s = " << spec.record_interval_s << " is not a whole multiple of case " << id
          << "'s record interval " << catalog.find(id).record_interval_s << " s";
        throw SpecError(m.str());
      }
  }
  for (std::size_t i = 0; i < spec.record.size(); ++i)
    if (std::find(spec.record.begin(), spec.record.begin() + static_cast<long>(i), spec.record[i]) !=
        spec.record.begin() + static_cast<long>(i))
      throw SpecError("record: signal " + spec.record[i] + " named twice");
  if (spec.samples < 0) throw SpecError("monte_carlo.samples must be >= 0");
  if (spec.samples > 0 && spec.dispersions.empty()) throw SpecError("monte_carlo.samples > 0 but no dispersion");
  // Every axis and every dispersion means something for every case it reaches.
  for (const std::string& id : spec.cases) {
    const Scenario& s = catalog.find(id);
    for (const GridAxis& axis : kGridAxes)
      for (const std::string& v : spec.values(axis.id)) check_axis(s, axis, v);
    for (const Dispersion& d : spec.dispersions) {
      if (const auto c = model_constant_of(d.parameter)) {
        std::string why = model_constant_refusal(s, *c);
        if (why.empty()) {
          try {
            model_constant(data_dir / "models" / model_file(s, c->role), c->var_id, s.overrides.of(c->role));
          } catch (const std::exception& e) {
            why = e.what();
          }
        }
        if (!why.empty())
          throw SpecError("dispersion parameter '" + d.parameter + "' for case " + id + " cannot be dispersed: " + why);
      } else if (const std::string why = scenario_number_refusal(s, d.parameter); !why.empty()) {
        throw SpecError(why);
      }
    }
  }
  for (const Dispersion& d : spec.dispersions) {
    for (double v : {d.sigma, d.low, d.high, d.limit_sigma})
      if (!std::isfinite(v)) throw SpecError("dispersion of " + d.parameter + ": values must be finite");
    if (d.kind != Dispersion::Kind::Uniform && !(d.sigma > 0.0))
      throw SpecError("dispersion of " + d.parameter + ": sigma must be positive");
    if (d.kind == Dispersion::Kind::Uniform && !(d.high > d.low))
      throw SpecError("dispersion of " + d.parameter + ": high must exceed low");
    if (d.kind == Dispersion::Kind::TruncatedNormal && !(d.limit_sigma > 0.0))
      throw SpecError("dispersion of " + d.parameter + ": limit_sigma must be positive");
  }
}

VariantSpec read_variant_spec(const std::filesystem::path& file, const reference::Catalog& catalog,
                              const std::filesystem::path& data_dir) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw SpecError(file.string() + ": cannot open variant spec");
  std::stringstream buf;
  buf << in.rdbuf();
  return read_variant_spec_text(file, buf.str(), catalog, data_dir);
}

VariantSpec read_variant_spec_text(const std::filesystem::path& file, std::string text,
                                   const reference::Catalog& catalog, const std::filesystem::path& data_dir) {
  VariantSpec spec;
  spec.source_text = std::move(text);
  toml::table root;
  try {
    root = toml::parse(spec.source_text, file.string());
  } catch (const toml::parse_error& e) {
    std::ostringstream m;
    m << file.string() << ":" << e.source().begin.line << ": not valid TOML: " << e.description();
    throw SpecError(m.str());
  }
  const ScenarioReader r(file, root);
  try {
    r.only_keys(root,
                {"name", "cases", "grid", "error_control", "monte_carlo", "stop_outside_tables", "record",
                 "record_interval_s"},
                "");
    if (root.get("stop_outside_tables")) spec.stop_outside_tables = r.boolean(root, "stop_outside_tables", "stop_outside_tables");
    spec.record = string_list(r, root, "record", "record", {});
    if (root.get("record_interval_s")) spec.record_interval_s = r.number(root, "record_interval_s", "record_interval_s");
    spec.name = root.get("name") ? r.string(root, "name", "name") : file.stem().string();
    const toml::node* cases = root.get("cases");
    if (!cases) r.fail(&root, "missing key 'cases' (a list of case ids, or \"all\")");
    if (cases->is_string() && cases->as_string()->get() == "all") {
      for (const Scenario* s : catalog.runnable()) spec.cases.push_back(s->id);
    } else {
      spec.cases = string_list(r, root, "cases", "cases", {});
    }
    if (const toml::node* g = root.get("grid")) {
      if (!g->is_table()) r.fail(g, "[grid] must be a table");
      const toml::table& grid = *g->as_table();
      std::vector<const char*> keys;
      for (const GridAxis& axis : kGridAxes) keys.push_back(axis.key);
      r.only_keys(grid, keys, "grid");
      for (const GridAxis& axis : kGridAxes) {
        const std::string path = std::string("grid.") + axis.key;
        std::vector<std::string>& values = spec.values(axis.id);
        if (!grid.get(axis.key)) continue;
        if (axis.column == GridColumn::Text) {
          values = string_list(r, grid, axis.key, path, {});
        } else {
          values.clear();
          for (double v : number_list(r, grid, axis.key, path, {})) values.push_back(grid_number_text(v));
        }
        for (const std::string& v : values) {
          try {
            axis.check(v);
          } catch (const std::invalid_argument& e) {
            r.fail(grid.get(axis.key), path + ": " + e.what());
          }
        }
      }
    }
    if (root.get("error_control")) {
      const toml::table& ec = r.table(root, "error_control", "error_control");
      r.only_keys(ec, {"rtol", "atol", "min_step_s", "max_step_s"}, "error_control");
      if (ec.get("rtol")) spec.error_control.rtol = r.number(ec, "rtol", "error_control.rtol");
      if (ec.get("atol")) spec.error_control.atol = r.number(ec, "atol", "error_control.atol");
      if (ec.get("min_step_s")) spec.error_control.min_step_s = r.number(ec, "min_step_s", "error_control.min_step_s");
      if (ec.get("max_step_s")) spec.error_control.max_step_s = r.number(ec, "max_step_s", "error_control.max_step_s");
    }
    if (const toml::node* m = root.get("monte_carlo")) {
      const toml::table& mc = r.table(root, "monte_carlo", "monte_carlo");
      r.only_keys(mc, {"samples", "seed", "dispersion"}, "monte_carlo");
      // Whole numbers, range-checked before the conversion (a double out of
      // the target's range does not convert). 1e9 samples is beyond any
      // store that fits a disk; the seed is a 64-bit counter key, 2^53 keeps
      // it exact in a TOML float too.
      const double samples = r.number(mc, "samples", "monte_carlo.samples");
      if (!(samples >= 0.0 && samples <= 1e9 && samples == std::floor(samples)))
        r.fail(mc.get("samples"), "monte_carlo.samples must be a whole number in 0..1000000000");
      spec.samples = static_cast<long>(samples);
      const double seed = r.number(mc, "seed", "monte_carlo.seed");
      if (!(seed >= 0.0 && seed <= 9007199254740992.0 && seed == std::floor(seed)))
        r.fail(mc.get("seed"), "monte_carlo.seed must be a whole number in 0..2^53");
      spec.seed = static_cast<std::uint64_t>(seed);
      const toml::node* dn = mc.get("dispersion");
      if (!dn || !dn->is_array_of_tables()) r.fail(m, "[[monte_carlo.dispersion]] entries are required");
      for (const toml::node& dnode : *dn->as_array()) {
        const toml::table& d = *dnode.as_table();
        Dispersion disp;
        disp.parameter = r.string(d, "parameter", "monte_carlo.dispersion.parameter");
        const std::string kind = r.string(d, "distribution", "monte_carlo.dispersion.distribution");
        if (kind == "normal") {
          r.only_keys(d, {"parameter", "distribution", "sigma"}, "monte_carlo.dispersion");
          disp.kind = Dispersion::Kind::Normal;
          disp.sigma = r.number(d, "sigma", "monte_carlo.dispersion.sigma");
        } else if (kind == "uniform") {
          r.only_keys(d, {"parameter", "distribution", "low", "high"}, "monte_carlo.dispersion");
          disp.kind = Dispersion::Kind::Uniform;
          disp.low = r.number(d, "low", "monte_carlo.dispersion.low");
          disp.high = r.number(d, "high", "monte_carlo.dispersion.high");
        } else if (kind == "truncated-normal") {
          r.only_keys(d, {"parameter", "distribution", "sigma", "limit_sigma"}, "monte_carlo.dispersion");
          disp.kind = Dispersion::Kind::TruncatedNormal;
          disp.sigma = r.number(d, "sigma", "monte_carlo.dispersion.sigma");
          disp.limit_sigma = r.number(d, "limit_sigma", "monte_carlo.dispersion.limit_sigma");
        } else {
          r.fail(d.get("distribution"), "distribution '" + kind + "': expected normal, uniform or truncated-normal");
        }
        spec.dispersions.push_back(disp);
      }
    }
    validate(spec, catalog, data_dir);
  } catch (const reference::ScenarioError& e) {
    const std::string what = e.what();
    if (what.rfind(file.string(), 0) == 0) throw SpecError(what);
    throw SpecError(file.string() + ": " + what);
  } catch (const SpecError& e) {
    const std::string what = e.what();
    if (what.rfind(file.string(), 0) == 0) throw;
    throw SpecError(file.string() + ": " + what);
  } catch (const std::invalid_argument& e) {
    throw SpecError(file.string() + ": " + e.what());
  }
  return spec;
}

std::size_t record_stride(const VariantSpec& spec, const Scenario& s) {
  if (spec.record_interval_s == 0.0) return 1;
  const double ratio = spec.record_interval_s / s.record_interval_s;
  const double whole = std::round(ratio);
  // Within rounding of the two decimal intervals (e.g. 0.3 / 0.1).
  return whole >= 1.0 && std::abs(ratio - whole) <= 1e-9 * whole ? static_cast<std::size_t>(whole) : 0;
}

double max_variants_for_this_machine() {
  const double bytes = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  return std::floor(0.25 * bytes / kBytesPerVariant);
}

std::array<std::vector<std::string>, kGridAxisCount> VariantSpec::default_grid() {
  std::array<std::vector<std::string>, kGridAxisCount> g;
  for (const GridAxis& axis : kGridAxes) g[static_cast<std::size_t>(axis.id)] = {axis.default_value};
  return g;
}

std::vector<Variant> expand(const VariantSpec& spec) {
  std::vector<Variant> out;
  const long samples = spec.samples > 0 ? spec.samples : 0;
  for (const auto& values : spec.grid)
    if (values.empty()) return out;
  for (const std::string& c : spec.cases) {
    // An odometer over the axes: the last axis turns fastest.
    std::array<std::size_t, kGridAxisCount> at{};
    for (bool more = true; more;) {
      GridPoint point;
      for (std::size_t k = 0; k < kGridAxisCount; ++k) point[k] = spec.grid[k][at[k]];
      for (long smp = samples > 0 ? 0 : -1; smp < std::max(samples, 0L); ++smp) {
        Variant v;
        v.index = out.size();
        v.case_id = c;
        v.grid = point;
        v.sample = smp;
        v.deltas.assign(spec.dispersions.size(), 0.0);
        if (smp >= 0)
          for (std::size_t j = 0; j < spec.dispersions.size(); ++j) v.deltas[j] = draw_delta(spec, j, smp);
        out.push_back(std::move(v));
      }
      more = false;
      for (std::size_t k = kGridAxisCount; k-- > 0;) {
        if (++at[k] < spec.grid[k].size()) {
          more = true;
          break;
        }
        at[k] = 0;
      }
    }
  }
  return out;
}

double draw_delta(const VariantSpec& spec, std::size_t j, long sample) {
  const Dispersion& d = spec.dispersions[j];
  const auto smp = static_cast<std::uint64_t>(sample);
  const auto stream = static_cast<std::uint32_t>(j);
  switch (d.kind) {
    case Dispersion::Kind::Normal: return d.sigma * standard_normal(spec.seed, smp, stream, 0);
    case Dispersion::Kind::Uniform: return d.low + (d.high - d.low) * uniform_pair(spec.seed, smp, stream, 0)[0];
    case Dispersion::Kind::TruncatedNormal:
      // Rejection: successive draws (counter word 3) until |z| <= limit; the
      // expected number of draws is 1/P(|z| <= limit), 1.003 at 3 sigma.
      for (std::uint32_t draw = 0; draw < 1000000u; ++draw) {
        const double z = standard_normal(spec.seed, smp, stream, draw);
        if (std::abs(z) <= d.limit_sigma) return d.sigma * z;
      }
      throw SpecError("truncated normal of " + d.parameter + ": no draw inside the limit");
  }
  return 0.0;
}

std::pair<Scenario, RunSettings> materialize(const VariantSpec& spec, const Variant& v, const Scenario& nominal,
                                             const std::filesystem::path& data_dir) {
  // Scenario numbers first: the case file is read again by its kind's reader
  // with the sample's values, so every number means what the file says it
  // means (units, derived quantities such as the F-16's trim point).
  std::vector<reference::ParameterEdit> edits;
  for (std::size_t j = 0; j < spec.dispersions.size(); ++j)
    if (v.deltas[j] != 0.0 && !model_constant_of(spec.dispersions[j].parameter))
      edits.push_back({spec.dispersions[j].parameter, v.deltas[j]});
  Scenario s = edits.empty() ? nominal : reference::load_scenario_with(nominal, edits);
  RunSettings rs;
  rs.error_control = spec.error_control;
  rs.stop_outside_tables = spec.stop_outside_tables;
  apply_grid_point(v.grid, s, rs);
  // Model constants: overrides of the model's value (or of the case file's own override).
  for (std::size_t j = 0; j < spec.dispersions.size(); ++j) {
    const auto c = model_constant_of(spec.dispersions[j].parameter);
    const double delta = v.deltas[j];
    if (!c || delta == 0.0) continue;
    auto& overrides = s.overrides.of(c->role);
    const auto it = std::find_if(overrides.begin(), overrides.end(), [&](const auto& o) { return o.first == c->var_id; });
    if (it != overrides.end())
      it->second += delta;
    else
      overrides.emplace_back(c->var_id,
                             model_constant(data_dir / "models" / model_file(s, c->role), c->var_id, overrides) + delta);
  }
  return {std::move(s), rs};
}

double nominal_value(const std::string& parameter, const Scenario& nominal, const std::filesystem::path& data_dir) {
  if (const auto c = model_constant_of(parameter)) {
    const auto& overrides = nominal.overrides.of(c->role);
    const auto it = std::find_if(overrides.begin(), overrides.end(), [&](const auto& o) { return o.first == c->var_id; });
    if (it != overrides.end()) return it->second;
    try {
      return model_constant(data_dir / "models" / model_file(nominal, c->role), c->var_id, overrides);
    } catch (const std::exception&) {
      return std::nan("");
    }
  }
  // An inserted number (a wind the case lacks) starts from its reader's default.
  const ScenarioParameter* p = reference::find_parameter(nominal, parameter);
  return p ? p->nominal : std::nan("");
}

Variant select_variant(const VariantSpec& spec, const std::string& spec_label, const std::string& case_id,
                       std::optional<long> sample, std::optional<std::size_t> variant) {
  const std::vector<Variant> variants = expand(spec);
  const Variant* chosen = nullptr;
  for (const Variant& v : variants) {
    if (variant ? v.index == *variant : (v.case_id == case_id && v.sample == sample.value_or(-1))) {
      chosen = &v;
      break;
    }
  }
  if (!chosen)
    throw std::invalid_argument(spec_label + ": no variant " +
                                (variant ? std::to_string(*variant)
                                         : "of case " + case_id + " with sample " + std::to_string(sample.value_or(-1))) +
                                " (" + std::to_string(variants.size()) + " variants, samples 0.." +
                                std::to_string(spec.samples > 0 ? spec.samples - 1 : 0) + ")");
  if (chosen->case_id != case_id)
    throw std::invalid_argument(spec_label + ": variant " + std::to_string(chosen->index) + " is of case " +
                                chosen->case_id + ", not " + case_id);
  return *chosen;
}

std::vector<std::string> beyond_initial_state(const VariantSpec& spec, const Variant& v) {
  std::vector<std::string> out;
  for (std::size_t j = 0; j < spec.dispersions.size(); ++j)
    if (v.deltas[j] != 0.0 && spec.dispersions[j].parameter.rfind("initial.", 0) != 0)
      out.push_back(spec.dispersions[j].parameter);
  return out;
}

}  // namespace sixdof::sweeps
