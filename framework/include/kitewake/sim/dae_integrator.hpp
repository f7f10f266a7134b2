#pragma once
// Time integration of a kite-dynamics DAE F(xdot, x, u, z, theta, w) = 0
// (index 1 after the index reduction of paper B Eq. 7) by the 3-stage Radau
// IIA collocation method (order 5, stiffly accurate, L-stable), with Newton
// iterations on the stage derivatives and algebraic variables. The Newton
// matrix is assembled from exact Jacobians (Dual1 passes through the
// plugin's residual) and solved densely. Step sizes are controlled by step
// doubling: one step of h against two of h/2, error (y_2 - y_1) / (2^5 - 1)
// in the weighted norm of atol + rtol |y|.

#include <functional>
#include <span>
#include <vector>

#include "kitewake/core/export.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"

namespace kitewake {

struct DaeIntegratorOptions {
  double rtol = 1e-6, atol = 1e-6;
  double initial_step = 1e-2, min_step = 1e-8, max_step = 0.1;
  int max_newton = 12;
  // Newton stops when its update is below newton_tol in the weighted norm of
  // atol + rtol |y| (a small fraction of the error the step may make).
  double newton_tol = 1e-3;
};

// Inputs that are functions of time: controls, and the induced velocity at
// each wing (held by the caller, e.g. from a marched wake).
struct DaeInputs {
  std::function<void(double t, std::span<double> u)> controls;
  std::function<std::vector<Vec3<double>>(double t)> induced;
  std::vector<double> theta;
};

class KITEWAKE_API DaeIntegrator {
 public:
  DaeIntegrator(const KiteDynamics& model, DaeInputs inputs, DaeIntegratorOptions options = {});

  // Consistent xdot and z for a state x at time t (solving F = 0 for them);
  // throws RunError if Newton fails (an inconsistent or singular state).
  void initialize(double t, std::span<const double> x, std::span<double> xdot, std::span<double> z) const;

  // Advances (t, x, z) by at most `h_try`, adapting the step; returns the step
  // taken and updates h_try to the next proposal. Throws RunError naming the
  // time and the cause when the step size falls below min_step.
  double advance(double& t, std::vector<double>& x, std::vector<double>& z, double& h_try) const;

  // One Radau IIA step of exactly h from (t, x, z), without error control
  // (convergence studies); false if its Newton iteration fails.
  bool fixed_step(double t, double h, const std::vector<double>& x, const std::vector<double>& z,
                  std::vector<double>& x_out, std::vector<double>& z_out) const;

  // The residual of F for inspection (e.g. constraint rows).
  std::vector<double> residual(double t, std::span<const double> xdot, std::span<const double> x,
                               std::span<const double> z) const;

 private:
  // Newton on F(xdot, x, z) = 0 for xdot and z at fixed x; true if it
  // converged within max_iterations (throws RunError on a non-finite residual).
  bool solve_consistent(double t, std::span<const double> x, std::span<double> xdot, std::span<double> z,
                        int max_iterations) const;
  double weight(double y) const;
  bool newton_converged(double scale, double previous) const;
  void jacobians(double t, std::span<const double> xdot, std::span<const double> x, std::span<const double> z,
                 std::vector<double>& Fxdot, std::vector<double>& Fx, std::vector<double>& Fz) const;

  const KiteDynamics& model_;
  DaeInputs in_;
  DaeIntegratorOptions opt_;
  std::size_t nx_, nz_, nu_;
};

}  // namespace kitewake
