#include <string>

#include "kitewake/ocp/periodic_ocp.hpp"
#include "ocp_blocks.hpp"
#include "steady_wake_blocks.hpp"

// A steady wake model (paper T) in the OCP: its far-wake induction at the
// loop's operating point (kernels/steady_orbit.hpp), from lifted loop
// averages by Radau quadrature over the nodes (src/ocp/steady_wake_blocks.hpp).

namespace kitewake {

using namespace ocp_blocks;

void PeriodicOcp::build_steady_wake() {
  const DaeLayout& L = model_->layout();
  const WingInfo& wing = L.wings.front();
  const int N = s_.intervals, d = s_.degree;
  auto& V = nlp_.variables();
  const NodeSizes ns{nx_, nu_, nz_, nth_, nw_, nwings_};
  auto ident = std::make_shared<LinearBlock>(std::vector<double>{1.0});
  // The globals, each with its row  g - f(...) = 0.
  const char* names[kSteadyGlobals] = {"centre.x", "centre.y", "centre.z", "anchor.x", "anchor.y", "anchor.z",
                                       "C_L",      "speed",    "radius",   "wind_along_axis", "axial_far",
                                       "radial"};
  const double scales[kSteadyGlobals] = {100, 100, 100, 100, 100, 100, 1, 10, 100, 10, 0.01, 0.01};
  std::vector<int> G(kSteadyGlobals), rows(kSteadyGlobals);
  lift_steady_.assign(3, {});
  for (int g = 0; g < kSteadyGlobals; ++g) {
    NlpVariable v;
    v.name = std::string("steady wake ") + names[g];
    v.scale = scales[g];
    // A valid operating point before the first lift (lift_wake): a wide,
    // slow loop, C_L = 1, no induction.
    const double start[kSteadyGlobals] = {1000, 0, 0, 0, 0, 0, 1, 1, 1000, 1, 0, 0};
    v.initial = start[g];
    G[g] = nlp_.add_variable(v);
    rows[g] = nlp_.add_constraint({v.name, 0, 0, scales[g]});
    nlp_.add_block(ident, {G[g]}, {rows[g]});
    // The speed with the radius and the wind (level 1): lambda = u_0 / v_r stays at its start until both are lifted.
    const int level = g < kSpeed ? 0 : g < kAxialFar ? 1 : 2;
    lift_steady_[level].push_back({G[g], rows[g]});
  }
  // Loop averages: every node adds its weighted sample (Radau weights b_j / N).
  const std::vector<int> averages(rows.begin(), rows.begin() + kAverages);
  const std::vector<int> centre_anchor(G.begin(), G.begin() + 6);
  for (int j = 1; j <= d; ++j) {
    auto sample = std::make_shared<OrbitSampleBlock>(model_, ns, rc_.weights[j - 1] / N);
    for (int k = 0; k < N; ++k) {
      std::vector<int> in = node_inputs(k, j);
      in.insert(in.end(), centre_anchor.begin(), centre_anchor.end());
      nlp_.add_block(sample, in, averages);
    }
  }
  nlp_.add_block(std::make_shared<SteadyInductionBlock>(steady_wake_, wing.span, wing.aspect_ratio),
                 {G[kLiftCoefficient], G[kSpeed], G[kRadius], G[kWindAlongAxis]}, {rows[kAxialFar], rows[kRadial]});
  // The induced velocity at the wing at every node.
  auto velocity = std::make_shared<SteadyWakeVelocityBlock>(weights_);
  const int pos = wing.position_index;
  for (int k = 0; k < N; ++k)
    for (int j = 1; j <= d; ++j) {
      std::vector<int> wrows;
      for (int c = 0; c < 3; ++c) {
        const int var = v_.induced[k][j - 1][c];
        wrows.push_back(nlp_.add_constraint({node_name(V[var].name.substr(V[var].name.find(' ') + 1), k, j), 0, 0, 1}));
        nlp_.add_block(ident, {var}, {wrows.back()});
        lift_induced_.push_back({var, wrows.back()});
      }
      std::vector<int> in{v_.state[k][j][pos], v_.state[k][j][pos + 1], v_.state[k][j][pos + 2]};
      in.insert(in.end(), G.begin(), G.begin() + 6);
      in.insert(in.end(), {G[kWindAlongAxis], G[kAxialFar], G[kRadial]});
      nlp_.add_block(velocity, in, wrows);
      ++wake_blocks_;
    }
}

}  // namespace kitewake
