#pragma once
// The blocks of the periodic OCP transcription (paper B Sect. 5). Each is a
// small templated function of a few NLP variables; BlockNlp differentiates
// them exactly. Homotopy weights are read through a shared OcpWeights, so one
// NLP structure serves every homotopy step.

#include <memory>
#include <string>
#include <vector>

#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/kernels/wing_to_wake.hpp"
#include "kitewake/ocp/block_nlp.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"

namespace kitewake::ocp_blocks {

// A row's name at node (k, j): "NAME[k,j]".
inline std::string node_name(const std::string& what, int k, int j) {
  return what + "[" + std::to_string(k) + "," + std::to_string(j) + "]";
}

// Sizes of one collocation node's arguments.
struct NodeSizes {
  int nx = 0, nu = 0, nz = 0, nth = 0, nw = 0;  // nw: 3 per wing with induction, else 0
  int wings = 0;
  int inputs() const { return 2 * nx + nu + nz + nth + nw; }  // xdot, x, u, z, theta, w
};

// Splits a node's input span [xdot x u z theta w] into DaeArguments.
template <class S>
struct NodeArguments {
  DaeArguments<S> a;
  std::vector<Vec3<S>> induced;
  NodeArguments(const NodeSizes& n, std::span<const S> in) {
    std::size_t o = 0;
    auto take = [&](int k) {
      auto s = in.subspan(o, static_cast<std::size_t>(k));
      o += static_cast<std::size_t>(k);
      return s;
    };
    a.xdot = take(n.nx), a.x = take(n.nx), a.u = take(n.nu), a.z = take(n.nz), a.theta = take(n.nth);
    induced.assign(static_cast<std::size_t>(n.wings), Vec3<S>{});
    if (n.nw > 0) {
      auto w = take(n.nw);
      for (int i = 0; i < n.wings; ++i) induced[i] = Vec3<S>{w[3 * i], w[3 * i + 1], w[3 * i + 2]};
    }
    a.induced = induced;
  }
};

// F(xdot, x, u, z, theta, w) = 0 at a collocation node (paper B Eq. 1).
class DynamicsBlock final : public NlpBlockT<DynamicsBlock> {
 public:
  DynamicsBlock(std::shared_ptr<const KiteDynamics> m, NodeSizes n) : m_(std::move(m)), n_(n) {}
  int num_inputs() const override { return n_.inputs(); }
  int num_outputs() const override { return static_cast<int>(m_->layout().residuals.size()); }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    NodeArguments<S> na(n_, in);
    m_->residual(na.a, out);
  }

 private:
  std::shared_ptr<const KiteDynamics> m_;
  NodeSizes n_;
};

// h(x, u, z, theta) >= 0 (paper B Eq. 36).
class PathBlock final : public NlpBlockT<PathBlock> {
 public:
  PathBlock(std::shared_ptr<const KiteDynamics> m, NodeSizes n) : m_(std::move(m)), n_(n) {}
  int num_inputs() const override { return n_.inputs(); }
  int num_outputs() const override { return static_cast<int>(m_->layout().path_constraints.size()); }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    NodeArguments<S> na(n_, in);
    m_->path_constraints(na.a, out);
  }

 private:
  std::shared_ptr<const KiteDynamics> m_;
  NodeSizes n_;
};

// One node's share of the objective: - b_j / N * output / reference (paper B
// Eq. 35 by Radau quadrature; the period cancels), times the power weight.
class PowerBlock final : public NlpBlockT<PowerBlock> {
 public:
  PowerBlock(std::shared_ptr<const KiteDynamics> m, NodeSizes n, int output, double weight,
             std::shared_ptr<const OcpWeights> w, std::shared_ptr<const double> reference)
      : m_(std::move(m)), n_(n), output_(output), weight_(weight), w_(std::move(w)), ref_(std::move(reference)) {}
  int num_inputs() const override { return n_.inputs(); }
  int num_outputs() const override { return 1; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    NodeArguments<S> na(n_, in);
    std::vector<S> o(m_->layout().outputs.size());
    m_->outputs(na.a, o);
    out[0] = o[output_] * (-w_->power * weight_ / *ref_);
  }

 private:
  std::shared_ptr<const KiteDynamics> m_;
  NodeSizes n_;
  int output_;
  double weight_;
  std::shared_ptr<const OcpWeights> w_;
  std::shared_ptr<const double> ref_;
};

// Squared scaled distance of some variables to fixed values, times one of
// the homotopy weights: tracking of the initial guess at one node (the first
// homotopy step), and the design parameters' regularization towards their
// guess (AWEbox's theta_regularisation, which decides the design parameters
// the objective leaves free).
class TrackingBlock final : public NlpBlockT<TrackingBlock> {
 public:
  TrackingBlock(std::vector<double> track, std::vector<double> scale, double weight, std::shared_ptr<const OcpWeights> w,
                double OcpWeights::*which = &OcpWeights::tracking)
      : track_(std::move(track)), scale_(std::move(scale)), weight_(weight), w_(std::move(w)), which_(which) {}
  int num_inputs() const override { return static_cast<int>(track_.size()); }
  int num_outputs() const override { return 1; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    S t = S(0.0);
    for (std::size_t k = 0; k < track_.size(); ++k) {
      const S e = (in[k] - track_[k]) / scale_[k];
      t += e * e;
    }
    out[0] = t * ((*w_).*which_ * weight_ / static_cast<double>(track_.size()));
  }

 private:
  std::vector<double> track_, scale_;
  double weight_;
  std::shared_ptr<const OcpWeights> w_;
  double OcpWeights::*which_;
};

// Control regularization and the fictitious-force penalty of one interval.
class ControlCostBlock final : public NlpBlockT<ControlCostBlock> {
 public:
  ControlCostBlock(std::vector<double> scale, std::vector<char> homotopy, double weight,
                   std::shared_ptr<const OcpWeights> w)
      : scale_(std::move(scale)), homotopy_(std::move(homotopy)), weight_(weight), w_(std::move(w)) {}
  int num_inputs() const override { return static_cast<int>(scale_.size()); }
  int num_outputs() const override { return 1; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    S f = S(0.0);
    for (std::size_t k = 0; k < scale_.size(); ++k) {
      const S e = in[k] / scale_[k];
      f += e * e * (homotopy_[k] ? w_->fictitious : w_->regularization);
    }
    out[0] = f * weight_;
  }

 private:
  std::vector<double> scale_;
  std::vector<char> homotopy_;
  double weight_;
  std::shared_ptr<const OcpWeights> w_;
};

// sum_i c_i in_i: interpolation, periodicity, identities.
class LinearBlock final : public NlpBlockT<LinearBlock> {
 public:
  explicit LinearBlock(std::vector<double> c) : c_(std::move(c)) {}
  int num_inputs() const override { return static_cast<int>(c_.size()); }
  int num_outputs() const override { return 1; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    S s = S(0.0);
    for (std::size_t k = 0; k < c_.size(); ++k) s += in[k] * c_[k];
    out[0] = s;
  }

 private:
  std::vector<double> c_;
};

// Collocation (time transformation): xdot_j h - sum_r D_jr x_r = 0 with
// h = T / N. Inputs: xdot_j, T, x_0..x_d of one state component.
class CollocationBlock final : public NlpBlockT<CollocationBlock> {
 public:
  CollocationBlock(std::vector<double> d_row, double inv_intervals) : d_(std::move(d_row)), inv_n_(inv_intervals) {}
  int num_inputs() const override { return static_cast<int>(d_.size()) + 2; }
  int num_outputs() const override { return 1; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    S s = in[0] * in[1] * inv_n_;
    for (std::size_t r = 0; r < d_.size(); ++r) s -= in[2 + r] * d_[r];
    out[0] = s;
  }

 private:
  std::vector<double> d_;
  double inv_n_;
};

// One element's columns (kElementColumns, periodic_ocp.hpp) at an age in
// periods; `period` is T, whose product with the age is the element's age in
// seconds (WakeElement::age).
template <class S>
WakeElement<S> element_at(std::span<const S> e, double age_in_periods, double width, const S& period) {
  WakeElement<S> w;
  w.position = Vec3<S>{e[0], e[1], e[2]} + Vec3<S>{e[10], e[11], e[12]} * age_in_periods;
  w.circulation = e[3];
  w.normal = Vec3<S>{e[4], e[5], e[6]};
  w.chord = Vec3<S>{e[7], e[8], e[9]};
  w.width = S(width);
  w.age = period * age_in_periods;
  return w;
}

// Shedding (the jump of Eq. 45-46): element - g(x(t_s), ...) = 0. Inputs:
// the node arguments at the shedding time (interpolated, lifted), T, element.
class SheddingBlock final : public NlpBlockT<SheddingBlock> {
 public:
  SheddingBlock(std::shared_ptr<const KiteDynamics> m, std::shared_ptr<const ElementWakeModel> wake,
                std::shared_ptr<const ConvectionLaw> conv, NodeSizes n, int wing, double inv_elements,
                bool induction_in_shedding)
      : m_(std::move(m)), wake_(std::move(wake)), conv_(std::move(conv)), n_(n), wing_(wing), inv_m_(inv_elements),
        induced_shedding_(induction_in_shedding) {}
  // Inputs: x, u, z, theta, w (no xdot: wing states do not depend on it), T, element.
  int num_inputs() const override { return n_.inputs() - n_.nx + 1 + kElementSize; }
  int num_outputs() const override { return kElementSize; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    const std::size_t nn = static_cast<std::size_t>(n_.inputs() - n_.nx);
    std::vector<S> node(static_cast<std::size_t>(n_.nx), S(0.0));
    node.insert(node.end(), in.begin(), in.begin() + static_cast<std::ptrdiff_t>(nn));
    NodeArguments<S> na(n_, std::span<const S>(node));
    const S T = in[nn];
    auto e = in.subspan(nn + 1);
    const Vec3<S> w_wing = na.induced[wing_];
    if (!induced_shedding_)
      for (auto& v : na.induced) v = Vec3<S>{};
    na.a.induced = na.induced;
    std::vector<WingState<S>> ws(static_cast<std::size_t>(n_.wings));
    m_->wing_states(na.a, ws);
    const WingInfo& info = m_->layout().wings[wing_];
    const WingState<S>& s = ws[wing_];
    const WakeElement<S> g = wake_->shed(kernels::shedding_input(s, info));
    const ConvectionInput<S> ci = kernels::convection_input(s, w_wing, info);
    const S& airspeed = ci.airspeed;
    const Vec3<S> uc = conv_->convection_velocity(ci);
    const S strength = g.circulation * airspeed * T * inv_m_;
    const S target[kElementSize] = {g.position[0], g.position[1], g.position[2], strength,
                                    g.normal[0],   g.normal[1],   g.normal[2],   g.chord[0],
                                    g.chord[1],    g.chord[2],    uc[0] * T,     uc[1] * T,
                                    uc[2] * T};
    for (int k = 0; k < kElementSize; ++k) out[k] = e[k] - target[k];
  }

 private:
  std::shared_ptr<const KiteDynamics> m_;
  std::shared_ptr<const ElementWakeModel> wake_;
  std::shared_ptr<const ConvectionLaw> conv_;
  NodeSizes n_;
  int wing_;
  double inv_m_;
  bool induced_shedding_;
};

// One tracked element's contribution to the lifted induced velocity at an
// observing wing (Eq. 48, 51, 58): the element and its copies convected
// further by whole periods, each as the form the wake model gives for its
// age (in units of T) and origin. Inputs: observer position (3), element (13)
// and, when the wake's settings are carried as parameters, their values
// (ElementWakeModel::carried_settings(), in order).
// Output: - induction * sum, added to the row  w - sum = 0.
struct ElementCopy {
  double age = 0;  // in periods T
  bool own = false;
};

class InducedVelocityBlock final : public NlpBlockT<InducedVelocityBlock> {
 public:
  // `window_weight`: how much of the element the window of influence lets
  // the observer see (window_of_influence.hpp; 1 in the discrete window).
  // Inputs: the observer's position, the element, the carried settings, and
  // T last when the model reads element ages (ElementWakeModel::
  // reads_element_age); otherwise the ages in seconds are 0 and unread.
  InducedVelocityBlock(std::shared_ptr<const ElementWakeModel> wake, std::vector<ElementCopy> copies, double width,
                       std::shared_ptr<const OcpWeights> w, int carried_settings = 0, double window_weight = 1.0)
      : wake_(std::move(wake)), copies_(std::move(copies)), width_(width), w_(std::move(w)),
        carried_(carried_settings), window_weight_(window_weight), reads_age_(wake_->reads_element_age()) {}
  int num_inputs() const override { return 3 + kElementSize + carried_ + (reads_age_ ? 1 : 0); }
  int num_outputs() const override { return 3; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    const Vec3<S> q{in[0], in[1], in[2]};
    auto e = in.subspan(3, kElementSize);
    const auto carried = in.subspan(3 + kElementSize, static_cast<std::size_t>(carried_));
    const S period = reads_age_ ? in[3 + kElementSize + carried_] : S(0.0);
    Vec3<S> u{};
    for (const auto& c : copies_) {
      const WakeElement<S> el = element_at(e, c.age, width_, period);
      const ElementTag tag{c.age, c.own, AgeUnit::periods};
      u += carried_ > 0 ? wake_->element_velocity(q, el, tag, carried) : wake_->element_velocity(q, el, tag);
    }
    const double factor = -w_->induction * window_weight_;
    for (int k = 0; k < 3; ++k) out[k] = u[k] * factor;
  }

 private:
  std::shared_ptr<const ElementWakeModel> wake_;
  std::vector<ElementCopy> copies_;
  double width_;
  std::shared_ptr<const OcpWeights> w_;
  int carried_;
  double window_weight_;
  bool reads_age_;
};

}  // namespace kitewake::ocp_blocks
