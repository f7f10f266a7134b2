#pragma once
// The exact Jacobian of a function templated on the scalar type, by forward
// mode (Dual1) in chunks of kDualDirections inputs: for callers that want a
// whole small Jacobian at one point (the Python module's component calls, the
// derivative checks), not for the optimizer, whose blocks are sparse.
//
// F must provide  template <class S> std::vector<S> operator()(std::span<const S> x) const.

#include <algorithm>
#include <span>
#include <vector>

#include "kitewake/core/scalar.hpp"

namespace kitewake {

// Columns [c0, c0 + kDualDirections) of the Jacobian, as rows of outputs;
// `values`, if given, receives f(x).
template <class F>
std::vector<std::vector<double>> jacobian_columns(const F& f, std::span<const double> x, int c0,
                                                  std::vector<double>* values = nullptr) {
  const int n = static_cast<int>(x.size());
  std::vector<Dual1> xd(n);
  for (int i = 0; i < n; ++i) {
    xd[i] = Dual1(x[i]);
    if (i >= c0 && i < c0 + kDualDirections) xd[i].d[i - c0] = 1.0;
  }
  const std::vector<Dual1> y = f.template operator()<Dual1>(std::span<const Dual1>(xd));
  std::vector<std::vector<double>> cols(y.size());
  if (values) values->resize(y.size());
  for (std::size_t r = 0; r < y.size(); ++r) {
    if (values) (*values)[r] = y[r].v;
    for (int j = c0; j < std::min(n, c0 + kDualDirections); ++j) cols[r].push_back(y[r].d[j - c0]);
  }
  return cols;
}

// f(x) and its whole Jacobian, rows of outputs by columns of inputs.
template <class F>
std::vector<std::vector<double>> dense_jacobian(const F& f, std::span<const double> x, std::vector<double>& values) {
  const int n = static_cast<int>(x.size());
  std::vector<std::vector<double>> jac;
  if (n == 0) {
    values = f.template operator()<double>(x);
    jac.assign(values.size(), {});
    return jac;
  }
  for (int c0 = 0; c0 < n; c0 += kDualDirections) {
    const auto cols = jacobian_columns(f, x, c0, c0 == 0 ? &values : nullptr);
    if (c0 == 0) jac.assign(cols.size(), {});
    for (std::size_t r = 0; r < cols.size(); ++r) jac[r].insert(jac[r].end(), cols[r].begin(), cols[r].end());
  }
  return jac;
}

}  // namespace kitewake
