#include "outputs/report_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "batch/batch_runner.hpp"
#include "core/integrators/steppers.hpp"
#include "io/csv.hpp"
#include "outputs/signal_labels.hpp"
#include "reference/nesc_csv.hpp"
#include "sweeps/store_sensitivity.hpp"

namespace sixdof::report {
namespace fs = std::filesystem;
using Verdict = reference::SignalComparison::Verdict;

namespace {

std::string attribute(const RootAttributes& a, const std::string& key) {
  for (const auto& [k, v] : a)
    if (k == key) return v;
  return {};
}

// The signals plotted per case: this list, in this order, where the case
// records them (altitude, speed, position, attitude, body rates; the
// orbital cases record SI names).
const std::vector<std::string> kDefaultSignals{
    "altitudeMsl_ft", "trueAirspeed_nmi_h", "latitude_deg", "longitude_deg",
    "eulerAngle_deg_Roll", "eulerAngle_deg_Pitch", "eulerAngle_deg_Yaw",
    "bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Pitch", "bodyAngularRateWrtEi_deg_s_Yaw",
    "altitudeMsl_m", "semiMajorAxis_m", "eiPosition_m_X", "eiPosition_m_Y", "eiPosition_m_Z",
    "eulerAngle_rad_Roll", "eulerAngle_rad_Pitch", "eulerAngle_rad_Yaw",
    "bodyAngularRateWrtEi_rad_s_Roll", "bodyAngularRateWrtEi_rad_s_Pitch", "bodyAngularRateWrtEi_rad_s_Yaw"};

// A number of the explanation table to 4 significant digits (the CSV keeps
// round-trip digits); anything else as written.
std::string readable(const std::string& cell) {
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  return !cell.empty() && end && *end == '\0' ? format_number(v, 4) : cell;
}

bool is_cause(const sweeps::ExplanationRow& e) {
  return e.signal != "all" && e.explanation != "not explained" && e.explanation != "no significant difference" &&
         e.explanation.rfind("not explained", 0) != 0 && e.explanation.rfind("skipped", 0) != 0;
}

double fraction(const sweeps::ExplanationRow& e) {
  char* end = nullptr;
  const double f = std::strtod(e.fraction_explained.c_str(), &end);
  return end && *end == '\0' && !e.fraction_explained.empty() ? f : 0.0;
}

Table explanation_table(const std::vector<sweeps::ExplanationRow>& rows, const std::string& case_id) {
  Table t;
  t.caption = "Explanation of each SIM's deviation from sixdof's baseline (sixdof explain)";
  t.header = {"SIM", "signal", "explanation", "fraction explained", "residual"};
  for (const sweeps::ExplanationRow& e : rows)
    if (e.case_id == case_id)
      t.rows.push_back({e.sim, e.signal, e.explanation, readable(e.fraction_explained), readable(e.residual)});
  return t;
}

// The unit as the axis label writes it ("deg/s"), else as stored.
std::string readable_unit(const std::string& signal, const std::string& stored) {
  const std::string u = signal_label(signal).unit;
  return u.empty() ? stored : u;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string o;
  for (std::size_t k = 0; k < v.size(); ++k) o += (k ? sep : "") + v[k];
  return o;
}

Plot time_plot(const std::string& title, const std::string& signal, bool difference) {
  Plot p;
  p.title = title;
  p.x_label = axis_label("time");
  p.y_label = (difference ? "\u0394 " : "") + axis_label(signal);
  return p;
}

std::vector<double> differences(const std::vector<double>& a, const std::vector<double>& b, double period) {
  std::vector<double> d(a.size());
  for (std::size_t g = 0; g < d.size(); ++g) d[g] = reference::difference(a[g], b[g], period);
  return d;
}

// ---- case runs ------------------------------------------------------------

// The independent checks of one case (its rows of checks.csv): the table,
// then the effects no check covers and any check that could not run, a line each.
void add_check_blocks(Section& sec, const std::vector<IndependentCheckRow>& rows) {
  Table t;
  t.caption = "Independent checks (checks.csv, docs/comparison.md \u00a710): pass when value <= tolerance";
  t.header = {"check", "quantity", "value", "tolerance", "unit", "verdict", "tolerance from"};
  std::vector<std::string> unchecked, errors;
  for (const IndependentCheckRow& k : rows) {
    if (k.check == "not checked") {
      unchecked.push_back(k.quantity);
    } else if (k.check == "error") {
      errors.push_back(k.quantity);
    } else {
      t.rows.push_back({k.check + (k.note.empty() ? std::string() : " (" + k.note + ")"), k.quantity,
                        format_number(k.value, 4), format_number(k.tolerance, 4), k.unit, k.verdict,
                        k.tolerance_source});
      t.row_class.push_back(k.verdict == "pass" ? "" : "outside");
    }
  }
  if (!t.rows.empty()) sec.blocks.push_back(std::move(t));
  for (const std::string& e : errors) sec.blocks.push_back(Paragraph{"Checks incomplete: " + e + "."});
  if (!unchecked.empty()) sec.blocks.push_back(Paragraph{"Not checked: " + join(unchecked, "; ") + ".", true});
}

struct CaseResult {
  Section section;
  OverviewRow overview;
};

CaseResult case_section(const CaseRun& in, const reference::Catalog& catalog, const ReportOptions& opt,
                        const ReportInputs& inputs) {
  Section sec;
  sec.id = in.case_id;
  std::vector<IndependentCheckRow> checks;
  for (const IndependentCheckRow& k : inputs.checks)
    if (k.case_id == in.case_id) checks.push_back(k);
  const Scenario* scenario = nullptr;
  try {
    scenario = &catalog.find(in.case_id);
  } catch (const std::exception&) {
    // A case file the catalog does not know: plotted without reference data.
  }
  const std::string title = scenario ? scenario->title : std::string();
  sec.title = in.case_id + (title.empty() ? std::string() : "  " + title);
  std::vector<std::pair<std::string, TimeHistory>> sims;
  if (scenario && scenario->nesc_folder && opt.data_dir)
    sims = reference::load_reference_sims(*opt.data_dir, *scenario->nesc_folder);
  const reference::CaseComparison cmp = reference::compare_case(in.case_id, in.ours, sims);
  {
    std::ostringstream p;
    p << in.file.filename().string() << (in.variant ? " variant " + std::to_string(*in.variant) : std::string())
      << ": " << in.ours.rows() << " records, run settings " << attribute(in.attributes, "run_settings")
      << ", status " << attribute(in.attributes, "status") << ". ";
    if (!cmp.has_reference && !checks.empty()) {
      p << "No NESC time histories for this case: its verdicts are the independent checks (checks.csv, "
           "docs/comparison.md \u00a710), in the table below.";
    } else if (!cmp.has_reference) {
      p << "No NESC reference data for this case: sixdof's trajectory only.";
    } else {
      p << "Against the SIMs " << join(cmp.sim_ids, ", ") << ": " << cmp.count(Verdict::Inside)
        << " signals inside the family, " << cmp.count(Verdict::Outside) << " outside, " << cmp.count(Verdict::NoFamily)
        << " single SIM, " << cmp.count(Verdict::NotRecorded) << " not recorded"
        << (cmp.all_inside() ? " (all inside)." : ".");
    }
    sec.blocks.push_back(Paragraph{p.str()});
  }
  if (!checks.empty()) add_check_blocks(sec, checks);  // the verdicts first, as the family table's place is
  std::vector<Paragraph> unresolved;
  for (const std::string& s : plotted_signals(in.ours.names, opt.signals, inputs.explanations, in.case_id)) {
    const auto oc = static_cast<std::size_t>(in.ours.find(s));
    const std::string unit = readable_unit(s, in.ours.units.size() > oc ? in.ours.units[oc] : std::string());
    std::vector<const std::vector<double>*> pooled{&in.ours.columns[oc]};
    for (const auto& [sim, th] : sims)
      if (const long c = th.find(s); c >= 0) pooled.push_back(&th.columns[static_cast<std::size_t>(c)]);
    const Resolution res = resolution_of(pooled);
    const std::string whose = pooled.size() > 1 ? "sixdof and every SIM" : "sixdof";
    if (!res.resolved()) {
      unresolved.push_back({unresolved_line(s, unit, res, whose), true});
      continue;
    }
    Plot over = time_plot(signal_label(s).quantity + ": sixdof and the SIMs", s, false);
    for (const auto& [sim, th] : sims)
      if (const long c = th.find(s); c >= 0)
        over.lines.push_back({"SIM " + sim, th.time_s, th.columns[static_cast<std::size_t>(c)], sim_color(sim), 1.2, ""});
    over.lines.push_back({"sixdof", in.ours.time_s, in.ours.columns[oc], kOursColor, 1.6, kOursDash});
    sec.blocks.push_back(std::move(over));

    if (sims.empty()) continue;
    const reference::FamilySeries fam = reference::family_series(s, sims);
    if (fam.time_s.empty()) continue;
    const double period = reference::wrap_period(fam.unit);
    std::vector<std::vector<double>> dev;  // per SIM, then ours
    for (std::size_t j = 0; j < fam.sims.size(); ++j) dev.push_back(differences(fam.values[j], fam.median, period));
    // Ours at the grid times, matched as the comparison does (nearest sample
    // within half the coarser of the two record intervals).
    const double gap = 0.5 * std::max(fam.grid_interval_s, reference::record_interval(in.ours.time_s));
    const std::vector<long> oi = reference::nearest_indices(fam.time_s, in.ours.time_s, gap);
    std::vector<double> od(fam.time_s.size(), std::nan(""));
    for (std::size_t g = 0; g < od.size(); ++g)
      if (oi[g] >= 0) od[g] = reference::difference(in.ours.columns[oc][static_cast<std::size_t>(oi[g])], fam.median[g], period);
    dev.push_back(od);
    if (const double worst = max_abs(dev); worst <= res.floor) {
      unresolved.push_back({axis_label(s) + ": every difference from the SIM consensus is within the resolution floor " +
                                format_number(res.floor, 2) + " " + unit + " (largest " + format_number(worst, 2) +
                                "); no difference plot.",
                            true});
      continue;
    }
    Plot diff = time_plot(signal_label(s).quantity + ": difference from the SIM consensus (pointwise median)", s, true);
    Band env{"family envelope (agreeing SIMs)", fam.time_s, std::vector<double>(fam.time_s.size(), std::nan("")),
             std::vector<double>(fam.time_s.size(), std::nan("")), "#9ecae1"};
    std::size_t agreeing = 0;
    for (std::size_t j = 0; j < fam.sims.size(); ++j) {
      if (fam.agreeing[j]) {
        ++agreeing;
        for (std::size_t g = 0; g < dev[j].size(); ++g) {
          env.low[g] = std::isnan(env.low[g]) ? dev[j][g] : std::min(env.low[g], dev[j][g]);
          env.high[g] = std::isnan(env.high[g]) ? dev[j][g] : std::max(env.high[g], dev[j][g]);
        }
      }
      diff.lines.push_back({"SIM " + fam.sims[j] + (fam.agreeing[j] ? "" : " (outside the family)"), fam.time_s,
                            std::move(dev[j]), sim_color(fam.sims[j]), 1.2, fam.agreeing[j] ? "" : "5 3"});
    }
    if (agreeing >= 2) diff.bands.push_back(std::move(env));
    diff.lines.push_back({"sixdof", fam.time_s, std::move(dev.back()), kOursColor, 1.6, ""});
    sec.blocks.push_back(std::move(diff));
  }
  if (!unresolved.empty()) {
    sec.blocks.push_back(Paragraph{"At the files' resolution (not plotted; floor 1e-9 of the magnitude + 1e-12, "
                                   "docs/comparison.md):",
                                   true});
    for (Paragraph& p : unresolved) sec.blocks.push_back(std::move(p));
  }
  if (cmp.has_reference) {
    Table t;
    t.caption = "Comparison with the family (docs/comparison.md): max |sixdof - SIM| of the nearest agreeing SIM";
    t.header = {"signal", "quantity", "verdict", "nearest SIM", "deviation", "family spread W", "tolerance T"};
    for (const auto& sc : cmp.signals) {
      t.rows.push_back({sc.signal, axis_label(sc.signal), reference::to_string(sc.verdict), sc.nearest_sim,
                        format_number(sc.nearest_dev), format_number(sc.family_spread), format_number(sc.tolerance)});
      t.row_class.push_back(sc.verdict == Verdict::Outside ? "outside" : "");
    }
    sec.blocks.push_back(std::move(t));
  }
  if (checks.empty()) {  // explain compares with SIMs: nothing to explain for a case checked without them
    Table ex = explanation_table(inputs.explanations, in.case_id);
    if (!ex.rows.empty())
      sec.blocks.push_back(std::move(ex));
    else
      sec.blocks.push_back(Paragraph{inputs.have_explanations ? "The explanation table has no row for this case."
                                                              : "No explanation table given (sixdof explain CASE -o DIR, "
                                                                "then pass DIR to sixdof report).",
                                     true});
  }
  OverviewRow row = overview_row(cmp, title, inputs.explanations);
  add_checks(row, checks);
  return {std::move(sec), std::move(row)};
}

// ---- Monte-Carlo stores ---------------------------------------------------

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
    const std::vector<std::string> f = io::split_csv_record(line);
    if (f.size() != 11) throw std::invalid_argument(csv.string() + ":" + std::to_string(n) + ": expected 11 fields");
    try {
      out[f[0] + "|" + f[1] + "|" + f[2]].push_back(
          {std::stod(f[4]), std::stod(f[8]), std::stod(f[9]), std::stod(f[10]), std::stod(f[6])});
    } catch (const std::exception&) {
      throw std::invalid_argument(csv.string() + ":" + std::to_string(n) + ": not a number");
    }
  }
  return out;
}

void add_monte_carlo_sections(Report& rep, const fs::path& store, const std::vector<batch::StoredVariant>& variants,
                              const ReportOptions& opt) {
  const std::map<std::string, std::vector<StatsRow>> stats = read_stats(store, opt.out_dir);
  // Sensitivity at the end of the record of every plotted signal.
  const sweeps::StoreSensitivity sens = sweeps::store_sensitivity(store, {}, {}, opt.resamples, true);
  for (const std::string& id : batch::read_case_ids(store)) {
    const batch::CaseData d = batch::read_case_data(store, id);
    Section sec;
    sec.id = store.stem().string() + "-" + id;
    sec.title = store.filename().string() + ": " + id + " (Monte-Carlo)";
    std::size_t ok = 0, failed = 0;
    for (std::int64_t v : d.variant_of_row) {
      const auto& sv = variants[static_cast<std::size_t>(v)];
      ok += sv.status == batch::VariantStatus::Ok;
      failed += sv.status == batch::VariantStatus::Failed;
    }
    sec.blocks.push_back(Paragraph{std::to_string(d.variant_of_row.size()) + " samples, " + std::to_string(ok) +
                                   " ok, " + std::to_string(failed) + " failed; dispersed inputs: " +
                                   join(sens.parameters, ", ") + "."});
    const std::vector<std::string> signals = plotted_signals(d.layout.signals, opt.signals, {}, id);
    std::vector<Paragraph> unresolved;
    for (const std::string& s : signals) {
      const auto k = static_cast<std::size_t>(std::find(d.layout.signals.begin(), d.layout.signals.end(), s) -
                                              d.layout.signals.begin());
      Plot p = time_plot(signal_label(s).quantity + ": Monte-Carlo dispersion (1-99 % band, median, mean)", s, false);
      std::vector<std::vector<double>> spreads;
      std::vector<const std::vector<double>*> pooled;
      for (const auto& [key, rows] : stats) {
        if (key.rfind(id + "|", 0) != 0 || key.substr(key.rfind('|') + 1) != s) continue;
        Band b{"1-99 % of samples", {}, {}, {}, "#f28e2b"};
        Line med{"median", {}, {}, "#c0392b", 1.4, ""}, mean{"mean", {}, {}, "#000000", 1.0, "5 3"};
        std::vector<double> width;
        for (const StatsRow& r : rows) {
          b.x.push_back(r.time_s);
          b.low.push_back(r.p01);
          b.high.push_back(r.p99);
          med.x.push_back(r.time_s);
          med.y.push_back(r.p50);
          mean.x.push_back(r.time_s);
          mean.y.push_back(r.mean);
          width.push_back(r.p99 - r.p01);
        }
        spreads.push_back(std::move(width));
        p.bands.push_back(std::move(b));
        p.lines.push_back(std::move(med));
        p.lines.push_back(std::move(mean));
      }
      for (const Band& b : p.bands) {
        pooled.push_back(&b.low);
        pooled.push_back(&b.high);
      }
      const Resolution res = resolution_of(pooled);
      if (!res.resolved()) {
        unresolved.push_back({unresolved_line(s, d.layout.units[k], res, "every sample"), true});
        continue;
      }
      if (max_abs(spreads) <= res.floor)
        p.title = signal_label(s).quantity + ": the samples agree to the resolution floor " +
                  format_number(res.floor, 2) + " " + readable_unit(s, d.layout.units[k]) + " (median and mean)";
      sec.blocks.push_back(std::move(p));
    }
    if (!unresolved.empty()) {
      sec.blocks.push_back(Paragraph{"At the store's resolution (not plotted):", true});
      for (Paragraph& p : unresolved) sec.blocks.push_back(std::move(p));
    }
    for (const std::string& s : signals)
      for (const sweeps::StoreSensitivityRow& r : sens.rows) {
        if (r.case_id != id || r.signal != s || r.time_s != d.layout.time_s.back() || !r.apportioned()) continue;
        Bars b;
        b.title = signal_label(s).quantity + " at t = " + format_number(r.time_s) +
                  " s: share of variance per dispersed input";
        b.labels = sens.parameters;
        BarGroup first{"first-order index S_i", "#4e79a7", {}, {}, {}}, src2{"SRC^2", "#a0cbe8", {}, {}, {}};
        for (const auto& in : r.result.inputs) {
          first.value.push_back(in.first_order.estimate);
          first.low.push_back(in.first_order.low);
          first.high.push_back(in.first_order.high);
          const sweeps::Share sq = sweeps::squared_src(in);
          src2.value.push_back(sq.value);
          src2.low.push_back(sq.low);
          src2.high.push_back(sq.high);
        }
        b.groups = {first, src2};
        b.note = "R^2 of the linear fit " + format_number(r.result.r2.estimate, 3) + " [" +
                 format_number(r.result.r2.low, 3) + ", " + format_number(r.result.r2.high, 3) + "]: read " +
                 (r.result.linear() ? "SRC^2 (near-linear response)" : "the first-order indices (non-linear response)") +
                 "; " + r.grid + "; " + std::to_string(r.result.samples) + " samples.";
        sec.blocks.push_back(std::move(b));
      }
    rep.sections.push_back(std::move(sec));
  }
}

// ---- sweeps ---------------------------------------------------------------

void add_sweep_sections(Report& rep, const fs::path& store, const std::vector<batch::StoredVariant>& variants,
                        const reference::Catalog& catalog, const ReportOptions& opt) {
  fs::path csv = fs::path(store).replace_extension("").string() + ".summary.csv";
  if (!fs::exists(csv) && opt.data_dir) {
    csv = opt.out_dir / (store.stem().string() + ".summary.csv");
    batch::write_variant_summary(store, *opt.data_dir, catalog, csv);
  }
  const std::map<std::size_t, VariantVerdict> verdicts =
      fs::exists(csv) ? read_variant_summary(csv) : std::map<std::size_t, VariantVerdict>{};
  for (const std::string& id : batch::read_case_ids(store))
    rep.sections.push_back(
        sweep_section(store.filename().string(), batch::read_case_data(store, id), variants, verdicts, opt.signals,
                      opt.sweep_baseline));
}

// "01, 02, 03, 04, 06" -> "01-04, 06": runs of three or more consecutive SIMs
// as a range, so the overview's SIM column stays narrow.
std::string sim_list(const std::vector<std::string>& sims) {
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < sims.size();) {
    std::size_t j = i;
    auto number = [&](std::size_t k) { return std::atoi(sims[k].c_str()); };
    while (j + 1 < sims.size() && number(j + 1) == number(j) + 1 && number(j) > 0) ++j;
    if (j >= i + 2) parts.push_back(sims[i] + "\u2013" + sims[j]);
    else
      for (std::size_t k = i; k <= j; ++k) parts.push_back(sims[k]);
    i = j + 1;
  }
  return join(parts, ", ");
}

std::string setting_text(const std::vector<std::string>& names, const std::vector<std::string>& values) {
  std::vector<std::string> parts;
  for (std::size_t k = 0; k < names.size(); ++k) parts.push_back(names[k] + " " + values[k]);
  return join(parts, ", ");
}

// A run's grid point in words: the integrator and step, then only the axes
// off their defaults (most cases never move the trim or the upper atmosphere).
std::string grid_point_words(const batch::VariantRow& r) {
  std::vector<std::string> parts;
  for (const sweeps::GridAxis& axis : sweeps::kGridAxes)
    if (axis.id == sweeps::GridAxisId::Integrator || axis.id == sweeps::GridAxisId::Step ||
        r.grid[axis.id] != axis.default_value)
      parts.push_back(std::string(axis.label) + " " + r.grid[axis.id]);
  return join(parts, ", ");
}

}  // namespace

// ---- inputs ---------------------------------------------------------------

std::vector<IndependentCheckRow> read_checks_csv(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::invalid_argument(csv.string() + ": cannot open the independent checks");
  std::string line;
  std::getline(in, line);
  if (line != "case,check,quantity,value,tolerance,unit,verdict,tolerance_source,note")
    throw std::invalid_argument(csv.string() + ":1: not a sixdof checks file (header '" + line + "')");
  std::vector<IndependentCheckRow> out;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> f = io::split_csv_record(line);
    const std::string where = csv.string() + ":" + std::to_string(n);
    if (f.size() != 9) throw std::invalid_argument(where + ": expected 9 fields, found " + std::to_string(f.size()));
    auto number = [&](const std::string& cell) {
      if (cell.empty()) return std::nan("");
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (*end != '\0') throw std::invalid_argument(where + ": '" + cell + "' is not a number");
      return v;
    };
    out.push_back({f[0], f[1], f[2], number(f[3]), number(f[4]), f[5], f[6], f[7], f[8]});
  }
  return out;
}

ReportInputs gather_report_inputs(const std::vector<std::string>& paths, const reference::Catalog& catalog) {
  ReportInputs in;
  auto add_h5 = [&](const fs::path& f) {
    const RootAttributes a = read_root_attributes_h5(f);
    if (attribute(a, "kind") == "check") {
      // sixdof check's cases, one variant each (batch/case_runs_store.hpp).
      const batch::StoreReader store(f);
      const std::vector<batch::StoredVariant> variants = store.variants();
      for (std::size_t v = 0; v < variants.size(); ++v) {
        const batch::StoredVariant& sv = variants[v];
        const std::string status = sv.message.empty() ? batch::to_string(sv.status) : sv.message;
        in.cases.push_back({sv.row.case_id, f,
                            {{"case_id", sv.row.case_id},
                             {"run_settings", grid_point_words(sv.row)},
                             {"status", status}},
                            store.history(v), v});
      }
    } else if (!attribute(a, "format").empty()) {
      in.stores.push_back(f);
    } else if (const std::string id = attribute(a, "case_id"); !id.empty()) {
      in.cases.push_back({id, f, a, read_time_history_h5(f), std::nullopt});
    } else {
      throw std::invalid_argument(f.string() + ": neither a sixdof case file (case_id attribute) nor a batch store");
    }
  };
  auto add_checks_csv = [&](const fs::path& f) {
    const std::vector<IndependentCheckRow> rows = read_checks_csv(f);
    in.checks.insert(in.checks.end(), rows.begin(), rows.end());
  };
  auto add_explain = [&](const fs::path& f) {
    const std::vector<sweeps::ExplanationRow> rows = sweeps::read_explain_csv(f);
    in.explanations.insert(in.explanations.end(), rows.begin(), rows.end());
    in.have_explanations = true;
  };
  for (const std::string& s : paths) {
    const fs::path p(s);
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
        } else if (f.filename() == "checks.csv") {
          add_checks_csv(f);
        }
      }
      if (used == 0)
        throw std::invalid_argument(p.string() + ": no case files (*.h5), batch stores or explain.csv in this directory");
    } else if (!fs::exists(p)) {
      throw std::invalid_argument(p.string() + ": no such file or directory");
    } else if (p.extension() == ".h5") {
      add_h5(p);
    } else if (p.filename() == "checks.csv") {
      add_checks_csv(p);
    } else if (p.extension() == ".csv") {
      add_explain(p);
    } else {
      throw std::invalid_argument(p.string() + ": expected a check output directory, a .h5 store or an explain .csv");
    }
  }
  // Catalog order (atmos-01 .. orbit-...), which is also how 'check' runs them.
  std::map<std::string, std::size_t> order;
  for (std::size_t k = 0; k < catalog.all().size(); ++k) order[catalog.all()[k].id] = k;
  auto rank = [&](const std::string& id) { return order.count(id) ? order.at(id) : order.size(); };
  std::stable_sort(in.cases.begin(), in.cases.end(), [&](const CaseRun& a, const CaseRun& b) {
    return rank(a.case_id) != rank(b.case_id) ? rank(a.case_id) < rank(b.case_id) : a.case_id < b.case_id;
  });
  return in;
}

// ---- signal selection and resolution --------------------------------------

std::vector<std::string> plotted_signals(const std::vector<std::string>& available, const std::vector<std::string>& wanted,
                                         const std::vector<sweeps::ExplanationRow>& explanations,
                                         const std::string& case_id) {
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
  for (const sweeps::ExplanationRow& e : explanations) {
    if (e.case_id != case_id || !is_cause(e)) continue;
    auto [it, fresh] = best.try_emplace(e.explanation, fraction(e), e.signal);
    if (fresh) causes.push_back(e.explanation);
    else if (fraction(e) > it->second.first) it->second = {fraction(e), e.signal};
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

Resolution resolution_of(const std::vector<const std::vector<double>*>& series) {
  Resolution r;
  r.low = std::numeric_limits<double>::infinity();
  r.high = -r.low;
  for (const std::vector<double>* s : series)
    for (double v : *s)
      if (std::isfinite(v)) {
        r.low = std::min(r.low, v);
        r.high = std::max(r.high, v);
        r.max_abs = std::max(r.max_abs, std::abs(v));
      }
  if (!(r.high >= r.low)) r.low = r.high = 0.0;  // no finite value: nothing to plot either
  r.floor = reference::resolution_floor(r.max_abs);
  return r;
}

double max_abs(const std::vector<std::vector<double>>& differences) {
  double m = 0.0;
  for (const auto& d : differences)
    for (double v : d)
      if (std::isfinite(v)) m = std::max(m, std::abs(v));
  return m;
}

std::string unresolved_line(const std::string& signal, const std::string& stored_unit, const Resolution& r,
                            const std::string& whose) {
  // The value it is constant at, rounded to the floor: 1e-18 reads as 0.
  const double mid = 0.5 * (r.low + r.high);
  const double shown = std::abs(mid) <= r.floor ? 0.0 : mid;
  const std::string unit = readable_unit(signal, stored_unit);
  return axis_label(signal) + ": " + format_number(shown, 10) + " " + unit + " for " + whose +
         " to within the resolution floor " + format_number(r.floor, 2) + " " + unit + " (values spread by " +
         format_number(r.spread(), 2) + ")";
}

// ---- overview -------------------------------------------------------------

std::string explanation_in_words(const std::vector<sweeps::ExplanationRow>& rows, const std::string& case_id) {
  std::vector<std::string> parts;
  bool summaries = false;
  for (const sweeps::ExplanationRow& e : rows) {
    if (e.case_id != case_id) continue;
    if (e.sim == "-") {
      parts.push_back(e.explanation);  // "skipped: <reason>"
      summaries = true;
    } else if (e.signal == "all") {
      // The summary lists the named causes with their signal counts, then
      // the unexplained and insignificant counts: the causes are the words.
      std::vector<std::string> named;
      std::istringstream items(e.explanation);
      for (std::string item; std::getline(items, item, ';');) {
        while (!item.empty() && item.front() == ' ') item.erase(0, 1);
        if (item.rfind("not explained", 0) != 0 && item.rfind("no significant difference", 0) != 0 && !item.empty())
          named.push_back(item);
      }
      parts.push_back("SIM " + e.sim + ": " + (named.empty() ? std::string("not explained") : join(named, "; ")));
      summaries = true;
    }
  }
  if (summaries) return join(parts, " | ");
  // No summary rows (a hand-written table): each cause once, by SIM.
  std::set<std::string> seen;
  for (const sweeps::ExplanationRow& e : rows) {
    if (e.case_id != case_id || !is_cause(e) || !seen.insert(e.sim + "|" + e.explanation).second) continue;
    double best = fraction(e);
    std::string signal = e.signal;
    for (const sweeps::ExplanationRow& o : rows)
      if (o.case_id == case_id && o.sim == e.sim && o.explanation == e.explanation && fraction(o) > best) {
        best = fraction(o);
        signal = o.signal;
      }
    parts.push_back("SIM " + e.sim + ": " + e.explanation + " (" + signal + ", " + format_number(100 * best, 3) + " %)");
  }
  return join(parts, "; ");
}

OverviewRow overview_row(const reference::CaseComparison& cmp, const std::string& title,
                         const std::vector<sweeps::ExplanationRow>& explanations) {
  OverviewRow r;
  r.case_id = cmp.case_id;
  r.title = title;
  r.has_reference = cmp.has_reference;
  r.sims = cmp.sim_ids.empty() ? "none" : sim_list(cmp.sim_ids);
  r.inside = cmp.count(Verdict::Inside);
  r.outside = cmp.count(Verdict::Outside);
  r.no_family = cmp.count(Verdict::NoFamily);
  if (const reference::SignalComparison* w = cmp.worst()) {
    r.worst_signal = w->signal;
    r.worst_ratio = w->nearest_dev / w->tolerance;
  }
  r.explanation = explanation_in_words(explanations, cmp.case_id);
  return r;
}

void add_checks(OverviewRow& r, const std::vector<IndependentCheckRow>& checks) {
  for (const IndependentCheckRow& k : checks) {
    if (k.case_id != r.case_id || k.check == "not checked") continue;
    r.has_checks = true;
    if (k.check == "error") continue;  // counted by neither: the case section says why
    (k.verdict == "pass" ? r.checks_passed : r.checks_failed) += 1;
    // A ratio that is not a number (0 / 0, a NaN value): nil for a pass, the worst for a fail.
    double ratio = k.value / k.tolerance;
    if (std::isnan(ratio)) ratio = k.verdict == "pass" ? 0.0 : std::numeric_limits<double>::infinity();
    if (r.worst_check.empty() || ratio > r.worst_check_ratio) {
      r.worst_check = k.check;
      r.worst_check_ratio = ratio;
    }
  }
}

Table overview_table(const std::vector<OverviewRow>& rows) {
  Table t;
  t.caption = "Overview: sixdof against the NESC family per case (signals inside / outside the family's "
              "tolerance, or published by a single SIM); the worst signal's deviation in tolerances. Orbital "
              "cases: their independent checks passed / failed, the worst check's value in tolerances";
  t.header = {"case", "title", "SIMs", "inside", "outside", "no family", "worst signal", "deviation / tolerance",
              "explanation"};
  for (const OverviewRow& r : rows) {
    if (r.has_reference)
      t.rows.push_back({r.case_id, r.title, r.sims, std::to_string(r.inside), std::to_string(r.outside),
                        std::to_string(r.no_family), r.worst_signal.empty() ? "-" : axis_label(r.worst_signal),
                        r.worst_signal.empty() ? "-" : format_number(r.worst_ratio, 3), r.explanation});
    else if (r.has_checks)  // orbital: the counts are checks passed / failed, not signals
      t.rows.push_back({r.case_id, r.title, "none: independent checks",
                        std::to_string(r.checks_passed) + " checks pass",
                        std::to_string(r.checks_failed) + " checks fail", "-",
                        r.worst_check.empty() ? "-" : "check: " + r.worst_check,
                        r.worst_check.empty() ? "-" : format_number(r.worst_check_ratio, 3), r.explanation});
    else
      t.rows.push_back({r.case_id, r.title, r.sims, "-", "-", "-", "-", "-", r.explanation});
    t.row_link.push_back(r.case_id);
    t.row_class.push_back(r.outside > 0 || r.checks_failed > 0 ? "outside" : "");
  }
  return t;
}

// ---- sweeps ---------------------------------------------------------------

std::map<std::size_t, VariantVerdict> read_variant_summary(const fs::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::invalid_argument(csv.string() + ": cannot open the variant summary");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head = io::split_csv_record(line);
  auto col = [&](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    return it == head.end() ? -1L : static_cast<long>(it - head.begin());
  };
  const long cv = col("variant"), cs = col("status"), ci = col("signals_inside"), co = col("signals_outside"),
             cw = col("worst_signal"), cr = col("worst_deviation_over_tolerance");
  if (cv < 0 || cs < 0)
    throw std::invalid_argument(csv.string() + ":1: not a sixdof variant summary (no variant and status columns)");
  std::map<std::size_t, VariantVerdict> out;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    const std::vector<std::string> f = io::split_csv_record(line);
    auto at = [&](long c) { return c >= 0 && static_cast<std::size_t>(c) < f.size() ? f[static_cast<std::size_t>(c)] : std::string(); };
    VariantVerdict v;
    v.status = at(cs);
    try {
      const std::size_t index = std::stoul(at(cv));
      if (!at(ci).empty() && !at(co).empty()) {
        v.has_verdict = true;
        v.inside = std::stoul(at(ci));
        v.outside = std::stoul(at(co));
        v.worst_signal = at(cw);
        v.worst_ratio = at(cr).empty() ? 0.0 : std::stod(at(cr));
      }
      out[index] = v;
    } catch (const std::exception&) {
      throw std::invalid_argument(csv.string() + ":" + std::to_string(n) + ": not a number");
    }
  }
  return out;
}

const std::vector<std::string> kGridSettings = [] {
  std::vector<std::string> labels;  // the axis table's (sweeps/grid_axes.hpp)
  for (const sweeps::GridAxis& axis : sweeps::kGridAxes) labels.push_back(axis.label);
  return labels;
}();

std::vector<std::string> grid_values(const batch::VariantRow& r) {
  return {r.grid.values().begin(), r.grid.values().end()};
}

SweepAxes sweep_axes(const std::vector<batch::VariantRow>& rows) {
  SweepAxes a;
  for (std::size_t k = 0; k < kGridSettings.size(); ++k) {
    std::vector<std::string> distinct;
    for (const batch::VariantRow& r : rows) {
      const std::string v = grid_values(r)[k];
      if (std::find(distinct.begin(), distinct.end(), v) == distinct.end()) distinct.push_back(v);
    }
    if (distinct.size() > 1) {
      a.varied.push_back(kGridSettings[k]);
      a.values.push_back(distinct);
    } else if (!distinct.empty() && distinct.front() != sweeps::kGridAxes[k].default_value) {
      a.fixed.push_back(kGridSettings[k]);
      a.fixed_values.push_back(distinct.front());
    }
  }
  return a;
}

std::size_t choose_baseline(const std::vector<std::size_t>& variants, const std::vector<batch::StoredVariant>& all,
                            const std::map<std::size_t, VariantVerdict>& verdicts) {
  auto order = [](const std::string& integrator) {
    try {
      return integrator_order(integrator_from_name(integrator));
    } catch (const std::invalid_argument&) {
      return 0;  // a name this build does not know ranks last
    }
  };
  std::optional<std::size_t> best;
  auto better = [&](std::size_t a, std::size_t b) {  // a strictly better than b
    const auto ia = verdicts.find(a), ib = verdicts.find(b);
    const bool va = ia != verdicts.end() && ia->second.has_verdict, vb = ib != verdicts.end() && ib->second.has_verdict;
    if (va != vb) return va;
    if (va) {
      const VariantVerdict &x = ia->second, &y = ib->second;
      if (x.inside != y.inside) return x.inside > y.inside;
      if (x.outside != y.outside) return x.outside < y.outside;
    }
    // Among equals, the most accurate integration: the highest order, then
    // the smallest step (adaptive schemes: the first step, of no weight).
    const batch::VariantRow &ra = all.at(a).row, &rb = all.at(b).row;
    const std::string &ia_name = ra.grid[sweeps::GridAxisId::Integrator], &ib_name = rb.grid[sweeps::GridAxisId::Integrator];
    if (order(ia_name) != order(ib_name)) return order(ia_name) > order(ib_name);
    const double ha = sweeps::grid_number(ra.grid[sweeps::GridAxisId::Step]),
                 hb = sweeps::grid_number(rb.grid[sweeps::GridAxisId::Step]);
    if (ha != hb) return ha < hb;
    return va && ia->second.worst_ratio < ib->second.worst_ratio;
  };
  for (std::size_t v : variants)
    if (all.at(v).status == batch::VariantStatus::Ok && (!best || better(v, *best))) best = v;
  if (!best) throw std::invalid_argument("no successful variant to take as the sweep's baseline");
  return *best;
}

Section sweep_section(const std::string& store_name, const batch::CaseData& d,
                      const std::vector<batch::StoredVariant>& variants,
                      const std::map<std::size_t, VariantVerdict>& verdicts, const std::vector<std::string>& wanted,
                      std::optional<std::size_t> baseline) {
  Section sec;
  const std::string& id = d.layout.case_id;
  sec.id = store_name.substr(0, store_name.rfind('.')) + "-" + id;
  sec.title = store_name + ": " + id + " (sweep)";
  std::vector<std::size_t> index;  // store variant of each row
  std::vector<batch::VariantRow> rows;
  std::size_t ok = 0, failed = 0;
  for (std::int64_t v : d.variant_of_row) {
    index.push_back(static_cast<std::size_t>(v));
    const batch::StoredVariant& sv = variants.at(index.back());
    rows.push_back(sv.row);
    ok += sv.status == batch::VariantStatus::Ok;
    failed += sv.status == batch::VariantStatus::Failed;
  }
  const SweepAxes axes = sweep_axes(rows);
  if (ok == 0) {  // nothing to take differences from: the count alone
    sec.blocks.push_back(Paragraph{std::to_string(rows.size()) + " variants, none successful (" +
                                   std::to_string(failed) + " failed): no baseline, nothing plotted."});
    return sec;
  }
  std::size_t base = 0;
  bool chosen = false;
  if (baseline && std::find(index.begin(), index.end(), *baseline) != index.end()) {
    base = *baseline;
  } else {
    base = choose_baseline(index, variants, verdicts);
    chosen = true;
  }
  const std::size_t base_row = static_cast<std::size_t>(std::find(index.begin(), index.end(), base) - index.begin());
  std::vector<std::size_t> varied_k;  // positions in kGridSettings of the varied settings
  for (std::size_t k = 0; k < kGridSettings.size(); ++k)
    if (std::find(axes.varied.begin(), axes.varied.end(), kGridSettings[k]) != axes.varied.end()) varied_k.push_back(k);
  auto varied_values = [&](std::size_t row) {
    std::vector<std::string> v;
    const std::vector<std::string> all = grid_values(rows[row]);
    for (std::size_t k : varied_k) v.push_back(all[k]);
    return v;
  };
  const std::vector<std::string> base_values = varied_values(base_row);
  sec.blocks.push_back(Paragraph{std::to_string(rows.size()) + " variants, " + std::to_string(ok) + " ok, " +
                                 std::to_string(failed) + " failed. Varied: " +
                                 (axes.varied.empty() ? std::string("none") : join(axes.varied, ", ")) +
                                 ". Fixed for every variant: " +
                                 (axes.fixed.empty() ? std::string("")
                                                     : setting_text(axes.fixed, axes.fixed_values) + "; ") +
                                 "every other axis at its default."});
  sec.blocks.push_back(Paragraph{
      "Baseline: variant " + std::to_string(base) + " (" + setting_text(axes.varied, base_values) + ")" +
      (chosen ? std::string(", the successful variant with the most signals inside the NESC family and the fewest "
                            "outside, then the highest integrator order and the smallest step.")
              : std::string(", as asked.")) +
      " The plots show each other variant's difference from it.",
      true});
  {
    Table t;
    t.caption = "Verdicts per variant (" + store_name.substr(0, store_name.rfind('.')) +
                ".summary.csv): signals inside / outside the NESC family, the worst signal's deviation in tolerances";
    t.header = {"variant"};
    for (const std::string& a : axes.varied) t.header.push_back(a);
    for (const char* h : {"status", "inside", "outside", "worst signal", "deviation / tolerance"}) t.header.push_back(h);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      std::vector<std::string> cells{std::to_string(index[r]) + (index[r] == base ? " (baseline)" : "")};
      for (const std::string& v : varied_values(r)) cells.push_back(v);
      const auto it = verdicts.find(index[r]);
      const std::string status = batch::to_string(variants[index[r]].status);
      cells.push_back(status);
      if (it != verdicts.end() && it->second.has_verdict) {
        cells.push_back(std::to_string(it->second.inside));
        cells.push_back(std::to_string(it->second.outside));
        cells.push_back(it->second.worst_signal.empty() ? "-" : axis_label(it->second.worst_signal));
        cells.push_back(format_number(it->second.worst_ratio, 3));
      } else {
        for (int k = 0; k < 4; ++k) cells.push_back("-");
      }
      t.rows.push_back(std::move(cells));
      t.row_class.push_back(index[r] == base ? "baseline"
                            : variants[index[r]].status == batch::VariantStatus::Failed ? "failed"
                            : it != verdicts.end() && it->second.outside > 0 ? "outside"
                                                                             : "");
    }
    sec.blocks.push_back(std::move(t));
  }
  // Styles: with two or more varied settings the first picks the colour and
  // the others the dash pattern, so "rk4" is one colour at every step; with
  // one, colours cycle and then dashes.
  auto style = [&](std::size_t row) -> std::pair<std::string, std::string> {
    const std::vector<std::string> v = varied_values(row);
    if (axes.values.size() >= 2) {
      const auto c = static_cast<std::size_t>(std::find(axes.values[0].begin(), axes.values[0].end(), v[0]) - axes.values[0].begin());
      std::size_t rest = 0;
      for (std::size_t k = 1; k < axes.values.size(); ++k)
        rest = rest * axes.values[k].size() +
               static_cast<std::size_t>(std::find(axes.values[k].begin(), axes.values[k].end(), v[k]) - axes.values[k].begin());
      return {series_color(c), series_dash(rest * kSeriesColors)};
    }
    return {series_color(row), series_dash(row)};
  };
  const std::size_t T = d.layout.time_s.size();
  std::vector<Paragraph> unresolved;
  for (const std::string& s : plotted_signals(d.layout.signals, wanted, {}, id)) {
    const auto k = static_cast<std::size_t>(std::find(d.layout.signals.begin(), d.layout.signals.end(), s) -
                                            d.layout.signals.begin());
    const std::string& unit = d.layout.units[k];  // as stored: angles wrap by it
    const std::string shown_unit = readable_unit(s, unit);
    auto values = [&](std::size_t row) {
      return std::vector<double>(d.values[k].begin() + static_cast<long>(row * T),
                                 d.values[k].begin() + static_cast<long>((row + 1) * T));
    };
    const std::vector<double> ref = values(base_row);
    const double period = reference::wrap_period(unit);
    Plot p = time_plot(signal_label(s).quantity + ": difference from the baseline", s, true);
    std::vector<std::vector<double>> devs;
    std::vector<std::vector<double>> all_values;
    for (std::size_t r = 0; r < rows.size(); ++r) all_values.push_back(values(r));
    std::vector<const std::vector<double>*> pooled;
    for (const auto& v : all_values) pooled.push_back(&v);
    const Resolution res = resolution_of(pooled);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (r == base_row) continue;
      devs.push_back(differences(all_values[r], ref, period));
      const auto [color, dash] = style(r);
      p.lines.push_back({std::to_string(index[r]) + ": " + join(varied_values(r), ", "), d.layout.time_s, devs.back(),
                         color, 1.2, dash});
    }
    if (!res.resolved()) {
      unresolved.push_back({unresolved_line(s, unit, res, "every variant"), true});
      continue;
    }
    if (const double worst = max_abs(devs); worst <= res.floor) {
      unresolved.push_back({axis_label(s) + ": every variant equals the baseline to within the resolution floor " +
                                format_number(res.floor, 2) + " " + shown_unit + " (largest difference " +
                                format_number(worst, 2) + ")",
                            true});
      continue;
    }
    // Beside it |difference| on a log axis: the worst variant sets the
    // linear plot's range, the log plot shows the others' orders of magnitude.
    Plot lg = p;
    lg.title = signal_label(s).quantity + ": |difference| from the baseline (log; below the floor drawn at it)";
    lg.y_label = "|\u0394| " + axis_label(s);
    lg.log_floor = res.floor;
    sec.blocks.push_back(std::move(p));
    sec.blocks.push_back(std::move(lg));
  }
  if (!unresolved.empty()) {
    sec.blocks.push_back(Paragraph{"At the store's resolution (not plotted):", true});
    for (Paragraph& p : unresolved) sec.blocks.push_back(std::move(p));
  }
  return sec;
}

// ---- the whole report -----------------------------------------------------

Report build_report(const ReportInputs& inputs, const reference::Catalog& catalog, const ReportOptions& opt) {
  Report rep;
  rep.title = "sixdof report";
  {
    std::ostringstream p;
    p << opt.provenance << (opt.provenance.empty() ? "" : "; ") << inputs.cases.size() << " case run(s), "
      << inputs.stores.size() << " batch store(s), " << inputs.explanations.size() << " explanation row(s); NESC data: "
      << (opt.data_dir ? opt.data_dir->string() : std::string("none")) << ".";
    rep.intro.push_back({p.str()});
    rep.intro.push_back({"Per case: sixdof (black, dashed) over-plotted on every SIM that publishes the signal; "
                         "the difference of each from the SIM consensus (the pointwise median of the SIMs, "
                         "docs/comparison.md) with the family envelope (the spread of the agreeing SIMs) shaded; "
                         "the family verdicts and the explanation table. Sweeps: each variant's difference from "
                         "the baseline variant and the verdicts per variant. Monte-Carlo stores: the 1-99 % band "
                         "of the samples and the share of variance per dispersed input (docs/report.md).",
                         true});
  }
  std::vector<OverviewRow> overview;
  std::set<std::string> with_section;
  std::vector<Section> cases;
  for (const CaseRun& c : inputs.cases) {
    CaseResult r = case_section(c, catalog, opt, inputs);
    cases.push_back(std::move(r.section));
    overview.push_back(std::move(r.overview));
    with_section.insert(c.case_id);
  }
  // Explanation rows of cases that have no run here: the table alone.
  std::vector<std::string> extra;
  for (const sweeps::ExplanationRow& e : inputs.explanations)
    if (!with_section.count(e.case_id) && std::find(extra.begin(), extra.end(), e.case_id) == extra.end())
      extra.push_back(e.case_id);
  for (const std::string& id : extra) {
    Section sec;
    sec.id = id;
    sec.title = id + " (explanation table only)";
    sec.blocks.push_back(explanation_table(inputs.explanations, id));
    cases.push_back(std::move(sec));
  }
  if (!overview.empty()) {
    Section sec;
    sec.id = "overview";
    sec.title = "Overview";
    sec.blocks.push_back(overview_table(overview));
    rep.sections.push_back(std::move(sec));
  }
  for (Section& s : cases) rep.sections.push_back(std::move(s));
  for (const fs::path& store : inputs.stores) {
    const std::vector<batch::StoredVariant> variants = batch::read_variants(store);
    const bool mc = std::any_of(variants.begin(), variants.end(), [](const auto& v) { return v.row.sample >= 0; });
    if (mc) add_monte_carlo_sections(rep, store, variants, opt);
    else add_sweep_sections(rep, store, variants, catalog, opt);
  }
  return rep;
}

}  // namespace sixdof::report
