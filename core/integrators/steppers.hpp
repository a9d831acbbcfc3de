// Explicit one-step integrators over a derivative functor
//     f(double t, const X& x, X& dxdt)
// X is a fixed-size Eigen vector (no heap use). A stepper owns only scratch
// stages, so one instance per task; it keeps no history between steps.
// Each Butcher tableau is written in the doc comment of its stepper.
#pragma once
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sixdof {

enum class IntegratorKind { Euler, Rk2Heun, Rk3, Rk4, AdamsBashforthMoulton4, DormandPrince54, Fehlberg78 };

// The integrators in one table: the CLI help, the name parser (options and
// specs), the control-law timing, explain and the lane eligibility read it.
// (The run loop dispatches on the kind, run_loop.hpp: ABM4, the multistep
// one, is restarted there at every event.)
struct IntegratorInfo {
  IntegratorKind kind;
  const char* name;    // in options and specs
  const char* words;   // for help texts
  int order;
  bool adaptive;       // error-controlled step (ErrorControl); the step given is the first one
  // Fixed-step, single-step: inputs sampled at a step's start (a control law
  // sampled per frame) may be held through its stages.
  bool holds_sampled_inputs;
  bool lanes;          // the lane kernels (core/lanes/) step it
};
inline constexpr IntegratorInfo kIntegrators[] = {
    {IntegratorKind::Euler, "euler", "forward Euler", 1, false, true, true},
    {IntegratorKind::Rk2Heun, "rk2", "Heun RK2", 2, false, true, true},
    {IntegratorKind::Rk3, "rk3", "Kutta RK3", 3, false, true, true},
    {IntegratorKind::Rk4, "rk4", "classical RK4", 4, false, true, true},
    {IntegratorKind::AdamsBashforthMoulton4, "abm4", "Adams-Bashforth-Moulton 4 (PECE, RK4 start; multistep)", 4, false,
     false, true},
    {IntegratorKind::DormandPrince54, "dp54", "Dormand-Prince 5(4), adaptive", 5, true, false, false},
    {IntegratorKind::Fehlberg78, "rkf78", "Fehlberg 7(8), adaptive", 7, true, false, false},
};
const IntegratorInfo& integrator_info(IntegratorKind kind);
// One of the names of kIntegrators; std::invalid_argument listing them otherwise.
IntegratorKind integrator_from_name(const std::string& name);
// "euler, rk2, rk3, rk4, abm4, dp54, rkf78" (for help and error texts).
std::string integrator_names();
inline bool is_adaptive(IntegratorKind kind) { return integrator_info(kind).adaptive; }
inline std::string integrator_name(IntegratorKind kind) { return integrator_info(kind).name; }
inline int integrator_order(IntegratorKind kind) { return integrator_info(kind).order; }

// Forward Euler:   0 |
//                  --+--
//                    | 1
template <class X>
struct EulerStepper {
  static constexpr int kOrder = 1;
  X k1;
  template <class F>
  void step(F& f, double t, X& x, double h) {
    f(t, x, k1);
    x += h * k1;
  }
};

// Heun's method (explicit trapezoid):  0 |
//                                      1 | 1
//                                      --+---------
//                                        | 1/2 1/2
template <class X>
struct Rk2HeunStepper {
  static constexpr int kOrder = 2;
  X k1, k2, xt;
  template <class F>
  void step(F& f, double t, X& x, double h) {
    f(t, x, k1);
    xt = x + h * k1;
    f(t + h, xt, k2);
    x += (0.5 * h) * (k1 + k2);
  }
};

// Kutta's third-order method:  0   |
//                               1/2 | 1/2
//                               1   | -1  2
//                               ----+-------------
//                                   | 1/6 2/3 1/6
template <class X>
struct Rk3Stepper {
  static constexpr int kOrder = 3;
  X k1, k2, k3, xt;
  template <class F>
  void step(F& f, double t, X& x, double h) {
    f(t, x, k1);
    xt = x + (0.5 * h) * k1;
    f(t + 0.5 * h, xt, k2);
    xt = x + h * (2.0 * k2 - k1);
    f(t + h, xt, k3);
    x += (h / 6.0) * (k1 + 4.0 * k2 + k3);
  }
};

// Classical Runge-Kutta:  0   |
//                         1/2 | 1/2
//                         1/2 | 0   1/2
//                         1   | 0   0   1
//                         ----+----------------
//                             | 1/6 1/3 1/3 1/6
template <class X>
struct Rk4Stepper {
  static constexpr int kOrder = 4;
  X k1, k2, k3, k4, xt;
  template <class F>
  void step(F& f, double t, X& x, double h) {
    f(t, x, k1);
    xt = x + (0.5 * h) * k1;
    f(t + 0.5 * h, xt, k2);
    xt = x + (0.5 * h) * k2;
    f(t + 0.5 * h, xt, k3);
    xt = x + h * k3;
    f(t + h, xt, k4);
    x += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
};

// Adams-Bashforth-Moulton 4, PECE: predictor
//   x_p = x_n + h/24 (55 f_n - 59 f_n-1 + 37 f_n-2 - 9 f_n-3),
// corrector x_n+1 = x_n + h/24 (9 f(x_p) + 19 f_n - 5 f_n-1 + f_n-2).
// The past derivatives are scratch of this stepper (one per task), not part of
// the vehicle state. The history restarts with classical RK4 steps whenever
// the step size changes or the step does not continue from the last one
// (events, the first steps, a projection such as attitude renormalisation is
// allowed: it only perturbs the state at round-off level).
template <class X>
struct AdamsBashforthMoulton4Stepper {
  static constexpr int kOrder = 4;
  Rk4Stepper<X> starter;
  X f0, f1, f2, f3, xp, fp;  // f0 = f(t_n), f1 = f(t_n-1), ...
  int history = 0;           // how many consecutive past derivatives are valid
  double t_last = 0.0, h_last = 0.0;
  void reset() { history = 0; }
  template <class F>
  void step(F& f, double t, X& x, double h) {
    if (history > 0 && (h != h_last || std::abs(t - t_last) > 1e-9 * h)) history = 0;
    if (history < 3) {
      // Starter: derivative at the start of this step joins the history.
      f(t, x, fp);
      f3 = f2;
      f2 = f1;
      f1 = f0;
      f0 = fp;
      starter.step(f, t, x, h);
      ++history;
    } else {
      f(t, x, fp);
      f3 = f2;
      f2 = f1;
      f1 = f0;
      f0 = fp;
      xp = x + (h / 24.0) * (55.0 * f0 - 59.0 * f1 + 37.0 * f2 - 9.0 * f3);
      f(t + h, xp, fp);
      x += (h / 24.0) * (9.0 * fp + 19.0 * f0 - 5.0 * f1 + f2);
    }
    t_last = t + h;
    h_last = h;
  }
};

// Error control policy for embedded pairs: mixed absolute/relative RMS norm,
// step factor safety * err^(-1/(q+1)) clamped to [min_factor, max_factor].
struct ErrorControl {
  double rtol = 1e-10;
  double atol = 1e-10;
  double safety = 0.9;
  double min_factor = 0.2;
  double max_factor = 5.0;
  double min_step_s = 1e-9;  // below this the variant fails ("step rejected below the minimum")
  double max_step_s = 1.0;
};

// The smallest relative tolerance an adaptive stepper is given: below about
// 100 machine epsilons (2.2e-14) the error estimate of a step is rounding
// noise, so the controller cannot meet the tolerance and only shrinks the
// step (the variant would end at min_step_s having made no progress).
inline constexpr double kMinRelativeTolerance = 100.0 * 2.220446049250313e-16;

struct StepRejectedBelowMinimum : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// "adaptive step 3.2e-10 s fell below the minimum 1e-09 s" (%g: readable at any size).
std::string step_below_minimum_message(double step_s, double min_step_s);

// Dormand & Prince (1980) RK5(4)7M, 5th-order solution propagated:
//  0    |
//  1/5  | 1/5
//  3/10 | 3/40        9/40
//  4/5  | 44/45      -56/15       32/9
//  8/9  | 19372/6561 -25360/2187  64448/6561 -212/729
//  1    | 9017/3168  -355/33      46732/5247  49/176  -5103/18656
//  1    | 35/384      0           500/1113    125/192 -2187/6784    11/84
//  -----+-----------------------------------------------------------------------
//  b5   | 35/384      0           500/1113    125/192 -2187/6784    11/84    0
//  b4   | 5179/57600  0           7571/16695  393/640 -92097/339200 187/2100 1/40
template <class X>
struct DormandPrince54Stepper {
  static constexpr int kOrder = 5;
  X k1, k2, k3, k4, k5, k6, k7, xt, x5, err;
  // One attempt from (t, x) with step h. On success x is advanced and true is
  // returned; h_next is the proposed next step either way.
  template <class F>
  bool try_step(F& f, double t, X& x, double h, const ErrorControl& ec, double& h_next) {
    f(t, x, k1);
    xt = x + h * (1.0 / 5.0) * k1;
    f(t + h / 5.0, xt, k2);
    xt = x + h * ((3.0 / 40.0) * k1 + (9.0 / 40.0) * k2);
    f(t + 0.3 * h, xt, k3);
    xt = x + h * ((44.0 / 45.0) * k1 - (56.0 / 15.0) * k2 + (32.0 / 9.0) * k3);
    f(t + 0.8 * h, xt, k4);
    xt = x + h * ((19372.0 / 6561.0) * k1 - (25360.0 / 2187.0) * k2 + (64448.0 / 6561.0) * k3 -
                  (212.0 / 729.0) * k4);
    f(t + h * 8.0 / 9.0, xt, k5);
    xt = x + h * ((9017.0 / 3168.0) * k1 - (355.0 / 33.0) * k2 + (46732.0 / 5247.0) * k3 +
                  (49.0 / 176.0) * k4 - (5103.0 / 18656.0) * k5);
    f(t + h, xt, k6);
    x5 = x + h * ((35.0 / 384.0) * k1 + (500.0 / 1113.0) * k3 + (125.0 / 192.0) * k4 -
                  (2187.0 / 6784.0) * k5 + (11.0 / 84.0) * k6);
    f(t + h, x5, k7);
    err = h * ((35.0 / 384.0 - 5179.0 / 57600.0) * k1 + (500.0 / 1113.0 - 7571.0 / 16695.0) * k3 +
               (125.0 / 192.0 - 393.0 / 640.0) * k4 + (-2187.0 / 6784.0 + 92097.0 / 339200.0) * k5 +
               (11.0 / 84.0 - 187.0 / 2100.0) * k6 - (1.0 / 40.0) * k7);
    double sum = 0.0;
    for (int i = 0; i < x.size(); ++i) {
      const double scale = ec.atol + ec.rtol * std::max(std::abs(x(i)), std::abs(x5(i)));
      const double e = err(i) / scale;
      sum += e * e;
    }
    const double en = std::sqrt(sum / static_cast<double>(x.size()));
    const double factor = en == 0.0 ? ec.max_factor
                                    : std::clamp(ec.safety * std::pow(en, -1.0 / kOrder), ec.min_factor,
                                                 ec.max_factor);
    h_next = std::min(h * factor, ec.max_step_s);
    if (!(en <= 1.0)) return false;  // also rejects NaN
    x = x5;
    return true;
  }
};

// Fehlberg (1968) RK7(8), 13 stages, 7th-order solution propagated with the
// 8th-order estimate for error control (NASA TR R-287, Table X):
//   c  = 0, 2/27, 1/9, 1/6, 5/12, 1/2, 5/6, 1/6, 2/3, 1/3, 1, 0, 1
//   a  = rows of kA below (a_ij, j < i)
//   b7 = 41/840, 0,0,0,0, 34/105, 9/35, 9/35, 9/280, 9/280, 41/840, 0, 0
//   b8 = 0, 0,0,0,0, 34/105, 9/35, 9/35, 9/280, 9/280, 0, 41/840, 41/840
//   error estimate b7 - b8 = 41/840 (k1 + k11 - k12 - k13)
template <class X>
struct Fehlberg78Stepper {
  static constexpr int kOrder = 7;
  X k[13];
  X xt, x7;
  template <class F>
  bool try_step(F& f, double t, X& x, double h, const ErrorControl& ec, double& h_next) {
    static constexpr double c[13] = {0.0, 2.0 / 27, 1.0 / 9, 1.0 / 6, 5.0 / 12, 0.5, 5.0 / 6, 1.0 / 6, 2.0 / 3,
                                     1.0 / 3, 1.0, 0.0, 1.0};
    static constexpr double a[13][12] = {
        {},
        {2.0 / 27},
        {1.0 / 36, 1.0 / 12},
        {1.0 / 24, 0, 1.0 / 8},
        {5.0 / 12, 0, -25.0 / 16, 25.0 / 16},
        {1.0 / 20, 0, 0, 1.0 / 4, 1.0 / 5},
        {-25.0 / 108, 0, 0, 125.0 / 108, -65.0 / 27, 125.0 / 54},
        {31.0 / 300, 0, 0, 0, 61.0 / 225, -2.0 / 9, 13.0 / 900},
        {2.0, 0, 0, -53.0 / 6, 704.0 / 45, -107.0 / 9, 67.0 / 90, 3.0},
        {-91.0 / 108, 0, 0, 23.0 / 108, -976.0 / 135, 311.0 / 54, -19.0 / 60, 17.0 / 6, -1.0 / 12},
        {2383.0 / 4100, 0, 0, -341.0 / 164, 4496.0 / 1025, -301.0 / 82, 2133.0 / 4100, 45.0 / 82, 45.0 / 164,
         18.0 / 41},
        {3.0 / 205, 0, 0, 0, 0, -6.0 / 41, -3.0 / 205, -3.0 / 41, 3.0 / 41, 6.0 / 41, 0},
        {-1777.0 / 4100, 0, 0, -341.0 / 164, 4496.0 / 1025, -289.0 / 82, 2193.0 / 4100, 51.0 / 82, 33.0 / 164,
         12.0 / 41, 0, 1.0}};
    static constexpr double b7[13] = {41.0 / 840, 0, 0, 0, 0, 34.0 / 105, 9.0 / 35, 9.0 / 35, 9.0 / 280, 9.0 / 280,
                                      41.0 / 840, 0, 0};
    for (int i = 0; i < 13; ++i) {
      xt = x;
      for (int j = 0; j < i; ++j)
        if (a[i][j] != 0.0) xt += (h * a[i][j]) * k[j];
      f(t + c[i] * h, xt, k[i]);
    }
    x7 = x;
    for (int i = 0; i < 13; ++i)
      if (b7[i] != 0.0) x7 += (h * b7[i]) * k[i];
    double sum = 0.0;
    for (int i = 0; i < x.size(); ++i) {
      const double e = h * (41.0 / 840) * (k[0](i) + k[10](i) - k[11](i) - k[12](i));
      const double scale = ec.atol + ec.rtol * std::max(std::abs(x(i)), std::abs(x7(i)));
      sum += (e / scale) * (e / scale);
    }
    const double en = std::sqrt(sum / static_cast<double>(x.size()));
    const double factor = en == 0.0 ? ec.max_factor
                                    : std::clamp(ec.safety * std::pow(en, -1.0 / (kOrder + 1)), ec.min_factor,
                                                 ec.max_factor);
    h_next = std::min(h * factor, ec.max_step_s);
    if (!(en <= 1.0)) return false;
    x = x7;
    return true;
  }
};

// Advances (t, x) to t_end with the adaptive stepper; the last step is
// shortened to land on t_end exactly. `project` is applied after every
// accepted step (attitude renormalisation). h carries the step proposal.
template <class Stepper, class X, class F, class P>
void advance_adaptive(Stepper& st, F& f, P& project, double& t, X& x, double t_end,
                      const ErrorControl& ec, double& h) {
  while (t < t_end) {
    const double remaining = t_end - t;
    const bool last = h >= remaining;
    const double h_try = last ? remaining : h;
    double h_next = h_try;
    if (st.try_step(f, t, x, h_try, ec, h_next)) {
      t = last ? t_end : t + h_try;
      project(x);
      if (!last || h_next < h) h = h_next;
    } else {
      h = h_next;
      // Written so that a NaN proposal (a non-finite error estimate) fails
      // too; h < min would be false for it and the loop would never end.
      if (!(h >= ec.min_step_s))
        throw StepRejectedBelowMinimum(step_below_minimum_message(h, ec.min_step_s));
    }
  }
}

}  // namespace sixdof
