// The NLP of paper B's periodic OCP: one evaluation of the constraints, the
// constraint Jacobian and the Lagrangian Hessian, for the no-induction (NI)
// case, the reference hybrid wake (Table 3: M 24, N_d 3, 2 N_f + 1 = 9) and
// case A (M 8, N_d 2, 2 N_f + 1 = 3), the last two also with the continuous
// window of influence (optimize.window: continuous); and whole Ipopt
// iterations (10 from the circular guess; linear solves included), the
// paper's t_CPU per iteration.
// Figures in docs/performance.md.

#include <benchmark/benchmark.h>

#include "components.hpp"
#include "kitewake/interfaces/nlp_backend.hpp"
#include "ocp_cases.hpp"

namespace {

using namespace kitewake;
using kitewake::benchmarks::kOcpCaseNames;
using kitewake::benchmarks::ocp_case;
using kitewake::benchmarks::OcpCase;

void BM_Constraints(benchmark::State& st) {
  OcpCase& c = ocp_case(static_cast<int>(st.range(0)));
  std::vector<double> g(c.ocp->nlp().num_constraints());
  for (auto _ : st) benchmark::DoNotOptimize(c.ocp->nlp().constraints(c.y, g));
  st.SetLabel(kOcpCaseNames[st.range(0)]);
}
void BM_Jacobian(benchmark::State& st) {
  OcpCase& c = ocp_case(static_cast<int>(st.range(0)));
  std::vector<double> v(c.ocp->nlp().jacobian_pattern().nnz());
  for (auto _ : st) benchmark::DoNotOptimize(c.ocp->nlp().jacobian(c.y, v));
  st.SetLabel(kOcpCaseNames[st.range(0)]);
}
void BM_Hessian(benchmark::State& st) {
  OcpCase& c = ocp_case(static_cast<int>(st.range(0)));
  std::vector<double> v(c.ocp->nlp().hessian_pattern().nnz());
  for (auto _ : st) benchmark::DoNotOptimize(c.ocp->nlp().hessian(c.y, 1.0, c.lambda, v));
  st.SetLabel(kOcpCaseNames[st.range(0)]);
}
void BM_IpoptIteration(benchmark::State& st) {
  OcpCase& c = ocp_case(static_cast<int>(st.range(0)));
  static kitewake::testing::YamlComponents solver("solver: {type: ipopt, max_iter: 10, print_level: 0}\n");
  static std::shared_ptr<NlpBackend> ipopt = solver.make<NlpBackend>("solver", ComponentKind::solver);
  int iterations = 0;
  for (auto _ : st) {
    const NlpResult r = ipopt->solve(c.ocp->nlp());
    iterations += r.iterations;
  }
  st.SetLabel(kOcpCaseNames[st.range(0)]);
  st.counters["iterations"] = benchmark::Counter(iterations, benchmark::Counter::kAvgIterations);
}

BENCHMARK(BM_Constraints)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Jacobian)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Hessian)->DenseRange(0, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IpoptIteration)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

}  // namespace
