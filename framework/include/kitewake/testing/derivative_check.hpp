#pragma once
// Checks that a function templated on the scalar type agrees across the
// closed scalar set: values of double, Dual1, Dual2 and Adjoint1 agree to
// round-off, first derivatives (Dual1) match central finite differences of
// the double version, second derivatives (Dual2) match central finite
// differences of the Dual1 gradients and are symmetric, and the
// forward-over-reverse Hessian of a weighted sum of outputs (Adjoint1)
// matches the Dual2 Hessians. Inputs wider than the dual's directions
// are taken in chunks. Used by the conformance kit, available to plugin tests.
//
// F must provide  template <class S> std::vector<S> operator()(std::span<const S> x) const.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "kitewake/core/dense_jacobian.hpp"
#include "kitewake/core/scalar.hpp"

namespace kitewake::testing {

struct DerivativeCheckOptions {
  double value_rtol = 1e-12;      // dual values against double
  double jacobian_rtol = 1e-5;    // against finite differences, relative to the row's scale
  double hessian_rtol = 1e-4;
  double fd_step = 1e-6;          // relative step, times max(1, |x_j|)
  double symmetry_rtol = 1e-8;    // AD Hessian against its transpose (round-off of iterated solves)
  double reverse_rtol = 1e-8;     // forward-over-reverse Hessian against Dual2
  std::size_t reverse_tape_limit = 200000;  // operations (about 50 MB of tape); longer evaluations are noted, not checked
  bool check_hessian = true;      // every chunk pair of inputs, however wide
};

struct DerivativeReport {
  // The first few disagreements, each with both values, the absolute and
  // relative error and the tolerance; the rest are only counted.
  static constexpr std::size_t kShownFailures = 3;
  std::vector<std::string> failures;  // empty: all agree
  std::size_t more_failures = 0;      // beyond those shown
  std::vector<std::string> notes;     // what was not checked, and why
  double max_jacobian_error = 0;      // relative, worst entry
  double max_hessian_error = 0;
  double max_asymmetry = 0;           // relative, worst |H_ij - H_ji|
  double max_reverse_error = 0;       // relative, forward-over-reverse against Dual2
  bool ok() const { return failures.empty(); }
};

namespace detail {

inline double rel_err(double a, double b, double scale) {
  return std::abs(a - b) / std::max(scale, 1e-300);
}

// A number with its significant digits, for messages.
inline std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// "WHAT: A_NAME a, B_NAME b (absolute error |a - b|, relative error
// |a - b| / scale, tolerance tol)": what a failed comparison prints.
inline std::string mismatch(const std::string& what, const char* a_name, double a, const char* b_name, double b,
                            double scale, double tol) {
  char tail[160];
  std::snprintf(tail, sizeof tail, " (absolute error %.3g, relative error %.3g, tolerance %.3g)", std::abs(a - b),
                rel_err(a, b, scale), tol);
  return what + ": " + a_name + " " + num(a) + ", " + b_name + " " + num(b) + tail;
}

inline std::string output_name(std::size_t r) { return "output " + std::to_string(r); }

template <class F>
std::vector<double> eval_double(const F& f, const std::vector<double>& x) {
  return f.template operator()<double>(std::span<const double>(x));
}

}  // namespace detail

template <class F>
DerivativeReport check_derivatives(const F& f, const std::vector<double>& x,
                                   const DerivativeCheckOptions& opt = {}) {
  DerivativeReport rep;
  const int n = static_cast<int>(x.size());
  const std::vector<double> y = detail::eval_double(f, x);
  const std::size_t m = y.size();
  auto fail = [&](std::string s) {
    if (rep.failures.size() < DerivativeReport::kShownFailures) rep.failures.push_back(std::move(s));
    else ++rep.more_failures;
  };
  using detail::mismatch;
  using detail::output_name;
  for (std::size_t r = 0; r < m; ++r)
    if (!std::isfinite(y[r])) fail(output_name(r) + " is not finite: " + detail::num(y[r]));
  if (!rep.ok()) return rep;
  if (detail::eval_double(f, x) != y) fail("two evaluations at the same point differ (not deterministic)");

  // Full Jacobian by Dual1, chunk by chunk; values checked on the way.
  std::vector<std::vector<double>> J(m, std::vector<double>(n));
  for (int c0 = 0; c0 < n; c0 += kDualDirections) {
    std::vector<double> v;
    auto cols = jacobian_columns(f, std::span<const double>(x), c0, &v);
    if (cols.size() != m) {
      fail("Dual1 evaluation returns a different number of outputs than double");
      return rep;
    }
    for (std::size_t r = 0; r < m; ++r) {
      if (detail::rel_err(v[r], y[r], std::max(1.0, std::abs(y[r]))) > opt.value_rtol)
        fail(mismatch(output_name(r) + ": value", "Dual1", v[r], "double", y[r], std::max(1.0, std::abs(y[r])),
                      opt.value_rtol));
      for (std::size_t j = 0; j < cols[r].size(); ++j) J[r][c0 + j] = cols[r][j];
    }
  }
  // Against central differences.
  std::vector<std::vector<double>> Jfd(m, std::vector<double>(n));
  for (int j = 0; j < n; ++j) {
    const double h = opt.fd_step * std::max(1.0, std::abs(x[j]));
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    const auto yp = detail::eval_double(f, xp), ym = detail::eval_double(f, xm);
    for (std::size_t r = 0; r < m; ++r) Jfd[r][j] = (yp[r] - ym[r]) / (2 * h);
  }
  // Per-row scale of the first derivatives: entries are compared relative to
  // the largest of their row, with a floor tied to the output's magnitude.
  std::vector<double> row_scale(m);
  for (std::size_t r = 0; r < m; ++r) {
    double scale = 1e-8 * std::max(1.0, std::abs(y[r]));
    for (int j = 0; j < n; ++j) scale = std::max({scale, std::abs(J[r][j]), std::abs(Jfd[r][j])});
    row_scale[r] = scale;
    for (int j = 0; j < n; ++j) {
      if (!std::isfinite(J[r][j])) {
        fail("d output " + std::to_string(r) + " / d input " + std::to_string(j) + " is not finite");
        continue;
      }
      const double e = detail::rel_err(J[r][j], Jfd[r][j], scale);
      rep.max_jacobian_error = std::max(rep.max_jacobian_error, e);
      if (e > opt.jacobian_rtol)
        fail(mismatch("d output " + std::to_string(r) + " / d input " + std::to_string(j), "AD", J[r][j],
                      "finite differences", Jfd[r][j], scale, opt.jacobian_rtol));
    }
  }
  if (!opt.check_hessian) return rep;

  // Second derivatives by Dual2: outer seeds chunk A, inner seeds chunk B,
  // for every pair of chunks, so every entry H_ij is computed twice (as
  // (i, j) and (j, i)); the full Hessian of each output is kept for the
  // symmetry check.
  const int chunks = (n + kDualDirections - 1) / kDualDirections;
  std::vector<std::vector<double>> H(m, std::vector<double>(static_cast<std::size_t>(n) * n, 0.0));
  std::vector<double> hessian_scale(m, 0.0);
  for (int a = 0; a < chunks; ++a) {
    for (int b = 0; b < chunks; ++b) {
      const int A0 = a * kDualDirections, B0 = b * kDualDirections;
      std::vector<Dual2> xd(n);
      for (int i = 0; i < n; ++i) {
        Dual1 inner(x[i]);
        if (i >= B0 && i < B0 + kDualDirections) inner.d[i - B0] = 1.0;
        xd[i] = Dual2(inner);
        if (i >= A0 && i < A0 + kDualDirections) xd[i].d[i - A0] = Dual1(1.0);
      }
      const std::vector<Dual2> y2 = f.template operator()<Dual2>(std::span<const Dual2>(xd));
      // Finite differences of the Dual1 gradient (columns B) along inputs A.
      for (int i = A0; i < std::min(n, A0 + kDualDirections); ++i) {
        const double h = opt.fd_step * 10 * std::max(1.0, std::abs(x[i]));
        std::vector<double> xp = x, xm = x;
        xp[i] += h;
        xm[i] -= h;
        const auto gp = jacobian_columns(f, std::span<const double>(xp), B0),
                   gm = jacobian_columns(f, std::span<const double>(xm), B0);
        for (std::size_t r = 0; r < m; ++r) {
          if (a == 0 && b == 0 && detail::rel_err(y2[r].v.v, y[r], std::max(1.0, std::abs(y[r]))) > opt.value_rtol)
            fail(mismatch(output_name(r) + ": value", "Dual2", y2[r].v.v, "double", y[r],
                          std::max(1.0, std::abs(y[r])), opt.value_rtol));
          // Floor: finite differences of a gradient carry noise of about
          // eps |grad| / h, so Hessian entries below 1e-4 |grad| / |x| count as zero.
          double scale = 1e-4 * row_scale[r] / std::max(1.0, std::abs(x[i]));
          for (std::size_t j = 0; j < gp[r].size(); ++j)
            scale = std::max({scale, std::abs(y2[r].d[i - A0].d[j]), std::abs(gp[r][j] - gm[r][j]) / (2 * h)});
          hessian_scale[r] = std::max(hessian_scale[r], scale);
          for (std::size_t j = 0; j < gp[r].size(); ++j) {
            const double ad = y2[r].d[i - A0].d[j];
            const double fd = (gp[r][j] - gm[r][j]) / (2 * h);
            H[r][static_cast<std::size_t>(i) * n + B0 + j] = ad;
            const double e = detail::rel_err(ad, fd, scale);
            rep.max_hessian_error = std::max(rep.max_hessian_error, e);
            if (!std::isfinite(ad) || e > opt.hessian_rtol)
              fail(mismatch("d2 output " + std::to_string(r) + " / d input " + std::to_string(i) + " d input " +
                                std::to_string(B0 + j),
                            "AD", ad, "finite differences", fd, scale, opt.hessian_rtol));
            // The first-order parts of Dual2 must equal the Dual1 Jacobian.
            if (detail::rel_err(y2[r].v.d[j], J[r][B0 + j], row_scale[r]) > 1e-10)
              fail(mismatch("d output " + std::to_string(r) + " / d input " + std::to_string(B0 + j), "Dual2",
                            y2[r].v.d[j], "Dual1", J[r][B0 + j], row_scale[r], 1e-10));
          }
        }
      }
    }
  }
  // Forward-over-reverse (Adjoint1, what the optimizer's Hessian uses): one
  // reverse sweep per chunk of 16 columns of the Hessian of a weighted sum of
  // the outputs; its values and Dual1 parts against double and Dual1, its
  // Hessian against the weighted sum of the Dual2 Hessians.
  {
    std::vector<double> weight(m);
    for (std::size_t r = 0; r < m; ++r) weight[r] = 1.0 + 0.5 * std::sin(1.0 + 2.0 * static_cast<double>(r));
    double lagrangian_scale = 0;
    for (std::size_t r = 0; r < m; ++r) lagrangian_scale += std::abs(weight[r]) * hessian_scale[r];
    AdjointTape<Dual1> tape;
    tape.set_limit(opt.reverse_tape_limit);
    std::vector<Dual1> adjoint;
    std::vector<char> live;
    for (int c0 = 0; c0 < n; c0 += kDualDirections) {
      tape.clear();
      std::vector<Adjoint1> xa(n);
      for (int i = 0; i < n; ++i) {
        Dual1 v(x[i]);
        if (i >= c0 && i < c0 + kDualDirections) v.d[i - c0] = 1.0;
        xa[i] = Adjoint1(v, &tape, tape.variable());
      }
      std::vector<Adjoint1> ya;
      try {
        ya = f.template operator()<Adjoint1>(std::span<const Adjoint1>(xa));
      } catch (const TapeBudgetExceeded&) {
        rep.notes.push_back("forward-over-reverse not checked: one evaluation records more than " +
                            std::to_string(opt.reverse_tape_limit) + " operations");
        break;
      }
      if (ya.size() != m) {
        fail("Adjoint1 evaluation returns a different number of outputs than double");
        break;
      }
      adjoint.assign(tape.size(), Dual1(0.0));
      live.assign(tape.size(), 0);
      for (std::size_t r = 0; r < m; ++r) {
        if (detail::rel_err(ya[r].v.v, y[r], std::max(1.0, std::abs(y[r]))) > opt.value_rtol)
          fail(mismatch(output_name(r) + ": value", "Adjoint1", ya[r].v.v, "double", y[r],
                        std::max(1.0, std::abs(y[r])), opt.value_rtol));
        for (int j = c0; j < std::min(n, c0 + kDualDirections); ++j)
          if (detail::rel_err(ya[r].v.d[j - c0], J[r][j], row_scale[r]) > 1e-10)
            fail(mismatch("d output " + std::to_string(r) + " / d input " + std::to_string(j), "Adjoint1",
                          ya[r].v.d[j - c0], "Dual1", J[r][j], row_scale[r], 1e-10));
        if (ya[r].recorded() && ya[r].tape == &tape)
          adjoint[static_cast<std::size_t>(ya[r].id)] += Dual1(weight[r]), live[static_cast<std::size_t>(ya[r].id)] = 1;
      }
      tape.reverse(adjoint, live);
      for (int i = 0; i < n; ++i)
        for (int j = c0; j < std::min(n, c0 + kDualDirections); ++j) {
          double expected = 0;
          for (std::size_t r = 0; r < m; ++r) expected += weight[r] * H[r][static_cast<std::size_t>(i) * n + j];
          const double got = adjoint[static_cast<std::size_t>(xa[i].id)].d[j - c0];
          const double e = detail::rel_err(got, expected, std::max(lagrangian_scale, 1e-300));
          rep.max_reverse_error = std::max(rep.max_reverse_error, e);
          if (!std::isfinite(got) || e > opt.reverse_rtol)
            fail(mismatch("d2 (weighted sum) / d input " + std::to_string(i) + " d input " + std::to_string(j),
                          "forward-over-reverse", got, "Dual2", expected, std::max(lagrangian_scale, 1e-300),
                          opt.reverse_rtol));
        }
    }
  }
  // Symmetry: the outer and inner seeds of Dual2 are different code paths
  // through the plugin's arithmetic; a term differentiated in one and not the
  // other shows up here even where finite differences are too noisy.
  for (std::size_t r = 0; r < m; ++r)
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const double hij = H[r][static_cast<std::size_t>(i) * n + j], hji = H[r][static_cast<std::size_t>(j) * n + i];
        const double e = detail::rel_err(hij, hji, std::max(hessian_scale[r], 1e-300));
        rep.max_asymmetry = std::max(rep.max_asymmetry, e);
        if (e > opt.symmetry_rtol)
          fail(mismatch("d2 output " + std::to_string(r) + " / d input " + std::to_string(i) + " d input " +
                            std::to_string(j) + " against its transpose (the Hessian is not symmetric)",
                        "H_ij", hij, "H_ji", hji, std::max(hessian_scale[r], 1e-300), opt.symmetry_rtol));
      }
  return rep;
}

}  // namespace kitewake::testing
