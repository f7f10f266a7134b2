#pragma once
// The blocks of a steady wake model (paper T) in the periodic OCP
// (kernels/steady_orbit.hpp has the formulas). Lifted loop averages
// G = (C, A, C_L, u_0, R_0, v_r) with rows  G - sum_nodes weight * g(node) = 0,
// the far-wake inductions (a_far, a_r) with rows  a - model(G) = 0, and the
// induced velocity at each node  w - induction * w_far(q; G, a) = 0. Every
// row couples a node to a dozen globals only, so the KKT system stays sparse.

#include "kitewake/kernels/steady_orbit.hpp"
#include "ocp_blocks.hpp"

namespace kitewake::ocp_blocks {

// Layout of the globals.
enum SteadyGlobal {
  kCentre = 0,          // 3: C
  kAnchor = 3,          // 3: A
  kLiftCoefficient = 6,
  kSpeed = 7,
  kRadius = 8,
  kWindAlongAxis = 9,
  kAverages = 10,       // the averages above, in this order
  kAxialFar = 10,
  kRadial = 11,
  kSteadyGlobals = 12,
};

// One node's share of the averages: inputs [node arguments, C, A], outputs
// -weight * (q, anchor, C_L, |dq/dt|, radial distance, u_inf . n).
class OrbitSampleBlock final : public NlpBlockT<OrbitSampleBlock> {
 public:
  OrbitSampleBlock(std::shared_ptr<const KiteDynamics> m, NodeSizes n, double weight)
      : m_(std::move(m)), n_(n), weight_(weight) {}
  int num_inputs() const override { return n_.inputs() + 6; }
  int num_outputs() const override { return kAverages; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    NodeArguments<S> na(n_, in.first(static_cast<std::size_t>(n_.inputs())));
    const auto g = in.subspan(static_cast<std::size_t>(n_.inputs()));
    const Vec3<S> centre{g[0], g[1], g[2]}, anchor_mean{g[3], g[4], g[5]};
    std::vector<WingState<S>> ws(1);
    m_->wing_states(na.a, ws);
    const int ai = m_->layout().anchor_position_index;
    const Vec3<S> anchor = ai >= 0 ? Vec3<S>{na.a.x[ai], na.a.x[ai + 1], na.a.x[ai + 2]} : Vec3<S>{};
    const Vec3<S> axis = kernels::orbit_axis(centre, anchor_mean);
    const WingState<S>& w = ws[0];
    const S values[kAverages] = {w.position.x, w.position.y, w.position.z, anchor.x, anchor.y, anchor.z,
                                 w.lift_coefficient, norm(w.velocity),
                                 norm(kernels::radial_offset(w.position, centre, axis)), dot(w.wind, axis)};
    for (int k = 0; k < kAverages; ++k) out[k] = values[k] * (-weight_);
  }

 private:
  std::shared_ptr<const KiteDynamics> m_;
  NodeSizes n_;
  double weight_;
};

// The model at the loop's operating point: inputs (C_L, u_0, R_0, v_r),
// outputs -(a_z - a_near), -a_r.
class SteadyInductionBlock final : public NlpBlockT<SteadyInductionBlock> {
 public:
  SteadyInductionBlock(std::shared_ptr<const SteadyWakeModel> wake, double span, double aspect_ratio)
      : wake_(std::move(wake)), span_(span), ar_(aspect_ratio) {}
  int num_inputs() const override { return 4; }
  int num_outputs() const override { return 2; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    kernels::OrbitAverages<S> m;
    m.lift_coefficient = in[0], m.speed = in[1], m.radius = in[2], m.wind_along_axis = in[3];
    const auto r = wake_->steady_induction(kernels::orbit_operating_point(m, span_, ar_));
    out[0] = -(r.axial_induction - r.near_axial_induction);
    out[1] = -r.radial_induction;
  }

 private:
  std::shared_ptr<const SteadyWakeModel> wake_;
  double span_, ar_;
};

// The far wake's induced velocity at a node: inputs (q, C, A, v_r, a_far,
// a_r), outputs -induction * w_far, added to the row  w - ... = 0.
class SteadyWakeVelocityBlock final : public NlpBlockT<SteadyWakeVelocityBlock> {
 public:
  explicit SteadyWakeVelocityBlock(std::shared_ptr<const OcpWeights> w) : w_(std::move(w)) {}
  int num_inputs() const override { return 12; }
  int num_outputs() const override { return 3; }
  template <class S>
  void eval(std::span<const S> in, std::span<S> out) const {
    const Vec3<S> q{in[0], in[1], in[2]}, centre{in[3], in[4], in[5]}, anchor{in[6], in[7], in[8]};
    const Vec3<S> u = kernels::steady_far_wake_velocity(q, centre, kernels::orbit_axis(centre, anchor), in[9],
                                                        in[10], in[11]);
    for (int k = 0; k < 3; ++k) out[k] = u[k] * (-w_->induction);
  }

 private:
  std::shared_ptr<const OcpWeights> w_;
};

}  // namespace kitewake::ocp_blocks
