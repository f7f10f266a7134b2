#include "kitewake/ocp/periodic_ocp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kitewake/core/error.hpp"
#include "ocp_blocks.hpp"

// The transcription's pieces that every OCP has: the settings' and the
// model's checks, the node variables and their guess, the rows of each node
// (collocation, dynamics, path constraints) with its share of the objective,
// the interval and design costs, periodicity and the bound options. The
// wakes add theirs in periodic_ocp_wake.cpp and periodic_ocp_steady_wake.cpp.

namespace kitewake {

using namespace ocp_blocks;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::vector<OcpSettingsProblem> settings_problems(const OcpSettings& s) {
  std::vector<OcpSettingsProblem> out;
  const int N = s.intervals;
  const int K = s.loops_per_period;
  // The loop's length in half periods (role reversal) or periods.
  const int halves = s.role_reversal ? 2 : 1;
  if (N < 1) out.push_back({"intervals", "must be at least 1"});
  if (K < 1) out.push_back({"loops_per_period", "must be at least 1"});
  if (K > 1 && s.role_reversal && K % 2 == 0)
    out.push_back({"loops_per_period",
                   fmt::format("K = {}: role reversal swaps the wings after half the period, and after half "
                               "of K loops each wing is where the other one started only if K is odd; with an "
                               "even K use `periodicity: periodic`",
                               K)});
  if (K > 1 && N >= 1 && (halves * N) % K != 0)
    out.push_back({"intervals", fmt::format("N = {} does not give each of the K = {} loops a whole number of "
                                            "intervals ({} N must be a multiple of K)",
                                            N, K, halves)});
  if (s.degree < 1) out.push_back({"degree", "must be at least 1"});
  if (s.period_min <= 0 || s.period_max < s.period_min)
    out.push_back({"period_max", fmt::format("the period bounds [{}, {}] s are empty or not positive", s.period_min,
                                             s.period_max)});
  if (s.period_initial > 0 && (s.period_initial < s.period_min || s.period_initial > s.period_max))
    out.push_back({"period_initial", fmt::format("{} s is outside the bounds [{}, {}] s", s.period_initial,
                                                 s.period_min, s.period_max)});
  if (!s.induction || N < 1) return out;
  if (s.wake_elements < 1) out.push_back({"wake_elements", "must be at least 1"});
  if (K > 1 && s.wake_elements >= 1 && (halves * s.wake_elements) % K != 0)
    out.push_back({"wake_elements", fmt::format("M = {} does not give each of the K = {} loops a whole number of "
                                                "elements ({} M must be a multiple of K)",
                                                s.wake_elements, K, halves)});
  if (s.window_intervals < 1 || N % s.window_intervals != 0)
    out.push_back({"window_intervals", fmt::format("N_w = {} must divide intervals (N = {})", s.window_intervals, N)});
  if (K > 1 && s.window_intervals >= 1 && (halves * s.window_intervals) % K != 0)
    out.push_back({"window_intervals", fmt::format("N_w = {} does not give each of the K = {} loops a whole number "
                                                   "of window intervals ({} N_w must be a multiple of K)",
                                                   s.window_intervals, K, halves)});
  const int loop = std::max(1, halves * s.window_intervals / std::max(1, K));
  if (s.window_neighbours < 0 || 2 * s.window_neighbours + 1 > loop)
    out.push_back({"window_neighbours", fmt::format("N_f = {}: the window 2 N_f + 1 = {} is wider than the {} "
                                                    "window intervals of one loop",
                                                    s.window_neighbours, 2 * s.window_neighbours + 1, loop)});
  if (s.continuous_window && s.wake_elements >= 1 && 2 * s.window_neighbours + 1 < loop) {
    // The blend must fit between the window's centre and the far side of the
    // loop, where the distance round it turns back (a kink in the weight).
    const int width = 2 * s.window_neighbours + 1;
    const double e = s.window_edge * s.window_intervals / s.wake_elements;  // in window intervals
    if (!(e > 0) || e > width || width + e > loop)
      out.push_back({"window_edge", fmt::format("e = {} element spacings ({:.4g} window intervals): the continuous "
                                                "window's edge must lie in (0, 2 N_f + 1 = {}] window intervals "
                                                "and 2 N_f + 1 + e within the {} of one loop",
                                                s.window_edge, e, width, loop)});
  }
  if (s.duplicates < 0) out.push_back({"duplicates", "must be at least 0"});
  return out;
}

PeriodicOcp::PeriodicOcp(std::shared_ptr<const KiteDynamics> model, std::shared_ptr<const WakeModel> wake,
                         std::shared_ptr<const ConvectionLaw> convection, OcpSettings settings)
    : model_(std::move(model)),
      wake_(std::dynamic_pointer_cast<const ElementWakeModel>(wake)),
      steady_wake_(std::dynamic_pointer_cast<const SteadyWakeModel>(wake)),
      conv_(std::move(convection)),
      s_(std::move(settings)),
      weights_(std::make_shared<OcpWeights>()), objective_ref_(std::make_shared<double>(1.0)) {
  if (const auto problems = settings_problems(s_); !problems.empty())
    throw InputError("optimize." + problems.front().key + ": " + problems.front().message);
  rc_ = radau_collocation(s_.degree);
  const DaeLayout& L = model_->layout();
  nx_ = static_cast<int>(L.states.size()), nu_ = static_cast<int>(L.controls.size());
  nz_ = static_cast<int>(L.algebraics.size()), nth_ = static_cast<int>(L.parameters.size());
  nwings_ = static_cast<int>(L.wings.size());
  check_periodicity();
  objective_output_ = output_index(s_.objective_output);  // a name the model has (the error lists them)
  check_wake();
  if (s_.induction) nw_ = 3 * nwings_;
  loop_period_guess_ = model_->guess_loop_period();
  const double T0 = initial_period();

  add_node_variables(T0);
  const auto tracked = set_guess(T0);
  add_node_rows(tracked);
  add_interval_and_design_costs();
  add_periodicity();
  apply_bound_and_phase_options();
  if (s_.induction) steady_wake_ ? build_steady_wake() : build_wake();

  // Probe the sparsity with every weight on, then start from the NI tracking step.
  *weights_ = OcpWeights{1, 1, 1, 1, 1, 1};
  auto x0 = initial();
  if (s_.induction) lift_wake(x0);
  set_initial(x0);
  nlp_.finalize();
  *weights_ = OcpWeights{};
}

// What the model must provide for the settings: a symmetry map for role
// reversal (paper B Eq. 60); with induction, a wake of a face it can use with
// its convection law, and the wings' positions in the state.
void PeriodicOcp::check_periodicity() const {
  if (s_.role_reversal && model_->layout().symmetry.empty())
    throw InputError("optimize.periodicity: role_reversal needs a model with a symmetry map (paper B Eq. 60); "
                     "this model has none, use 'periodic'");
  if (s_.role_reversal && nwings_ != 2)
    throw InputError("optimize.periodicity: role_reversal is for two wings");
}

void PeriodicOcp::check_wake() const {
  const DaeLayout& L = model_->layout();
  if (!s_.induction) return;
  if (!wake_ && !steady_wake_) throw InputError("optimize.induction: true needs a `wake:` component");
  if (wake_ && !conv_) throw InputError("optimize.induction: true needs a `convection:` component");
  if (steady_wake_ && nwings_ != 1)
    throw InputError(fmt::format("optimize.induction: a steady wake model (paper T) describes one wing on its "
                                 "loop; this model has {} wings (use an element wake: `kitewake plugins` lists "
                                 "them)",
                                 nwings_));
  for (const auto& w : L.wings)
    if (w.position_index < 0 || w.position_index + 3 > nx_)
      throw InputError("optimize.induction: the model does not declare where wing " + w.name +
                       "'s position is in the state (WingInfo::position_index)");
}

// T at the start: optimize.period_initial, else K of the model's guess
// loops (half of them with role reversal, where T is the half period).
double PeriodicOcp::initial_period() const {
  if (s_.period_initial > 0) return s_.period_initial;
  if (loop_period_guess_ <= 0) throw InputError("optimize.period_initial: the model has no guess orbit; give the period");
  const double loops = s_.loops_per_period * loop_period_guess_;
  const double T0 = s_.role_reversal ? loops / 2 : loops;
  // With several loops the guess's period is K of the one-loop problem's: a
  // file that gained loops_per_period without new period bounds is told so.
  // (One loop keeps its old behaviour: a guess outside the bounds starts the
  // solver at the nearest bound.)
  if (s_.loops_per_period > 1 && (T0 < s_.period_min || T0 > s_.period_max))
    throw InputError(fmt::format("optimize.{}: the guess's {} loops of {:.4g} s give T = {:.4g} s, outside the "
                                 "period bounds [{}, {}] s; widen them or give period_initial",
                                 T0 < s_.period_min ? "period_min" : "period_max", s_.loops_per_period,
                                 loop_period_guess_, T0, s_.period_min, s_.period_max));
  return T0;
}

// One loop's duration for a period (or half period with role reversal) T.
double PeriodicOcp::loop_duration(double T) const {
  return (s_.role_reversal ? 2 * T : T) / s_.loops_per_period;
}

void PeriodicOcp::add_variables(std::vector<int>& idx, const std::vector<VariableInfo>& info, const std::string& prefix,
                                double scale_factor) {
  idx.clear();
  for (const auto& v : info) {
    NlpVariable n;
    n.name = prefix.empty() ? v.name : prefix + v.name;
    n.lower = std::isfinite(v.lower) ? v.lower : -1e20;
    n.upper = std::isfinite(v.upper) ? v.upper : 1e20;
    n.scale = v.scale * scale_factor;
    n.initial = v.nominal;
    n.parameter = !v.setting.empty();  // a setting carried as a parameter: a constant of the NLP
    idx.push_back(nlp_.add_variable(std::move(n)));
  }
}

std::vector<VariableInfo> PeriodicOcp::induced_velocity_info() const {
  std::vector<VariableInfo> info;
  for (const auto& w : model_->layout().wings)
    for (const char* c : {"x", "y", "z"}) {
      VariableInfo v;
      v.name = fmt::format("w_{}.{}", w.name, c), v.unit = "m/s", v.scale = 1.0;
      v.lower = -s_.induced_speed_max, v.upper = s_.induced_speed_max;
      info.push_back(v);
    }
  return info;
}

// theta, T, then per interval its controls and per collocation node x, xdot,
// z and (with induction) the induced velocity at each wing; x at an
// interval's start is the previous interval's end.
void PeriodicOcp::add_node_variables(double T0) {
  const DaeLayout& L = model_->layout();
  const int N = s_.intervals, d = s_.degree;
  const double rate = 2 * std::numbers::pi / loop_duration(T0);  // xdot ~ x / (loop / 2 pi)
  v_.state.assign(N, std::vector<std::vector<int>>(d + 1));
  v_.state_rate.assign(N, std::vector<std::vector<int>>(d));
  v_.algebraic = v_.state_rate, v_.induced = v_.state_rate;
  v_.control.assign(N, {});
  std::vector<VariableInfo> rate_info = L.states;
  for (auto& v : rate_info) {
    v.name = "d/dt " + v.name;
    v.lower = -kInf, v.upper = kInf;
    v.scale *= rate;
  }
  const auto w_info = induced_velocity_info();
  add_variables(v_.theta, L.parameters, "");
  v_.period = nlp_.add_variable(NlpVariable{"T", s_.period_min, s_.period_max, T0, T0});
  add_variables(v_.state[0][0], L.states, "[0,0] ");
  for (int k = 0; k < N; ++k) {
    if (k > 0) v_.state[k][0] = v_.state[k - 1][d];
    add_variables(v_.control[k], L.controls, fmt::format("[{}] ", k));
    for (int j = 1; j <= d; ++j) {
      const std::string p = fmt::format("[{},{}] ", k, j);
      add_variables(v_.state[k][j], L.states, p);
      add_variables(v_.state_rate[k][j - 1], rate_info, p);
      add_variables(v_.algebraic[k][j - 1], L.algebraics, p);
      if (nw_ > 0) add_variables(v_.induced[k][j - 1], w_info, p);
    }
  }
}

// Initial values from the model's periodic guess (K loops of the period,
// each sampled at its nodes; controls at the intervals' midpoints; xdot
// from the collocation derivative). Returns the guessed states at the
// nodes, which the first homotopy step tracks.
std::vector<std::vector<std::vector<double>>> PeriodicOcp::set_guess(double T0) {
  const DaeLayout& L = model_->layout();
  const int N = s_.intervals, d = s_.degree;
  const double loop = loop_duration(T0);
  std::vector<double> gx(nx_), gu(nu_), gz(nz_), gth(nth_);
  auto guess_at = [&](double t) {
    for (int c = 0; c < nx_; ++c) gx[c] = L.states[c].nominal;
    for (int c = 0; c < nu_; ++c) gu[c] = 0;
    for (int c = 0; c < nz_; ++c) gz[c] = L.algebraics[c].nominal;
    for (int c = 0; c < nth_; ++c) gth[c] = L.parameters[c].nominal;
    // K windings: the phase within the loop the node falls in (K = 1 keeps
    // the period's end at phase 1, as the single loop always had it).
    const double phase = t / loop;
    model_->periodic_guess(s_.loops_per_period == 1 ? phase : phase - std::floor(phase), gx, gu, gz, gth);
  };
  auto& V = nlp_.variables();
  guess_at(0);
  for (int c = 0; c < nth_; ++c) V[v_.theta[c]].initial = gth[c];
  for (int c = 0; c < nx_; ++c) V[v_.state[0][0][c]].initial = gx[c];
  std::vector<std::vector<std::vector<double>>> tracked(N, std::vector<std::vector<double>>(d));
  for (int k = 0; k < N; ++k) {
    guess_at((k + 0.5) / N * T0);
    for (int c = 0; c < nu_; ++c) V[v_.control[k][c]].initial = gu[c];
    for (int j = 1; j <= d; ++j) {
      guess_at((k + rc_.points[j - 1]) / N * T0);
      for (int c = 0; c < nx_; ++c) V[v_.state[k][j][c]].initial = gx[c];
      for (int c = 0; c < nz_; ++c) V[v_.algebraic[k][j - 1][c]].initial = gz[c];
      tracked[k][j - 1] = gx;
    }
    for (int j = 1; j <= d; ++j)
      for (int c = 0; c < nx_; ++c) {
        double s = 0;
        for (int r = 0; r <= d; ++r) s += rc_.derivative[j - 1][r] * V[v_.state[k][r][c]].initial;
        V[v_.state_rate[k][j - 1][c]].initial = s * N / T0;
      }
  }
  return tracked;
}

// At each collocation node, in this order (the order the derivatives are
// summed in): the collocation rows xdot_j h - sum_r D_jr x_r = 0, the
// model's residual F = 0 (Eq. 1), its path constraints h >= 0 at the
// interval's end (Eq. 36; at every node with path_constraints_at_nodes), the node's share of the objective (Eq. 35 by
// Radau quadrature, weights b_j / N) and of the tracking of the guess.
void PeriodicOcp::add_node_rows(const std::vector<std::vector<std::vector<double>>>& tracked) {
  const DaeLayout& L = model_->layout();
  const int N = s_.intervals, d = s_.degree;
  const NodeSizes ns{nx_, nu_, nz_, nth_, nw_, nwings_};
  std::vector<std::shared_ptr<const NlpBlock>> collocation(d), power(d);
  for (int j = 0; j < d; ++j) {
    collocation[j] = std::make_shared<CollocationBlock>(rc_.derivative[j], 1.0 / N);
    power[j] = std::make_shared<PowerBlock>(model_, ns, objective_output_, rc_.weights[j] / N, weights_, objective_ref_);
  }
  const auto dynamics = std::make_shared<DynamicsBlock>(model_, ns);
  const auto path = std::make_shared<PathBlock>(model_, ns);
  std::vector<double> xscale(nx_);
  for (int c = 0; c < nx_; ++c) xscale[c] = L.states[c].scale;
  for (int k = 0; k < N; ++k)
    for (int j = 1; j <= d; ++j) {
      for (int c = 0; c < nx_; ++c) {
        const int row = nlp_.add_constraint({node_name("collocation " + L.states[c].name, k, j), 0, 0, 1});
        std::vector<int> in{v_.state_rate[k][j - 1][c], v_.period};
        for (int r = 0; r <= d; ++r) in.push_back(v_.state[k][r][c]);
        nlp_.add_block(collocation[j - 1], in, {row});
      }
      std::vector<int> rows;
      for (const auto& r : L.residuals) rows.push_back(nlp_.add_constraint({node_name(r, k, j), 0, 0, 1}));
      nlp_.add_block(dynamics, node_inputs(k, j), rows);
      if ((j == d || s_.path_constraints_at_nodes) && !L.path_constraints.empty()) {
        std::vector<int> prow;
        for (const auto& h : L.path_constraints) prow.push_back(nlp_.add_constraint({node_name(h, k, j), 0, 1e20, 1}));
        nlp_.add_block(path, node_inputs(k, j), prow);
      }
      nlp_.add_block(power[j - 1], node_inputs(k, j), {BlockNlp::kObjective});
      nlp_.add_block(std::make_shared<TrackingBlock>(tracked[k][j - 1], xscale, rc_.weights[j - 1] / N, weights_),
                     v_.state[k][j], {BlockNlp::kObjective});
    }
}

// The design parameters' regularization towards their guess, and each
// interval's control regularization and fictitious-force penalty.
void PeriodicOcp::add_interval_and_design_costs() {
  const DaeLayout& L = model_->layout();
  const auto& V = nlp_.variables();
  if (!v_.theta.empty()) {
    std::vector<double> th0, ths;
    for (int c : v_.theta) th0.push_back(V[c].initial), ths.push_back(V[c].scale);
    nlp_.add_block(std::make_shared<TrackingBlock>(th0, ths, 1.0, weights_, &OcpWeights::design), v_.theta,
                   {BlockNlp::kObjective});
  }
  std::vector<double> us(nu_);
  std::vector<char> homotopy(nu_);
  for (int c = 0; c < nu_; ++c) us[c] = L.controls[c].scale, homotopy[c] = L.controls[c].homotopy;
  const auto cost = std::make_shared<ControlCostBlock>(us, homotopy, 1.0 / s_.intervals, weights_);
  for (int k = 0; k < s_.intervals; ++k) nlp_.add_block(cost, v_.control[k], {BlockNlp::kObjective});
}

// Periodicity x(T) = x(0), or role reversal (Eq. 60): x_i(T) = x_sym(i)(0).
void PeriodicOcp::add_periodicity() {
  const DaeLayout& L = model_->layout();
  const auto difference = std::make_shared<LinearBlock>(std::vector<double>{1.0, -1.0});
  for (int c = 0; c < nx_; ++c) {
    const int sym = s_.role_reversal ? L.symmetry[c] : c;
    const int row = nlp_.add_constraint({"periodicity " + L.states[c].name, 0, 0, 1});
    nlp_.add_block(difference, {v_.state[s_.intervals - 1][s_.degree][c], v_.state[0][0][sym]}, {row});
  }
}

// Bounds of x and z only at the interval ends (paper B's code holds them at
// its shooting nodes; x(0) is the last interval's end by periodicity), and
// the phase fix: one state at 0 at t = 0.
void PeriodicOcp::apply_bound_and_phase_options() {
  auto& V = nlp_.variables();
  if (s_.bounds_at_interval_ends) {
    auto relax = [&](const std::vector<int>& vars) {
      for (int v : vars) V[v].lower = -1e20, V[v].upper = 1e20;
    };
    relax(v_.state[0][0]);
    for (int k = 0; k < s_.intervals; ++k)
      for (int j = 1; j < s_.degree; ++j) relax(v_.state[k][j]), relax(v_.algebraic[k][j - 1]);
  }
  for (const auto& [k, value] : s_.held_parameters) {
    if (k < 0 || k >= nth_) throw InputError(fmt::format("optimize.hold: no design parameter {}", k));
    auto& v = V[v_.theta[k]];
    if (value < v.lower || value > v.upper)
      throw InputError(fmt::format("optimize.hold.{}: {} is outside its bounds [{}, {}]", model_->layout().parameters[k].name,
                                   value, v.lower, v.upper));
    v.lower = v.upper = v.initial = value;
  }
  if (s_.phase_fix.empty()) return;
  const auto& states = model_->layout().states;
  int c = -1;
  for (int k = 0; k < nx_; ++k)
    if (states[k].name == s_.phase_fix) c = k;
  if (c < 0) throw InputError("optimize.phase_fix: '" + s_.phase_fix + "' is not a state of the model");
  V[v_.state[0][0][c]].lower = V[v_.state[0][0][c]].upper = 0.0;
  V[v_.state[0][0][c]].initial = 0.0;
}

std::vector<int> PeriodicOcp::node_inputs(int k, int j) const {
  std::vector<int> in;
  auto add = [&](const std::vector<int>& v) { in.insert(in.end(), v.begin(), v.end()); };
  add(v_.state_rate[k][j - 1]), add(v_.state[k][j]), add(v_.control[k]), add(v_.algebraic[k][j - 1]), add(v_.theta);
  if (nw_ > 0) add(v_.induced[k][j - 1]);
  return in;
}

}  // namespace kitewake
