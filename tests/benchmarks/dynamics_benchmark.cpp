// One DAE residual of the `dual_kite` plugin, through the plugin interface:
// value only, and value plus the full Jacobian with respect to all 61 inputs
// (xdot 22, x 22, u 4, z 3, theta 4, induced velocities 6) in chunks of 16
// directions (4 Dual1 passes). Figures in docs/performance.md.

#include <benchmark/benchmark.h>

#include "kitewake/config/yaml_config.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/plugin/registry.hpp"

namespace {

using namespace kitewake;

struct Fixture {
  PluginRegistry registry;
  std::shared_ptr<KiteDynamics> model;
  std::vector<double> inputs;
  Fixture() {
    registry.discover(plugin_search_path());
    ParameterSpec slot("bench");
    slot.component("dynamics", ComponentKind::dynamics, "dual_kite", "model");
    const Parameters p = load_yaml_text("{}", "bench", slot, registry);
    model = registry.create_as<KiteDynamics>(p.get_component("dynamics"), ComponentKind::dynamics, "dynamics");
    const auto& l = model->layout();
    for (std::size_t i = 0; i < l.states.size(); ++i) inputs.push_back(0.01 * l.states[i].scale);
    for (const auto* g : {&l.states, &l.controls, &l.algebraics, &l.parameters})
      for (const auto& v : *g) inputs.push_back(v.nominal);
    for (int i = 0; i < 6; ++i) inputs.push_back(-1.0);
  }
  template <class S>
  void residual(const std::vector<S>& v, std::vector<S>& r) const {
    const auto& l = model->layout();
    const std::size_t nx = l.states.size(), nu = l.controls.size(), nz = l.algebraics.size(), np = l.parameters.size();
    std::span<const S> s(v);
    const std::size_t w0 = 2 * nx + nu + nz + np;
    std::vector<Vec3<S>> w{{v[w0], v[w0 + 1], v[w0 + 2]}, {v[w0 + 3], v[w0 + 4], v[w0 + 5]}};
    DaeArguments<S> a;
    a.xdot = s.subspan(0, nx), a.x = s.subspan(nx, nx), a.u = s.subspan(2 * nx, nu), a.z = s.subspan(2 * nx + nu, nz);
    a.theta = s.subspan(2 * nx + nu + nz, np), a.induced = w;
    model->residual(a, r);
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_DualKiteResidual(benchmark::State& state) {
  auto& f = fixture();
  std::vector<double> r(f.model->layout().residuals.size());
  for (auto _ : state) {
    f.residual(f.inputs, r);
    benchmark::DoNotOptimize(r.data());
  }
}

void BM_DualKiteResidualAndJacobian(benchmark::State& state) {
  auto& f = fixture();
  const std::size_t n = f.inputs.size();
  std::vector<Dual1> v(n), r(f.model->layout().residuals.size());
  for (auto _ : state) {
    for (std::size_t c0 = 0; c0 < n; c0 += kDualDirections) {
      for (std::size_t i = 0; i < n; ++i) {
        v[i] = Dual1(f.inputs[i]);
        if (i >= c0 && i < c0 + kDualDirections) v[i].d[i - c0] = 1.0;
      }
      f.residual(v, r);
      benchmark::DoNotOptimize(r.data());
    }
  }
}

}  // namespace

BENCHMARK(BM_DualKiteResidual);
BENCHMARK(BM_DualKiteResidualAndJacobian);
