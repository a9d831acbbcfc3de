#include "sweeps/explain.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <tuple>
#include <stdexcept>

#include "core/scenario/run.hpp"
#include "io/csv.hpp"
#include "reference/comparison.hpp"
#include "sweeps/variant_options.hpp"
#include "sweeps/variant_spec.hpp"

namespace sixdof::sweeps {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string ms(double s) {
  std::ostringstream o;
  o << s * 1000.0 << " ms";
  return o.str();
}

std::string seconds(double s) {
  std::ostringstream o;
  o << s << " s";
  return o.str();
}

// "table:0,1000,1500,...": a table whose first breakpoint above sea level is
// at 1000 m, then every 500 m to 86 km (the paper's description of SIM 2's
// density table in case 9).
std::string first_1000m_then_500m_form() {
  std::ostringstream o;
  o << "table:0,1000";
  for (int h = 1500; h <= static_cast<int>(us1976::kLowerTopAltitude_m); h += 500) o << "," << h;
  return o.str();
}

Choice atmosphere_choice(const std::string& form, const std::string& words) {
  const Atmosphere a = parse_atmosphere_form(form);
  const std::string key = form.rfind("table:", 0) == 0 ? "--atmosphere table:0,1000,1500,...,86000" : "--atmosphere " + form;
  return {"atmosphere", key, words, [a](Scenario&, RunSettings& s) {
            s.atmosphere = a;
            return true;
          }};
}

// A value of a grid axis as a candidate, applied through the axis table
// (grid_axes.hpp), offered only where the case's kind honours it; its key is
// the option that reproduces it.
void add_axis_choice(std::vector<Choice>& c, const Scenario& scenario, const char* factor, GridAxisId id,
                     const std::string& value, const std::string& words) {
  const GridAxis& axis = grid_axis(id);
  if (!unhonoured(scenario, axis, value).empty()) return;
  const std::string key = axis.run_option ? std::string(axis.run_option) + " " + value
                                          : std::string("sweep ") + axis.batch_option + " " + value;
  c.push_back({factor, key, words, [&axis, value](Scenario& sc, RunSettings& s) {
                 axis.apply(value, sc, s);
                 return true;
               }});
}

}  // namespace

std::vector<Choice> candidate_choices(const Scenario& scenario, const RunSettings& baseline) {
  if (baseline.step_from_scenario) throw std::invalid_argument("candidate_choices: the baseline step must be resolved");
  std::vector<Choice> c;
  // Only choices of the axes the case's kind honours (flight_kind.hpp): a
  // candidate that changes nothing would "explain" nothing at some cost.
  const auto has = [&](RunAxis axis) { return honours(scenario.kind, axis); };
  if (has(RunAxis::Atmosphere)) {
    c.push_back(atmosphere_choice("table-1000m", "atmosphere table, 1000 m breakpoints"));
    c.push_back(atmosphere_choice("table-500m", "atmosphere table, 500 m breakpoints"));
    c.push_back(atmosphere_choice("table-2000m", "atmosphere table, 2000 m breakpoints"));
    c.push_back(atmosphere_choice(first_1000m_then_500m_form(), "atmosphere table, 1000 m then 500 m breakpoints"));
    c.push_back(atmosphere_choice("table-1000m-500m", "atmosphere table, 1000 m breakpoints to 11 km then 500 m"));
    // Its own factor, applied on top of any table: the rounded English
    // sea-level constants (SIM 05's atmosphere in the F-16 cases).
    if (baseline.atmosphere.sea_level() == SeaLevelSet::Standard)
      c.push_back({"atmosphere constants", "--atmosphere <form>+english-sea-level",
                   "English sea-level constants (2116.22 lbf/ft2, 0.0023769 slug/ft3, 32.17405 ft/s2)",
                   [](Scenario&, RunSettings& s) {
                     s.atmosphere = s.atmosphere.with_sea_level(SeaLevelSet::EnglishHandbook);
                     return true;
                   }});
  }
  // Case 17 (docs/case17.md): what sits above 86 km, on top of any atmosphere
  // choice (applied after it), and the J-dot omega term of Euler's equation.
  // (Copies for the captures: clang 14 cannot capture structured bindings.)
  add_axis_choice(c, scenario, "upper atmosphere", GridAxisId::UpperAtmosphere, "vacuum",
                  "no atmosphere above 86 km (vacuum)");
  add_axis_choice(c, scenario, "upper atmosphere", GridAxisId::UpperAtmosphere, "isothermal",
                  "isothermal atmosphere above 86 km");
  add_axis_choice(c, scenario, "inertia rate", GridAxisId::InertiaRateTerm, "half",
                  "inertia-rate term -1/2 J-dot omega in Euler's equation");
  add_axis_choice(c, scenario, "inertia rate", GridAxisId::InertiaRateTerm, "full",
                  "inertia-rate term -J-dot omega in Euler's equation");
  if (baseline.gravity_direction == GravityDirection::FullVector && scenario.gravitation == GravitationModel::J2)
    add_axis_choice(c, scenario, "gravity", GridAxisId::GravityDirection, "geocentric", "gravity along geocentric radius");
  // The scenario's J2 Earth gravitation: the atmospheric kinds' (the orbital ones have their own field).
  if (has(RunAxis::GravityDirection) && scenario.gravitation == GravitationModel::J2)
    c.push_back({"gravitation", "[environment] gravitation = \"inverse-square\"", "gravitation without J2 (inverse square)",
                 [](Scenario& sc, RunSettings&) {
                   sc.gravitation = GravitationModel::InverseSquare;
                   return true;
                 }});
  add_axis_choice(c, scenario, "constants", GridAxisId::Constants, "spreadsheet",
                  "workbook constants (3.28084 ft/m, Earth rate 0.004178073 deg/s)");
  // Recording lag, stated in seconds: 1 and 2 steps of the case's step, and
  // 2 frames of a 10 ms tool (0.02 s). Applied after the integrator choice,
  // so it is a whole number of the run's own steps or not combinable.
  if (!is_adaptive(baseline.integrator)) {
    std::vector<double> lags_s{baseline.step_s, 2.0 * baseline.step_s};
    if (std::abs(baseline.step_s - 0.005) < 1e-12) lags_s.push_back(0.02);
    for (double lag_s : lags_s) {
      std::ostringstream words;
      words << "recording lag " << seconds(lag_s) << " (" << std::lround(lag_s / baseline.step_s) << " step"
            << (std::lround(lag_s / baseline.step_s) > 1 ? "s" : "") << " of " << ms(baseline.step_s) << ")";
      c.push_back({"lag", "sweep --lags " + std::to_string(std::lround(lag_s / baseline.step_s)), words.str(),
                   [lag_s](Scenario&, RunSettings& s) {
                     const double steps = lag_s / s.step_s;
                     if (is_adaptive(s.integrator) || std::abs(steps - std::round(steps)) > 1e-9) return false;
                     s.recording_lag_steps = static_cast<int>(std::lround(steps));
                     return true;
                   }});
    }
  }
  // Integrators at the case's step, and RK4 at coarser steps that still divide the record interval.
  struct Scheme {
    IntegratorKind kind;
    double step_s;
    const char* words;
  };
  const double h = baseline.step_s;
  const std::vector<Scheme> schemes{{IntegratorKind::Euler, h, "Euler (first-order) integration"},
                                    {IntegratorKind::Euler, 2 * h, "Euler (first-order) integration"},
                                    {IntegratorKind::Rk2Heun, h, "RK2 (Heun) integration"},
                                    {IntegratorKind::Rk3, h, "RK3 integration"},
                                    {IntegratorKind::AdamsBashforthMoulton4, h, "Adams-Bashforth-Moulton 4 (multistep) integration"},
                                    {IntegratorKind::Rk4, 2 * h, "RK4 integration"},
                                    {IntegratorKind::Rk4, 4 * h, "RK4 integration"},
                                    {IntegratorKind::Rk4, 10 * h, "RK4 integration"}};
  for (const Scheme& sc : schemes) {
    if (sc.kind == baseline.integrator && sc.step_s == h) continue;
    const double per_record = scenario.record_interval_s / sc.step_s;
    if (std::abs(per_record - std::round(per_record)) > 1e-9 * per_record || per_record < 1.0) continue;
    std::ostringstream words, key;
    words << sc.words << ", step " << ms(sc.step_s);
    key << "--integrator " << integrator_name(sc.kind) << " --step " << sc.step_s;
    c.push_back({"integrator", key.str(), words.str(), [sc](Scenario&, RunSettings& s) {
                   s.integrator = sc.kind;
                   s.step_s = sc.step_s;
                   return true;
                 }});
  }
  if (has(RunAxis::ControlLaw) && !is_adaptive(baseline.integrator)) {
    // Control-law timing (docs/results.md, F-16 cases): sampled once per
    // integration step (the default), evaluated continuously, or sampled
    // every 2 steps (a control frame of twice the step).
    if (!baseline.control_law_continuous)
      add_axis_choice(c, scenario, "control law", GridAxisId::ControlLaw, "continuous",
                      "control law evaluated continuously (in every stage)");
    const double frame_s = 2.0 * baseline.step_s;
    std::ostringstream words, key;
    words << "control law sampled every " << ms(frame_s);
    key << "--control-law " << frame_s;
    c.push_back({"control law", key.str(), words.str(), [frame_s](Scenario&, RunSettings& s) {
                   // Applied after the integrator choice: a whole number of its steps, a single-step scheme.
                   const double steps = frame_s / s.step_s;
                   const bool single_step = integrator_info(s.integrator).holds_sampled_inputs;
                   if (!single_step || steps < 1.0 - 1e-9 || std::abs(steps - std::round(steps)) > 1e-9) return false;
                   s.control_law_continuous = false;
                   s.control_frame_s = frame_s;
                   return true;
                 }});
  }
  // (The default definition departs on no axis, so the kind is asked first.)
  if (has(RunAxis::TrimDefinition))
    for (TrimDefinition d : kTrimDefinitions) {
      if (d == baseline.trim_definition) continue;
      const std::string words = d == TrimDefinition::ZeroInertialRate ? "trim with zero inertial body rate"
                                : d == TrimDefinition::FollowEarthCurvaturePitch
                                    ? "trim with pitch rate following the Earth's curvature"
                                    : "trim holding the local-level attitude";
      add_axis_choice(c, scenario, "trim", GridAxisId::TrimDefinition, std::string(trim_definition_name(d)), words);
    }
  return c;
}

Attribution attribute(std::span<const double> d, std::span<const double> delta) {
  if (d.size() != delta.size()) throw std::invalid_argument("attribute: deviation and change differ in length");
  Attribution a;
  if (d.empty()) return {kNaN, kNaN, kNaN};
  double sd = 0.0, sr = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) {
    sd += d[i] * d[i];
    sr += (d[i] - delta[i]) * (d[i] - delta[i]);
  }
  a.rms_deviation = std::sqrt(sd / static_cast<double>(d.size()));
  a.residual = std::sqrt(sr / static_cast<double>(d.size()));
  a.fraction_explained = a.rms_deviation > 0.0 ? 1.0 - a.residual / a.rms_deviation : kNaN;
  return a;
}

double print_quantum_rms(std::span<const double> values) {
  // Significant digits of the shortest round-trip form, trailing zeros dropped.
  auto digits = [](double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
    int n = 0, pending_zeros = 0;
    bool started = false;
    for (const char* p = buf; p < r.ptr && *p != 'e'; ++p) {
      if (*p < '0' || *p > '9') continue;
      if (*p == '0') {
        if (started) ++pending_zeros;
        continue;
      }
      started = true;
      n += pending_zeros + 1;
      pending_zeros = 0;
    }
    return n;
  };
  int precision = 0;
  for (double v : values)
    if (v != 0.0 && std::isfinite(v)) precision = std::max(precision, digits(v));
  if (precision == 0 || values.empty()) return 0.0;
  double s = 0.0;
  for (double v : values) {
    if (v == 0.0 || !std::isfinite(v)) continue;
    const double q = std::pow(10.0, std::floor(std::log10(std::abs(v))) - precision + 1);
    s += q * q;
  }
  return std::sqrt(s / static_cast<double>(values.size()));
}

namespace {

using Combination = std::vector<std::size_t>;  // sorted candidate indices

// One SIM signal aligned with the baseline: sample g compares SIM sample
// sim_row[g] with baseline record base_row[g].
struct Aligned {
  std::string signal, unit;
  long base_col = -1;
  double period = 0.0;
  std::vector<double> time_s, d;
  std::vector<std::size_t> base_row;
  double noise_floor = 0.0;
};

// Pairs SIM and baseline samples at the same instants: the coarser record
// sets the times, the finer is matched by nearest time within half its own
// interval (no interpolation, as in docs/comparison.md §2).
std::vector<Aligned> align(const TimeHistory& base, const TimeHistory& sim) {
  const double dt_base = reference::record_interval(base.time_s);
  const double dt_sim = reference::record_interval(sim.time_s);
  std::vector<std::size_t> brow, srow;
  if (dt_sim >= dt_base * (1.0 - 1e-3)) {
    const std::vector<long> idx = reference::nearest_indices(sim.time_s, base.time_s, 0.5 * dt_base);
    for (std::size_t i = 0; i < idx.size(); ++i)
      if (idx[i] >= 0) {
        srow.push_back(i);
        brow.push_back(static_cast<std::size_t>(idx[i]));
      }
  } else {
    const std::vector<long> idx = reference::nearest_indices(base.time_s, sim.time_s, 0.5 * dt_sim);
    for (std::size_t i = 0; i < idx.size(); ++i)
      if (idx[i] >= 0) {
        brow.push_back(i);
        srow.push_back(static_cast<std::size_t>(idx[i]));
      }
  }
  std::vector<Aligned> out;
  for (std::size_t k = 0; k < sim.names.size(); ++k) {
    const long bc = base.find(sim.names[k]);
    if (bc < 0 || srow.empty()) continue;
    Aligned a;
    a.signal = sim.names[k];
    a.unit = k < sim.units.size() ? sim.units[k] : "";
    a.base_col = bc;
    a.period = reference::wrap_period(a.unit);
    const std::vector<double>& x_sim = sim.columns[k];
    const std::vector<double>& x_base = base.columns[static_cast<std::size_t>(bc)];
    std::vector<double> sim_values;
    double max_abs = 0.0;
    for (std::size_t g = 0; g < srow.size(); ++g) {
      const double xs = x_sim[srow[g]], xb = x_base[brow[g]];
      if (!std::isfinite(xs) || !std::isfinite(xb)) continue;
      a.time_s.push_back(base.time_s[brow[g]]);
      a.d.push_back(reference::difference(xs, xb, a.period));
      a.base_row.push_back(brow[g]);
      sim_values.push_back(xs);
      max_abs = std::max(max_abs, std::abs(xs));
    }
    if (a.d.empty()) continue;
    // The comparison's numerical floor (docs/comparison.md §4.5) or the
    // file's print resolution, whichever is larger.
    a.noise_floor = std::max(1e-9 * max_abs + 1e-12, print_quantum_rms(sim_values));
    out.push_back(std::move(a));
  }
  return out;
}

struct Runner {
  const Scenario& scenario;
  const RunSettings& baseline;
  const std::vector<Choice>& choices;
  const std::filesystem::path& data_dir;
  std::map<Combination, RunResult> done;
  std::size_t runs = 0;

  // Runs every combination not yet run, in parallel. Invalid combinations
  // (a choice refuses) get ok = false.
  void run(const std::set<Combination>& wanted) {
    std::vector<Combination> todo;
    for (const Combination& c : wanted)
      if (!done.count(c)) todo.push_back(c);
    std::vector<RunResult> results(todo.size());
    tbb::parallel_for(std::size_t{0}, todo.size(), [&](std::size_t i) {
      Scenario s = scenario;
      RunSettings rs = baseline;
      // Integrator before lag: the lag is a number of the run's own steps.
      Combination order = todo[i];
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return (choices[a].factor == "integrator") > (choices[b].factor == "integrator");
      });
      for (std::size_t k : order)
        if (!choices[k].apply(s, rs)) {
          results[i].ok = false;
          results[i].status = "not combinable";
          return;
        }
      try {
        results[i] = run_scenario(s, rs, data_dir);
      } catch (const std::exception& e) {
        results[i].ok = false;
        results[i].status = e.what();
      }
    });
    for (std::size_t i = 0; i < todo.size(); ++i) done.emplace(todo[i], std::move(results[i]));
    runs += todo.size();
  }
};

// delta_c on the aligned samples; empty if the run failed or is too short.
bool change(const Aligned& a, const TimeHistory& base, const RunResult& r, std::vector<double>& delta) {
  if (!r.ok || r.history.rows() != base.rows()) return false;
  const long col = r.history.find(a.signal);
  if (col < 0) return false;
  const std::vector<double>& xc = r.history.columns[static_cast<std::size_t>(col)];
  const std::vector<double>& xb = base.columns[static_cast<std::size_t>(a.base_col)];
  delta.resize(a.d.size());
  for (std::size_t g = 0; g < a.d.size(); ++g) {
    delta[g] = reference::difference(xc[a.base_row[g]], xb[a.base_row[g]], a.period);
    if (!std::isfinite(delta[g])) return false;
  }
  return true;
}

std::string words_of(const Combination& c, const std::vector<Choice>& choices) {
  std::string w;
  for (std::size_t k : c) w += (w.empty() ? "" : " + ") + choices[k].words;
  return w;
}

std::string percent(double f) {
  std::ostringstream o;
  o << std::lround(100.0 * std::max(0.0, f)) << " %";
  return o.str();
}

}  // namespace

CaseExplanation skipped_case(const std::string& case_id, const std::string& note) {
  CaseExplanation c;
  c.case_id = case_id;
  c.explained = false;
  c.note = note;
  return c;
}

CaseExplanation explain_case(const Scenario& scenario, const std::vector<std::pair<std::string, TimeHistory>>& sims,
                             const std::filesystem::path& data_dir, const ExplainOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  CaseExplanation out;
  out.case_id = scenario.id;
  if (sims.empty()) {
    out.note = "no reference data";
    return out;
  }
  RunSettings baseline;
  baseline.step_s = scenario.default_step_s;
  baseline.step_from_scenario = false;
  out.baseline = describe(baseline);
  const std::vector<Choice> choices = candidate_choices(scenario, baseline);
  for (const Choice& c : choices) out.choice_words.push_back(c.words);

  Runner runner{scenario, baseline, choices, data_dir, {}, 0};
  runner.run({Combination{}});
  const RunResult& base = runner.done.at(Combination{});
  if (!base.ok) {
    out.note = "baseline run failed: " + base.status;
    return out;
  }
  {
    std::set<Combination> singles;
    for (std::size_t k = 0; k < choices.size(); ++k) singles.insert({k});
    runner.run(singles);
  }

  // Per (SIM, signal): the aligned deviation and the combination chosen for it.
  struct Work {
    Aligned a;
    Attribution best;  // of `combo`; of no change (fraction 0) while combo is empty
    Combination combo;
    bool significant = false;
  };
  struct SimWork {
    std::string sim;
    std::vector<Work> ws;
    Combination chain;  // the SIM-level combination (greedy over the aggregate score)
    double score = 1.0; // its aggregate normalised residual
    bool open = true;
  };
  std::vector<SimWork> work;
  std::vector<double> delta;
  auto attribution_of = [&](const Work& w, const Combination& c, Attribution& at) {
    const auto it = runner.done.find(c);
    if (it == runner.done.end() || !change(w.a, base.history, it->second, delta)) return false;
    at = attribute(w.a.d, delta);
    return true;
  };
  // Aggregate over the SIM's significant signals: sqrt(mean (residual_k / RMS(d_k))^2).
  auto score = [&](const SimWork& sw, const Combination& c, double& a) {
    double sum = 0.0;
    std::size_t n = 0;
    Attribution at;
    for (const Work& w : sw.ws) {
      if (!w.significant) continue;
      if (!attribution_of(w, c, at)) return false;
      const double r = at.residual / at.rms_deviation;
      sum += r * r;
      ++n;
    }
    if (n == 0) return false;
    a = std::sqrt(sum / static_cast<double>(n));
    return true;
  };
  auto extensions = [&](const Combination& c, const char* only_factor) {
    std::vector<Combination> ext;
    for (std::size_t k = 0; k < choices.size(); ++k) {
      if (only_factor && choices[k].factor != only_factor) continue;
      bool clash = false;
      for (std::size_t j : c) clash |= choices[j].factor == choices[k].factor;
      if (clash) continue;
      Combination e = c;
      e.push_back(k);
      std::sort(e.begin(), e.end());
      ext.push_back(std::move(e));
    }
    return ext;
  };
  for (const auto& [sim, history] : sims) {
    SimWork sw;
    sw.sim = sim;
    for (Aligned& a : align(base.history, history)) {
      Work w{std::move(a), {}, {}, false};
      w.best = attribute(w.a.d, std::vector<double>(w.a.d.size(), 0.0));
      w.significant = w.best.rms_deviation > w.a.noise_floor;
      sw.ws.push_back(std::move(w));
    }
    sw.open = std::any_of(sw.ws.begin(), sw.ws.end(), [](const Work& w) { return w.significant; });
    work.push_back(std::move(sw));
  }

  // SIM level, greedy: add the choice (of a factor not yet in the chain) that
  // lowers the aggregate score most, while that is material (ExplainOptions).
  for (std::size_t size = 1; size <= options.max_choices; ++size) {
    std::set<Combination> wanted;
    for (const SimWork& sw : work)
      if (sw.open)
        for (Combination& e : extensions(sw.chain, nullptr)) wanted.insert(std::move(e));
    if (wanted.empty()) break;
    runner.run(wanted);
    for (SimWork& sw : work) {
      if (!sw.open) continue;
      double best = sw.score;
      Combination best_c;
      for (const Combination& e : extensions(sw.chain, nullptr)) {
        double a = 0.0;
        if (score(sw, e, a) && a < best) {
          best = a;
          best_c = e;
        }
      }
      // Material: the choice removes at least the equivalent of one whole
      // signal's deviation, 1/n of the mean normalised square (n significant signals).
      const double n = static_cast<double>(std::count_if(sw.ws.begin(), sw.ws.end(), [](const Work& w) { return w.significant; }));
      if (!best_c.empty() && sw.score * sw.score - best * best >= options.min_signals_gain / n) {
        sw.chain = best_c;
        sw.score = best;
      } else {
        sw.open = false;
      }
    }
  }

  // Per signal: the SIM's chain, or the chain plus a recording lag when that
  // removes materially more (tools record some signals at another point of
  // their frame than others: case 9 SIM 2's forces).
  {
    std::set<Combination> wanted;
    for (const SimWork& sw : work)
      for (Combination& e : extensions(sw.chain, "lag")) wanted.insert(std::move(e));
    runner.run(wanted);
  }
  for (SimWork& sw : work)
    for (Work& w : sw.ws) {
      if (!w.significant) continue;
      Attribution at;
      if (!sw.chain.empty() && attribution_of(w, sw.chain, at)) {
        w.best = at;
        w.combo = sw.chain;
      }
      Attribution lagged = w.best;
      Combination lagged_c;
      for (const Combination& e : extensions(sw.chain, "lag"))
        if (attribution_of(w, e, at) && at.residual < lagged.residual) {
          lagged = at;
          lagged_c = e;
        }
      const double gain = w.best.residual - lagged.residual;
      if (!lagged_c.empty() && gain >= options.lag_gain * w.best.rms_deviation && gain > w.a.noise_floor) {
        w.best = lagged;
        w.combo = lagged_c;
      }
    }

  // The best single choice of a signal, named when nothing is.
  auto best_single = [&](const Work& w, Attribution& best) {
    Combination out;
    Attribution at;
    for (std::size_t k = 0; k < choices.size(); ++k)
      if (attribution_of(w, {k}, at) && (out.empty() || at.residual < best.residual)) {
        best = at;
        out = {k};
      }
    return out;
  };

  for (SimWork& sw : work) {
    SimExplanation se;
    se.sim = sw.sim;
    std::map<std::string, std::size_t> counts;
    std::size_t insignificant = 0, unexplained = 0;
    double sum_r2 = 0.0;
    for (Work& w : sw.ws) {
      SignalExplanation e;
      e.signal = w.a.signal;
      e.unit = w.a.unit;
      e.rms_deviation = w.best.rms_deviation;
      e.noise_floor = w.a.noise_floor;
      e.significant = w.significant;
      e.time_s = w.a.time_s;
      e.deviation = w.a.d;
      e.explained.assign(w.a.d.size(), 0.0);
      if (!e.significant) {
        e.explanation = "no significant difference";
        e.fraction_explained = kNaN;
        e.residual = w.best.rms_deviation;
        ++insignificant;
      } else {
        e.choice = w.combo;
        e.fraction_explained = w.combo.empty() ? 0.0 : w.best.fraction_explained;
        e.residual = w.best.residual;
        if (!w.combo.empty()) change(w.a, base.history, runner.done.at(w.combo), e.explained);
        // Named: removes at least name_fraction of RMS(d), and more than the noise.
        e.named = !w.combo.empty() && w.best.fraction_explained >= options.name_fraction &&
                  w.best.rms_deviation - w.best.residual > w.a.noise_floor;
        if (e.named) {
          e.explanation = words_of(w.combo, choices);
          ++counts[e.explanation];
          const double r = w.best.residual / w.best.rms_deviation;
          sum_r2 += r * r;
        } else {
          e.explanation = "not explained by the choices tried";
          Attribution single;
          const Combination c1 = best_single(w, single);
          if (!w.combo.empty())
            e.explanation += " (" + words_of(w.combo, choices) + ": " + percent(w.best.fraction_explained) + ")";
          else if (!c1.empty())
            e.explanation += " (best single choice: " + words_of(c1, choices) + ", " + percent(single.fraction_explained) + ")";
          ++unexplained;
          sum_r2 += 1.0;
        }
        ++se.significant_signals;
      }
      se.signals.push_back(std::move(e));
    }
    if (se.significant_signals == 0) {
      se.summary = "no significant difference";
      se.fraction_explained = se.residual = kNaN;
    } else {
      se.residual = std::sqrt(sum_r2 / static_cast<double>(se.significant_signals));
      se.fraction_explained = 1.0 - se.residual;
      std::vector<std::pair<std::size_t, std::string>> ranked;
      for (const auto& [words, n] : counts) ranked.emplace_back(n, words);
      std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
      std::ostringstream s;
      auto signals = [](std::size_t n) { return " (" + std::to_string(n) + (n == 1 ? " signal)" : " signals)"); };
      for (const auto& [n, words] : ranked) s << (s.tellp() > 0 ? "; " : "") << words << signals(n);
      if (unexplained) s << (s.tellp() > 0 ? "; " : "") << "not explained" << signals(unexplained);
      if (insignificant) s << (s.tellp() > 0 ? "; " : "") << "no significant difference" << signals(insignificant);
      se.summary = s.str();
    }
    out.sims.push_back(std::move(se));
  }
  out.explained = true;
  out.runs = runner.runs;
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

std::vector<ExplanationRow> read_explain_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open explanation table");
  std::string line;
  if (!std::getline(in, line))
    throw std::invalid_argument(file.string() + ": empty file, expected the header " + kExplainCsvHeader);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kExplainCsvHeader)
    throw std::invalid_argument(file.string() + ":1: header is '" + line + "', expected '" + kExplainCsvHeader + "'");
  std::vector<ExplanationRow> rows;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = io::split_csv_record(line);
    if (f.size() != 6)
      throw std::invalid_argument(file.string() + ":" + std::to_string(n) + ": " + std::to_string(f.size()) +
                                  " fields, expected 6 (" + kExplainCsvHeader + ")");
    rows.push_back({f[0], f[1], f[2], f[3], f[4], f[5]});
  }
  return rows;
}

namespace {

std::string number(double v) {
  return std::isfinite(v) ? io::shortest_number(v) : std::string();
}

}  // namespace

void write_explain_csv(std::ostream& out, const std::vector<CaseExplanation>& cases) {
  out << kExplainCsvHeader << '\n';
  auto row = [&](const std::string& c, const std::string& sim, const std::string& signal, const std::string& words,
                 double fraction, double residual) {
    out << io::csv_field(c) << ',' << io::csv_field(sim) << ',' << io::csv_field(signal) << ',' << io::csv_field(words) << ','
        << number(std::isfinite(fraction) ? std::max(0.0, fraction) : fraction) << ',' << number(residual) << '\n';
  };
  for (const CaseExplanation& c : cases) {
    if (!c.explained) {
      row(c.case_id, "-", "-", "skipped: " + c.note, kNaN, kNaN);
      continue;
    }
    for (const SimExplanation& s : c.sims) {
      row(c.case_id, s.sim, "all", s.summary, s.fraction_explained, s.residual);
      for (const SignalExplanation& e : s.signals)
        row(c.case_id, s.sim, e.signal, e.explanation, e.fraction_explained, e.residual);
    }
  }
}

}  // namespace sixdof::sweeps
