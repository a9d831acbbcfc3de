// The sixdof subcommands, separate from main.cpp so that only main.cpp pays
// for CLI11's headers. Each returns the process exit code.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace sixdof::cli {

struct CommonOptions {
  std::optional<std::string> data_dir;   // --data
  std::optional<std::string> cases_dir;  // --cases
  std::string integrator = "rk4";
  double step_s = 0.005;
  std::string atmosphere = "equations";
  std::string gravity_direction = "full";
  bool quiet = false;
};

int cmd_cases(const CommonOptions& opt);
int cmd_run(const CommonOptions& opt, const std::vector<std::string>& ids, const std::string& out_dir);
int cmd_check(const CommonOptions& opt, const std::string& out_dir, bool require_inside);
int cmd_compare(const CommonOptions& opt, std::vector<std::string> ids, bool all,
                const std::optional<std::string>& results_dir, const std::optional<std::string>& out_dir);

}  // namespace sixdof::cli
