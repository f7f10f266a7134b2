#include <algorithm>
#include <cmath>

#include "kitewake/core/error.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"
#include "ocp_blocks.hpp"

// What the OCP reads off a point of its NLP (the trajectory, averages of an
// output, the largest induced velocity) and sets on it (the initial point,
// the lifted wake, the homotopy's switches).

namespace kitewake {

using namespace ocp_blocks;

void PeriodicOcp::lift_wake(std::vector<double>& x) const {
  if (!s_.induction) return;
  std::vector<double> g;
  // Each lifted variable v has the row  v - f(others) = 0  with f independent of v.
  auto lift = [&](const Lift& pairs) {
    for (const auto& [v, r] : pairs) x[v] = 0.0;
    nlp_.evaluate_si(x, g);
    for (const auto& [v, r] : pairs) x[v] = -g[r];
  };
  if (steady_wake_) {
    // Each level from the levels before it, in place (v -= its row): every
    // block is evaluated on the way, so the globals never pass through zero
    // (the model refuses C_L = 0 or kappa_0 >= 1).
    auto update = [&](const Lift& pairs) {
      nlp_.evaluate_si(x, g);
      for (const auto& [v, r] : pairs) x[v] -= g[r];
    };
    for (const auto& level : lift_steady_) update(level);
    update(lift_induced_);
    return;
  }
  for (int it = 0; it < 4; ++it) {  // the far-wake convection couples w and the elements
    lift(lift_interpolation_);
    lift(lift_elements_);
    lift(lift_induced_);
  }
}

void PeriodicOcp::set_objective_reference(std::span<const double> x) {
  const double a = std::abs(average_output(x, objective_output_));
  *objective_ref_ = a > 0 && std::isfinite(a) ? a : 1.0;
}

void PeriodicOcp::set_homotopy_controls_free(bool free) {
  const DaeLayout& L = model_->layout();
  auto& V = nlp_.variables();
  for (int k = 0; k < s_.intervals; ++k)
    for (int c = 0; c < nu_; ++c)
      if (L.controls[c].homotopy) {
        auto& v = V[v_.control[k][c]];
        v.lower = free ? -1e20 : 0.0, v.upper = free ? 1e20 : 0.0;
        if (!free) v.initial = 0.0;
      }
}

void PeriodicOcp::fix_period(bool fixed, double value) {
  auto& v = nlp_.variables()[v_.period];
  if (fixed) v.lower = v.upper = v.initial = value;
  else v.lower = s_.period_min, v.upper = s_.period_max;
}

std::vector<double> PeriodicOcp::initial() const {
  std::vector<double> x;
  for (const auto& v : nlp_.variables()) x.push_back(v.initial);
  return x;
}

void PeriodicOcp::set_initial(std::span<const double> x) {
  auto& V = nlp_.variables();
  for (std::size_t i = 0; i < V.size(); ++i) V[i].initial = std::clamp(x[i], V[i].lower, V[i].upper);
}

int PeriodicOcp::output_index(const std::string& name) const {
  const auto& o = model_->layout().outputs;
  const auto it = std::find(o.begin(), o.end(), name);
  if (it == o.end()) {
    std::string list;
    for (const auto& n : o) list += (list.empty() ? "" : ", ") + n;
    throw InputError("optimize.objective_output: '" + name + "' is not an output of the model (outputs: " + list + ")");
  }
  return static_cast<int>(it - o.begin());
}

OcpTrajectory PeriodicOcp::trajectory(std::span<const double> x) const {
  const DaeLayout& L = model_->layout();
  OcpTrajectory t;
  t.period = x[v_.period];
  for (int c : v_.theta) t.theta.push_back(x[c]);
  auto get = [&](const std::vector<int>& idx) {
    std::vector<double> v;
    for (int i : idx) v.push_back(x[i]);
    return v;
  };
  const NodeSizes ns{nx_, nu_, nz_, nth_, nw_, nwings_};
  t.x0 = get(v_.state[0][0]);
  for (int k = 0; k < s_.intervals; ++k) t.interval_controls.push_back(get(v_.control[k]));
  for (int k = 0; k < s_.intervals; ++k)
    for (int j = 1; j <= s_.degree; ++j) {
      t.time.push_back((k + rc_.points[j - 1]) / s_.intervals * t.period);
      t.x.push_back(get(v_.state[k][j])), t.u.push_back(get(v_.control[k])), t.z.push_back(get(v_.algebraic[k][j - 1]));
      t.w.push_back(nw_ > 0 ? get(v_.induced[k][j - 1]) : std::vector<double>(3 * nwings_, 0.0));
      const auto in = get(node_inputs(k, j));
      NodeArguments<double> na(ns, in);
      std::vector<double> o(L.outputs.size());
      model_->outputs(na.a, o);
      t.outputs.push_back(o);
    }
  for (const auto& wing : v_.element) {
    t.elements.emplace_back();
    for (const auto& e : wing) t.elements.back().push_back(get(e));
  }
  if (!v_.element.empty())
    for (double s : shed_time_) t.shed_time.push_back(s * t.period);
  t.element_width = element_width_;
  return t;
}

double PeriodicOcp::max_induced_velocity(std::span<const double> x) const {
  double m = 0;
  for (const auto& k : v_.induced)
    for (const auto& j : k)
      for (std::size_t c = 0; c + 2 < j.size(); c += 3)
        m = std::max(m, std::sqrt(x[j[c]] * x[j[c]] + x[j[c + 1]] * x[j[c + 1]] + x[j[c + 2]] * x[j[c + 2]]));
  return m;
}

double PeriodicOcp::average_output_derivative(std::span<const double> x, std::span<const double> dx,
                                              int output) const {
  // Forward mode along dx: each node's output in Dual1 seeded with dx, the
  // same quadrature as average_output.
  const DaeLayout& L = model_->layout();
  const NodeSizes ns{nx_, nu_, nz_, nth_, nw_, nwings_};
  std::vector<Dual1> o(L.outputs.size());
  double s = 0;
  for (int k = 0; k < s_.intervals; ++k)
    for (int j = 1; j <= s_.degree; ++j) {
      std::vector<Dual1> in;
      for (int i : node_inputs(k, j)) {
        Dual1 v(x[i]);
        v.d[0] = dx[i];
        in.push_back(v);
      }
      NodeArguments<Dual1> na(ns, in);
      model_->outputs(na.a, o);
      s += rc_.weights[j - 1] * o[output].d[0];
    }
  return s / s_.intervals;
}

double PeriodicOcp::average_output(std::span<const double> x, int output) const {
  const auto t = trajectory(x);
  double s = 0;
  for (int k = 0; k < s_.intervals; ++k)
    for (int j = 0; j < s_.degree; ++j) s += rc_.weights[j] * t.outputs[k * s_.degree + j][output];
  return s / s_.intervals;
}

// The same quadrature over each loop's intervals (settings_problems makes
// them a whole number, halves N / K).
std::vector<double> PeriodicOcp::loop_averages(std::span<const double> x, int output) const {
  const auto t = trajectory(x);
  const int halves = s_.role_reversal ? 2 : 1, K = s_.loops_per_period, N = s_.intervals;
  const int per_loop = halves * N / K;
  std::vector<double> avg(static_cast<std::size_t>(K), 0.0);
  for (int k = 0; k < halves * N; ++k)
    for (int j = 0; j < s_.degree; ++j)
      avg[static_cast<std::size_t>(k / per_loop)] += rc_.weights[j] * t.outputs[(k % N) * s_.degree + j][output] / per_loop;
  return avg;
}

}  // namespace kitewake
