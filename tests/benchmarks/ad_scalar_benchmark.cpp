// Which forward-mode AD type for the kernels (DESIGN: Derivatives): our
// Dual<double, 16> against Eigen's AutoDiffScalar over a fixed-size and over a
// fixed-capacity dynamic derivative vector, on one wake-element kernel (the
// dipole of paper B Eq. 26, 14 inputs: field point and element state), value
// and full gradient in one pass. Figures in docs/performance.md.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <numbers>
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "kitewake/core/scalar.hpp"

namespace {

constexpr int kInputs = 14;

// The kernel, written once for any scalar with +, -, *, / and sqrt.
template <class S>
std::array<S, 3> dipole(const std::array<S, kInputs>& x) {
  using std::sqrt;
  const S rx = x[0] - x[3], ry = x[1] - x[4], rz = x[2] - x[5];
  const S mx = -x[6] * x[13] * x[7], my = -x[6] * x[13] * x[8], mz = -x[6] * x[13] * x[9];
  const S r2 = rx * rx + ry * ry + rz * rz;
  const S rm = rx * mx + ry * my + rz * mz;
  const S inv5 = 1.0 / (r2 * r2 * sqrt(r2));
  const S k = inv5 * (1.0 / (4.0 * std::numbers::pi));
  return {(3.0 * rx * rm - mx * r2) * k, (3.0 * ry * rm - my * r2) * k, (3.0 * rz * rm - mz * r2) * k};
}

const std::array<double, kInputs> kPoint{30, -12, 140, 1, 2, 100, 25, 0, 0.6, 0.8, 1, 0, 0, 35};

template <class S, class Seed>
void run(benchmark::State& state, Seed seed) {
  std::array<S, kInputs> x;
  for (int i = 0; i < kInputs; ++i) x[i] = seed(kPoint[i], i);
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    auto u = dipole(x);
    benchmark::DoNotOptimize(u);
  }
}

void BM_Double(benchmark::State& s) {
  run<double>(s, [](double v, int) { return v; });
}

void BM_KitewakeDual16(benchmark::State& s) {
  run<kitewake::Dual1>(s, [](double v, int i) {
    kitewake::Dual1 d(v);
    d.d[i] = 1;
    return d;
  });
}

using FixedAD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 16, 1>>;
void BM_EigenAutoDiffFixed16(benchmark::State& s) {
  run<FixedAD>(s, [](double v, int i) {
    Eigen::Matrix<double, 16, 1> d = Eigen::Matrix<double, 16, 1>::Zero();
    d[i] = 1;
    return FixedAD(v, d);
  });
}

using CappedAD = Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 16, 1>>;
void BM_EigenAutoDiffCapped16(benchmark::State& s) {
  run<CappedAD>(s, [](double v, int i) { return CappedAD(v, kInputs, i); });
}

void BM_KitewakeDual2Hessian(benchmark::State& s) {
  run<kitewake::Dual2>(s, [](double v, int i) {
    kitewake::Dual1 inner(v);
    inner.d[i] = 1;
    kitewake::Dual2 d(inner);
    d.d[i] = kitewake::Dual1(1.0);
    return d;
  });
}

using NestedAD = Eigen::AutoDiffScalar<Eigen::Matrix<FixedAD, 16, 1>>;
void BM_EigenAutoDiffNestedHessian(benchmark::State& s) {
  run<NestedAD>(s, [](double v, int i) {
    Eigen::Matrix<double, 16, 1> di = Eigen::Matrix<double, 16, 1>::Zero();
    di[i] = 1;
    Eigen::Matrix<FixedAD, 16, 1> d;
    for (int k = 0; k < 16; ++k) d[k] = FixedAD(k == i ? 1.0 : 0.0, Eigen::Matrix<double, 16, 1>::Zero());
    return NestedAD(FixedAD(v, di), d);
  });
}

}  // namespace

BENCHMARK(BM_EigenAutoDiffNestedHessian);
BENCHMARK(BM_Double);
BENCHMARK(BM_KitewakeDual16);
BENCHMARK(BM_EigenAutoDiffFixed16);
BENCHMARK(BM_EigenAutoDiffCapped16);
BENCHMARK(BM_KitewakeDual2Hessian);
