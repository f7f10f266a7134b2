#include "kitewake/ocp/periodic_ocp.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "kitewake/core/error.hpp"
#include "ocp_blocks.hpp"
#include "steady_wake_blocks.hpp"

namespace kitewake {

using namespace ocp_blocks;

namespace {
std::string node_name(const std::string& v, int k, int j) { return fmt::format("{}[{},{}]", v, k, j); }
}  // namespace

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

std::vector<OcpSettingsProblem> settings_problems(const OcpSettings& s) {
  std::vector<OcpSettingsProblem> out;
  const int N = s.intervals;
  if (N < 1) out.push_back({"intervals", "must be at least 1"});
  if (s.degree < 1) out.push_back({"degree", "must be at least 1"});
  if (s.period_min <= 0 || s.period_max < s.period_min)
    out.push_back({"period_max", fmt::format("the period bounds [{}, {}] s are empty or not positive", s.period_min,
                                             s.period_max)});
  if (s.period_initial > 0 && (s.period_initial < s.period_min || s.period_initial > s.period_max))
    out.push_back({"period_initial", fmt::format("{} s is outside the bounds [{}, {}] s", s.period_initial,
                                                 s.period_min, s.period_max)});
  if (!s.induction || N < 1) return out;
  if (s.wake_elements < 1 || s.wake_elements % N != 0)
    out.push_back({"wake_elements", fmt::format("M = {} must be a positive multiple of intervals (N = {})",
                                                s.wake_elements, N)});
  if (s.window_intervals < 1 || N % s.window_intervals != 0)
    out.push_back({"window_intervals", fmt::format("N_w = {} must divide intervals (N = {})", s.window_intervals, N)});
  const int loop = (s.role_reversal ? 2 : 1) * s.window_intervals;
  if (s.window_neighbours < 0 || 2 * s.window_neighbours + 1 > loop)
    out.push_back({"window_neighbours", fmt::format("N_f = {}: the window 2 N_f + 1 = {} is wider than the {} "
                                                    "window intervals of one loop",
                                                    s.window_neighbours, 2 * s.window_neighbours + 1, loop)});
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
  const DaeLayout& L = model_->layout();
  const int N = s_.intervals, d = s_.degree;
  if (const auto problems = settings_problems(s_); !problems.empty())
    throw InputError("optimize." + problems.front().key + ": " + problems.front().message);
  rc_ = radau_collocation(d);
  nx_ = static_cast<int>(L.states.size()), nu_ = static_cast<int>(L.controls.size());
  nz_ = static_cast<int>(L.algebraics.size()), nth_ = static_cast<int>(L.parameters.size());
  nwings_ = static_cast<int>(L.wings.size());
  if (s_.role_reversal && L.symmetry.empty())
    throw InputError("optimize.periodicity: role_reversal needs a model with a symmetry map (paper B Eq. 60); "
                     "this model has none, use 'periodic'");
  if (s_.role_reversal && nwings_ != 2)
    throw InputError("optimize.periodicity: role_reversal is for two wings");
  objective_output_ = output_index(s_.objective_output);
  if (s_.induction) {
    if (!wake_ && !steady_wake_) throw InputError("optimize.induction: true needs a `wake:` component");
    if (wake_ && !conv_) throw InputError("optimize.induction: true needs a `convection:` component");
    if (steady_wake_ && nwings_ != 1)
      throw InputError(fmt::format("optimize.induction: a steady wake model (paper T) describes one wing on its "
                                   "loop; this model has {} wings (use an element wake: vortex_loop, "
                                   "vortex_dipole or hybrid)",
                                   nwings_));
    for (const auto& w : L.wings)
      if (w.position_index < 0 || w.position_index + 3 > nx_)
        throw InputError("optimize.induction: the model does not declare where wing " + w.name +
                         "'s position is in the state (WingInfo::position_index)");
    nw_ = 3 * nwings_;
  }

  // Guess: the model's periodic orbit; T is half its loop with role reversal.
  loop_period_guess_ = model_->guess_loop_period();
  double T0 = s_.period_initial;
  if (T0 <= 0) {
    if (loop_period_guess_ <= 0)
      throw InputError("optimize.period_initial: the model has no guess orbit; give the period");
    T0 = s_.role_reversal ? loop_period_guess_ / 2 : loop_period_guess_;
  }
  const double P = s_.role_reversal ? 2 * T0 : T0;  // one loop
  std::vector<double> gx(nx_), gu(nu_), gz(nz_), gth(nth_);
  auto guess_at = [&](double t) {
    for (int c = 0; c < nx_; ++c) gx[c] = L.states[c].nominal;
    for (int c = 0; c < nu_; ++c) gu[c] = 0;
    for (int c = 0; c < nz_; ++c) gz[c] = L.algebraics[c].nominal;
    for (int c = 0; c < nth_; ++c) gth[c] = L.parameters[c].nominal;
    model_->periodic_guess(t / P, gx, gu, gz, gth);
  };

  // ---- variables ----
  const double rate = 2 * std::numbers::pi / P;  // xdot ~ x / (loop / 2 pi)
  X_.assign(N, std::vector<std::vector<int>>(d + 1));
  XD_.assign(N, std::vector<std::vector<int>>(d));
  Z_ = XD_, W_ = XD_;
  U_.assign(N, {});
  std::vector<VariableInfo> xdot_info = L.states;
  for (auto& v : xdot_info) {
    v.name = "d/dt " + v.name;
    v.lower = -std::numeric_limits<double>::infinity(), v.upper = std::numeric_limits<double>::infinity();
    v.scale *= rate;
  }
  std::vector<VariableInfo> w_info;
  for (const auto& w : L.wings)
    for (const char* c : {"x", "y", "z"}) {
      VariableInfo v;
      v.name = fmt::format("w_{}.{}", w.name, c), v.unit = "m/s", v.scale = 1.0;
      w_info.push_back(v);
    }
  add_variables(TH_, L.parameters, "");
  {
    NlpVariable t{"T", s_.period_min, s_.period_max, T0, T0};
    T_ = nlp_.add_variable(t);
  }
  add_variables(X_[0][0], L.states, "[0,0] ");
  for (int k = 0; k < N; ++k) {
    if (k > 0) X_[k][0] = X_[k - 1][d];
    add_variables(U_[k], L.controls, fmt::format("[{}] ", k));
    for (int j = 1; j <= d; ++j) {
      const std::string p = fmt::format("[{},{}] ", k, j);
      add_variables(X_[k][j], L.states, p);
      add_variables(XD_[k][j - 1], xdot_info, p);
      add_variables(Z_[k][j - 1], L.algebraics, p);
      if (nw_ > 0) add_variables(W_[k][j - 1], w_info, p);
    }
  }
  // Initial values from the guess.
  auto& V = nlp_.variables();
  guess_at(0);
  for (int c = 0; c < nth_; ++c) V[TH_[c]].initial = gth[c];
  for (int c = 0; c < nx_; ++c) V[X_[0][0][c]].initial = gx[c];
  std::vector<std::vector<std::vector<double>>> track(N, std::vector<std::vector<double>>(d));
  for (int k = 0; k < N; ++k) {
    guess_at((k + 0.5) / N * T0);
    for (int c = 0; c < nu_; ++c) V[U_[k][c]].initial = gu[c];
    for (int j = 1; j <= d; ++j) {
      guess_at((k + rc_.points[j - 1]) / N * T0);
      for (int c = 0; c < nx_; ++c) V[X_[k][j][c]].initial = gx[c];
      for (int c = 0; c < nz_; ++c) V[Z_[k][j - 1][c]].initial = gz[c];
      track[k][j - 1] = gx;
    }
    for (int j = 1; j <= d; ++j)
      for (int c = 0; c < nx_; ++c) {
        double s = 0;
        for (int r = 0; r <= d; ++r) s += rc_.derivative[j - 1][r] * V[X_[k][r][c]].initial;
        V[XD_[k][j - 1][c]].initial = s * N / T0;
      }
  }

  // ---- constraints ----
  NodeSizes ns{nx_, nu_, nz_, nth_, nw_, nwings_};
  std::vector<std::shared_ptr<const NlpBlock>> coll(d);
  for (int j = 0; j < d; ++j) coll[j] = std::make_shared<CollocationBlock>(rc_.derivative[j], 1.0 / N);
  auto dyn = std::make_shared<DynamicsBlock>(model_, ns);
  auto path = std::make_shared<PathBlock>(model_, ns);
  std::vector<double> xscale(nx_);
  for (int c = 0; c < nx_; ++c) xscale[c] = L.states[c].scale;
 std::vector<std::shared_ptr<const NlpBlock>> powers(d);
  for (int k = 0; k < N; ++k)
    for (int j = 1; j <= d; ++j) {
      auto& power = powers[j - 1];
      if (!power) power = std::make_shared<PowerBlock>(model_, ns, objective_output_, rc_.weights[j - 1] / N, weights_, objective_ref_);
      for (int c = 0; c < nx_; ++c) {
        const int row = nlp_.add_constraint({node_name("collocation " + L.states[c].name, k, j), 0, 0, 1});
        std::vector<int> in{XD_[k][j - 1][c], T_};
        for (int r = 0; r <= d; ++r) in.push_back(X_[k][r][c]);
        nlp_.add_block(coll[j - 1], in, {row});
      }
      std::vector<int> rows;
      for (const auto& r : L.residuals) rows.push_back(nlp_.add_constraint({node_name(r, k, j), 0, 0, 1}));
      nlp_.add_block(dyn, node_inputs(k, j), rows);
      if (j == d && !L.path_constraints.empty()) {
        std::vector<int> prow;
        for (const auto& h : L.path_constraints) prow.push_back(nlp_.add_constraint({node_name(h, k, j), 0, 1e20, 1}));
        nlp_.add_block(path, node_inputs(k, j), prow);
      }
      nlp_.add_block(power, node_inputs(k, j), {BlockNlp::kObjective});
      nlp_.add_block(std::make_shared<TrackingBlock>(track[k][j - 1], xscale, rc_.weights[j - 1] / N, weights_),
                     X_[k][j], {BlockNlp::kObjective});
    }
  {
    std::vector<double> th0, ths;
    for (int c : TH_) th0.push_back(V[c].initial), ths.push_back(V[c].scale);
    if (!TH_.empty())
      nlp_.add_block(std::make_shared<TrackingBlock>(th0, ths, 1.0, weights_, &OcpWeights::design), TH_,
                     {BlockNlp::kObjective});
  }
  {
    std::vector<double> us(nu_);
    std::vector<char> hom(nu_);
    for (int c = 0; c < nu_; ++c) us[c] = L.controls[c].scale, hom[c] = L.controls[c].homotopy;
    auto cc = std::make_shared<ControlCostBlock>(us, hom, 1.0 / N, weights_);
    for (int k = 0; k < N; ++k) nlp_.add_block(cc, U_[k], {BlockNlp::kObjective});
  }
  // Periodicity, or role reversal (Eq. 60): x_i(T) = x_sym(i)(0).
  auto diff = std::make_shared<LinearBlock>(std::vector<double>{1.0, -1.0});
  for (int c = 0; c < nx_; ++c) {
    const int sym = s_.role_reversal ? L.symmetry[c] : c;
    const int row = nlp_.add_constraint({"periodicity " + L.states[c].name, 0, 0, 1});
    nlp_.add_block(diff, {X_[N - 1][d][c], X_[0][0][sym]}, {row});
  }
  if (s_.bounds_at_interval_ends) {
    // Bounds only where paper B's code has them: at the interval ends
    // (j = d, the next interval's start); x(0) is the end of the last
    // interval by the periodicity rows.
    auto relax = [&](const std::vector<int>& vars) {
      for (int v : vars) V[v].lower = -1e20, V[v].upper = 1e20;
    };
    relax(X_[0][0]);
    for (int k = 0; k < N; ++k)
      for (int j = 1; j < d; ++j) relax(X_[k][j]), relax(Z_[k][j - 1]);
  }
  if (!s_.phase_fix.empty()) {
    int c = -1;
    for (int k = 0; k < nx_; ++k)
      if (L.states[k].name == s_.phase_fix) c = k;
    if (c < 0) throw InputError("optimize.phase_fix: '" + s_.phase_fix + "' is not a state of the model");
    V[X_[0][0][c]].lower = V[X_[0][0][c]].upper = 0.0;
    V[X_[0][0][c]].initial = 0.0;
  }
  if (s_.induction) steady_wake_ ? build_steady_wake() : build_wake();

  // Probe the sparsity with every weight on, then start from the NI tracking step.
  *weights_ = OcpWeights{1, 1, 1, 1, 1, 1};
  auto x0 = initial();
  if (s_.induction) lift_wake(x0);
  set_initial(x0);
  nlp_.finalize();
  *weights_ = OcpWeights{};
}

std::vector<int> PeriodicOcp::node_inputs(int k, int j) const {
  std::vector<int> in;
  auto add = [&](const std::vector<int>& v) { in.insert(in.end(), v.begin(), v.end()); };
  add(XD_[k][j - 1]), add(X_[k][j]), add(U_[k]), add(Z_[k][j - 1]), add(TH_);
  if (nw_ > 0) add(W_[k][j - 1]);
  return in;
}

void PeriodicOcp::build_wake() {
  const DaeLayout& L = model_->layout();
  const int N = s_.intervals, d = s_.degree, Me = s_.wake_elements / N;
  const int Nw = s_.window_intervals, Nf = s_.window_neighbours;
  auto& V = nlp_.variables();
  NodeSizes ns{nx_, nu_, nz_, nth_, nw_, nwings_};
  std::vector<double> nodes{0.0};
  nodes.insert(nodes.end(), rc_.points.begin(), rc_.points.end());
  const int S = N * Me;
  XS_.assign(S, {}), ZS_.assign(S, {}), WS_.assign(S, {});
  EL_.assign(nwings_, std::vector<std::vector<int>>(S));
  shed_time_.assign(S, 0.0);
  std::vector<VariableInfo> w_info;
  for (const auto& w : L.wings)
    for (const char* c : {"x", "y", "z"}) {
      VariableInfo v;
      v.name = fmt::format("w_{}.{}", w.name, c), v.scale = 1.0;
      w_info.push_back(v);
    }
  for (int k = 0; k < N; ++k)
    for (int e = 0; e < Me; ++e) {
      const int s = k * Me + e;
      const double tau = (e + 0.5) / Me;  // within the interval (midpoint rule, Eq. 51)
      shed_time_[s] = (k + tau) / N;
      const std::string p = fmt::format("shed[{}] ", s);
      // Interpolated node arguments at the shedding time (lifted, linear rows).
      add_variables(XS_[s], L.states, p);
      add_variables(ZS_[s], L.algebraics, p);
      add_variables(WS_[s], w_info, p);
      if (s_.bounds_at_interval_ends)
        for (const auto* vars : {&XS_[s], &ZS_[s]})
          for (int v : *vars) V[v].lower = -1e20, V[v].upper = 1e20;
      const auto lx = lagrange_basis(nodes, tau);
      const auto lz = lagrange_basis(rc_.points, tau);
      for (int c = 0; c < nx_; ++c) {
        std::vector<double> coef{1.0};
        std::vector<int> in{XS_[s][c]};
        for (int r = 0; r <= d; ++r) coef.push_back(-lx[r]), in.push_back(X_[k][r][c]);
        const int row = nlp_.add_constraint({p + "interpolation " + L.states[c].name, 0, 0, L.states[c].scale});
        nlp_.add_block(std::make_shared<LinearBlock>(coef), in, {row});
        lift_interp_.push_back({XS_[s][c], row});
      }
      auto interp_rows = [&](const std::vector<int>& target, const std::vector<std::vector<int>>& src,
                             const std::string& what) {
        for (std::size_t c = 0; c < target.size(); ++c) {
          std::vector<double> coef{1.0};
          std::vector<int> in{target[c]};
          for (int r = 0; r < d; ++r) coef.push_back(-lz[r]), in.push_back(src[r][c]);
          const int row = nlp_.add_constraint({p + "interpolation " + what + std::to_string(c), 0, 0, V[target[c]].scale});
          nlp_.add_block(std::make_shared<LinearBlock>(coef), in, {row});
          lift_interp_.push_back({target[c], row});
        }
      };
      interp_rows(ZS_[s], Z_[k], "z");
      interp_rows(WS_[s], W_[k], "w");
    }
  // The wake's own settings as parameters, when asked (optimize.sensitivities:
  // [wake.core_radius]): constants of the NLP that its element velocities
  // take as arguments, so the optimum can be differentiated by them.
  if (s_.carry_wake_settings)
    for (const auto& c : wake_->carried_settings()) {
      NlpVariable v;
      v.name = "wake." + c.name;
      v.lower = v.upper = v.initial = c.value;
      v.parameter = true;
      WC_.push_back(nlp_.add_variable(v));
      wake_setting_units_.push_back(c.unit);
    }
  // Elements, fixed by the shedding law at their shedding point.
  const double inv_m = 1.0 / s_.wake_elements;
  std::vector<double> widths(nwings_);
  for (int i = 0; i < nwings_; ++i) {
    const WingInfo& w = L.wings[i];
    SheddingInput<double> probe{{0, 0, 0}, {50, 0, 0}, {0, 0, 1}, 1.0, w.span, w.aspect_ratio, w.span_efficiency};
    widths[i] = wake_->shed(probe).width;
    element_width_.push_back(widths[i]);
    auto shed = std::make_shared<SheddingBlock>(model_, wake_, conv_, ns, i, inv_m, s_.induction_in_shedding);
    const char* names[kElementSize] = {"p.x", "p.y", "p.z", "strength", "n.x", "n.y", "n.z",
                                       "c.x", "c.y", "c.z", "D.x",      "D.y", "D.z"};
    for (int s = 0; s < S; ++s) {
      const std::string p = fmt::format("element[{},{}] ", L.wings[i].name, s);
      std::vector<int> in = XS_[s];
      in.insert(in.end(), U_[s / Me].begin(), U_[s / Me].end());
      in.insert(in.end(), ZS_[s].begin(), ZS_[s].end());
      in.insert(in.end(), TH_.begin(), TH_.end());
      in.insert(in.end(), WS_[s].begin(), WS_[s].end());
      in.push_back(T_);
      std::vector<int> rows;
      for (int c = 0; c < kElementSize; ++c) {
        NlpVariable v;
        v.name = p + names[c];
        v.scale = c < 3 ? 100.0 : c == 3 ? 1e4 : c < 10 ? 1.0 : 100.0;
        EL_[i][s].push_back(nlp_.add_variable(v));
        rows.push_back(nlp_.add_constraint({p + "shedding " + names[c], 0, 0, v.scale}));
        lift_element_.push_back({EL_[i][s].back(), rows.back()});
      }
      in.insert(in.end(), EL_[i][s].begin(), EL_[i][s].end());
      nlp_.add_block(shed, in, rows);
    }
  }
  // Induced velocity at each wing and node: w - sum(window, copies) = 0.
  const int loop = (s_.role_reversal ? 2 : 1) * Nw;
  auto ident = std::make_shared<LinearBlock>(std::vector<double>{1.0});
  for (int k = 0; k < N; ++k)
    for (int j = 1; j <= d; ++j) {
      const double tn = (k + rc_.points[j - 1]) / N;  // node time in units of T
      const int kw = k * Nw / N;
      for (int l = 0; l < nwings_; ++l) {
        std::vector<int> rows;
        for (int c = 0; c < 3; ++c) {
          const int var = W_[k][j - 1][3 * l + c];
          rows.push_back(nlp_.add_constraint({node_name(V[var].name.substr(V[var].name.find(' ') + 1), k, j), 0, 0, 1}));
          nlp_.add_block(ident, {var}, {rows.back()});
          lift_w_.push_back({var, rows.back()});
        }
        const int obs = s_.role_reversal ? kw + l * Nw : kw;
        const int pos = L.wings[l].position_index;
        const std::vector<int> q{X_[k][j][pos], X_[k][j][pos + 1], X_[k][j][pos + 2]};
        for (int i = 0; i < nwings_; ++i)
          for (int s = 0; s < S; ++s) {
            const double sigma = shed_time_[s];
            // Window of influence (Eq. 56-57), on the loop's intervals.
            const int ke = static_cast<int>(std::floor(sigma * Nw)) + (s_.role_reversal ? i * Nw : 0);
            int dist = std::abs(ke - obs) % loop;
            dist = std::min(dist, loop - dist);
            if (dist > Nf) continue;
            // Copies m = m0 .. m0 + N_d (Eq. 48); age in units of T.
            std::vector<ElementCopy> copies;
            const int m0 = sigma <= tn ? 0 : 1;
            // With duplicates_after_near_wake, on until N_d + 1 copies are
            // kept (the bound stops a wake that ignores every age).
            const int last = m0 + s_.duplicates + (s_.duplicates_after_near_wake ? s_.duplicates + 2 : 0);
            for (int m = m0; m <= last && static_cast<int>(copies.size()) <= s_.duplicates; ++m) {
              const int shedder = s_.role_reversal ? (i + m) % 2 : i;
              ElementCopy cp{tn - sigma + m, shedder == l};
              if (wake_->element_form(ElementTag{cp.age, cp.own, AgeUnit::periods}) == ElementForm::ignored) continue;
              copies.push_back(cp);
            }
            if (copies.empty()) continue;
            std::vector<int> in = q;
            in.insert(in.end(), EL_[i][s].begin(), EL_[i][s].end());
            in.insert(in.end(), WC_.begin(), WC_.end());
            nlp_.add_block(std::make_shared<InducedVelocityBlock>(wake_, copies, widths[i], weights_,
                                                                  static_cast<int>(WC_.size())),
                           in, rows);
            ++wake_blocks_;
            wake_copies_ += copies.size();
          }
      }
    }
}

void PeriodicOcp::build_steady_wake() {
  const DaeLayout& L = model_->layout();
  const WingInfo& wing = L.wings.front();
  const int N = s_.intervals, d = s_.degree;
  auto& V = nlp_.variables();
  NodeSizes ns{nx_, nu_, nz_, nth_, nw_, nwings_};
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
        const int var = W_[k][j - 1][c];
        wrows.push_back(nlp_.add_constraint({node_name(V[var].name.substr(V[var].name.find(' ') + 1), k, j), 0, 0, 1}));
        nlp_.add_block(ident, {var}, {wrows.back()});
        lift_w_.push_back({var, wrows.back()});
      }
      std::vector<int> in{X_[k][j][pos], X_[k][j][pos + 1], X_[k][j][pos + 2]};
      in.insert(in.end(), G.begin(), G.begin() + 6);
      in.insert(in.end(), {G[kWindAlongAxis], G[kAxialFar], G[kRadial]});
      nlp_.add_block(velocity, in, wrows);
      ++wake_blocks_;
    }
}

void PeriodicOcp::lift_wake(std::vector<double>& x) const {
  if (!s_.induction) return;
  std::vector<double> g;
  // Each lifted variable v has the row  v - f(others) = 0  with f independent of v.
  auto lift = [&](const std::vector<std::pair<int, int>>& pairs) {
    for (const auto& [v, r] : pairs) x[v] = 0.0;
    nlp_.evaluate_si(x, g);
    for (const auto& [v, r] : pairs) x[v] = -g[r];
  };
  if (steady_wake_) {
    // Each level from the levels before it, in place (v -= its row): every
    // block is evaluated on the way, so the globals never pass through zero
    // (the model refuses C_L = 0 or kappa_0 >= 1).
    auto update = [&](const std::vector<std::pair<int, int>>& pairs) {
      nlp_.evaluate_si(x, g);
      for (const auto& [v, r] : pairs) x[v] -= g[r];
    };
    for (const auto& level : lift_steady_) update(level);
    update(lift_w_);
    return;
  }
  for (int it = 0; it < 4; ++it) {  // the far-wake convection couples w and the elements
    lift(lift_interp_);
    lift(lift_element_);
    lift(lift_w_);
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
        auto& v = V[U_[k][c]];
        v.lower = free ? -1e20 : 0.0, v.upper = free ? 1e20 : 0.0;
        if (!free) v.initial = 0.0;
      }
}

void PeriodicOcp::fix_period(bool fixed, double value) {
  auto& v = nlp_.variables()[T_];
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
  t.period = x[T_];
  for (int c : TH_) t.theta.push_back(x[c]);
  auto get = [&](const std::vector<int>& idx) {
    std::vector<double> v;
    for (int i : idx) v.push_back(x[i]);
    return v;
  };
  NodeSizes ns{nx_, nu_, nz_, nth_, nw_, nwings_};
  t.x0 = get(X_[0][0]);
  for (int k = 0; k < s_.intervals; ++k) t.interval_controls.push_back(get(U_[k]));
  for (int k = 0; k < s_.intervals; ++k)
    for (int j = 1; j <= s_.degree; ++j) {
      t.time.push_back((k + rc_.points[j - 1]) / s_.intervals * t.period);
      t.x.push_back(get(X_[k][j])), t.u.push_back(get(U_[k])), t.z.push_back(get(Z_[k][j - 1]));
      t.w.push_back(nw_ > 0 ? get(W_[k][j - 1]) : std::vector<double>(3 * nwings_, 0.0));
      const auto in = get(node_inputs(k, j));
      NodeArguments<double> na(ns, in);
      std::vector<double> o(L.outputs.size());
      model_->outputs(na.a, o);
      t.outputs.push_back(o);
    }
  for (const auto& wing : EL_) {
    t.elements.emplace_back();
    for (const auto& e : wing) t.elements.back().push_back(get(e));
  }
  if (!EL_.empty())
    for (double s : shed_time_) t.shed_time.push_back(s * t.period);
  t.element_width = element_width_;
  return t;
}

double PeriodicOcp::max_induced_velocity(std::span<const double> x) const {
  double m = 0;
  for (const auto& k : W_)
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
  NodeSizes ns{nx_, nu_, nz_, nth_, nw_, nwings_};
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

}  // namespace kitewake
