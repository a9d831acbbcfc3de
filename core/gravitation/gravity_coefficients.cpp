#include "core/gravitation/gravity_coefficients.hpp"

#include <fstream>
#include <sstream>
#include <string>

namespace sixdof {

GravityCoefficients::GravityCoefficients(int max_degree, double mu, double r_ref)
    : max_degree_(max_degree), mu_m3_s2_(mu), r_ref_m_(r_ref) {
  if (max_degree < 0) throw std::invalid_argument("gravity field degree must be >= 0");
  const std::size_t n = static_cast<std::size_t>(index(max_degree, max_degree) + 1);
  c_.assign(n, 0.0);
  s_.assign(n, 0.0);
  c_[0] = 1.0;
}

void GravityCoefficients::set(int n, int m, double c, double s) {
  if (n < 0 || m < 0 || m > n || n > max_degree_) throw std::out_of_range("gravity coefficient index out of range");
  c_[static_cast<std::size_t>(index(n, m))] = c;
  s_[static_cast<std::size_t>(index(n, m))] = s;
}

GravityCoefficients GravityCoefficients::truncated(int n_max) const {
  if (n_max > max_degree_) throw std::invalid_argument("cannot truncate a gravity field to a higher degree");
  GravityCoefficients g(n_max, mu_m3_s2_, r_ref_m_);
  for (int n = 0; n <= n_max; ++n)
    for (int m = 0; m <= n; ++m) g.set(n, m, C(n, m), S(n, m));
  return g;
}

GravityCoefficients read_gravity_coefficients(const std::filesystem::path& file, int max_degree, double mu,
                                              double r_ref) {
  std::ifstream in(file);
  if (!in) throw GravityFileError(file.string() + ": cannot open gravity coefficient file");
  if (max_degree < 2) throw GravityFileError(file.string() + ": requested degree " + std::to_string(max_degree) + " < 2");
  GravityCoefficients g(max_degree, mu, r_ref);
  std::vector<int> seen_line(static_cast<std::size_t>(GravityCoefficients::index(max_degree, max_degree) + 1), 0);
  std::string line;
  int line_no = 0;
  bool header_seen = false;
  auto fail = [&](const std::string& what) -> void {
    throw GravityFileError(file.string() + ":" + std::to_string(line_no) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    if (!header_seen) {
      std::istringstream h(line);
      std::string a, b, c, d;
      h >> a >> b >> c >> d;
      if (a != "Degree" || b != "Order" || c != "C" || d != "S")
        fail("expected the header line 'Degree Order C S', got '" + line + "'");
      header_seen = true;
      continue;
    }
    std::istringstream row(line);
    long n = -1, m = -1;
    double c = 0.0, s = 0.0;
    std::string extra;
    if (!(row >> n >> m >> c >> s)) fail("expected 'degree order C S' (two integers, two numbers), got '" + line + "'");
    if (row >> extra) fail("unexpected text '" + extra + "' after 'degree order C S'");
    if (n < 2 || m < 0 || m > n) fail("invalid degree/order (" + std::to_string(n) + ", " + std::to_string(m) + ")");
    if (m == 0 && s != 0.0) fail("S(n, 0) must be 0");
    if (n > max_degree) continue;
    const auto k = static_cast<std::size_t>(GravityCoefficients::index(static_cast<int>(n), static_cast<int>(m)));
    if (seen_line[k])
      fail("duplicate coefficient (" + std::to_string(n) + ", " + std::to_string(m) + "), first on line " +
           std::to_string(seen_line[k]));
    seen_line[k] = line_no;
    g.set(static_cast<int>(n), static_cast<int>(m), c, s);
  }
  if (!header_seen) throw GravityFileError(file.string() + ": no 'Degree Order C S' header and no coefficients");
  for (int n = 2; n <= max_degree; ++n)
    for (int m = 0; m <= n; ++m)
      if (!seen_line[static_cast<std::size_t>(GravityCoefficients::index(n, m))])
        throw GravityFileError(file.string() + ": coefficient (" + std::to_string(n) + ", " + std::to_string(m) +
                               ") missing (degree " + std::to_string(max_degree) + " requested)");
  return g;
}

}  // namespace sixdof
