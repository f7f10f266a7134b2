#pragma once
// Globally adaptive Gauss-Kronrod (7-15) quadrature of a vector-valued
// function: the interval with the largest error estimate |K15 - G7| is
// bisected until the sum of the estimates is within
// max(abs_tol, rel_tol |I|). Used for the analytic wake integral of paper B
// Eq. 19 over the wake age. Not reaching the tolerance within the interval
// budget is a RunError with the estimate reached.

#include <functional>

#include "kitewake/core/export.hpp"
#include "kitewake/core/vec3.hpp"

namespace kitewake {

struct QuadratureResult {
  Vec3<double> value;
  double error_estimate = 0;
  int evaluations = 0;
};

struct QuadratureOptions {
  double abs_tol = 1e-8;
  double rel_tol = 1e-8;
  int max_intervals = 20000;
};

KITEWAKE_API QuadratureResult integrate_adaptive(const std::function<Vec3<double>(double)>& f, double a,
                                                 double b, const QuadratureOptions& opt = {});

}  // namespace kitewake
