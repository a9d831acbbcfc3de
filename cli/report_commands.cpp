// sixdof sensitivity / report (docs/report.md): variance shares of a
// Monte-Carlo store, and the self-contained HTML report of check outputs,
// batch stores and explanation tables.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "batch/batch_runner.hpp"
#include "batch/batch_store.hpp"
#include "cli/commands.hpp"
#include "outputs/hdf5_store.hpp"
#include "outputs/html_report.hpp"
#include "outputs/nesc_csv_writer.hpp"
#include "reference/catalog.hpp"
#include "reference/comparison.hpp"
#include "reference/data_dir.hpp"
#include "reference/nesc_csv.hpp"
#include "sweeps/sensitivity.hpp"

namespace sixdof::cli {
namespace fs = std::filesystem;

namespace {

// ---- small CSV helpers (the explain table has free-text fields) ----------

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

std::string fmt(double v, int precision = 4) {
  if (std::isnan(v)) return "";
  std::ostringstream o;
  o << std::setprecision(precision) << v;
  return o.str();
}

// ---- the explanation table (sixdof explain) ------------------------------

struct Explanation {
  std::string case_id, sim, signal, explanation, fraction_explained, residual;
};

const char* kExplainHeader = "case,sim,signal,explanation,fraction_explained,residual";

std::vector<Explanation> read_explain_csv(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::invalid_argument(file.string() + ": cannot open explanation table");
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument(file.string() + ": empty file, expected the header " + kExplainHeader);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kExplainHeader)
    throw std::invalid_argument(file.string() + ":1: header is '" + line + "', expected '" + kExplainHeader + "'");
  std::vector<Explanation> rows;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() != 6)
      throw std::invalid_argument(file.string() + ":" + std::to_string(n) + ": " + std::to_string(f.size()) +
                                  " fields, expected 6 (" + kExplainHeader + ")");
    rows.push_back({f[0], f[1], f[2], f[3], f[4], f[5]});
  }
  return rows;
}

// ---- Monte-Carlo stores ---------------------------------------------------

std::string grid_label(const batch::VariantRow& r) {
  std::ostringstream o;
  o << r.integrator << " " << r.step_s << " s, atmosphere " << r.atmosphere << ", gravity " << r.gravity_direction
    << ", constants " << r.constants << ", lag " << r.recording_lag_frames;
  return o.str();
}

struct SensitivityRow {
  std::string case_id, grid, signal, unit;
  double time_s;
  sweeps::SensitivityResult result;
  // The spread exceeds the resolution floor of docs/comparison.md (1e-9 of
  // the magnitude + 1e-12): below it the "variance" is rounding noise (e.g.
  // a northward velocity of 1e-14 ft/s) and is not apportioned.
  bool resolved;
  bool apportioned() const { return resolved && result.var_y > 0; }
};

// Index of the record time nearest to t (the times must lie in the record).
std::size_t time_index(const std::vector<double>& time_s, double t, const fs::path& store, const std::string& id) {
  if (time_s.empty() || t < time_s.front() - 1e-9 || t > time_s.back() + 1e-9)
    throw std::invalid_argument(store.string() + ": --times " + fmt(t) + " s is outside case " + id +
                                "'s record (" + fmt(time_s.empty() ? 0.0 : time_s.front()) + " .. " +
                                fmt(time_s.empty() ? 0.0 : time_s.back()) + " s)");
  const auto it = std::lower_bound(time_s.begin(), time_s.end(), t);
  std::size_t k = static_cast<std::size_t>(it - time_s.begin());
  if (k == time_s.size() || (k > 0 && t - time_s[k - 1] <= time_s[k] - t)) --k;
  return k;
}

// Per case, grid point, signal and time: the sensitivity of the signal to the
// dispersed inputs over the successful samples. Default times: 1/4, 1/2, 3/4
// and all of the record.
std::vector<SensitivityRow> store_sensitivity(const fs::path& store, const std::vector<double>& times,
                                              const std::vector<std::string>& signals, std::size_t resamples,
                                              std::vector<std::string>& parameters, bool end_only = false) {
  if (!fs::exists(store)) throw std::invalid_argument(store.string() + ": no such file");
  const std::vector<batch::StoredVariant> variants = batch::read_variants(store);
  parameters = batch::read_dispersion_parameters(store);
  if (parameters.empty())
    throw std::invalid_argument(store.string() + ": not a Monte-Carlo store (no dispersed parameters)");
  sweeps::SensitivityOptions sopt;
  sopt.bootstrap_resamples = resamples;
  std::vector<SensitivityRow> out;
  for (const std::string& id : batch::read_case_ids(store)) {
    const batch::CaseData d = batch::read_case_data(store, id);
    const std::vector<double>& ts = d.layout.time_s;
    const std::size_t T = ts.size();
    if (T == 0) continue;
    std::vector<std::size_t> tk;
    if (end_only) {
      tk.push_back(T - 1);
    } else if (times.empty()) {
      for (double f : {0.25, 0.5, 0.75, 1.0}) tk.push_back(time_index(ts, ts.front() + f * (ts.back() - ts.front()), store, id));
    } else {
      for (double t : times) tk.push_back(time_index(ts, t, store, id));
    }
    std::map<std::string, std::vector<std::size_t>> rows_of_grid;
    for (std::size_t row = 0; row < d.variant_of_row.size(); ++row) {
      const batch::StoredVariant& v = variants.at(static_cast<std::size_t>(d.variant_of_row[row]));
      if (v.row.sample >= 0 && v.status == batch::VariantStatus::Ok) rows_of_grid[grid_label(v.row)].push_back(row);
    }
    for (const std::string& s : signals)
      if (std::find(d.layout.signals.begin(), d.layout.signals.end(), s) == d.layout.signals.end())
        throw std::invalid_argument(store.string() + ": case " + id + " has no signal " + s);
    for (const auto& [grid, rows] : rows_of_grid) {
      for (std::size_t k = 0; k < d.layout.signals.size(); ++k) {
        if (!signals.empty() && std::find(signals.begin(), signals.end(), d.layout.signals[k]) == signals.end())
          continue;
        for (std::size_t t : tk) {
          std::vector<std::vector<double>> X;
          std::vector<double> y;
          for (std::size_t row : rows) {
            const double v = d.values[k][row * T + t];
            if (!std::isfinite(v)) continue;  // a sample that ended before t
            X.push_back(variants[static_cast<std::size_t>(d.variant_of_row[row])].row.deltas);
            y.push_back(v);
          }
          if (y.size() < 3) continue;
          double max_abs = 0.0;
          for (double v : y) max_abs = std::max(max_abs, std::abs(v));
          sweeps::SensitivityResult res = sweeps::analyse_sensitivity(X, y, sopt);
          const bool resolved = std::sqrt(res.var_y) > reference::resolution_floor(max_abs);
          out.push_back({id, grid, d.layout.signals[k], d.layout.units[k], ts[t], std::move(res), resolved});
        }
      }
    }
  }
  return out;
}

void write_sensitivity_csv(const fs::path& file, const std::vector<SensitivityRow>& rows,
                           const std::vector<std::string>& parameters) {
  std::ostringstream o;
  o << std::setprecision(17);
  o << "case,grid,signal,unit,time_s,samples,mean,var,r2,r2_low,r2_high,measure,parameter,first_order,"
       "first_order_low,first_order_high,src,src_low,src_high\n";
  auto n = [](double v) { return std::isnan(v) ? std::string() : fmt(v, 17); };
  for (const SensitivityRow& r : rows)
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      const sweeps::SensitivityResult& s = r.result;
      const sweeps::InputSensitivity& in = s.inputs[i];
      o << csv_field(r.case_id) << ',' << csv_field(r.grid) << ',' << r.signal << ',' << r.unit << ',' << n(r.time_s)
        << ',' << s.samples << ',' << n(s.mean_y) << ',' << n(s.var_y) << ',';
      if (r.apportioned())
        o << n(s.r2.estimate) << ',' << n(s.r2.low) << ',' << n(s.r2.high) << ',' << (s.linear() ? "src" : "first_order")
          << ',' << csv_field(parameters[i]) << ',' << n(in.first_order.estimate) << ',' << n(in.first_order.low)
          << ',' << n(in.first_order.high) << ',' << n(in.src.estimate) << ',' << n(in.src.low) << ','
          << n(in.src.high) << '\n';
      else
        o << ",,,none," << csv_field(parameters[i]) << ",,,,,,\n";
    }
  const std::string text = o.str();
  detail::write_file_atomically(file, text.data(), text.size(), "sensitivity");
}

// ---- the check outputs (sixdof check / run -o DIR) ------------------------

struct CaseInput {
  std::string case_id;
  fs::path file;
  RootAttributes attributes;
  TimeHistory ours;
};

std::string attribute(const RootAttributes& a, const std::string& key) {
  for (const auto& [k, v] : a)
    if (k == key) return v;
  return {};
}

// The signals plotted per case: this list, in this order, where the case
// records them (altitude, speed, position, attitude, body rates; the
// orbital cases record SI names), plus up to four signals the explanation
// table explains for the case; a case that records none gets its first six.
const std::vector<std::string> kDefaultSignals{
    "altitudeMsl_ft", "trueAirspeed_nmi_h", "latitude_deg", "longitude_deg",
    "eulerAngle_deg_Roll", "eulerAngle_deg_Pitch", "eulerAngle_deg_Yaw",
    "bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Pitch", "bodyAngularRateWrtEi_deg_s_Yaw",
    "altitudeMsl_m", "semiMajorAxis_m", "eiPosition_m_X", "eiPosition_m_Y", "eiPosition_m_Z",
    "eulerAngle_rad_Roll", "eulerAngle_rad_Pitch", "eulerAngle_rad_Yaw",
    "bodyAngularRateWrtEi_rad_s_Roll", "bodyAngularRateWrtEi_rad_s_Pitch", "bodyAngularRateWrtEi_rad_s_Yaw"};

std::vector<std::string> plotted_signals(const std::vector<std::string>& available, const std::vector<std::string>& wanted,
                                         const std::vector<Explanation>& explanations, const std::string& case_id) {
  std::vector<std::string> out;
  auto add = [&](const std::string& s) {
    if (std::find(available.begin(), available.end(), s) != available.end() &&
        std::find(out.begin(), out.end(), s) == out.end())
      out.push_back(s);
  };
  for (const std::string& s : wanted.empty() ? kDefaultSignals : wanted) add(s);
  // Explained signals: for each distinct explanation of the case, the signal
  // it explains best (highest fraction), at most kExplainedPlots of them,
  // so each cause is seen once without plotting every signal.
  constexpr std::size_t kExplainedPlots = 4;
  std::map<std::string, std::pair<double, std::string>> best;  // explanation -> (fraction, signal)
  std::vector<std::string> causes;                              // in order of first appearance
  for (const Explanation& e : explanations) {
    if (e.case_id != case_id || e.signal == "all" || e.explanation == "not explained" ||
        e.explanation == "no significant difference")
      continue;
    char* end = nullptr;
    const double f = std::strtod(e.fraction_explained.c_str(), &end);
    const double frac = end && *end == '\0' && !e.fraction_explained.empty() ? f : 0.0;
    auto [it, fresh] = best.try_emplace(e.explanation, frac, e.signal);
    if (fresh) causes.push_back(e.explanation);
    else if (frac > it->second.first) it->second = {frac, e.signal};
  }
  for (std::size_t k = 0, added = 0; k < causes.size() && added < kExplainedPlots; ++k) {
    const std::size_t before = out.size();
    add(best[causes[k]].second);
    added += out.size() > before;
  }
  if (out.empty() && wanted.empty())
    for (std::size_t k = 0; k < std::min<std::size_t>(6, available.size()); ++k) add(available[k]);
  return out;
}

// A number of the explanation table to 4 significant digits (the CSV keeps
// round-trip digits); anything else as written.
std::string readable(const std::string& cell) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  return !cell.empty() && end && *end == '\0' ? fmt(v, 4) : cell;
}

report::Table explanation_table(const std::vector<Explanation>& rows, const std::string& case_id) {
  report::Table t;
  t.caption = "Explanation of each SIM's deviation from sixdof's baseline (sixdof explain)";
  t.header = {"SIM", "signal", "explanation", "fraction explained", "residual"};
  for (const Explanation& e : rows)
    if (e.case_id == case_id) t.rows.push_back({e.sim, e.signal, e.explanation, readable(e.fraction_explained), readable(e.residual)});
  return t;
}

void add_case_sections(report::Report& rep, const CaseInput& in, const reference::Catalog& catalog,
                       const std::optional<fs::path>& data_dir, const std::vector<std::string>& wanted,
                       const std::vector<Explanation>& explanations, bool have_explanations) {
  report::Section sec;
  sec.id = in.case_id;
  const Scenario* scenario = nullptr;
  try {
    scenario = &catalog.find(in.case_id);
  } catch (const std::exception&) {
    // A case file the catalog does not know: plotted without reference data.
  }
  sec.title = in.case_id + (scenario ? "  " + scenario->title : std::string());
  std::vector<std::pair<std::string, TimeHistory>> sims;
  if (scenario && scenario->nesc_folder && data_dir) sims = reference::load_reference_sims(*data_dir, *scenario->nesc_folder);
  const reference::CaseComparison cmp = reference::compare_case(in.case_id, in.ours, sims);
  {
    std::ostringstream p;
    p << in.file.filename().string() << ": " << in.ours.rows() << " records, run settings "
      << attribute(in.attributes, "run_settings") << ", status " << attribute(in.attributes, "status") << ". ";
    if (!cmp.has_reference) {
      p << "No NESC reference data for this case: sixdof's trajectory only.";
    } else {
      using V = reference::SignalComparison::Verdict;
      p << "Against the SIMs " ;
      for (std::size_t k = 0; k < cmp.sim_ids.size(); ++k) p << (k ? ", " : "") << cmp.sim_ids[k];
      p << ": " << cmp.count(V::Inside) << " signals inside the family, " << cmp.count(V::Outside) << " outside, "
        << cmp.count(V::NoFamily) << " single SIM, " << cmp.count(V::NotRecorded) << " not recorded"
        << (cmp.all_inside() ? " (all inside)." : ".");
    }
    sec.blocks.push_back(report::Paragraph{p.str()});
  }
  std::vector<std::string> available = in.ours.names;
  for (const std::string& s : plotted_signals(available, wanted, explanations, in.case_id)) {
    const long oc = in.ours.find(s);
    report::Plot over;
    over.title = s + ": sixdof and the SIMs";
    over.x_label = "time [s]";
    over.y_label = s;
    for (const auto& [sim, th] : sims)
      if (const long c = th.find(s); c >= 0)
        over.lines.push_back({"SIM " + sim, th.time_s, th.columns[static_cast<std::size_t>(c)], report::sim_color(sim), 1.2, false});
    over.lines.push_back({"sixdof", in.ours.time_s, in.ours.columns[static_cast<std::size_t>(oc)], report::kOursColor, 1.6, true});
    sec.blocks.push_back(std::move(over));

    if (sims.empty()) continue;
    const reference::FamilySeries fam = reference::family_series(s, sims);
    if (fam.time_s.empty()) continue;
    const double period = reference::wrap_period(fam.unit);
    report::Plot diff;
    diff.title = s + ": difference from the SIM consensus (pointwise median)";
    diff.x_label = "time [s]";
    diff.y_label = "\u0394 " + s;
    report::Band env{"family envelope (agreeing SIMs)", fam.time_s, std::vector<double>(fam.time_s.size(), std::nan("")),
                     std::vector<double>(fam.time_s.size(), std::nan("")), "#6baed6"};
    std::size_t agreeing = 0;
    for (std::size_t j = 0; j < fam.sims.size(); ++j) {
      std::vector<double> d(fam.time_s.size());
      for (std::size_t g = 0; g < d.size(); ++g) d[g] = reference::difference(fam.values[j][g], fam.median[g], period);
      if (fam.agreeing[j]) {
        ++agreeing;
        for (std::size_t g = 0; g < d.size(); ++g) {
          env.low[g] = std::isnan(env.low[g]) ? d[g] : std::min(env.low[g], d[g]);
          env.high[g] = std::isnan(env.high[g]) ? d[g] : std::max(env.high[g], d[g]);
        }
      }
      diff.lines.push_back({"SIM " + fam.sims[j] + (fam.agreeing[j] ? "" : " (outside the family)"), fam.time_s,
                            std::move(d), report::sim_color(fam.sims[j]), 1.2, !fam.agreeing[j]});
    }
    if (agreeing >= 2) diff.bands.push_back(std::move(env));
    // Ours at the grid times, matched as the comparison does (nearest sample
    // within half the coarser of the two record intervals).
    const double gap = 0.5 * std::max(fam.grid_interval_s, reference::record_interval(in.ours.time_s));
    const std::vector<long> oi = reference::nearest_indices(fam.time_s, in.ours.time_s, gap);
    std::vector<double> od(fam.time_s.size(), std::nan(""));
    for (std::size_t g = 0; g < od.size(); ++g)
      if (oi[g] >= 0)
        od[g] = reference::difference(in.ours.columns[static_cast<std::size_t>(oc)][static_cast<std::size_t>(oi[g])],
                                      fam.median[g], period);
    diff.lines.push_back({"sixdof", fam.time_s, std::move(od), report::kOursColor, 1.6, false});
    sec.blocks.push_back(std::move(diff));
  }
  if (cmp.has_reference) {
    report::Table t;
    t.caption = "Comparison with the family (docs/comparison.md): max |sixdof - SIM| of the nearest agreeing SIM";
    t.header = {"signal", "unit", "verdict", "nearest SIM", "deviation", "family spread W", "tolerance T"};
    for (const auto& sc : cmp.signals)
      t.rows.push_back({sc.signal, sc.unit, reference::to_string(sc.verdict), sc.nearest_sim, fmt(sc.nearest_dev),
                        fmt(sc.family_spread), fmt(sc.tolerance)});
    sec.blocks.push_back(std::move(t));
  }
  report::Table ex = explanation_table(explanations, in.case_id);
  if (!ex.rows.empty())
    sec.blocks.push_back(std::move(ex));
  else
    sec.blocks.push_back(report::Paragraph{have_explanations ? "The explanation table has no row for this case."
                                                             : "No explanation table given (sixdof explain CASE -o DIR, then "
                                                               "pass DIR to sixdof report)."});
  rep.sections.push_back(std::move(sec));
}

// ---- batch stores ---------------------------------------------------------

struct StatsRow {
  double time_s, p01, p50, p99, mean;
};

// The store's Monte-Carlo statistics (<stem>.stats.csv, written by sixdof mc;
// recomputed into the report directory when absent), per case, grid and signal.
std::map<std::string, std::vector<StatsRow>> read_stats(const fs::path& store, const fs::path& out_dir) {
  fs::path csv = fs::path(store).replace_extension("").string() + ".stats.csv";
  if (!fs::exists(csv)) {
    csv = out_dir / (store.stem().string() + ".stats.csv");
    batch::write_monte_carlo_statistics(store, csv);
  }
  std::ifstream in(csv);
  if (!in) throw std::invalid_argument(csv.string() + ": cannot open Monte-Carlo statistics");
  std::string line;
  std::getline(in, line);
  if (line.rfind("case,grid,signal,unit,time_s,samples,mean,std,p01,p50,p99", 0) != 0)
    throw std::invalid_argument(csv.string() + ":1: not a sixdof statistics file (header '" + line + "')");
  std::map<std::string, std::vector<StatsRow>> out;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() != 11) throw std::invalid_argument(csv.string() + ":" + std::to_string(n) + ": expected 11 fields");
    try {
      out[f[0] + "|" + f[1] + "|" + f[2]].push_back({std::stod(f[4]), std::stod(f[8]), std::stod(f[9]), std::stod(f[10]), std::stod(f[6])});
    } catch (const std::exception&) {
      throw std::invalid_argument(csv.string() + ":" + std::to_string(n) + ": not a number");
    }
  }
  return out;
}

void add_store_sections(report::Report& rep, const fs::path& store, const fs::path& out_dir,
                        const std::vector<std::string>& wanted, std::size_t resamples) {
  const std::vector<batch::StoredVariant> variants = batch::read_variants(store);
  const bool mc = std::any_of(variants.begin(), variants.end(), [](const auto& v) { return v.row.sample >= 0; });
  std::map<std::string, std::vector<StatsRow>> stats;
  std::vector<SensitivityRow> sens;
  std::vector<std::string> params;
  if (mc) {
    stats = read_stats(store, out_dir);
    // Sensitivity at the end of the record of every plotted signal.
    sens = store_sensitivity(store, {}, {}, resamples, params, true);
  }
  for (const std::string& id : batch::read_case_ids(store)) {
    const batch::CaseData d = batch::read_case_data(store, id);
    report::Section sec;
    sec.id = store.stem().string() + "-" + id;
    sec.title = store.filename().string() + ": " + id + (mc ? " (Monte-Carlo)" : " (sweep)");
    std::size_t ok = 0, failed = 0;
    for (std::int64_t v : d.variant_of_row) {
      const auto& sv = variants[static_cast<std::size_t>(v)];
      ok += sv.status == batch::VariantStatus::Ok;
      failed += sv.status == batch::VariantStatus::Failed;
    }
    sec.blocks.push_back(report::Paragraph{std::to_string(d.variant_of_row.size()) + " variants, " + std::to_string(ok) +
                                           " ok, " + std::to_string(failed) + " failed."});
    const std::size_t T = d.layout.time_s.size();
    const std::vector<std::string> signals = plotted_signals(d.layout.signals, wanted, {}, id);
    for (const std::string& s : signals) {
      const auto k = static_cast<std::size_t>(std::find(d.layout.signals.begin(), d.layout.signals.end(), s) -
                                              d.layout.signals.begin());
      report::Plot p;
      p.x_label = "time [s]";
      p.y_label = s;
      if (mc) {
        p.title = s + ": Monte-Carlo dispersion (1-99 % band, median, mean)";
        for (const auto& [key, rows] : stats) {
          if (key.rfind(id + "|", 0) != 0 || key.substr(key.rfind('|') + 1) != s) continue;
          report::Band b{"1-99 % of samples", {}, {}, {}, "#fdae6b"};
          report::Line med{"median", {}, {}, "#d94801", 1.4, false}, mean{"mean", {}, {}, "#000000", 1.0, true};
          for (const StatsRow& r : rows) {
            b.x.push_back(r.time_s);
            b.low.push_back(r.p01);
            b.high.push_back(r.p99);
            med.x.push_back(r.time_s);
            med.y.push_back(r.p50);
            mean.x.push_back(r.time_s);
            mean.y.push_back(r.mean);
          }
          p.bands.push_back(std::move(b));
          p.lines.push_back(std::move(med));
          p.lines.push_back(std::move(mean));
        }
      } else {
        p.title = s + ": every variant of the sweep";
        std::size_t shown = 0;
        for (std::size_t row = 0; row < d.variant_of_row.size() && shown < 30; ++row, ++shown) {
          const auto& sv = variants[static_cast<std::size_t>(d.variant_of_row[row])];
          std::vector<double> y(d.values[k].begin() + static_cast<long>(row * T),
                                d.values[k].begin() + static_cast<long>((row + 1) * T));
          p.lines.push_back({grid_label(sv.row), d.layout.time_s, std::move(y),
                             report::sim_color(std::to_string(row + 1)), 1.1, false});
        }
      }
      sec.blocks.push_back(std::move(p));
    }
    for (const std::string& s : signals)
      for (const SensitivityRow& r : sens) {
        if (r.case_id != id || r.signal != s || r.time_s != d.layout.time_s.back() || !r.apportioned()) continue;
        report::Bars b;
        b.title = s + " at t = " + fmt(r.time_s) + " s: share of variance per dispersed input";
        b.labels = params;
        report::BarGroup first{"first-order index S_i", "#3182bd", {}, {}, {}}, src2{"SRC^2", "#9ecae1", {}, {}, {}};
        for (const auto& in : r.result.inputs) {
          first.value.push_back(in.first_order.estimate);
          first.low.push_back(in.first_order.low);
          first.high.push_back(in.first_order.high);
          const double lo = in.src.low * in.src.low, hi = in.src.high * in.src.high;
          src2.value.push_back(in.src.estimate * in.src.estimate);
          // The square of an interval that straddles 0 starts at 0.
          src2.low.push_back(in.src.low < 0 && in.src.high > 0 ? 0.0 : std::min(lo, hi));
          src2.high.push_back(std::max(lo, hi));
        }
        b.groups = {first, src2};
        b.note = "R^2 of the linear fit " + fmt(r.result.r2.estimate, 3) + " [" + fmt(r.result.r2.low, 3) + ", " +
                 fmt(r.result.r2.high, 3) + "]: read " +
                 (r.result.linear() ? "SRC^2 (near-linear response)" : "the first-order indices (non-linear response)") +
                 "; " + r.grid + "; " + std::to_string(r.result.samples) + " samples.";
        sec.blocks.push_back(std::move(b));
      }
    rep.sections.push_back(std::move(sec));
  }
}

}  // namespace

int cmd_sensitivity(const SensitivityCommandOptions& s) {
  std::vector<std::string> params;
  const std::vector<SensitivityRow> rows = store_sensitivity(s.store, s.times, s.signals, s.resamples, params);
  const fs::path csv = s.out ? fs::path(*s.out) : fs::path(fs::path(s.store).replace_extension("").string() + ".sensitivity.csv");
  write_sensitivity_csv(csv, rows, params);
  if (!s.quiet) {
    std::cout << "Share of variance per dispersed input (SRC^2 where R^2 >= " << sweeps::kLinearR2
              << ", else first-order index S_i; 95 % bootstrap interval in brackets)\n";
    std::string last;
    for (const SensitivityRow& r : rows) {
      const std::string head = r.case_id + "  " + r.grid;
      if (head != last) {
        std::cout << "\n" << head << "\n  " << std::left << std::setw(34) << "signal" << std::setw(9) << "t [s]"
                  << std::setw(8) << "R^2" << std::setw(6) << "read";
        for (const std::string& p : params) std::cout << std::setw(26) << p;
        std::cout << "\n";
        last = head;
      }
      std::cout << "  " << std::left << std::setw(34) << r.signal << std::setw(9) << fmt(r.time_s, 6);
      if (!r.apportioned()) {
        std::cout << (r.resolved ? "no variance\n" : "spread below the resolution floor (rounding noise)\n");
        continue;
      }
      std::cout << std::setw(8) << fmt(r.result.r2.estimate, 3) << std::setw(6) << (r.result.linear() ? "SRC^2" : "S_i");
      for (const auto& in : r.result.inputs) {
        std::string cell = "-";
        if (r.result.linear() && !std::isnan(in.src.estimate)) {
          const double lo = in.src.low < 0 && in.src.high > 0 ? 0.0 : std::min(in.src.low * in.src.low, in.src.high * in.src.high);
          cell = fmt(in.src.estimate * in.src.estimate, 3) + " [" + fmt(lo, 2) + "," +
                 fmt(std::max(in.src.low * in.src.low, in.src.high * in.src.high), 2) + "]";
        } else if (!std::isnan(in.first_order.estimate)) {
          cell = fmt(in.first_order.estimate, 3) + " [" + fmt(in.first_order.low, 2) + "," + fmt(in.first_order.high, 2) + "]";
        }
        std::cout << std::setw(26) << cell;
      }
      std::cout << "\n";
    }
  }
  std::cout << rows.size() << " (signal, time) rows -> " << csv.string() << "\n";
  return 0;
}

int cmd_report(const CommonOptions& opt, const ReportCommandOptions& r) {
  const reference::Catalog catalog = load_catalog(opt);
  std::optional<fs::path> data_dir;
  try {
    data_dir = reference::resolve_data_dir(opt.data_dir, SIXDOF_DEFAULT_DATA_DIR);
  } catch (const reference::DataDirError&) {
    if (opt.data_dir) throw;  // asked for and wrong: bad input
    std::cerr << "sixdof: no NESC data directory found; the report shows sixdof's runs without SIMs\n";
  }
  // Sort the inputs: per-case files, batch stores, explanation tables.
  std::vector<CaseInput> cases;
  std::vector<fs::path> stores;
  std::vector<Explanation> explanations;
  bool have_explanations = false;
  auto add_h5 = [&](const fs::path& f) {
    const RootAttributes a = read_root_attributes_h5(f);
    if (!attribute(a, "format").empty()) {
      stores.push_back(f);
    } else if (const std::string id = attribute(a, "case_id"); !id.empty()) {
      cases.push_back({id, f, a, read_time_history_h5(f)});
    } else {
      throw std::invalid_argument(f.string() + ": neither a sixdof case file (case_id attribute) nor a batch store");
    }
  };
  auto add_explain = [&](const fs::path& f) {
    const std::vector<Explanation> rows = read_explain_csv(f);
    explanations.insert(explanations.end(), rows.begin(), rows.end());
    have_explanations = true;
  };
  for (const std::string& in : r.inputs) {
    const fs::path p(in);
    if (fs::is_directory(p)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(p))
        if (e.is_regular_file()) files.push_back(e.path());
      std::sort(files.begin(), files.end());
      std::size_t used = 0;
      for (const fs::path& f : files) {
        if (f.extension() == ".h5" && f.filename() != "explain.h5") {
          add_h5(f);
          ++used;
        } else if (f.filename() == "explain.csv") {
          add_explain(f);
          ++used;
        }
      }
      if (used == 0)
        throw std::invalid_argument(p.string() + ": no case files (*.h5), batch stores or explain.csv in this directory");
    } else if (!fs::exists(p)) {
      throw std::invalid_argument(p.string() + ": no such file or directory");
    } else if (p.extension() == ".h5") {
      add_h5(p);
    } else if (p.extension() == ".csv") {
      add_explain(p);
    } else {
      throw std::invalid_argument(p.string() + ": expected a check output directory, a .h5 store or an explain .csv");
    }
  }
  // Catalog order (atmos-01 .. orbit-...), which is also how 'check' runs them.
  std::map<std::string, std::size_t> order;
  for (std::size_t k = 0; k < catalog.all().size(); ++k) order[catalog.all()[k].id] = k;
  std::stable_sort(cases.begin(), cases.end(), [&](const CaseInput& a, const CaseInput& b) {
    const auto ia = order.count(a.case_id) ? order[a.case_id] : order.size();
    const auto ib = order.count(b.case_id) ? order[b.case_id] : order.size();
    return ia != ib ? ia < ib : a.case_id < b.case_id;
  });

  std::error_code ec;
  fs::create_directories(r.out_dir, ec);
  if (ec || !fs::is_directory(r.out_dir))
    throw std::runtime_error(r.out_dir + ": cannot create output directory: " + ec.message());

  report::Report rep;
  rep.title = "sixdof report";
  {
    std::ostringstream p;
    p << "sixdof " << SIXDOF_VERSION << " (" << SIXDOF_GIT_REVISION << "); " << cases.size() << " case run(s), "
      << stores.size() << " batch store(s), " << explanations.size() << " explanation row(s); NESC data: "
      << (data_dir ? data_dir->string() : std::string("none")) << ".";
    rep.intro.push_back({p.str()});
    rep.intro.push_back({"Per case: sixdof (black, dashed) over-plotted on every SIM that publishes the signal; "
                         "the difference of each from the SIM consensus (the pointwise median of the SIMs, "
                         "docs/comparison.md) with the family envelope (the spread of the agreeing SIMs) shaded; "
                         "the family verdicts and the explanation table. Monte-Carlo stores: the 1-99 % band of "
                         "the samples and the share of variance per dispersed input (docs/report.md)."});
  }
  std::set<std::string> with_section;
  for (const CaseInput& c : cases) {
    add_case_sections(rep, c, catalog, data_dir, r.signals, explanations, have_explanations);
    with_section.insert(c.case_id);
  }
  // Explanation rows of cases that have no run here: the table alone.
  std::vector<std::string> extra;
  for (const Explanation& e : explanations)
    if (!with_section.count(e.case_id) && std::find(extra.begin(), extra.end(), e.case_id) == extra.end())
      extra.push_back(e.case_id);
  for (const std::string& id : extra) {
    report::Section sec;
    sec.id = id;
    sec.title = id + " (explanation table only)";
    sec.blocks.push_back(explanation_table(explanations, id));
    rep.sections.push_back(std::move(sec));
  }
  for (const fs::path& s : stores) add_store_sections(rep, s, r.out_dir, r.signals, r.resamples);

  const fs::path index = fs::path(r.out_dir) / "index.html";
  report::write_html_report(index, rep);
  std::cout << rep.sections.size() << " section(s) -> " << index.string() << " (" << fs::file_size(index) / 1024
            << " KiB)\n";
  return 0;
}

}  // namespace sixdof::cli
