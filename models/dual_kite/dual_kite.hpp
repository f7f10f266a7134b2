#pragma once
// `dual_kite`: the point-mass dual-kite system of paper B Sect. 2 (Eq. 4-16).
// Node 0 is the tether junction at the end of the main tether (length l_t,
// from the ground station at the origin); wings 1 and 2 hang on secondary
// tethers of length l_s from node 0. Index-reduced Lagrangian dynamics
// (Eq. 7-9) with Baumgarte stabilization c'' + 2 kappa c' + kappa^2 c = 0 of
// the holonomic constraints (Eq. 5), wing lift and drag with roll (Eq. 10-14,
// 29), tether drag lumped on the tether end nodes (Eq. 15-16), tether inertia
// (Eq. 8) and weight (Eq. 9).
//
// States x (22): q0, dq0, then per wing i: q_i, dq_i, C_L,i, psi_i.
// Controls u: per wing dC_L,i/dt, dpsi_i/dt (and, with fictitious_forces,
//   a force f_i on each wing for homotopies).
// Algebraic z (3): lambda_0, lambda_1, lambda_2 (tension per unit length).
// Parameters theta (4): l_t, l_s, d_t, d_s (Eq. 6).

#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"
#include "kite_physics/kite_parameters.hpp"
#include "kite_physics/wind_profile.hpp"
#include "kitewake/kernels/wing_aerodynamics.hpp"

namespace kitewake::models {

class DualKite final : public KiteDynamicsT<DualKite> {
 public:
  explicit DualKite(const Parameters& p);
  static ParameterSpec parameters();
  const DaeLayout& layout() const override { return layout_; }
  void invariants(std::span<const double> x, std::span<const double> theta, std::span<double> out) const override;
  bool periodic_guess(double phase, std::span<double> x, std::span<double> u, std::span<double> z,
                      std::span<double> theta) const override;
  double guess_loop_period() const override;

  template <class S>
  void dae_residual(const DaeArguments<S>& a, std::span<S> r) const;
  template <class S>
  void dae_path_constraints(const DaeArguments<S>& a, std::span<S> h) const;
  template <class S>
  void dae_outputs(const DaeArguments<S>& a, std::span<S> o) const;
  template <class S>
  void dae_wing_states(const DaeArguments<S>& a, std::span<WingState<S>> w) const;

  // Index helpers into x: node 0 and wing i (0 or 1).
  static constexpr int kQ0 = 0, kDq0 = 3;
  static constexpr int kSettings = 4;  // theta: l_t, l_s, d_t, d_s, then wind_speed, wing_mass, tether_density, cd0
  static constexpr int wing_offset(int i) { return 6 + 8 * i; }

 private:
  template <class S>
  struct Forces;
  template <class S>
  Forces<S> forces(const DaeArguments<S>& a) const;

  KiteParameters k_;
  WindProfile wind_;
  double anticollision_;
  bool fictitious_;
  DaeLayout layout_;
};

}  // namespace kitewake::models
