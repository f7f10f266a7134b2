#pragma once
// Periodic cubic spline through samples (t_i, y_i) of one period P: twice
// continuously differentiable, including across the period boundary, with
// non-uniform knots. Used to interpolate prescribed periodic trajectories
// smoothly and periodically (fourth-order accurate in the sample spacing).

#include <vector>

#include "kitewake/core/export.hpp"

namespace kitewake {

class KITEWAKE_API PeriodicSpline {
 public:
  PeriodicSpline() = default;
  // t strictly increasing with t.back() - t.front() < period; at least 3 samples.
  // Throws InputError otherwise.
  PeriodicSpline(std::vector<double> t, std::vector<double> y, double period);

  double value(double t) const;
  double derivative(double t) const;
  double period() const { return period_; }

 private:
  // Interval index i and local coordinate for time t wrapped into the period.
  std::size_t locate(double t, double& local) const;
  // The interval [t_i, t_j] holding t: s = t - t_i, h its length, a = h - s.
  struct Segment {
    std::size_t i, j;
    double s, h, a;
  };
  Segment segment(double t) const;
  std::vector<double> t_, y_, m_;  // m_: second derivatives at the knots
  double period_ = 0;
};

}  // namespace kitewake
