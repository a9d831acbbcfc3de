// Spherical-harmonic gravity-field coefficients and their file reader (kept
// apart from the model that uses them, as Orekit does).
//
// Coefficients are fully normalised (Kaula / IERS convention: the 4 pi
// normalisation, N_nm = sqrt((2 - delta_m0)(2n + 1)(n - m)!/(n + m)!)), Earth-fixed.
// File format (NESC-RP-12-00770 Vol II Table 74, as staged in
// <data>/models/gravity/): '#' comment lines, one header line
// "Degree Order C S", then whitespace-separated rows "n m Cbar_nm Sbar_nm".
#pragma once
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace sixdof {

struct GravityFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class GravityCoefficients {
 public:
  GravityCoefficients() = default;
  GravityCoefficients(int max_degree, double mu_m3_s2, double r_ref_m);

  int max_degree() const { return max_degree_; }
  double mu_m3_s2() const { return mu_m3_s2_; }
  double r_ref_m() const { return r_ref_m_; }
  // Fully normalised coefficients, 0 <= m <= n <= max_degree (C00 = 1 is the central term).
  double C(int n, int m) const { return c_[index(n, m)]; }
  double S(int n, int m) const { return s_[index(n, m)]; }
  void set(int n, int m, double c, double s);
  // The same field truncated to degree and order <= n_max.
  GravityCoefficients truncated(int n_max) const;

  static int index(int n, int m) { return n * (n + 1) / 2 + m; }

 private:
  int max_degree_ = 0;
  double mu_m3_s2_ = 0.0, r_ref_m_ = 0.0;
  std::vector<double> c_, s_;
};

// Reads rows with n <= max_degree (rows beyond are skipped; every (n, m) with
// 2 <= n <= max_degree must be present exactly once). C00 = 1, C1m = S1m = 0
// (centre-of-mass origin). A malformed row, a duplicate, a missing
// coefficient or an out-of-range index is a GravityFileError naming file:line.
GravityCoefficients read_gravity_coefficients(const std::filesystem::path& file, int max_degree, double mu_m3_s2,
                                              double r_ref_m);

}  // namespace sixdof
