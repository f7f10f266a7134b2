// The NLP of paper B's periodic OCP: one evaluation of the constraints, the
// constraint Jacobian and the Lagrangian Hessian, for the no-induction (NI)
// case, the reference hybrid wake (Table 3: M 24, N_d 3, 2 N_f + 1 = 9) and
// case A (M 8, N_d 2, 2 N_f + 1 = 3), the last two also with the continuous
// window of influence (optimize.window: continuous); and whole Ipopt
// iterations (10 from the circular guess; linear solves included), the
// paper's t_CPU per iteration.
// Figures in docs/performance.md.

#include <benchmark/benchmark.h>

#include <random>

#include "components.hpp"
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

Case make_case(bool induction, int M, int Nd, int Nf, bool continuous = false) {
  static kitewake::testing::YamlComponents c(
      "wake: {type: hybrid, near_wake_time: 1, own_loop_time: 1, other_loop_time: 2}\n"
      "convection: far\ndynamics: {type: dual_kite, fictitious_forces: true}\n"
      "solver: {type: ipopt, max_iter: 10, print_level: 0}\n");
  OcpSettings os;
  os.phase_fix = "dq0.y";
  os.induction = induction;
  os.wake_elements = M, os.duplicates = Nd, os.window_neighbours = Nf;
  os.continuous_window = continuous;
  auto model = c.make<KiteDynamics>("dynamics", ComponentKind::dynamics);
  std::shared_ptr<const ElementWakeModel> wake;
  std::shared_ptr<const ConvectionLaw> conv;
  if (induction) {
    wake = c.make<ElementWakeModel>("wake", ComponentKind::wake);
    conv = c.make<ConvectionLaw>("convection", ComponentKind::convection);
  }
  Case k;
  k.ocp = std::make_unique<PeriodicOcp>(model, wake, conv, os);
  k.ocp->weights() = OcpWeights{1, 0, 0, 1e-6, 1};
  const auto x = k.ocp->initial();
  k.y = k.ocp->nlp().to_scaled(x);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  k.lambda.resize(k.ocp->nlp().num_constraints());
  for (auto& l : k.lambda) l = u(rng);
  return k;
}

Case& get(int which) {
  static Case cases[5] = {make_case(false, 8, 0, 0), make_case(true, 24, 3, 4), make_case(true, 8, 2, 1),
                          make_case(true, 24, 3, 4, true), make_case(true, 8, 2, 1, true)};
  return cases[which];
}
const char* kNames[5] = {"NI", "reference", "case_A", "reference_continuous", "case_A_continuous"};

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
  static kitewake::testing::YamlComponents solver("solver: {type: ipopt, max_iter: 10, print_level: 0}\n");
  static std::shared_ptr<NlpBackend> ipopt = solver.make<NlpBackend>("solver", ComponentKind::solver);
  int iterations = 0;
  for (auto _ : st) {
    const NlpResult r = ipopt->solve(c.ocp->nlp());
    iterations += r.iterations;
  }
  st.SetLabel(kNames[st.range(0)]);
  st.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}

BENCHMARK(BM_Constraints)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Jacobian)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hessian)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IpoptIteration)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace
