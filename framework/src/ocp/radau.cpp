#include "kitewake/ocp/radau.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "kitewake/core/error.hpp"

namespace kitewake {

namespace {
// P_n(x) and P_{n-1}(x) by the three-term recurrence.
std::pair<double, double> legendre(int n, double x) {
  double p0 = 1, p1 = x;
  if (n == 0) return {1.0, 0.0};
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
    p0 = p1, p1 = p2;
  }
  return {p1, p0};
}
double radau_function(int d, double t) {
  const double x = 2 * t - 1;
  const auto [pd, pd1] = legendre(d, x);
  return pd - pd1;
}
}  // namespace

std::vector<double> lagrange_basis(const std::vector<double>& nodes, double t) {
  std::vector<double> l(nodes.size(), 1.0);
  for (std::size_t r = 0; r < nodes.size(); ++r)
    for (std::size_t m = 0; m < nodes.size(); ++m)
      if (m != r) l[r] *= (t - nodes[m]) / (nodes[r] - nodes[m]);
  return l;
}

RadauCollocation radau_collocation(int d) {
  if (d < 1 || d > 9) throw InputError("collocation degree must be in [1, 9], got " + std::to_string(d));
  RadauCollocation c;
  c.degree = d;
  // The d roots interlace; bracket them on a fine grid and bisect (robust for
  // every degree, no initial-guess tuning).
  const int grid = 400 * d;
  double a = 0, fa = radau_function(d, 1e-14);
  for (int k = 1; k <= grid; ++k) {
    const double b = k == grid ? 1.0 : static_cast<double>(k) / grid;
    const double fb = radau_function(d, b);
    if (k == grid) {
      c.points.push_back(1.0);
      break;
    }
    if ((fa < 0) != (fb < 0)) {
      double lo = a, hi = b, flo = fa;
      for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
        const double m = 0.5 * (lo + hi), fm = radau_function(d, m);
        if ((fm < 0) == (flo < 0)) lo = m, flo = fm;
        else hi = m;
      }
      c.points.push_back(0.5 * (lo + hi));
    }
    a = b, fa = fb;
  }
  if (static_cast<int>(c.points.size()) != d) throw RunError("Radau points: root search failed");
  // Quadrature weights from the moments: sum_j b_j tau_j^k = 1 / (k + 1).
  Eigen::MatrixXd V(d, d);
  Eigen::VectorXd m(d);
  for (int k = 0; k < d; ++k) {
    for (int j = 0; j < d; ++j) V(k, j) = std::pow(c.points[j], k);
    m(k) = 1.0 / (k + 1);
  }
  const Eigen::VectorXd b = V.colPivHouseholderQr().solve(m);
  c.weights.assign(b.data(), b.data() + d);
  // Derivative of the Lagrange basis on {0, tau_1..tau_d} at each tau_j.
  std::vector<double> nodes{0.0};
  nodes.insert(nodes.end(), c.points.begin(), c.points.end());
  c.derivative.assign(d, std::vector<double>(d + 1, 0.0));
  for (int j = 0; j < d; ++j) {
    const double t = c.points[j];
    for (int r = 0; r <= d; ++r) {
      double s = 0;
      for (int m2 = 0; m2 <= d; ++m2) {
        if (m2 == r) continue;
        double p = 1.0 / (nodes[r] - nodes[m2]);
        for (int q = 0; q <= d; ++q)
          if (q != r && q != m2) p *= (t - nodes[q]) / (nodes[r] - nodes[q]);
        s += p;
      }
      c.derivative[j][r] = s;
    }
  }
  return c;
}

}  // namespace kitewake
