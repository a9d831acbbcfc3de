// sixdof sensitivity / report (docs/report.md): the command-line shells of
// the store's sensitivity table (sweeps/store_sensitivity.hpp) and of the
// HTML report (outputs/report_model.hpp, drawn by outputs/html_report.hpp).
#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

#include "cli/commands.hpp"
#include "outputs/html_report.hpp"
#include "outputs/report_model.hpp"
#include "reference/catalog.hpp"
#include "reference/data_dir.hpp"
#include "sweeps/store_sensitivity.hpp"

namespace sixdof::cli {
namespace fs = std::filesystem;

namespace {
std::string fmt(double v, int significant = 4) { return report::format_number(v, significant); }
}  // namespace

int cmd_sensitivity(const SensitivityCommandOptions& s) {
  const sweeps::StoreSensitivity result = sweeps::store_sensitivity(s.store, s.times, s.signals, s.resamples);
  const std::vector<std::string>& params = result.parameters;
  const std::vector<sweeps::StoreSensitivityRow>& rows = result.rows;
  const fs::path csv = s.out ? fs::path(*s.out) : fs::path(fs::path(s.store).replace_extension("").string() + ".sensitivity.csv");
  sweeps::write_sensitivity_csv(csv, result);
  if (!s.quiet) {
    // The cells first, so that every column is as wide as its widest cell.
    struct Line {
      std::string head, signal, time, r2, read;
      std::vector<std::string> shares;
      std::string note;  // instead of the numbers
    };
    std::vector<Line> lines;
    std::size_t w_signal = 6, w_time = 5;
    std::vector<std::size_t> w_param;
    for (const std::string& p : params) w_param.push_back(p.size());
    for (const sweeps::StoreSensitivityRow& r : rows) {
      Line l{r.case_id + "  " + r.grid, r.signal, fmt(r.time_s, 6), "", "", {}, ""};
      if (!r.apportioned()) {
        l.note = r.resolved ? "no variance" : "spread below the resolution floor (rounding noise)";
      } else {
        l.r2 = fmt(r.result.r2.estimate, 3);
        l.read = r.result.linear() ? "SRC^2" : "S_i";
        for (const auto& in : r.result.inputs) {
          std::string cell = "-";
          if (r.result.linear() && !std::isnan(in.src.estimate)) {
            const sweeps::Share sq = sweeps::squared_src(in);
            cell = fmt(sq.value, 3) + " [" + fmt(sq.low, 2) + "," + fmt(sq.high, 2) + "]";
          } else if (!std::isnan(in.first_order.estimate)) {
            cell = fmt(in.first_order.estimate, 3) + " [" + fmt(in.first_order.low, 2) + "," +
                   fmt(in.first_order.high, 2) + "]";
          }
          if (l.shares.size() < w_param.size()) w_param[l.shares.size()] = std::max(w_param[l.shares.size()], cell.size());
          l.shares.push_back(cell);
        }
      }
      w_signal = std::max(w_signal, l.signal.size());
      w_time = std::max(w_time, l.time.size());
      lines.push_back(std::move(l));
    }
    std::cout << "Share of variance per dispersed input (SRC^2 where R^2 >= " << sweeps::kLinearR2
              << ", else first-order index S_i; 95 % bootstrap interval in brackets)\n"
              << "  columns: R^2 of the linear fit; read = which index the shares are\n";
    std::string last;
    for (const Line& l : lines) {
      if (l.head != last) {
        std::cout << "\n" << l.head << "\n  " << std::left << std::setw(static_cast<int>(w_signal + 2)) << "signal"
                  << std::setw(static_cast<int>(w_time + 2)) << "t [s]" << std::setw(7) << "R^2" << std::setw(7)
                  << "read";
        for (std::size_t k = 0; k < params.size(); ++k)
          std::cout << std::setw(static_cast<int>(w_param[k] + 2)) << params[k];
        std::cout << "\n";
        last = l.head;
      }
      std::cout << "  " << std::left << std::setw(static_cast<int>(w_signal + 2)) << l.signal
                << std::setw(static_cast<int>(w_time + 2)) << l.time;
      if (!l.note.empty()) {
        std::cout << l.note << "\n";
        continue;
      }
      std::cout << std::setw(7) << l.r2 << std::setw(7) << l.read;
      for (std::size_t k = 0; k < l.shares.size(); ++k)
        std::cout << std::setw(static_cast<int>((k < w_param.size() ? w_param[k] : 0) + 2)) << l.shares[k];
      std::cout << "\n";
    }
  }
  std::cout << rows.size() << " (signal, time) rows -> " << csv.string() << "\n";
  return 0;
}

int cmd_report(const CommonOptions& opt, const ReportCommandOptions& r) {
  const reference::Catalog catalog = load_catalog(opt);
  report::ReportOptions ro;
  try {
    ro.data_dir = reference::resolve_data_dir(opt.data_dir, SIXDOF_DEFAULT_DATA_DIR);
  } catch (const reference::DataDirError&) {
    if (opt.data_dir) throw;  // asked for and wrong: bad input
    std::cerr << "sixdof: no NESC data directory found; the report shows sixdof's runs without SIMs\n";
  }
  const report::ReportInputs inputs = report::gather_report_inputs(r.inputs, catalog);
  std::error_code ec;
  fs::create_directories(r.out_dir, ec);
  if (ec || !fs::is_directory(r.out_dir))
    throw std::runtime_error(r.out_dir + ": cannot create output directory: " + ec.message());
  ro.signals = r.signals;
  ro.resamples = r.resamples;
  ro.out_dir = r.out_dir;
  ro.provenance = std::string("sixdof ") + SIXDOF_VERSION + " (" + SIXDOF_GIT_REVISION + ")";
  const report::Report rep = report::build_report(inputs, catalog, ro);
  const fs::path index = fs::path(r.out_dir) / "index.html";
  report::write_html_report(index, rep);
  std::cout << rep.sections.size() << " section(s) -> " << index.string() << " (" << fs::file_size(index) / 1024
            << " KiB)\n";
  return 0;
}

}  // namespace sixdof::cli
