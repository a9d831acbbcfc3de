// Benchmark of the F-16 (issue 4): the compiled DAVE-ML models evaluated per
// second, the full derivative per second, and case 11 end to end in RK4
// steps per second. A benchmark program, not a test: it measures and prints,
// asserts nothing. Figures: docs/performance.md.
//   sixdof_bench_f16 [DATA_DIR] [CASES_DIR]
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

#include "core/scenario/aircraft_flight.hpp"
#include "reference/catalog.hpp"

using namespace sixdof;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Calls f() in batches until at least min_s have passed; returns calls per second.
template <class F>
double rate(F&& f, double min_s, long batch) {
  long n = 0;
  const auto t0 = std::chrono::steady_clock::now();
  do {
    for (long i = 0; i < batch; ++i) f(i);
    n += batch;
  } while (seconds_since(t0) < min_s);
  return n / seconds_since(t0);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : SIXDOF_DEFAULT_DATA_DIR;
  const std::string cases = argc > 2 ? argv[2] : SIXDOF_CASES_DIR;
  const reference::Catalog catalog = reference::Catalog::load(cases);
  const Scenario& s = catalog.find("atmos-11");
  const AircraftModel model = load_aircraft_model(s, data);
  RunSettings settings;
  AircraftFlight flight(s, model, settings);
  const State13 x0 = flight.initial_state();

  // 1. The compiled models alone (control law -> aero -> propulsion), inputs
  // varied so that nothing is constant-folded or cached by the CPU.
  AircraftModel::Workspace ws = model.make_workspace();
  ControlInputs in;
  in.trim_throttle_frac = flight.trim().throttle_frac;
  in.trim_long_frac = flight.trim().long_stick_frac;
  AircraftFeedback fb;
  fb.air.tas_m_s = 172.4;
  fb.air.mach = 0.525;
  fb.air.qbar_Pa = 13000.0;
  fb.eas_m_s = 148.0;
  fb.position.h_m = 3052.0;
  double sink = 0.0;
  const double models_per_s = rate(
      [&](long i) {
        fb.air.alpha_rad = 0.046 + 1e-9 * static_cast<double>(i & 1023);
        sink += model.loads(in, fb, ws).aero_force_B_N.z();
      },
      2.0, 10000);

  // 2. The whole derivative: environment (geodesy, J2, US 1976), models, EOM.
  State13 dx;
  const double derivs_per_s = rate(
      [&](long i) {
        flight(1e-6 * static_cast<double>(i & 1023), x0, dx);
        sink += dx(3);
      },
      2.0, 10000);

  // 3. Case 11 end to end: load, trim, 180 s of RK4 at the default 0.005 s
  // (36000 steps, 4 derivatives each), recording 1801 samples.
  const double steps_per_run = s.duration_s / settings.step_s;
  long runs = 0;
  const auto t0 = std::chrono::steady_clock::now();
  do {
    const RunResult r = simulate_aircraft(s, settings, data);
    if (!r.ok) {
      std::cerr << "case 11 failed: " << r.status << "\n";
      return 1;
    }
    ++runs;
  } while (seconds_since(t0) < 3.0);
  const double run_s = seconds_since(t0) / runs;

  std::printf("F-16 compiled models (F16_control + F16_aero + F16_prop): %.3g evaluations/s\n", models_per_s);
  std::printf("F-16 full derivative (environment + models + rigid body): %.3g evaluations/s\n", derivs_per_s);
  std::printf("case 11 end to end (trim + 180 s, RK4 0.005 s, %d runs):    %.3g steps/s, %.3f s per run\n",
              static_cast<int>(runs), steps_per_run / run_s, run_s);
  std::printf("(checksum %g)\n", sink);
  return 0;
}
