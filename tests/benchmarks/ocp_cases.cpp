#include "ocp_cases.hpp"

#include <random>

#include "components.hpp"

namespace kitewake::benchmarks {

namespace {
OcpCase make_case(bool induction, int M, int Nd, int Nf, bool continuous = false) {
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
  OcpCase k;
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
}  // namespace

OcpCase& ocp_case(int which) {
  static OcpCase cases[5] = {make_case(false, 8, 0, 0), make_case(true, 24, 3, 4), make_case(true, 8, 2, 1),
                             make_case(true, 24, 3, 4, true), make_case(true, 8, 2, 1, true)};
  return cases[which];
}
const char* const kOcpCaseNames[5] = {"NI", "reference", "case_A", "reference_continuous", "case_A_continuous"};

}  // namespace kitewake::benchmarks
