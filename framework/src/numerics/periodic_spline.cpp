#include "kitewake/numerics/periodic_spline.hpp"

#include <algorithm>
#include <cmath>

#include "kitewake/core/error.hpp"

namespace kitewake {

PeriodicSpline::PeriodicSpline(std::vector<double> t, std::vector<double> y, double period)
    : t_(std::move(t)), y_(std::move(y)), period_(period) {
  const std::size_t n = t_.size();
  if (n < 3 || y_.size() != n) throw InputError("periodic spline: needs at least 3 samples");
  if (!(period > 0)) throw InputError("periodic spline: the period must be positive");
  for (std::size_t i = 1; i < n; ++i)
    if (!(t_[i] > t_[i - 1])) throw InputError("periodic spline: sample times must increase strictly");
  if (!(t_.back() - t_.front() < period))
    throw InputError("periodic spline: the samples span a full period or more (the last sample must "
                     "come before t0 + period)");
  // Cyclic tridiagonal system for the second derivatives:
  //   h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (s_i - s_{i-1}),
  // solved by the Thomas algorithm with a Sherman-Morrison correction.
  auto h = [&](std::size_t i) { return i + 1 < n ? t_[i + 1] - t_[i] : t_[0] + period_ - t_[n - 1]; };
  auto yy = [&](std::size_t i) { return y_[i % n]; };
  std::vector<double> a(n), b(n), c(n), r(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t im = (i + n - 1) % n;
    const double hm = h(im), hi = h(i);
    a[i] = hm;
    b[i] = 2 * (hm + hi);
    c[i] = hi;
    r[i] = 6 * ((yy(i + 1) - y_[i]) / hi - (y_[i] - y_[im]) / hm);
  }
  const double alpha = c[n - 1], beta = a[0];  // the corner entries
  const double gamma = -b[0];
  std::vector<double> bb = b;
  bb[0] -= gamma;
  bb[n - 1] -= alpha * beta / gamma;
  auto thomas = [&](std::vector<double> d) {
    std::vector<double> cp(n), x(n);
    cp[0] = c[0] / bb[0];
    d[0] /= bb[0];
    for (std::size_t i = 1; i < n; ++i) {
      const double m = bb[i] - a[i] * cp[i - 1];
      cp[i] = c[i] / m;
      d[i] = (d[i] - a[i] * d[i - 1]) / m;
    }
    x[n - 1] = d[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) x[i] = d[i] - cp[i] * x[i + 1];
    return x;
  };
  const std::vector<double> x = thomas(r);
  std::vector<double> u(n, 0.0);
  u[0] = gamma;
  u[n - 1] = alpha;
  const std::vector<double> z = thomas(u);
  const double fact = (x[0] + beta * x[n - 1] / gamma) / (1 + z[0] + beta * z[n - 1] / gamma);
  m_.resize(n);
  for (std::size_t i = 0; i < n; ++i) m_[i] = x[i] - fact * z[i];
}

std::size_t PeriodicSpline::locate(double t, double& local) const {
  double w = std::fmod(t - t_[0], period_);
  if (w < 0) w += period_;
  w += t_[0];
  const auto it = std::upper_bound(t_.begin(), t_.end(), w);
  const std::size_t i = static_cast<std::size_t>(it - t_.begin()) - 1;
  local = w - t_[i];
  return i;
}

PeriodicSpline::Segment PeriodicSpline::segment(double t) const {
  Segment g;
  const std::size_t n = t_.size();
  g.i = locate(t, g.s);
  g.j = (g.i + 1) % n;
  g.h = g.i + 1 < n ? t_[g.i + 1] - t_[g.i] : t_[0] + period_ - t_[g.i];
  g.a = g.h - g.s;
  return g;
}

double PeriodicSpline::value(double t) const {
  const auto [i, j, s, h, a] = segment(t);
  return m_[i] * a * a * a / (6 * h) + m_[j] * s * s * s / (6 * h) + (y_[i] / h - m_[i] * h / 6) * a +
         (y_[j] / h - m_[j] * h / 6) * s;
}

double PeriodicSpline::derivative(double t) const {
  const auto [i, j, s, h, a] = segment(t);
  return -m_[i] * a * a / (2 * h) + m_[j] * s * s / (2 * h) - (y_[i] / h - m_[i] * h / 6) +
         (y_[j] / h - m_[j] * h / 6);
}

}  // namespace kitewake
