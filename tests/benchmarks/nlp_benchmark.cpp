// The NLP of paper B's periodic OCP: one evaluation of the constraints, the
// constraint Jacobian and the Lagrangian Hessian, for the no-induction (NI)
// case, the reference hybrid wake (Table 3: M 24, N_d 3, 2 N_f + 1 = 9) and
// case A (M 8, N_d 2, 2 N_f + 1 = 3); and whole Ipopt iterations (10 from the
// circular guess; linear solves included), the paper's t_CPU per iteration.
// Figures in docs/performance.md.

#include <benchmark/benchmark.h>

#include <random>

#include "kitewake/config/yaml_config.hpp"
#include "kitewake/interfaces/nlp_backend.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"
#include "kitewake/plugin/registry.hpp"

namespace {

using namespace kitewake;

struct Case {
  std::unique_ptr<PeriodicOcp> ocp;
  std::vector<double> y, lambda;
};

Case make_case(bool induction, int M, int Nd, int Nf) {
  static PluginRegistry registry;
  static bool loaded = false;
  if (!loaded) registry.discover(plugin_search_path()), loaded = true;
  ParameterSpec s("bench");
  s.component("wake", ComponentKind::wake, "", "w");
  s.component("convection", ComponentKind::convection, "", "c");
  s.component("dynamics", ComponentKind::dynamics, "", "d");
  const Parameters p = load_yaml_text(
      "wake: {type: hybrid, near_wake_time: 1, own_loop_time: 1, other_loop_time: 2}\n"
      "convection: far\ndynamics: {type: dual_kite, fictitious_forces: true}\n",
      "bench", s, registry);
  OcpSettings os;
  os.phase_fix = "dq0.y";
  os.induction = induction;
  os.wake_elements = M, os.duplicates = Nd, os.window_neighbours = Nf;
  auto model = registry.create_as<KiteDynamics>(p.get_component("dynamics"), ComponentKind::dynamics, "d");
  std::shared_ptr<const ElementWakeModel> wake;
  std::shared_ptr<const ConvectionLaw> conv;
  if (induction) {
    wake = registry.create_as<ElementWakeModel>(p.get_component("wake"), ComponentKind::wake, "w");
    conv = registry.create_as<ConvectionLaw>(p.get_component("convection"), ComponentKind::convection, "c");
  }
  Case c;
  c.ocp = std::make_unique<PeriodicOcp>(model, wake, conv, os);
  c.ocp->weights() = OcpWeights{1, 0, 0, 1e-6, 1};
  const auto x = c.ocp->initial();
  c.y = c.ocp->nlp().to_scaled(x);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  c.lambda.resize(c.ocp->nlp().num_constraints());
  for (auto& l : c.lambda) l = u(rng);
  return c;
}

Case& get(int which) {
  static Case cases[3] = {make_case(false, 8, 0, 0), make_case(true, 24, 3, 4), make_case(true, 8, 2, 1)};
  return cases[which];
}
const char* kNames[3] = {"NI", "reference", "case_A"};

void BM_Constraints(benchmark::State& st) {
  Case& c = get(static_cast<int>(st.range(0)));
  std::vector<double> g(c.ocp->nlp().num_constraints());
  for (auto _ : st) benchmark::DoNotOptimize(c.ocp->nlp().constraints(c.y, g));
  st.SetLabel(kNames[st.range(0)]);
}
void BM_Jacobian(benchmark::State& st) {
  Case& c = get(static_cast<int>(st.range(0)));
  std::vector<double> v(c.ocp->nlp().jacobian_pattern().nnz());
  for (auto _ : st) benchmark::DoNotOptimize(c.ocp->nlp().jacobian(c.y, v));
  st.SetLabel(kNames[st.range(0)]);
}
void BM_Hessian(benchmark::State& st) {
  Case& c = get(static_cast<int>(st.range(0)));
  std::vector<double> v(c.ocp->nlp().hessian_pattern().nnz());
  for (auto _ : st) benchmark::DoNotOptimize(c.ocp->nlp().hessian(c.y, 1.0, c.lambda, v));
  st.SetLabel(kNames[st.range(0)]);
}
void BM_IpoptIteration(benchmark::State& st) {
  Case& c = get(static_cast<int>(st.range(0)));
  static PluginRegistry registry;
  static std::shared_ptr<NlpBackend> ipopt = [] {
    registry.discover(plugin_search_path());
    ParameterSpec s("bench");
    s.component("solver", ComponentKind::solver, "", "s");
    const Parameters p = load_yaml_text("solver: {type: ipopt, max_iter: 10, print_level: 0}\n", "bench", s, registry);
    return registry.create_as<NlpBackend>(p.get_component("solver"), ComponentKind::solver, "s");
  }();
  int iterations = 0;
  for (auto _ : st) {
    const NlpResult r = ipopt->solve(c.ocp->nlp());
    iterations += r.iterations;
  }
  st.SetLabel(kNames[st.range(0)]);
  st.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}

BENCHMARK(BM_Constraints)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Jacobian)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hessian)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IpoptIteration)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
