#include "reference/comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "io/csv.hpp"
#include "reference/nesc_csv.hpp"

namespace sixdof::reference {

namespace {

// The three constants of the method (docs/comparison.md). Stated once, not tuned.
constexpr double kOutlierFactor = 10.0;  // order-of-magnitude separation from the typical D
constexpr double kRelativeFloor = 1e-9;  // printed precision / double arithmetic
constexpr double kAbsoluteFloor = 1e-12; // signals that are identically ~0

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  if (v.size() % 2 == 1) return v[mid];
  const double upper = v[mid];
  const double lower = *std::max_element(v.begin(), v.begin() + mid);
  return 0.5 * (lower + upper);
}

void check_history(const TimeHistory& th, const std::string& what) {
  if (th.names.size() != th.columns.size())
    throw std::invalid_argument(what + ": names and columns differ in number");
  for (std::size_t k = 0; k < th.columns.size(); ++k)
    if (th.columns[k].size() != th.time_s.size())
      throw std::invalid_argument(what + ": column " + th.names[k] + " has " +
                                  std::to_string(th.columns[k].size()) + " samples, time has " +
                                  std::to_string(th.time_s.size()));
  for (std::size_t i = 1; i < th.time_s.size(); ++i)
    if (!(th.time_s[i] > th.time_s[i - 1]))
      throw std::invalid_argument(what + ": time does not increase at sample " +
                                  std::to_string(i));
}

struct Member {
  const std::string* sim;
  const TimeHistory* th;
  long col;
  double interval;
};

// The family of one signal on its grid (docs/comparison.md §2-4): what
// compare_signal judges against and what the report plots.
FamilySeries family_on_grid(const std::string& signal, const std::vector<Member>& members, double& coarse) {
  FamilySeries f;
  f.signal = signal;
  {
    const TimeHistory& first = *members.front().th;
    const auto c = static_cast<std::size_t>(members.front().col);
    f.unit = c < first.units.size() && !first.units[c].empty() ? first.units[c] : unit_from_name(signal);
  }
  const double period = wrap_period(f.unit);
  const std::size_t n = members.size();
  for (const Member& m : members) f.sims.push_back(*m.sim);
  f.values.resize(n);
  f.stamps.resize(n);
  f.agreeing.assign(n, true);
  f.dev_from_median.assign(n, 0.0);

  // Comparison grid: the time stamps of the coarsest record (lowest SIM number
  // among equally coarse ones, so the grid carries clean stamps), kept where
  // every SIM has a sample within half the coarsest interval.
  coarse = 0.0;
  for (const Member& m : members) coarse = std::max(coarse, m.interval);
  std::size_t ref = 0;
  while (members[ref].interval < coarse * (1.0 - 1e-3)) ++ref;
  const double max_gap = 0.5 * coarse;
  const std::vector<double>& ref_t = members[ref].th->time_s;
  std::vector<std::vector<long>> idx(n);
  for (std::size_t j = 0; j < n; ++j)
    idx[j] = nearest_indices(ref_t, members[j].th->time_s, max_gap);

  auto& x = f.values;
  for (std::size_t g = 0; g < ref_t.size(); ++g) {
    bool all = true;
    for (std::size_t j = 0; j < n && all; ++j) all = idx[j][g] >= 0;
    if (!all) continue;
    f.time_s.push_back(ref_t[g]);
    for (std::size_t j = 0; j < n; ++j) {
      const auto i = static_cast<std::size_t>(idx[j][g]);
      x[j].push_back(members[j].th->columns[members[j].col][i]);
      f.stamps[j].push_back(members[j].th->time_s[i]);
    }
  }
  const std::size_t G = f.time_s.size();
  if (G == 0) return f;

  // Pointwise median; angles are first unwrapped next to SIM 0's value so
  // that 179.9 and -179.9 have a median near 180, not near 0.
  f.median.resize(G);
  std::vector<double> column(n);
  for (std::size_t g = 0; g < G; ++g) {
    for (std::size_t j = 0; j < n; ++j)
      column[j] = period > 0 ? x[0][g] + difference(x[j][g], x[0][g], period) : x[j][g];
    f.median[g] = median(column);
  }
  double max_med = 0.0;
  for (std::size_t g = 0; g < G; ++g) max_med = std::max(max_med, std::abs(f.median[g]));
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t g = 0; g < G; ++g)
      f.dev_from_median[j] = std::max(f.dev_from_median[j], std::abs(difference(x[j][g], f.median[g], period)));

  // Outlier rule. The floor here comes from the median series because the
  // agreeing set (which defines F proper) is not known yet.
  if (n >= 3) {
    const double typical = median(f.dev_from_median);
    const double floor_med = resolution_floor(max_med);
    for (std::size_t j = 0; j < n; ++j)
      f.agreeing[j] = !(f.dev_from_median[j] > kOutlierFactor * typical && f.dev_from_median[j] > floor_med);
  }
  return f;
}

SignalComparison compare_signal(const std::string& signal, const std::vector<Member>& members,
                                const TimeHistory& ours, long ours_col, double ours_interval) {
  double coarse = 0.0;
  const FamilySeries fam = family_on_grid(signal, members, coarse);
  SignalComparison sc;
  sc.signal = signal;
  sc.unit = fam.unit;
  sc.family_spread = sc.floor = sc.tolerance = sc.nearest_dev = sc.t_at_spread = kNaN;
  sc.grid_points = sc.uncovered = 0;
  const double period = wrap_period(sc.unit);
  const std::size_t n = members.size();
  for (const Member& m : members) sc.sims.push_back({*m.sim, kNaN, kNaN, true, kNaN});
  const std::vector<double>& grid_t = fam.time_s;
  const auto& x = fam.values;
  const auto& xt = fam.stamps;
  const std::size_t G = grid_t.size();
  sc.grid_points = G;
  if (G == 0) {
    sc.verdict = ours_col < 0 ? SignalComparison::Verdict::NotRecorded
                              : SignalComparison::Verdict::NoFamily;
    return sc;
  }
  for (std::size_t j = 0; j < n; ++j) {
    sc.sims[j].dev_from_median = fam.dev_from_median[j];
    sc.sims[j].agreeing = fam.agreeing[j];
  }
  std::vector<std::size_t> agree;
  for (std::size_t j = 0; j < n; ++j)
    if (sc.sims[j].agreeing) agree.push_back(j);

  double max_x = 0.0;
  for (std::size_t j : agree)
    for (double v : x[j]) max_x = std::max(max_x, std::abs(v));
  sc.floor = resolution_floor(max_x);

  const bool family = agree.size() >= 2;
  if (family) {
    double w = -1.0;
    for (std::size_t a = 0; a < agree.size(); ++a)
      for (std::size_t b = a + 1; b < agree.size(); ++b)
        for (std::size_t g = 0; g < G; ++g) {
          const double d = std::abs(difference(x[agree[a]][g], x[agree[b]][g], period));
          if (d > w) {
            w = d;
            sc.t_at_spread = grid_t[g];
            sc.spread_pair = *members[agree[a]].sim + "/" + *members[agree[b]].sim;
          }
        }
    sc.family_spread = w;
    sc.tolerance = std::max(w, sc.floor);
  }

  if (ours_col < 0) {
    sc.verdict = SignalComparison::Verdict::NotRecorded;
    return sc;
  }

  // Ours against every SIM, at that SIM's own grid samples.
  const double ours_gap = 0.5 * std::max(coarse, ours_interval);
  const std::vector<double>& ours_x = ours.columns[ours_col];
  for (std::size_t j = 0; j < n; ++j) {
    const std::vector<long> oi = nearest_indices(xt[j], ours.time_s, ours_gap);
    std::size_t missing = 0;
    double dev = -1.0, t_max = kNaN;
    for (std::size_t g = 0; g < G; ++g) {
      if (oi[g] < 0) {
        ++missing;
        continue;
      }
      const double d = std::abs(difference(ours_x[oi[g]], x[j][g], period));
      if (!std::isfinite(d)) {  // a blown-up run: first non-finite value wins
        if (!std::isinf(dev)) {
          dev = std::numeric_limits<double>::infinity();
          t_max = grid_t[g];
        }
      } else if (d > dev) {
        dev = d;
        t_max = grid_t[g];
      }
    }
    sc.sims[j].max_abs_dev = dev < 0 ? kNaN : dev;
    sc.sims[j].t_at_max = t_max;
    sc.uncovered = std::max(sc.uncovered, missing);
  }

  // Nearest SIM: among the agreeing ones when there is a family.
  std::optional<std::size_t> best;
  for (std::size_t j = 0; j < n; ++j) {
    if (family && !sc.sims[j].agreeing) continue;
    const double d = sc.sims[j].max_abs_dev;
    if (!best || (!std::isnan(d) && (std::isnan(sc.sims[*best].max_abs_dev) ||
                                     d < sc.sims[*best].max_abs_dev)))
      best = j;
  }
  sc.nearest_sim = sc.sims[*best].sim;
  sc.nearest_dev = sc.sims[*best].max_abs_dev;

  if (!family)
    sc.verdict = SignalComparison::Verdict::NoFamily;
  else if (sc.uncovered == 0 && sc.nearest_dev <= sc.tolerance)
    sc.verdict = SignalComparison::Verdict::Inside;
  else
    sc.verdict = SignalComparison::Verdict::Outside;
  return sc;
}

struct SortedSim {
  const std::string* sim;
  const TimeHistory* th;
  double interval;
};

// The SIM records sorted by SIM number, checked, with their record intervals.
std::vector<SortedSim> sort_sims(const std::string& label,
                                 const std::vector<std::pair<std::string, TimeHistory>>& sims) {
  std::vector<SortedSim> sorted;
  for (const auto& s : sims) {
    check_history(s.second, label + " SIM " + s.first);
    sorted.push_back({&s.first, &s.second, record_interval(s.second.time_s)});
  }
  std::stable_sort(sorted.begin(), sorted.end(), [](const SortedSim& a, const SortedSim& b) { return *a.sim < *b.sim; });
  return sorted;
}

std::vector<Member> members_of(const std::string& name, const std::vector<SortedSim>& sorted) {
  std::vector<Member> members;
  for (const SortedSim& s : sorted)
    if (const long col = s.th->find(name); col >= 0) members.push_back({s.sim, s.th, col, s.interval});
  return members;
}

std::string number(double v) { return std::isnan(v) ? std::string() : io::shortest_number(v); }

std::string sci(double v, int width) {
  char buf[64];
  if (std::isnan(v))
    std::snprintf(buf, sizeof buf, "%*s", width, "-");
  else
    std::snprintf(buf, sizeof buf, "%*.3e", width, v);
  return buf;
}

}  // namespace

double resolution_floor(double max_abs) { return kRelativeFloor * max_abs + kAbsoluteFloor; }

double wrap_period(std::string_view unit) {
  if (unit == "deg") return 360.0;
  if (unit == "rad") return 2.0 * std::numbers::pi;
  return 0.0;
}

double difference(double a, double b, double period) {
  const double d = a - b;
  if (!(period > 0) || !std::isfinite(d)) return d;
  // floor() is 0 for |d| < period/2, so small differences come back bit-exact.
  return d - period * std::floor((d + 0.5 * period) / period);
}

double record_interval(const std::vector<double>& time_s) {
  if (time_s.size() < 2) return 0.0;
  std::vector<double> dt(time_s.size() - 1);
  for (std::size_t i = 1; i < time_s.size(); ++i) dt[i - 1] = time_s[i] - time_s[i - 1];
  return median(std::move(dt));
}

std::vector<long> nearest_indices(const std::vector<double>& at, const std::vector<double>& from,
                                  double max_gap) {
  std::vector<long> out(at.size(), -1);
  if (from.empty()) return out;
  std::size_t j = 0;  // last index with from[j] <= t (or 0); monotone since `at` increases
  for (std::size_t i = 0; i < at.size(); ++i) {
    const double t = at[i];
    while (j + 1 < from.size() && from[j + 1] <= t) ++j;
    std::size_t k = j;
    if (j + 1 < from.size() && std::abs(from[j + 1] - t) < std::abs(from[j] - t)) k = j + 1;
    if (std::abs(from[k] - t) <= max_gap) out[i] = static_cast<long>(k);
  }
  return out;
}

std::optional<double> sample_at(const TimeHistory& th, long col, double t, double max_gap) {
  if (col < 0 || static_cast<std::size_t>(col) >= th.columns.size() || th.time_s.empty())
    return std::nullopt;
  const auto& ts = th.time_s;
  const auto it = std::lower_bound(ts.begin(), ts.end(), t);
  std::size_t k = static_cast<std::size_t>(it - ts.begin());
  if (k == ts.size() || (k > 0 && std::abs(ts[k - 1] - t) <= std::abs(ts[k] - t))) --k;
  if (!(std::abs(ts[k] - t) <= max_gap)) return std::nullopt;
  return th.columns[col].at(k);
}

const char* to_string(SignalComparison::Verdict v) {
  switch (v) {
    case SignalComparison::Verdict::Inside: return "inside";
    case SignalComparison::Verdict::Outside: return "outside";
    case SignalComparison::Verdict::NoFamily: return "single SIM";
    case SignalComparison::Verdict::NotRecorded: return "not recorded";
  }
  return "?";
}

std::size_t CaseComparison::count(SignalComparison::Verdict v) const {
  return static_cast<std::size_t>(std::count_if(
      signals.begin(), signals.end(), [v](const SignalComparison& s) { return s.verdict == v; }));
}

bool CaseComparison::all_inside() const {
  return has_reference && count(SignalComparison::Verdict::Inside) > 0 &&
         count(SignalComparison::Verdict::Outside) == 0;
}

const SignalComparison* CaseComparison::worst() const {
  const SignalComparison* w = nullptr;
  double ratio = 0.0;  // a signal matching the family exactly (ratio 0) is nobody's worst
  for (const SignalComparison& sc : signals)
    if (sc.tolerance > 0.0 && sc.nearest_dev / sc.tolerance > ratio) {
      ratio = sc.nearest_dev / sc.tolerance;
      w = &sc;
    }
  return w;
}

CaseComparison compare_case(const std::string& case_id, const TimeHistory& ours,
                            const std::vector<std::pair<std::string, TimeHistory>>& sims) {
  CaseComparison cc;
  cc.case_id = case_id;
  cc.has_reference = !sims.empty();
  if (sims.empty()) return cc;

  check_history(ours, "case " + case_id + " ours");
  const std::vector<SortedSim> sorted = sort_sims("case " + case_id, sims);
  for (const SortedSim& s : sorted) cc.sim_ids.push_back(*s.sim);

  std::vector<std::string> signals;
  for (const SortedSim& s : sorted)
    for (const std::string& name : s.th->names)
      if (std::find(signals.begin(), signals.end(), name) == signals.end())
        signals.push_back(name);

  const double ours_interval = record_interval(ours.time_s);
  for (const std::string& name : signals) {
    cc.signals.push_back(compare_signal(name, members_of(name, sorted), ours, ours.find(name), ours_interval));
  }
  return cc;
}

FamilySeries family_series(const std::string& signal,
                           const std::vector<std::pair<std::string, TimeHistory>>& sims) {
  const std::vector<SortedSim> sorted = sort_sims("signal " + signal, sims);
  const std::vector<Member> members = members_of(signal, sorted);
  if (members.empty()) {
    FamilySeries f;
    f.signal = signal;
    f.unit = unit_from_name(signal);
    return f;
  }
  double coarse = 0.0;
  FamilySeries f = family_on_grid(signal, members, coarse);
  f.grid_interval_s = coarse;
  return f;
}

void write_summary_csv(std::ostream& out, const std::vector<CaseComparison>& cases) {
  out << "case,signal,unit,sim,max_abs_dev,t_at_max,agreeing,nearest_sim,nearest_dev,"
         "family_spread,tolerance,verdict,floor,dev_from_median,grid_points,uncovered\n";
  for (const CaseComparison& cc : cases) {
    if (!cc.has_reference) {
      out << io::csv_field(cc.case_id) << ",,,,,,,,,,,no reference,,,,\n";
      continue;
    }
    for (const SignalComparison& sc : cc.signals)
      for (const SimDeviation& sd : sc.sims)
        out << io::csv_field(cc.case_id) << ',' << io::csv_field(sc.signal) << ',' << io::csv_field(sc.unit)
            << ',' << io::csv_field(sd.sim) << ',' << number(sd.max_abs_dev) << ','
            << number(sd.t_at_max) << ',' << (sd.agreeing ? 1 : 0) << ','
            << io::csv_field(sc.nearest_sim) << ',' << number(sc.nearest_dev) << ','
            << number(sc.family_spread) << ',' << number(sc.tolerance) << ','
            << to_string(sc.verdict) << ',' << number(sc.floor) << ','
            << number(sd.dev_from_median) << ',' << sc.grid_points << ',' << sc.uncovered
            << '\n';
  }
}

void print_comparison_table(std::ostream& out, const std::vector<CaseComparison>& cases) {
  using V = SignalComparison::Verdict;
  constexpr int kNum = 11;
  if (std::any_of(cases.begin(), cases.end(), [](const CaseComparison& c) { return c.has_reference; }))
    out << "Columns (docs/comparison.md): |d-SIMnn| = max |sixdof - SIM nn| over the common time grid;\n"
           "  W = the family's spread (largest deviation between two agreeing SIMs); T = tolerance max(W, F),\n"
           "  F = the files' resolution floor 1e-9 |x| + 1e-12; inside: the nearest agreeing SIM within T.\n\n";
  for (const CaseComparison& cc : cases) {
    out << "Case " << cc.case_id;
    if (!cc.has_reference) {
      out << ": no reference (no SIM files for it in the data directory): no verdict, and no other check of it here\n\n";
      continue;
    }
    out << ": inside " << cc.count(V::Inside) << ", outside " << cc.count(V::Outside)
        << ", single SIM " << cc.count(V::NoFamily) << ", not recorded "
        << cc.count(V::NotRecorded) << (cc.all_inside() ? "  -> ALL INSIDE" : "") << '\n';
    std::size_t wname = 6;
    for (const auto& sc : cc.signals) wname = std::max(wname, sc.signal.size());
    char buf[256];
    std::snprintf(buf, sizeof buf, "  %-*s %-8s", static_cast<int>(wname), "signal", "unit");
    out << buf;
    for (const auto& id : cc.sim_ids) {
      std::snprintf(buf, sizeof buf, " %*s ", kNum, ("|d-SIM" + id + "|").c_str());
      out << buf;
    }
    std::snprintf(buf, sizeof buf, " %*s %*s  %-8s%s\n", kNum, "W", kNum, "T", "nearest",
                  "verdict");
    out << buf;
    for (const auto& sc : cc.signals) {
      std::snprintf(buf, sizeof buf, "  %-*s %-8s", static_cast<int>(wname), sc.signal.c_str(),
                    sc.unit.c_str());
      out << buf;
      for (const auto& id : cc.sim_ids) {
        const auto it = std::find_if(sc.sims.begin(), sc.sims.end(),
                                     [&](const SimDeviation& d) { return d.sim == id; });
        if (it == sc.sims.end())
          out << ' ' << std::string(kNum - 1, ' ') << ". ";
        else
          out << ' ' << sci(it->max_abs_dev, kNum) << (it->agreeing ? ' ' : '*');
      }
      out << ' ' << sci(sc.family_spread, kNum) << ' ' << sci(sc.tolerance, kNum) << "  "
          << (sc.nearest_sim.empty() ? std::string("-") : "SIM" + sc.nearest_sim)
          << std::string(sc.nearest_sim.empty() ? 7 : 3, ' ') << to_string(sc.verdict);
      if (sc.uncovered > 0) out << " (ours misses " << sc.uncovered << " grid times)";
      out << '\n';
    }
    out << "  (. = SIM does not publish the signal; * = SIM outside the family, not in W)\n\n";
  }
}

}  // namespace sixdof::reference
