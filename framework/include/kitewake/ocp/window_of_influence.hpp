#pragma once
// The window of influence (paper B Sect. 5.3) as the weight with which an
// observer sees a wake element, from the two places along the loop: where
// the element was shed and where the observer is, both in window intervals
// (T / N_w) counted round the loop of `loop` window intervals.
//
// discrete (Eq. 52-57): the observer's window interval and the element's are
//   compared; weight 1 within N_f intervals of each other, else 0. The window
//   jumps as the wing passes from one interval to the next.
// continuous (paper B Sect. 6.2 and 7, the remedy it names): the window is
//   centred on the observer's own time. Weight 1 up to the distance
//   N_f + 1/2 - e/2, 0 from N_f + 1/2 + e/2, and between them a quintic
//   smooth step (value, slope and curvature continuous, so an element enters
//   and leaves the window without a kink). The blend is point-symmetric about
//   N_f + 1/2 (w(c - x) + w(c + x) = 1), so the window still spans
//   2 N_f + 1 intervals on average: with elements spaced evenly by a
//   divisor of e and of 2 N_f + 1 - e, the weights of the elements a node
//   sees add up to exactly the discrete window's count, wherever the node is.
//
// In the OCP both positions are fixed fractions of the period (node and
// shedding times are in units of T), so the weights are constants of the
// NLP: the window changes which copies a row sums and by how much, never the
// smoothness or the exactness of its derivatives.

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace kitewake {

// The quintic smooth step on [0, 1]: 0 -> 1 with zero slope and curvature
// at both ends, and s(x) + s(1 - x) = 1.
inline double smooth_step(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
}

struct WindowOfInfluence {
  bool continuous = false;
  int loop = 16;        // window intervals per loop
  int neighbours = 4;   // N_f
  double edge = 1.0;    // width of the continuous window's blended edge, window intervals

  // The whole loop at full weight: no edge, both windows see every element.
  bool whole_loop() const { return 2 * neighbours + 1 >= loop; }

  // Eq. 56-57: the window intervals of the element and the observer.
  double discrete_weight(int shed_interval, int observer_interval) const {
    int d = std::abs(shed_interval - observer_interval) % loop;
    d = std::min(d, loop - d);
    return d <= neighbours ? 1.0 : 0.0;
  }

  // The continuous window at positions in window intervals (any real).
  double continuous_weight(double shed_position, double observer_position) const {
    if (whole_loop()) return 1.0;
    double d = std::fmod(std::abs(shed_position - observer_position), static_cast<double>(loop));
    d = std::min(d, loop - d);
    const double inner = neighbours + 0.5 - 0.5 * edge;
    return 1.0 - smooth_step((d - inner) / edge);
  }
};

}  // namespace kitewake
