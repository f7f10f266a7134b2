#include "kitewake/numerics/adaptive_quadrature.hpp"

#include <fmt/format.h>

#include <queue>

#include "kitewake/core/error.hpp"

namespace kitewake {

namespace {

// Kronrod 15-point nodes (positive half) and weights; Gauss 7-point weights
// at the odd-indexed Kronrod nodes.
constexpr double kXk[8] = {0.991455371120812639206854697526329, 0.949107912342758524526189684047851,
                           0.864864423359769072789712788640926, 0.741531185599394439863864773280788,
                           0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
                           0.207784955007898467600689403773245, 0.000000000000000000000000000000000};
constexpr double kWk[8] = {0.022935322010529224963732008058970, 0.063092092629978553290700663189204,
                           0.104790010322250183839876322541518, 0.140653259715525918745189590510238,
                           0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
                           0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
constexpr double kWg[4] = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                           0.381830050505118944950369775488975, 0.417959183673469387755102040816327};

struct Panel {
  double a, b;
  Vec3<double> value;
  double error;
  bool operator<(const Panel& o) const { return error < o.error; }
};

Panel gauss_kronrod(const std::function<Vec3<double>(double)>& f, double a, double b) {
  const double c = 0.5 * (a + b), h = 0.5 * (b - a);
  Vec3<double> k{}, g{};
  const Vec3<double> fc = f(c);
  k += fc * kWk[7];
  g += fc * kWg[3];
  for (int j = 0; j < 7; ++j) {
    const Vec3<double> f1 = f(c - h * kXk[j]), f2 = f(c + h * kXk[j]);
    k += (f1 + f2) * kWk[j];
    if (j % 2 == 1) g += (f1 + f2) * kWg[j / 2];
  }
  k *= h;
  g *= h;
  return {a, b, k, norm(k - g)};
}

}  // namespace

QuadratureResult integrate_adaptive(const std::function<Vec3<double>(double)>& f, double a, double b,
                                    const QuadratureOptions& opt) {
  QuadratureResult r;
  if (a == b) return r;
  std::priority_queue<Panel> q;
  Panel p = gauss_kronrod(f, a, b);
  Vec3<double> total = p.value;
  double error = p.error;
  q.push(p);
  int evaluations = 15;
  while (error > std::max(opt.abs_tol, opt.rel_tol * norm(total))) {
    if (static_cast<int>(q.size()) >= opt.max_intervals)
      throw RunError(fmt::format("adaptive quadrature over [{}, {}] did not reach the tolerance {:.3g} "
                                 "within {} intervals (error estimate {:.3g})",
                                 a, b, std::max(opt.abs_tol, opt.rel_tol * norm(total)), opt.max_intervals,
                                 error));
    const Panel worst = q.top();
    q.pop();
    const double mid = 0.5 * (worst.a + worst.b);
    const Panel l = gauss_kronrod(f, worst.a, mid), rr = gauss_kronrod(f, mid, worst.b);
    evaluations += 30;
    total += l.value + rr.value - worst.value;
    error += l.error + rr.error - worst.error;
    q.push(l);
    q.push(rr);
  }
  // Recompute the sum from the panels: the running update accumulates rounding.
  Vec3<double> sum{};
  double err = 0;
  while (!q.empty()) {
    sum += q.top().value;
    err += q.top().error;
    q.pop();
  }
  r.value = sum;
  r.error_estimate = err;
  r.evaluations = evaluations;
  return r;
}

}  // namespace kitewake
