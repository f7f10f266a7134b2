// Cost of one wake element's induced velocity (paper B's reason for the
// hybrid model: the loop element is dearer than the dipole), value only and
// with the exact derivatives the optimizer needs: Dual1 seeded on all 14
// inputs (field point 3, element state 11) gives the gradient, Dual2 also the
// Hessian. Figures in docs/performance.md.

#include <benchmark/benchmark.h>

#include "kitewake/core/scalar.hpp"
#include "kitewake/kernels/vortex_dipole.hpp"
#include "kitewake/kernels/vortex_loop.hpp"

namespace {

using namespace kitewake;

constexpr double kInputs[14] = {30, -12, 140, 1, 2, 100, 25, 0, 0.6, 0.8, 1, 0, 0, 35};

template <class S>
S seeded(int i) {
  if constexpr (std::is_same_v<S, double>) {
    return kInputs[i];
  } else if constexpr (std::is_same_v<S, Dual1>) {
    Dual1 d(kInputs[i]);
    d.d[i] = 1;
    return d;
  } else {
    Dual1 inner(kInputs[i]);
    inner.d[i] = 1;
    Dual2 d(inner);
    d.d[i] = Dual1(1.0);
    return d;
  }
}

template <class S, bool Loop>
void element(benchmark::State& state) {
  std::array<S, 14> x;
  for (int i = 0; i < 14; ++i) x[i] = seeded<S>(i);
  const Vec3<S> q{x[0], x[1], x[2]};
  const WakeElement<S> e{{x[3], x[4], x[5]}, x[6], {x[7], x[8], x[9]}, {x[10], x[11], x[12]}, x[13]};
  for (auto _ : state) {
    benchmark::DoNotOptimize(&q);
    benchmark::DoNotOptimize(&e);
    auto u = Loop ? kernels::loop_element_velocity(q, e) : kernels::dipole_element_velocity(q, e);
    benchmark::DoNotOptimize(u);
  }
}

}  // namespace

BENCHMARK(element<double, true>)->Name("loop_element/value");
BENCHMARK(element<Dual1, true>)->Name("loop_element/value+gradient");
BENCHMARK(element<Dual2, true>)->Name("loop_element/value+gradient+hessian");
BENCHMARK(element<double, false>)->Name("dipole_element/value");
BENCHMARK(element<Dual1, false>)->Name("dipole_element/value+gradient");
BENCHMARK(element<Dual2, false>)->Name("dipole_element/value+gradient+hessian");
