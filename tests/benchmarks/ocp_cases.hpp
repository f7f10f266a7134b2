#pragma once
// Paper B's dual-kite OCP at the circular initial guess (N 8, d 4), built once
// per process for the NLP and KKT benchmarks: the no-induction case, the
// reference hybrid wake (Table 3: M 24, N_d 3, 2 N_f + 1 = 9), case A (M 8,
// N_d 2, 2 N_f + 1 = 3), the last two also with the continuous window.

#include <memory>
#include <vector>

#include "kitewake/ocp/periodic_ocp.hpp"

namespace kitewake::benchmarks {

struct OcpCase {
  std::unique_ptr<PeriodicOcp> ocp;
  std::vector<double> y, lambda;  // the guess in the solver's units; fixed random multipliers
};

// 0 NI, 1 reference, 2 case A, 3 reference continuous, 4 case A continuous.
OcpCase& ocp_case(int which);
extern const char* const kOcpCaseNames[5];

}  // namespace kitewake::benchmarks
