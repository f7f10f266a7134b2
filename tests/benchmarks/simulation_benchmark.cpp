// One simulated period with wake: (a) the periodic wake of paper B's dual kite
// on its circular orbit (hybrid, far convection, 6.5 periods of history; the
// fixed point included), evaluated at both wings at 48 instants; (b) one
// period (10.6 s) of the single kite's DAE marched with the wake it sheds.
// Figures in docs/performance.md.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "components.hpp"
#include "kitewake/config/yaml_config.hpp"
#include "kitewake/plugin/registry.hpp"
#include "kitewake/sim/dae_integrator.hpp"
#include "kitewake/sim/periodic_wake.hpp"

namespace {

using namespace kitewake;
using V = Vec3<double>;
constexpr double pi = std::numbers::pi;

// The wake and dynamics of the benchmarks.
struct Components : kitewake::testing::YamlComponents {
  Components()
      : YamlComponents("wake: {type: hybrid, near_wake_time: 0.5, own_loop_time: 0.5, other_loop_time: 10.62}\n"
                       "convection: far\ndynamics: single_kite\n") {}
};

// The dual kite's circular initial-guess orbit (models/examples/dual_kite_circle.csv).
std::vector<PeriodicWing> dual_kite_circle() {
  const double lt = 600, ls = 120, cone = 25 * pi / 180, el = 30 * pi / 180, vg = 30;
  const V axis{std::cos(el), 0, std::sin(el)}, q0 = axis * lt, zr{0, -1, 0}, yr{-std::sin(el), 0, std::cos(el)};
  const double R = ls * std::sin(cone), h = ls * std::cos(cone), P = 2 * pi * R / vg;
  std::vector<PeriodicWing> wings;
  for (int i = 0; i < 2; ++i) {
    std::vector<double> t, cl, psi;
    std::vector<V> q;
    for (int k = 0; k < 48; ++k) {
      const double phi = 2 * pi * k / 48 + i * pi;
      t.push_back(P * k / 48), cl.push_back(1), psi.push_back(0);
      q.push_back(q0 + axis * h + (zr * std::cos(phi) - yr * std::sin(phi)) * R);
    }
    PeriodicWing w{PrescribedTrajectory(t, q, cl, psi, P), WingInfo{"wing", std::sqrt(2000.0), 10, 0.749}};
    w.trajectory.set_anchor(q0);
    wings.push_back(std::move(w));
  }
  return wings;
}

void BM_PeriodicWakeDualKitePeriod(benchmark::State& state) {
  Components c;
  auto wake = c.make<ElementWakeModel>("wake", ComponentKind::wake);
  auto conv = c.make<ConvectionLaw>("convection", ComponentKind::convection);
  const auto wings = dual_kite_circle();
  PeriodicWakeSettings s;
  s.wind = {11.979, 0, 0};
  s.near_wake_cutoff = 0.5;
  s.history = 6.5 * wings[0].trajectory.period();
  s.quadrature.abs_tol = 1e-4;
  s.fixed_point_tolerance = 1e-3;
  for (auto _ : state) {
    const PeriodicWake w(wings, wake, conv, s);
    V sum{};
    for (int k = 0; k < 48; ++k)
      for (int i = 0; i < 2; ++i) sum += w.induced_at_wing(i, wings[0].trajectory.period() * k / 48);
    benchmark::DoNotOptimize(sum);
  }
}

void BM_SingleKiteMarchedPeriodWithoutWake(benchmark::State& state) {
  Components c;
  auto model = c.make<KiteDynamics>("dynamics", ComponentKind::dynamics);
  DaeInputs in;
  in.controls = [](double, std::span<double> u) { std::fill(u.begin(), u.end(), 0.0); };
  in.induced = [](double) { return std::vector<V>(1); };
  in.theta = {400, 0.01};
  const DaeIntegrator I(*model, in);
  for (auto _ : state) {
    std::vector<double> x, z{50}, xd(8, 0.0);
    for (const auto& v : model->layout().states) x.push_back(v.nominal);
    x[6] = 0.8;
    I.initialize(0, x, xd, z);
    double t = 0, h = 0.01;
    while (t < 10.6) I.advance(t, x, z, h);
    benchmark::DoNotOptimize(x.data());
  }
}

}  // namespace

BENCHMARK(BM_PeriodicWakeDualKitePeriod)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SingleKiteMarchedPeriodWithoutWake)->Unit(benchmark::kMillisecond);
