#pragma once
// Radau IIA collocation on the unit interval (paper B Sect. 5.4): the d
// collocation points are the roots of P_d(2t-1) - P_{d-1}(2t-1) (the right
// Radau points, the last one at t = 1). With the interval start t_0 = 0 they
// carry a Lagrange polynomial of degree d for the states; the algebraic
// variables and the controls live on the collocation points only.

#include <vector>

#include "kitewake/core/export.hpp"

namespace kitewake {

struct RadauCollocation {
  int degree = 0;
  std::vector<double> points;   // tau_1 .. tau_d in (0, 1], tau_d = 1
  std::vector<double> weights;  // quadrature weights b_j, sum 1 (exact to degree 2d-2)
  // derivative[j][r] = l_r'(tau_j) for j = 1..d (row j-1), r = 0..d, where l_r
  // is the Lagrange basis on {0, tau_1, .., tau_d}: x'(tau_j) = sum_r D[j][r] x_r.
  std::vector<std::vector<double>> derivative;
};

KITEWAKE_API RadauCollocation radau_collocation(int degree);

// Lagrange basis on `nodes` evaluated at t.
KITEWAKE_API std::vector<double> lagrange_basis(const std::vector<double>& nodes, double t);

}  // namespace kitewake
