// The run loop every flight model shares: integrate from t = 0 to the
// scenario's duration with the selected stepper, land exactly on every record
// time and on every discontinuity the flight announces (pulse edges, staging,
// command steps), and record at the record interval.
//
// A Flight provides
//   using State = Eigen::Matrix<double, N, 1>;
//   State initial_state();
//   void operator()(double t, const State& x, State& dxdt);   // the derivative
//   void project(State& x);                                     // after each step (e.g. unit quaternion)
//   double next_event_after(double t);   // first discontinuity time > t, or +infinity
//   void apply_event(double t, State& x);   // discrete change at an event time (may do nothing)
//   void record(TimeHistory& h, double t, const State& x);
// and optionally
//   void begin_step(double t, const State& x);  // before each fixed step (sampled control laws)
#pragma once
#include <cmath>
#include <algorithm>
#include <limits>
#include <vector>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/integrators/steppers.hpp"
#include "core/recording/time_history.hpp"

namespace sixdof {

struct RunResult {
  TimeHistory history;  // what was recorded up to the end or the failure
  bool ok = true;
  std::string status;   // "ok" or the failure message
};

// Settings the loop needs; a subset of RunSettings (simulation.hpp).
struct LoopSettings {
  IntegratorKind integrator = IntegratorKind::Rk4;
  double step_s = 0.005;
  ErrorControl error_control;
  // Recording lag: each record at t carries the state of N fixed steps
  // earlier (how a tool that logs before it propagates looks). Fixed-step
  // integrators only.
  int recording_lag_steps = 0;
};

// A failure inside the run at a known time (the step that produced it).
struct RunFailure : std::runtime_error {
  double t_s;
  RunFailure(double t, const std::string& what) : std::runtime_error(what), t_s(t) {}
};

namespace detail {

// Name of state component i: the rigid-body layout (eom/rigid_body.hpp) that
// every flight's state begins with, then the flight's own model states.
inline std::string state_component_name(int i) {
  static const char* kNames[13] = {"r_EB_I.x", "r_EB_I.y", "r_EB_I.z", "v_EB_I.x", "v_EB_I.y",
                                   "v_EB_I.z", "q_IB.w",   "q_IB.x",   "q_IB.y",   "q_IB.z",
                                   "w_IB_B.x", "w_IB_B.y", "w_IB_B.z"};
  return i < 13 ? kNames[i] : "model state " + std::to_string(i);
}

// "state component v_EB_I.z became NaN" for the first non-finite component of
// x, or "" when x is finite.
// A lane pack's state is W x 13 (column k = component k of every lane,
// core/lanes/): the component of coefficient i is then i / rows.
template <class X>
std::string non_finite_component(const X& x, const char* what, const char* verb) {
  for (int i = 0; i < x.size(); ++i)
    if (!std::isfinite(x(i)))
      return std::string(what) + " " + state_component_name(X::ColsAtCompileTime == 1 ? i : i / x.rows()) + " " +
             verb + " " + (std::isnan(x(i)) ? "NaN" : x(i) > 0 ? "+Inf" : "-Inf");
  return {};
}

template <class X>
void require_finite(const X& x, double t) {
  if (!x.allFinite()) throw RunFailure(t, non_finite_component(x, "state component", "became"));
}

template <class Flight, class Stepper, class OnStep>
void fixed_advance(Stepper& st, Flight& f, double& t, typename Flight::State& x, double t_end, double h,
                   OnStep& on_step) {
  // Whole steps of h, then one shorter step to land on t_end exactly.
  const long n = static_cast<long>(std::floor((t_end - t) / h * (1.0 + 1e-12)));
  const double t0 = t;
  for (long k = 0; k < n; ++k) {
    if constexpr (requires { f.begin_step(t0, x); }) f.begin_step(t0 + k * h, x);
    st.step(f, t0 + k * h, x, h);
    f.project(x);
    on_step(t0 + (k + 1) * h, x);
  }
  t = t0 + n * h;
  const double rest = t_end - t;
  if (rest > 1e-12 * h) {
    if constexpr (requires { f.begin_step(t, x); }) f.begin_step(t, x);
    st.step(f, t, x, rest);
    f.project(x);
    on_step(t_end, x);
  }
  t = t_end;
}

// The last N+1 states at step resolution, allocated once before the loop.
template <class State>
struct LagBuffer {
  std::vector<State> x;
  std::vector<double> t;
  std::size_t next = 0, count = 0;
  explicit LagBuffer(int lag_steps) : x(static_cast<std::size_t>(lag_steps) + 1), t(x.size()) {}
  void push(double ti, const State& xi) {
    x[next] = xi;
    t[next] = ti;
    next = (next + 1) % x.size();
    count = std::min(count + 1, x.size());
  }
  // The state `lag` pushes before the newest, or the oldest kept (the initial state early on).
  std::size_t index(std::size_t lag) const {
    const std::size_t back = std::min(lag, count - 1);
    return (next + x.size() - 1 - back) % x.size();
  }
};

}  // namespace detail

// Integrates and records; never throws for a numerical or model-range failure
// inside the run: that becomes ok = false with the history recorded so far.
template <class Flight>
RunResult run_flight(Flight& flight, double duration_s, double record_interval_s, const LoopSettings& settings,
                     TimeHistory history) {
  using State = typename Flight::State;
  RunResult result;
  result.history = std::move(history);
  const long records = std::lround(duration_s / record_interval_s);
  const bool adaptive = is_adaptive(settings.integrator);
  if (settings.recording_lag_steps < 0 || (adaptive && settings.recording_lag_steps > 0))
    throw std::invalid_argument("a recording lag needs a fixed-step integrator and a non-negative frame count");
  if (!adaptive) {
    const double per_record = record_interval_s / settings.step_s;
    if (std::abs(per_record - std::round(per_record)) > 1e-9 * per_record || per_record < 0.5) {
      std::ostringstream m;
      m << "step " << settings.step_s << " s does not divide the record interval " << record_interval_s << " s";
      throw std::invalid_argument(m.str());
    }
  }
  EulerStepper<State> euler;
  Rk2HeunStepper<State> rk2;
  Rk3Stepper<State> rk3;
  Rk4Stepper<State> rk4;
  AdamsBashforthMoulton4Stepper<State> abm4;
  DormandPrince54Stepper<State> dp54;
  Fehlberg78Stepper<State> rkf78;
  double h_adaptive = settings.step_s;
  auto project = [&flight](State& s) { flight.project(s); };
  detail::LagBuffer<State> lag(settings.recording_lag_steps);
  // Every fixed step is checked, so a failure is named at the step that made it.
  auto on_step = [&lag, &settings](double ts, const State& xs) {
    detail::require_finite(xs, ts);
    if (settings.recording_lag_steps > 0) lag.push(ts, xs);
  };
  auto record = [&](double t_rec, const State& x_now) {
    if (settings.recording_lag_steps == 0) {
      flight.record(result.history, t_rec, x_now);
      return;
    }
    // The lagged state is observed at its own time (Earth angle, commands) and stamped t_rec.
    const std::size_t k = lag.index(static_cast<std::size_t>(settings.recording_lag_steps));
    flight.record(result.history, lag.t[k], lag.x[k]);
    result.history.time_s.back() = t_rec;
  };

  // Advance (t, x) to t_end, which never lies beyond the next event.
  auto advance = [&](double& t, State& x, double t_end) {
    switch (settings.integrator) {
      case IntegratorKind::Euler: detail::fixed_advance(euler, flight, t, x, t_end, settings.step_s, on_step); break;
      case IntegratorKind::Rk2Heun: detail::fixed_advance(rk2, flight, t, x, t_end, settings.step_s, on_step); break;
      case IntegratorKind::Rk3: detail::fixed_advance(rk3, flight, t, x, t_end, settings.step_s, on_step); break;
      case IntegratorKind::Rk4: detail::fixed_advance(rk4, flight, t, x, t_end, settings.step_s, on_step); break;
      case IntegratorKind::AdamsBashforthMoulton4:
        detail::fixed_advance(abm4, flight, t, x, t_end, settings.step_s, on_step);
        break;
      case IntegratorKind::DormandPrince54:
        advance_adaptive(dp54, flight, project, t, x, t_end, settings.error_control, h_adaptive);
        break;
      case IntegratorKind::Fehlberg78:
        advance_adaptive(rkf78, flight, project, t, x, t_end, settings.error_control, h_adaptive);
        break;
    }
  };

  State x = flight.initial_state();
  double t = 0.0;
  try {
    flight.apply_event(0.0, x);
    lag.push(0.0, x);
    record(0.0, x);
    for (long i = 0; i < records; ++i) {
      // Record times from the integer count, never accumulated.
      const double t_rec = (i + 1) * record_interval_s;
      while (t < t_rec) {
        const double t_event = flight.next_event_after(t);
        const double t_end = t_event < t_rec ? t_event : t_rec;
        advance(t, x, t_end);
        if (t_end == t_event) {
          flight.apply_event(t, x);
          abm4.reset();  // a discontinuity invalidates the multistep history
        }
        detail::require_finite(x, t);
      }
      t = t_rec;
      record(t_rec, x);
    }
    result.status = "ok";
  } catch (const RunFailure& e) {
    result.ok = false;
    std::ostringstream m;
    m << "failed at t = " << e.t_s << " s: " << e.what();
    result.status = m.str();
  } catch (const StepRejectedBelowMinimum& e) {
    // The step controller gave up at t: say whether the derivative there is
    // non-finite (a model fault) rather than merely stiff.
    result.ok = false;
    std::ostringstream m;
    m << "failed at t = " << t << " s: step controller failed: " << e.what();
    try {
      State dxdt;
      flight(t, x, dxdt);
      const std::string bad = detail::non_finite_component(dxdt, "the derivative of", "is");
      if (!bad.empty()) m << " (" << bad << " there)";
    } catch (const std::exception& inner) {
      m << " (the derivative there fails: " << inner.what() << ")";
    }
    result.status = m.str();
  } catch (const std::exception& e) {
    result.ok = false;
    std::ostringstream m;
    m << "failed at t = " << t << " s: " << e.what();
    result.status = m.str();
  }
  return result;
}

}  // namespace sixdof
