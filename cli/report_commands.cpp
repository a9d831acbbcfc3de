// sixdof sensitivity / report (docs/report.md): the command-line shells of
// the store's sensitivity table (sweeps/store_sensitivity.hpp) and of the
// HTML report (outputs/report_model.hpp, drawn by outputs/html_report.hpp).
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
    std::cout << "Share of variance per dispersed input (SRC^2 where R^2 >= " << sweeps::kLinearR2
              << ", else first-order index S_i; 95 % bootstrap interval in brackets)\n";
    std::string last;
    for (const sweeps::StoreSensitivityRow& r : rows) {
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
          const sweeps::Share sq = sweeps::squared_src(in);
          cell = fmt(sq.value, 3) + " [" + fmt(sq.low, 2) + "," + fmt(sq.high, 2) + "]";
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
