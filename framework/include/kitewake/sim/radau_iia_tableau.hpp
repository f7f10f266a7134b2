#pragma once
// The Butcher tableau of the 3-stage Radau IIA method (order 5, stiffly
// accurate: b is the last row of A), as Hairer & Wanner, Solving Ordinary
// Differential Equations II, Table IV.5.6, print it. The time integrator of
// the kite DAE (sim/dae_integrator.hpp) uses it; tests check it against the
// published values and the simplifying order conditions B(5), C(3), D(2).

#include <cmath>

namespace kitewake {

struct RadauIIATableau {
  double c[3];     // stage abscissae: the right Radau points on [0, 1], c_3 = 1
  double a[3][3];  // stage coefficients; row 3 is the weights b
};

inline RadauIIATableau radau_iia_tableau() {
  const double s6 = std::sqrt(6.0);
  return {{(4 - s6) / 10, (4 + s6) / 10, 1.0},
          {{(88 - 7 * s6) / 360, (296 - 169 * s6) / 1800, (-2 + 3 * s6) / 225},
           {(296 + 169 * s6) / 1800, (88 + 7 * s6) / 360, (-2 - 3 * s6) / 225},
           {(16 - s6) / 36, (16 + s6) / 36, 1.0 / 9}}};
}

}  // namespace kitewake
