// Benchmark and profiling driver of the lane path (issue 9): case 9 at
// 0.01 s with RK4, n propagations either one by one on the scalar path or in
// lane packs of W (the samples differ by their east velocity). Prints the
// wall time and steps per second. Small n under valgrind --tool=callgrind
// shows where the time goes (docs/performance.md). A benchmark program, not
// a test: it measures and prints, asserts nothing.
//   sixdof_bench_lanes scalar|lanes2|lanes4|lanes8[:sse2|:avx2|:avx512] [N] [DATA_DIR] [CASES_DIR]
// (the lane kernels' ISA: default the widest this CPU has).
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include "core/lanes/atmospheric_pack.hpp"
#include "reference/catalog.hpp"

using namespace sixdof;

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "lanes4";
  const long n = argc > 2 ? std::stol(argv[2]) : 64;
  const std::string data = argc > 3 ? argv[3] : SIXDOF_DEFAULT_DATA_DIR;
  const std::string cases = argc > 4 ? argv[4] : SIXDOF_CASES_DIR;
  const std::size_t colon = mode.find(':');
  const int w = mode == "scalar" ? 1 : std::stoi(mode.substr(5, colon - 5));
  const lanes::LaneIsa isa = colon == std::string::npos ? lanes::best_lane_isa() : lanes::lane_isa_from_name(mode.substr(colon + 1));
  const reference::Catalog catalog = reference::Catalog::load(cases);
  std::vector<Scenario> scenarios(static_cast<std::size_t>(w), catalog.find("atmos-09"));
  for (int l = 0; l < w; ++l) scenarios[static_cast<std::size_t>(l)].initial.v_EB_N_m_s.y() += 3.0 * l;
  std::vector<Vehicle> vehicles;
  for (const Scenario& s : scenarios) vehicles.push_back(load_vehicle(s, data));
  std::vector<const Scenario*> sp;
  std::vector<const Vehicle*> vp;
  for (int l = 0; l < w; ++l) {
    sp.push_back(&scenarios[static_cast<std::size_t>(l)]);
    vp.push_back(&vehicles[static_cast<std::size_t>(l)]);
  }
  RunSettings rs;
  rs.step_s = 0.01;
  rs.step_from_scenario = false;
  double check = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < n; k += w) {
    if (w == 1) {
      check += simulate(scenarios[0], vehicles[0], rs).history.columns[1].back();
    } else {
      for (const RunResult& r : lanes::simulate_pack(sp, vp, rs, isa)) check += r.history.columns[1].back();
    }
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double steps = static_cast<double>(n) * scenarios[0].duration_s / rs.step_s;
  std::cout << mode << ": " << n << " propagations of case 9, " << wall_s << " s, " << steps / wall_s
            << " RK4 steps/s (checksum " << check << ")\n";
  return 0;
}
