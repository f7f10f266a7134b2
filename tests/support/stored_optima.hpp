#pragma once
// The stored optima of tests/integration/optima/ (make_optima.sh) read onto a
// PeriodicOcp by variable name, and the loop they fly as prescribed
// trajectories for the simulation's independent wake code.

#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "kitewake/ocp/periodic_ocp.hpp"
#include "kitewake/ocp/radau.hpp"
#include "kitewake/sim/periodic_wake.hpp"
#include "test_paths.hpp"

namespace kitewake::testing {

// A stored optimum: its variables by name (every non-wake variable of the
// NLP; the wake's are lifted again from them).
inline std::map<std::string, double> stored_optimum(const std::string& name) {
  const std::string file = std::string(test_paths::source_dir) + "/tests/integration/optima/" + name;
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open " + file);
  const auto j = nlohmann::json::parse(in);
  std::map<std::string, double> v;
  for (const auto& [k, value] : j.at("variables").items()) v[k] = value.get<double>();
  return v;
}

// The OCP's point: the stored values by variable name, then the wake lifted
// from them (three times over, so that the far-wake convection's fixed point
// in the lift has converged). `unused` counts the stored values no variable
// of `ocp` takes: 0 when the OCP is the stored one up to its wake.
inline std::vector<double> point_from(const PeriodicOcp& ocp, const std::map<std::string, double>& stored,
                                      int* unused) {
  auto x = ocp.initial();
  const auto& V = ocp.nlp().variables();
  int matched = 0;
  for (std::size_t i = 0; i < V.size(); ++i)
    if (const auto it = stored.find(V[i].name); it != stored.end()) x[i] = it->second, ++matched;
  *unused = static_cast<int>(stored.size()) - matched;
  for (int k = 0; k < 3; ++k) ocp.lift_wake(x);
  return x;
}

// The loop flown: the collocation polynomials of x (through x at the
// interval's start and its d nodes) sampled `per_interval` times an interval,
// as splines (so the splines' own error, O(h^4) in the sampling step, stays
// below the wake's); with role reversal the second half period is the first
// with the wings swapped (Eq. 60).
inline std::vector<PeriodicWing> loop_of(const PeriodicOcp& ocp, const OcpTrajectory& t, int per_interval) {
  const DaeLayout& L = ocp.model().layout();
  const int nw = static_cast<int>(L.wings.size()), N = ocp.settings().intervals, d = ocp.settings().degree;
  const int halves = ocp.settings().role_reversal ? 2 : 1;
  const auto rc = radau_collocation(d);
  std::vector<double> nodes{0.0};
  nodes.insert(nodes.end(), rc.points.begin(), rc.points.end());
  std::vector<std::vector<double>> rows;  // the state at each sample
  std::vector<double> times;
  for (int k = 0; k < N; ++k)
    for (int r = 0; r < per_interval; ++r) {
      const double tau = static_cast<double>(r) / per_interval;
      const auto b = lagrange_basis(nodes, tau);
      std::vector<double> x(t.x0.size(), 0.0);
      for (int j = 0; j <= d; ++j) {
        const auto& xj = j == 0 ? (k == 0 ? t.x0 : t.x[k * d - 1]) : t.x[k * d + j - 1];
        for (std::size_t c = 0; c < x.size(); ++c) x[c] += b[j] * xj[c];
      }
      times.push_back((k + tau) / N * t.period), rows.push_back(std::move(x));
    }
  const std::size_t half = rows.size();
  std::vector<PeriodicWing> wings;
  for (int i = 0; i < nw; ++i) {
    std::vector<Vec3<double>> q, anchor;
    std::vector<double> cl, psi, ts;
    for (int h = 0; h < halves; ++h)
      for (std::size_t r = 0; r < half; ++r) {
        const WingInfo& w = L.wings[halves == 2 ? (i + h) % 2 : i];
        const auto& x = rows[r];
        ts.push_back(times[r] + h * t.period);
        q.push_back({x[w.position_index], x[w.position_index + 1], x[w.position_index + 2]});
        cl.push_back(x[w.lift_coefficient_index]), psi.push_back(x[w.roll_index]);
        const int a = L.anchor_position_index;
        anchor.push_back(a >= 0 ? Vec3<double>{x[a], x[a + 1], x[a + 2]} : Vec3<double>{});
      }
    PeriodicWing pw{PrescribedTrajectory(ts, q, cl, psi, halves * t.period), L.wings[i]};
    if (L.anchor_position_index >= 0) pw.trajectory.set_anchor(ts, anchor, halves * t.period);
    else pw.trajectory.set_anchor(Vec3<double>{});
    wings.push_back(std::move(pw));
  }
  return wings;
}

}  // namespace kitewake::testing
