// Piecewise Chebyshev interpolation of a smooth vector function of time,
// built lazily one segment at a time as the queried time advances.
//
// Segment k covers [k L, (k + 1) L) of t [s]. On it f is sampled at the N + 1
// Chebyshev points of the first kind, t_j = a + L/2 (1 + x_j),
// x_j = cos(pi (j + 1/2) / (N + 1)), and evaluated by Clenshaw's recurrence
// (Press et al., Numerical Recipes, 3rd ed., 2007, §5.8, eqs. 5.8.7-5.8.11).
//
// Error of the interpolant on a segment (Rivlin, Chebyshev Polynomials, 1990,
// §1.5; the node polynomial's max is 2^-N (L/2)^(N+1)):
//   |f(t) - p(t)| <= (L/2)^(N+1) / (2^N (N+1)!) max |f^(N+1)|          (1)
// plus rounding: the sample errors times the Lebesgue constant
// (<= 2/pi ln(N + 1) + 1, Rivlin §1.5) and Clenshaw's ~ 2 (N + 1) eps max |f|
// (Higham, Accuracy and Stability of Numerical Algorithms, 2002, §3.4 style
// bound for the recurrence on [-1, 1]). A component whose spectrum is bounded
// by amplitude A and angular frequency w has |f^(N+1)| <= A w^(N+1), so (1)
// becomes A (w L / 2)^(N+1) / (2^N (N+1)!): chebyshev_truncation_bound.
//
// Not thread-safe: one instance per flight (its time-only values could later
// be shared by a lane pack, which evaluates all its lanes at one time).
#pragma once
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/math/units.hpp"

namespace sixdof {

struct ChebyshevSettings {
  double segment_s = 3600.0;
  int degree = 8;
};

// Right-hand side of (1) for a spectrum bounded by amplitude A, angular frequency w.
inline double chebyshev_truncation_bound(const ChebyshevSettings& s, double amplitude, double w_rad_s) {
  double b = amplitude;
  const double h = 0.5 * w_rad_s * s.segment_s;
  for (int m = 1; m <= s.degree + 1; ++m) b *= h / m;  // h^(N+1) / (N+1)!
  return b / std::ldexp(1.0, s.degree);
}

template <int K>
class ChebyshevSegments {
 public:
  using Sample = std::array<double, K>;
  using Function = std::function<Sample(double t_s)>;

  ChebyshevSegments(const ChebyshevSettings& settings, Function f) : settings_(settings), f_(std::move(f)) {
    if (!(settings_.segment_s > 0.0) || settings_.degree < 1 || settings_.degree > kMaxDegree)
      throw std::invalid_argument("Chebyshev cache: segment " + std::to_string(settings_.segment_s) + " s, degree " +
                                  std::to_string(settings_.degree) + " (expected > 0 s, 1.." +
                                  std::to_string(kMaxDegree) + ")");
  }

  // A copy owns its own segments; the last-used pointer must not follow it.
  ChebyshevSegments(const ChebyshevSegments& o) : settings_(o.settings_), f_(o.f_), segments_(o.segments_) {}
  ChebyshevSegments& operator=(const ChebyshevSegments& o) {
    if (this != &o) {
      settings_ = o.settings_;
      f_ = o.f_;
      segments_ = o.segments_;
      last_ = nullptr;
    }
    return *this;
  }
  // The map's nodes move with it, so last_ stays valid in the target.
  ChebyshevSegments(ChebyshevSegments&& o) noexcept
      : settings_(o.settings_), f_(std::move(o.f_)), segments_(std::move(o.segments_)),
        last_(std::exchange(o.last_, nullptr)), last_index_(o.last_index_) {}
  ChebyshevSegments& operator=(ChebyshevSegments&& o) noexcept {
    settings_ = o.settings_;
    f_ = std::move(o.f_);
    segments_ = std::move(o.segments_);
    last_ = std::exchange(o.last_, nullptr);
    last_index_ = o.last_index_;
    return *this;
  }

  Sample operator()(double t_s) {
    const double kf = std::floor(t_s / settings_.segment_s);
    // Also refuses NaN and infinite times (no segment holds them).
    if (!(std::abs(kf) < 0x1p52))
      throw std::domain_error("Chebyshev cache: time " + std::to_string(t_s) + " s has no segment");
    const long long k = static_cast<long long>(kf);
    if (!last_ || k != last_index_) {
      auto it = segments_.find(k);
      if (it == segments_.end()) it = segments_.emplace(k, fit(static_cast<double>(k) * settings_.segment_s)).first;
      last_ = &it->second;
      last_index_ = k;
    }
    return evaluate(*last_, t_s);
  }

  const ChebyshevSettings& settings() const { return settings_; }
  std::size_t segments_built() const { return segments_.size(); }

 private:
  static constexpr int kMaxDegree = 32;
  struct Segment {
    double start_s = 0.0;
    std::array<Sample, kMaxDegree + 1> c{};  // c[j][i]: coefficient of T_j, component i; c[0] halved
  };

  Segment fit(double start_s) const {
    const int n = settings_.degree + 1;
    Segment s;
    s.start_s = start_s;
    std::array<Sample, kMaxDegree + 1> samples{};
    for (int j = 0; j < n; ++j) {
      const double x = std::cos(units::kPi * (j + 0.5) / n);
      samples[j] = f_(start_s + 0.5 * settings_.segment_s * (1.0 + x));
    }
    for (int m = 0; m < n; ++m) {
      Sample sum{};
      for (int j = 0; j < n; ++j) {
        const double w = std::cos(units::kPi * m * (j + 0.5) / n);
        for (int i = 0; i < K; ++i) sum[i] += w * samples[j][i];
      }
      for (int i = 0; i < K; ++i) s.c[m][i] = (m == 0 ? 1.0 : 2.0) / n * sum[i];
    }
    return s;
  }

  Sample evaluate(const Segment& s, double t_s) const {
    const double x = 2.0 * (t_s - s.start_s) / settings_.segment_s - 1.0;
    Sample b1{}, b2{}, out{};
    for (int m = settings_.degree; m >= 1; --m)
      for (int i = 0; i < K; ++i) {
        const double b0 = 2.0 * x * b1[i] - b2[i] + s.c[m][i];
        b2[i] = b1[i];
        b1[i] = b0;
      }
    for (int i = 0; i < K; ++i) out[i] = x * b1[i] - b2[i] + s.c[0][i];
    return out;
  }

  ChebyshevSettings settings_;
  Function f_;
  std::map<long long, Segment> segments_;  // node-based: last_ stays valid as segments are added
  const Segment* last_ = nullptr;
  long long last_index_ = 0;
};

}  // namespace sixdof
