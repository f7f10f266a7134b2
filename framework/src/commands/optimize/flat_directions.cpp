#include "flat_directions.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "kitewake/core/error.hpp"
#include "kitewake/core/atomic_file.hpp"
#include "kitewake/ocp/nlp_sensitivity.hpp"

namespace kitewake {

namespace {

// A quantity whose active set changes within this relative step, on either
// side, changes it at once: a weakly active limit, whose multiplier is zero
// to round-off (1e-16 .. 1e-9 in the small NI problems; the smallest range
// with a multiplier that is not, d_t's at the reference, is 4e-6).
constexpr double kAtOnce = 1e-7;

struct Quantity {
  std::string name, unit;
  int variable;
};

// T and the design parameters theta the optimizer chooses (not the
// components' carried settings, which are fixed).
std::vector<Quantity> design_quantities(const PeriodicOcp& ocp) {
  const DaeLayout& L = ocp.model().layout();
  std::vector<Quantity> q{{"T", "s", ocp.period_index()}};
  for (std::size_t k = 0; k < L.parameters.size(); ++k)
    if (L.parameters[k].setting.empty()) q.push_back({L.parameters[k].name, L.parameters[k].unit, ocp.theta_indices()[k]});
  const auto& V = ocp.nlp().variables();
  std::erase_if(q, [&](const Quantity& e) { return V[e.variable].lower == V[e.variable].upper; });
  return q;
}

}  // namespace

std::string write_flat_directions(const std::filesystem::path& out, PeriodicOcp& ocp, const std::vector<double>& x,
                                  const NlpResult& r) {
  const auto q = design_quantities(ocp);
  std::vector<int> vars;
  for (const auto& e : q) vars.push_back(e.variable);
  ValueCurvature c;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    c = value_curvature(ocp.nlp(), x, r, vars);
  } catch (const RunError& e) {
    fmt::print("flat directions not computed: {}\n", e.what());
    const std::string text = nlohmann::json{{"error", e.what()}}.dump(2) + "\n";
    write_file_atomically(out / "flat_directions.json", text);
    return text;
  }
  // Relative terms: a step s_i = dq_i / q_i changes the NLP's objective f
  // (the objective's negative average over its reference, plus the small
  // regularization) by 1/2 s^T R s with R_ij = q_i q_j C_ij, and the
  // objective itself by that over f.
  const double step = kFlatDirectionStep, f = c.objective;
  nlohmann::json j;
  j["step"] = step;
  j["kkt_residual"] = c.residual;
  j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  j["note"] = "change of the objective, to second order, for the problem re-solved with the quantity held "
              "(its optimum changes by relative_change for a step of `step` times its value)";
  std::vector<int> free;
  fmt::print("what the optimum determines: the objective's change with a quantity held {:g} % off its optimum, "
             "the others re-optimized (second order, active set held; {:.2f} s)\n",
             100 * step, double(j["seconds"]));
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double value = x[q[i].variable];
    nlohmann::json e{{"name", q[i].name}, {"unit", q[i].unit}, {"value", value}, {"free", bool(c.free[i])}};
    if (!c.free[i]) {
      e["determined_by"] = "an active bound";
      fmt::print("  {:<8} {:>12.6g} {:<3} at its bound\n", q[i].name, value, q[i].unit);
      j["quantities"].push_back(e);
      continue;
    }
    // Where the active set changes, relative to the value: past it the
    // change is not this quadratic (a limit that leaves the active set on
    // one side makes the quantity's optimum a kink, set by that limit).
    const double up = c.valid_up[i] / std::abs(value), down = c.valid_down[i] / std::abs(value);
    const double change = 0.5 * c.alone[i] * (step * value) * (step * value) / f;
    std::string no_figure;
    if (std::min(up, down) < kAtOnce)
      // A limit at its bound with a vanishing multiplier (weakly active)
      // leaves the active set as soon as the quantity moves: the quadratic
      // with it held describes no step, on that side or the other.
      no_figure = "the active set changes at once: " + (up < down ? c.limit_up[i] : c.limit_down[i]);
    else if (!(c.alone[i] > 0) || !std::isfinite(change))
      // Not a strict optimum along it (a saddle of the reduced Hessian, or
      // a singular one): no quadratic to report.
      no_figure = fmt::format("the optimum is not strictly curved along it (curvature {:.3g})", c.alone[i]);
    if (!no_figure.empty()) {
      e["free"] = false;
      e["no_figure"] = no_figure;
      fmt::print("  {:<8} {:>12.6g} {:<3} no figure: {}\n", q[i].name, value, q[i].unit, no_figure);
      j["quantities"].push_back(e);
      continue;
    }
    e["relative_change"] = change;
    e["curvature"] = c.alone[i];
    e["valid_from"] = std::isfinite(down) ? nlohmann::json(-down) : nlohmann::json(nullptr);
    e["valid_to"] = std::isfinite(up) ? nlohmann::json(up) : nlohmann::json(nullptr);
    e["limited_below_by"] = c.limit_down[i];
    e["limited_above_by"] = c.limit_up[i];
    free.push_back(static_cast<int>(i));
    std::string range;
    if (up < step || down < step)
      range = fmt::format(" (the active set holds from {} to {}{})", std::isfinite(down) ? fmt::format("-{:.3g} %", 100 * down) : "-inf",
                          std::isfinite(up) ? fmt::format("+{:.3g} %", 100 * up) : "+inf",
                          up < step ? ": above, " + c.limit_up[i] + " changes it" : ": below, " + c.limit_down[i] + " changes it");
    fmt::print("  {:<8} {:>12.6g} {:<3} {:+.3g} %{}\n", q[i].name, value, q[i].unit, 100 * change, range);
    j["quantities"].push_back(e);
  }
  // The combinations: eigenvectors of R over the quantities with a figure,
  // flattest first; their joint Hessian is the inverse of S restricted to
  // them (the others, a weakly active limit's, re-optimized).
  const int n = static_cast<int>(free.size());
  Eigen::MatrixXd Ssub(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) Ssub(a, b) = c.inverse[free[a]][free[b]];
  const Eigen::MatrixXd Csub = n > 0 ? Eigen::MatrixXd(Ssub.inverse()) : Eigen::MatrixXd();
  Eigen::MatrixXd R(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) R(a, b) = Csub(a, b) * x[q[free[a]].variable] * x[q[free[b]].variable];
  if (n > 0 && !R.allFinite()) fmt::print("  no combinations: their joint curvature is singular\n");
  if (n > 0 && R.allFinite()) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(R);
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd v = eig.eigenvectors().col(k);
      const Eigen::Index big = [&] { Eigen::Index m; v.cwiseAbs().maxCoeff(&m); return m; }();
      v *= step / v(big);  // the largest component +5 %
      nlohmann::json d;
      d["relative_change"] = 0.5 * v.dot(R * v) / f;
      for (int a = 0; a < n; ++a) d["step"][q[free[a]].name] = v(a);
      j["directions"].push_back(d);
      if (k == 0) {
        std::string s;
        for (int a = 0; a < n; ++a)
          if (std::abs(v(a)) >= 0.1 * step) s += fmt::format(" {} {:+.1f} %,", q[free[a]].name, 100 * v(a));
        if (!s.empty()) s.pop_back();
        fmt::print("  flattest combination, held together:{}: {:+.3g} %\n", s, 100 * double(d["relative_change"]));
      }
    }
  }
  const std::string text = j.dump(2) + "\n";
  write_file_atomically(out / "flat_directions.json", text);
  return text;
}

}  // namespace kitewake
