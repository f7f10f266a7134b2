// Periodic spline, adaptive quadrature and CSV input against closed forms.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "kitewake/core/error.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/numerics/adaptive_quadrature.hpp"
#include "kitewake/numerics/periodic_spline.hpp"
#include "test_files.hpp"

using namespace kitewake;
using ::testing::HasSubstr;
constexpr double pi = std::numbers::pi;

namespace {
double f(double t, double P) { return std::sin(2 * pi * t / P) + 0.3 * std::cos(4 * pi * t / P + 1); }
double df(double t, double P) {
  return 2 * pi / P * std::cos(2 * pi * t / P) - 0.3 * 4 * pi / P * std::sin(4 * pi * t / P + 1);
}
// Max error of the spline through n jittered samples of f, over a dense grid.
std::pair<double, double> spline_errors(int n, double P) {
  std::vector<double> t, y;
  for (int i = 0; i < n; ++i) {
    const double ti = 0.7 + P * (i + 0.2 * std::sin(i)) / n;  // non-uniform, shifted start
    t.push_back(ti);
    y.push_back(f(ti, P));
  }
  const PeriodicSpline s(t, y, P);
  double ev = 0, ed = 0;
  for (int k = 0; k <= 2000; ++k) {
    const double tt = -P + 3 * P * k / 2000;  // three periods: the wrap is exercised
    ev = std::max(ev, std::abs(s.value(tt) - f(tt, P)));
    ed = std::max(ed, std::abs(s.derivative(tt) - df(tt, P)));
  }
  return {ev, ed};
}
}  // namespace

TEST(PeriodicSpline, InterpolatesTheSamplesExactly) {
  const std::vector<double> t{0, 0.5, 1.7, 2.2}, y{1, -2, 0.5, 3};
  const PeriodicSpline s(t, y, 3.0);
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(s.value(t[i]), y[i], 1e-14);
    EXPECT_NEAR(s.value(t[i] + 3.0), y[i], 1e-13);  // periodic
  }
}

TEST(PeriodicSpline, FourthOrderValuesAndThirdOrderDerivatives) {
  const auto [v1, d1] = spline_errors(40, 5.0);
  const auto [v2, d2] = spline_errors(80, 5.0);
  EXPECT_NEAR(std::log2(v1 / v2), 4.0, 0.3);
  EXPECT_NEAR(std::log2(d1 / d2), 3.0, 0.3);
  EXPECT_LT(v2, 2e-6);
}

TEST(PeriodicSpline, RejectsBadSamples) {
  EXPECT_THROW(PeriodicSpline({0, 1}, {0, 1}, 2.0), InputError);
  EXPECT_THROW(PeriodicSpline({0, 1, 1}, {0, 1, 2}, 2.0), InputError);
  EXPECT_THROW(PeriodicSpline({0, 1, 2}, {0, 1, 2}, 2.0), InputError);  // spans the period
}

TEST(AdaptiveQuadrature, ClosedFormIntegrals) {
  // int_0^pi (sin, t^2, e^t) dt = (2, pi^3/3, e^pi - 1)
  const auto r = integrate_adaptive([](double t) { return Vec3<double>{std::sin(t), t * t, std::exp(t)}; }, 0, pi,
                                    {1e-12, 1e-12, 1000});
  EXPECT_NEAR(r.value.x, 2.0, 1e-12);
  EXPECT_NEAR(r.value.y, pi * pi * pi / 3, 1e-11);
  EXPECT_NEAR(r.value.z, std::exp(pi) - 1, 1e-11);
  // An integrable end-point singularity: int_0^1 t^(-1/2) dt = 2.
  const auto s = integrate_adaptive([](double t) { return Vec3<double>{1 / std::sqrt(t), 0, 0}; }, 0, 1,
                                    {1e-9, 1e-9, 5000});
  EXPECT_NEAR(s.value.x, 2.0, 1e-8);
  // Not reachable within the budget: a RunError, not a wrong number.
  EXPECT_THROW(integrate_adaptive([](double t) { return Vec3<double>{1 / t, 0, 0}; }, 0, 1, {1e-9, 1e-9, 50}),
               RunError);
}

namespace {
std::string write_temp(const std::string& name, const std::string& text) { return test_files::write(name, text); }
std::string csv_error(const std::string& path, const std::vector<std::string>& cols) {
  try {
    CsvTable::read(path, cols);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(Csv, ReadsColumnsInAnyOrderSkippingCommentsAndBlankLines) {
  const auto p = write_temp("ok.csv", "# points\nz,x,y\n\n3,1,2\n 6 , 4 ,5\n");
  const auto t = CsvTable::read(p, {"x", "y", "z"});
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.number(0, "x"), 1);
  EXPECT_EQ(t.number(1, "z"), 6);
  EXPECT_EQ(t.line(1), 5);
}

TEST(Csv, ErrorsNameFileLineAndColumn) {
  const auto p = write_temp("bad.csv", "x,y,z\n1,2,3\n1,abc,3\n1,2\n");
  const std::string e = csv_error(p, {"x", "y", "z"});
  EXPECT_THAT(e, HasSubstr(p + ":3:3: column 'y': 'abc' is not a finite number"));
  EXPECT_THAT(e, HasSubstr(p + ":4: 2 values, the header has 3"));
  const auto q = write_temp("hdr.csv", "x,yy,z\n1,2,3\n");
  EXPECT_THAT(csv_error(q, {"x", "y", "z"}), HasSubstr(q + ":1:3: unknown column 'yy'; did you mean 'y'?"));
  EXPECT_THAT(csv_error(q, {"x", "y", "z"}), HasSubstr("missing column 'y'"));
  const auto n = write_temp("nan.csv", "x,y,z\n1,nan,3\n");
  EXPECT_THAT(csv_error(n, {"x", "y", "z"}), HasSubstr(":2:3: column 'y': 'nan' is not a finite number"));
  EXPECT_THAT(csv_error("/nonexistent.csv", {"x"}), HasSubstr("/nonexistent.csv: cannot open file"));
  // A path holding a newline (the sweep fuzz target's base file name): the
  // error stays one line.
  EXPECT_EQ(csv_error("/no\nsuch.csv", {"x"}), "/no\\nsuch.csv: cannot open file: no such file");
}
