#include "sweeps/store_sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/csv.hpp"
#include "outputs/nesc_csv_writer.hpp"
#include "reference/comparison.hpp"
#include "sweeps/explain.hpp"

namespace sixdof::sweeps {
namespace fs = std::filesystem;

namespace {

std::string seconds_text(double t) {
  std::ostringstream o;
  o << std::setprecision(6) << t;
  return o.str();
}

// Index of the record time nearest to t (the times must lie in the record).
std::size_t time_index(const std::vector<double>& time_s, double t, const fs::path& store, const std::string& id) {
  if (time_s.empty() || t < time_s.front() - 1e-9 || t > time_s.back() + 1e-9)
    throw std::invalid_argument(store.string() + ": --times " + seconds_text(t) + " s is outside case " + id +
                                "'s record (" + seconds_text(time_s.empty() ? 0.0 : time_s.front()) + " .. " +
                                seconds_text(time_s.empty() ? 0.0 : time_s.back()) + " s)");
  const auto it = std::lower_bound(time_s.begin(), time_s.end(), t);
  std::size_t k = static_cast<std::size_t>(it - time_s.begin());
  if (k == time_s.size() || (k > 0 && t - time_s[k - 1] <= time_s[k] - t)) --k;
  return k;
}

}  // namespace

std::string grid_label(const batch::VariantRow& r) {
  std::string out;  // the axes off their defaults, in the axis table's words: "integrator euler, step [s] 0.01"
  for (const sweeps::GridAxis& axis : sweeps::kGridAxes)
    if (r.grid[axis.id] != axis.default_value)
      out += (out.empty() ? "" : ", ") + std::string(axis.label) + " " + r.grid[axis.id];
  return out.empty() ? "every axis at its default" : out;
}

StoreSensitivity store_sensitivity(const fs::path& store, const std::vector<double>& times,
                                   const std::vector<std::string>& signals, std::size_t resamples, bool end_only) {
  if (!fs::exists(store)) throw std::invalid_argument(store.string() + ": no such file");
  const std::vector<batch::StoredVariant> variants = batch::read_variants(store);
  StoreSensitivity out;
  out.parameters = batch::read_dispersion_parameters(store);
  if (out.parameters.empty())
    throw std::invalid_argument(store.string() + ": not a Monte-Carlo store (no dispersed parameters)");
  SensitivityOptions sopt;
  sopt.bootstrap_resamples = resamples;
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
          SensitivityResult res = analyse_sensitivity(X, y, sopt);
          const bool resolved = std::sqrt(res.var_y) > reference::resolution_floor(max_abs);
          out.rows.push_back({id, grid, d.layout.signals[k], d.layout.units[k], ts[t], std::move(res), resolved});
        }
      }
    }
  }
  return out;
}

void write_sensitivity_csv(const fs::path& file, const StoreSensitivity& s) {
  std::ostringstream o;
  o << "case,grid,signal,unit,time_s,samples,mean,var,r2,r2_low,r2_high,measure,parameter,first_order,"
       "first_order_low,first_order_high,src,src_low,src_high\n";
  auto n = [](double v) {
    if (std::isnan(v)) return std::string();
    std::ostringstream t;
    t << std::setprecision(17) << v;
    return t.str();
  };
  for (const StoreSensitivityRow& r : s.rows)
    for (std::size_t i = 0; i < s.parameters.size(); ++i) {
      const SensitivityResult& res = r.result;
      const InputSensitivity& in = res.inputs[i];
      o << io::csv_field(r.case_id) << ',' << io::csv_field(r.grid) << ',' << r.signal << ',' << r.unit << ',' << n(r.time_s)
        << ',' << res.samples << ',' << n(res.mean_y) << ',' << n(res.var_y) << ',';
      if (r.apportioned())
        o << n(res.r2.estimate) << ',' << n(res.r2.low) << ',' << n(res.r2.high) << ','
          << (res.linear() ? "src" : "first_order") << ',' << io::csv_field(s.parameters[i]) << ','
          << n(in.first_order.estimate) << ',' << n(in.first_order.low) << ',' << n(in.first_order.high) << ','
          << n(in.src.estimate) << ',' << n(in.src.low) << ',' << n(in.src.high) << '\n';
      else
        o << ",,,none," << io::csv_field(s.parameters[i]) << ",,,,,,\n";
    }
  const std::string text = o.str();
  io::write_file_atomically(file, text.data(), text.size(), "sensitivity");
}

Share squared_src(const InputSensitivity& in) {
  const double lo = in.src.low * in.src.low, hi = in.src.high * in.src.high;
  return {in.src.estimate * in.src.estimate, in.src.low < 0 && in.src.high > 0 ? 0.0 : std::min(lo, hi),
          std::max(lo, hi)};
}

}  // namespace sixdof::sweeps
