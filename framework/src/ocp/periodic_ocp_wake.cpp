#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "kitewake/ocp/periodic_ocp.hpp"
#include "kitewake/ocp/window_of_influence.hpp"
#include "ocp_blocks.hpp"

// The element wake of paper B Sect. 5.2-5.3 in the OCP: M elements per wing
// and period shed at the midpoints of M / N sub-intervals of each interval,
// each lifted as kElementSize variables fixed by the shedding law at the
// node arguments interpolated there; the induced velocity at every wing and
// node lifted too, equal to the sum over the elements in the window of
// influence and their copies (Eq. 48, 51, 56-58).

namespace kitewake {

using namespace ocp_blocks;

void PeriodicOcp::build_wake() {
  add_shedding_points();
  add_wake_settings();
  add_elements();
  add_induced_velocity_rows();
}

// The node arguments (x, z, w) at each shedding time, lifted, with linear
// rows from the interval's collocation polynomials (x through the interval's
// start and its nodes, z and w through its nodes).
void PeriodicOcp::add_shedding_points() {
  const DaeLayout& L = model_->layout();
  const int N = s_.intervals, d = s_.degree, M = s_.wake_elements;
  auto& V = nlp_.variables();
  std::vector<double> nodes{0.0};
  nodes.insert(nodes.end(), rc_.points.begin(), rc_.points.end());
  v_.shed_state.assign(M, {}), v_.shed_algebraic.assign(M, {}), v_.shed_induced.assign(M, {});
  shed_time_.assign(M, 0.0), shed_interval_.assign(M, 0);
  const auto w_info = induced_velocity_info();
  for (int s = 0; s < M; ++s) {
    // Shedding point s at the midpoint (s + 1/2) / M of its share of the
    // period (midpoint rule, Eq. 51), in interval k at tau within it.
    const int k = (2 * s + 1) * N / (2 * M);
    const double tau = static_cast<double>((2 * s + 1) * N - 2 * M * k) / (2 * M);
    shed_time_[s] = (k + tau) / N, shed_interval_[s] = k;
    const std::string p = fmt::format("shed[{}] ", s);
    add_variables(v_.shed_state[s], L.states, p);
    add_variables(v_.shed_algebraic[s], L.algebraics, p);
    add_variables(v_.shed_induced[s], w_info, p);
    if (s_.bounds_at_interval_ends)
      for (const auto* vars : {&v_.shed_state[s], &v_.shed_algebraic[s]})
        for (int v : *vars) V[v].lower = -1e20, V[v].upper = 1e20;
    const auto lx = lagrange_basis(nodes, tau);
    const auto lz = lagrange_basis(rc_.points, tau);
    for (int c = 0; c < nx_; ++c) {
      std::vector<double> coef{1.0};
      std::vector<int> in{v_.shed_state[s][c]};
      for (int r = 0; r <= d; ++r) coef.push_back(-lx[r]), in.push_back(v_.state[k][r][c]);
      const int row = nlp_.add_constraint({p + "interpolation " + L.states[c].name, 0, 0, L.states[c].scale});
      nlp_.add_block(std::make_shared<LinearBlock>(coef), in, {row});
      lift_interpolation_.push_back({v_.shed_state[s][c], row});
    }
    auto node_rows = [&](const std::vector<int>& target, const std::vector<std::vector<int>>& at_nodes,
                         const std::string& what) {
      for (std::size_t c = 0; c < target.size(); ++c) {
        std::vector<double> coef{1.0};
        std::vector<int> in{target[c]};
        for (int r = 0; r < d; ++r) coef.push_back(-lz[r]), in.push_back(at_nodes[r][c]);
        const int row =
            nlp_.add_constraint({p + "interpolation " + what + std::to_string(c), 0, 0, V[target[c]].scale});
        nlp_.add_block(std::make_shared<LinearBlock>(coef), in, {row});
        lift_interpolation_.push_back({target[c], row});
      }
    };
    node_rows(v_.shed_algebraic[s], v_.algebraic[k], "z");
    node_rows(v_.shed_induced[s], v_.induced[k], "w");
  }
}

// The wake's own settings as parameters, when asked (optimize.sensitivities:
// [wake.core_radius]): constants of the NLP that its element velocities take
// as arguments, so the optimum can be differentiated by them.
void PeriodicOcp::add_wake_settings() {
  if (!s_.carry_wake_settings) return;
  for (const auto& c : wake_->carried_settings()) {
    NlpVariable v;
    v.name = "wake." + c.name;
    v.lower = v.upper = v.initial = c.value;
    v.parameter = true;
    v_.wake_settings.push_back(nlp_.add_variable(v));
    wake_setting_units_.push_back(c.unit);
  }
}

// Each wing's elements, fixed by the shedding law at their shedding point
// (the jump of Eq. 45-46): element - g(node arguments, T) = 0.
void PeriodicOcp::add_elements() {
  const DaeLayout& L = model_->layout();
  const int S = static_cast<int>(shed_time_.size());
  const NodeSizes ns{nx_, nu_, nz_, nth_, nw_, nwings_};
  v_.element.assign(nwings_, std::vector<std::vector<int>>(S));
  for (int i = 0; i < nwings_; ++i) {
    const WingInfo& w = L.wings[i];
    const SheddingInput<double> probe{{0, 0, 0}, {50, 0, 0}, {0, 0, 1}, 1.0, w.span, w.aspect_ratio, w.span_efficiency};
    element_width_.push_back(wake_->shed(probe).width);
    const auto shed = std::make_shared<SheddingBlock>(model_, wake_, conv_, ns, i, 1.0 / s_.wake_elements,
                                                      s_.induction_in_shedding);
    for (int s = 0; s < S; ++s) {
      const std::string p = fmt::format("element[{},{}] ", w.name, s);
      std::vector<int> in = v_.shed_state[s];
      const auto& u = v_.control[shed_interval_[s]];
      in.insert(in.end(), u.begin(), u.end());
      in.insert(in.end(), v_.shed_algebraic[s].begin(), v_.shed_algebraic[s].end());
      in.insert(in.end(), v_.theta.begin(), v_.theta.end());
      in.insert(in.end(), v_.shed_induced[s].begin(), v_.shed_induced[s].end());
      in.push_back(v_.period);
      std::vector<int> rows;
      for (int c = 0; c < kElementSize; ++c) {
        NlpVariable v;
        v.name = p + kElementColumns[c];
        v.scale = c < 3 ? 100.0 : c == 3 ? 1e4 : c < 10 ? 1.0 : 100.0;
        v_.element[i][s].push_back(nlp_.add_variable(v));
        rows.push_back(nlp_.add_constraint({p + "shedding " + kElementColumns[c], 0, 0, v.scale}));
        lift_elements_.push_back({v_.element[i][s].back(), rows.back()});
      }
      in.insert(in.end(), v_.element[i][s].begin(), v_.element[i][s].end());
      nlp_.add_block(shed, in, rows);
    }
  }
}

namespace {
// The copies of one tracked element that an observing wing sees (Eq. 48):
// m = m0 .. m0 + N_d, at age node time - shedding time + m (in T), each of
// the form the wake model gives it for its age and origin; with role
// reversal copy m of tracked wing i's element was shed by wing (i + m) mod 2.
std::vector<ElementCopy> copies_seen(const ElementWakeModel& wake, const OcpSettings& s, int tracked_wing,
                                     double sigma, double node_time, int observer) {
  std::vector<ElementCopy> copies;
  const int m0 = sigma <= node_time ? 0 : 1;
  // With duplicates_after_near_wake, on until N_d + 1 copies are kept (the
  // bound stops a wake that ignores every age).
  const int last = m0 + s.duplicates + (s.duplicates_after_near_wake ? s.duplicates + 2 : 0);
  for (int m = m0; m <= last && static_cast<int>(copies.size()) <= s.duplicates; ++m) {
    const int shedder = s.role_reversal ? (tracked_wing + m) % 2 : tracked_wing;
    const ElementCopy cp{node_time - sigma + m, shedder == observer};
    if (wake.element_form(ElementTag{cp.age, cp.own, AgeUnit::periods}) == ElementForm::ignored) continue;
    copies.push_back(cp);
  }
  return copies;
}
}  // namespace

struct PeriodicOcp::SeenElement {
  int wing, shed;  // the tracked element v_.element[wing][shed]
  std::vector<ElementCopy> copies;
  double weight;   // the window's
};

// The window of influence on the loop's window intervals (Eq. 56-57, or
// centred on the node's own time): window interval n of the period is
// position n mod (halves N_w / K) round the loop. With K loops per period
// the loops pass the same places, so a wing sees the elements every loop
// shed near where it flies: those of the loop before it, the multi-loop
// orbit's point, as well as its own loop's (K = 1: Eq. 56-57 as they are).
WindowOfInfluence PeriodicOcp::window() const {
  WindowOfInfluence w;
  w.continuous = s_.continuous_window;
  w.loop = (s_.role_reversal ? 2 : 1) * s_.window_intervals / s_.loops_per_period;
  w.neighbours = s_.window_neighbours;
  w.edge = s_.window_edge * s_.window_intervals / s_.wake_elements;  // element spacings T / M to window intervals
  return w;
}

// What wing `observer` sees at time (k + tau) T / N in interval k: each
// element in its window with the copies it sees and the window's weight.
// With role reversal the loop is two half periods, the second flown by the
// other wing, so wing l's place in it is half a loop on (l N_w), and so is
// that of the elements wing i shed.
std::vector<PeriodicOcp::SeenElement> PeriodicOcp::elements_seen(int k, double tau, int observer) const {
  const int N = s_.intervals, Nw = s_.window_intervals, S = static_cast<int>(shed_time_.size());
  const WindowOfInfluence win = window();
  const double tn = (k + tau) / N;  // node time in units of T
  const int half_loop = s_.role_reversal ? Nw : 0;
  std::vector<SeenElement> seen;
  for (int i = 0; i < nwings_; ++i)
    for (int s = 0; s < S; ++s) {
      const double sigma = shed_time_[s];
      const double weight =
          win.continuous
              ? win.continuous_weight(sigma * Nw + i * half_loop, tn * Nw + observer * half_loop)
              : win.discrete_weight(static_cast<int>(std::floor(sigma * Nw)) + i * half_loop,
                                    k * Nw / N + observer * half_loop);
      if (weight == 0.0) continue;
      auto copies = copies_seen(*wake_, s_, i, sigma, tn, observer);
      if (copies.empty()) continue;
      seen.push_back({i, s, std::move(copies), weight});
    }
  return seen;
}

// The induced velocity at each wing and node: w - sum(window, copies) = 0.
void PeriodicOcp::add_induced_velocity_rows() {
  const DaeLayout& L = model_->layout();
  const int N = s_.intervals, d = s_.degree;
  auto& V = nlp_.variables();
  const auto ident = std::make_shared<LinearBlock>(std::vector<double>{1.0});
  const int carried = static_cast<int>(v_.wake_settings.size());
  for (int k = 0; k < N; ++k)
    for (int j = 1; j <= d; ++j)
      for (int l = 0; l < nwings_; ++l) {
        std::vector<int> rows;
        for (int c = 0; c < 3; ++c) {
          const int var = v_.induced[k][j - 1][3 * l + c];
          const std::string& name = V[var].name;
          rows.push_back(nlp_.add_constraint({node_name(name.substr(name.find(' ') + 1), k, j), 0, 0, 1}));
          nlp_.add_block(ident, {var}, {rows.back()});
          lift_induced_.push_back({var, rows.back()});
        }
        const int pos = L.wings[l].position_index;
        const std::vector<int> q{v_.state[k][j][pos], v_.state[k][j][pos + 1], v_.state[k][j][pos + 2]};
        for (auto& e : elements_seen(k, rc_.points[j - 1], l)) {
          std::vector<int> in = q;
          in.insert(in.end(), v_.element[e.wing][e.shed].begin(), v_.element[e.wing][e.shed].end());
          in.insert(in.end(), v_.wake_settings.begin(), v_.wake_settings.end());
          if (wake_->reads_element_age()) in.push_back(v_.period);  // ages in seconds: age in T times T
          wake_copies_ += e.copies.size();
          nlp_.add_block(std::make_shared<InducedVelocityBlock>(wake_, std::move(e.copies), element_width_[e.wing],
                                                                weights_, carried, e.weight),
                         in, rows);
          ++wake_blocks_;
        }
      }
}

// The same sum between the nodes: the wing where the interval's collocation
// polynomial puts it, each element where its age puts it, the window at the
// sample's own time (so the profile shows what the window does between the
// nodes, where the NLP does not look).
InducedVelocityProfile PeriodicOcp::induced_velocity_profile(std::span<const double> x, int samples_per_interval) const {
  InducedVelocityProfile out;
  if (!s_.induction || !wake_) return out;
  const DaeLayout& L = model_->layout();
  const int N = s_.intervals, d = s_.degree;
  const double T = x[v_.period];
  std::vector<double> nodes{0.0};
  nodes.insert(nodes.end(), rc_.points.begin(), rc_.points.end());
  std::vector<double> carried;
  for (int v : v_.wake_settings) carried.push_back(x[v]);
  for (int k = 0; k < N; ++k) {
    // tau = r / samples (r = 0 .. samples - 1) and the collocation nodes.
    std::vector<std::pair<double, bool>> taus;
    for (int r = 0; r < samples_per_interval; ++r) taus.push_back({static_cast<double>(r) / samples_per_interval, false});
    for (double p : rc_.points) taus.push_back({p, true});
    std::sort(taus.begin(), taus.end());
    for (const auto& [tau, at_node] : taus) {
      const auto basis = lagrange_basis(nodes, tau);
      std::vector<double> w(3 * nwings_, 0.0);
      for (int l = 0; l < nwings_; ++l) {
        std::vector<double> in(3, 0.0);
        for (int r = 0; r <= d; ++r)
          for (int c = 0; c < 3; ++c) in[c] += basis[r] * x[v_.state[k][r][L.wings[l].position_index + c]];
        in.resize(3 + kElementSize + carried.size());
        std::copy(carried.begin(), carried.end(), in.begin() + 3 + kElementSize);
        if (wake_->reads_element_age()) in.push_back(T);
        for (auto& e : elements_seen(k, tau, l)) {
          for (int c = 0; c < kElementSize; ++c) in[3 + c] = x[v_.element[e.wing][e.shed][c]];
          const InducedVelocityBlock block(wake_, std::move(e.copies), element_width_[e.wing], weights_,
                                           static_cast<int>(carried.size()), e.weight);
          double u[3];
          block.eval<double>(std::span<const double>(in), std::span<double>(u, 3));
          for (int c = 0; c < 3; ++c) w[3 * l + c] -= u[c];
        }
      }
      out.time.push_back((k + tau) / N * T);
      out.at_node.push_back(at_node);
      out.w.push_back(std::move(w));
    }
  }
  return out;
}

// Element centres where the rows put them (element_at) and the points where
// its two trailing filaments cross the element (the kernels' singular places,
// width / 2 either side along e_n x e_c); the spacing from the shedding
// positions of neighbouring elements of the same wing.
ElementApproach PeriodicOcp::closest_element_approach(std::span<const double> x) const {
  ElementApproach best;
  if (!s_.induction || !wake_) return best;
  const DaeLayout& L = model_->layout();
  const int N = s_.intervals, d = s_.degree, S = static_cast<int>(shed_time_.size());
  const double T = x[v_.period];
  auto columns = [&](int wing, int shed) {
    std::vector<double> e(kElementSize);
    for (int c = 0; c < kElementSize; ++c) e[c] = x[v_.element[wing][shed][c]];
    return e;
  };
  for (int k = 0; k < N; ++k)
    for (int j = 1; j <= d; ++j)
      for (int l = 0; l < nwings_; ++l) {
        const int pos = L.wings[l].position_index;
        const Vec3<double> q{x[v_.state[k][j][pos]], x[v_.state[k][j][pos + 1]], x[v_.state[k][j][pos + 2]]};
        for (const auto& e : elements_seen(k, rc_.points[j - 1], l)) {
          // The neighbour shed after it, or before it for the last one (with
          // role reversal the period's first element is the other wing's).
          const int next = e.shed + 1 < S ? e.shed + 1 : e.shed - 1;
          if (next < 0) continue;
          const std::vector<double> cols = columns(e.wing, e.shed), neighbour = columns(e.wing, next);
          const Vec3<double> p0{cols[0], cols[1], cols[2]}, p1{neighbour[0], neighbour[1], neighbour[2]};
          const double spacing = norm(p1 - p0);  // the wake length the element stands for, about
          if (!(spacing > 0)) continue;
          for (const auto& c : e.copies) {
            const WakeElement<double> el = element_at<double>(cols, c.age, element_width_[e.wing], T);
            const Vec3<double> half = cross(el.normal, el.chord) * (0.5 * el.width);  // centre to a trailing filament
            const Vec3<double>& centre = el.position;
            const double dist = std::min({norm(q - centre), norm(q - centre - half), norm(q - centre + half)});
            if (best.wing < 0 || dist / spacing < best.ratio())
              best = {dist, spacing, (k + rc_.points[j - 1]) / N * T, l};
          }
        }
      }
  return best;
}

}  // namespace kitewake
