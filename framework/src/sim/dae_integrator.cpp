#include "kitewake/sim/dae_integrator.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "kitewake/core/error.hpp"
#include "kitewake/sim/radau_iia_tableau.hpp"

namespace kitewake {

namespace {
const RadauIIATableau kTableau = radau_iia_tableau();
const auto& kC = kTableau.c;
const auto& kA = kTableau.a;

bool finite(const Eigen::VectorXd& v) { return v.allFinite(); }
}  // namespace

double DaeIntegrator::weight(double y) const { return opt_.atol + opt_.rtol * std::abs(y); }

// Converged: the update (in units of the error tolerance) is below
// newton_tol, or it stopped shrinking while already well inside the
// tolerance (round-off: with rtol near 1e-10 and forces of 1e5 N the update
// cannot fall further).
bool DaeIntegrator::newton_converged(double scale, double previous) const {
  return scale < opt_.newton_tol || (scale < 0.1 && scale > 0.5 * previous);
}

DaeIntegrator::DaeIntegrator(const KiteDynamics& model, DaeInputs inputs, DaeIntegratorOptions options)
    : model_(model), in_(std::move(inputs)), opt_(options) {
  const auto& l = model.layout();
  nx_ = l.states.size(), nz_ = l.algebraics.size(), nu_ = l.controls.size();
  if (in_.theta.size() != l.parameters.size())
    throw InputError(fmt::format("the model has {} parameters, {} given", l.parameters.size(), in_.theta.size()));
}

std::vector<double> DaeIntegrator::residual(double t, std::span<const double> xdot, std::span<const double> x,
                                            std::span<const double> z) const {
  std::vector<double> u(nu_);
  in_.controls(t, u);
  const std::vector<Vec3<double>> w = in_.induced(t);
  DaeArguments<double> a;
  a.time = t, a.xdot = xdot, a.x = x, a.u = u, a.z = z, a.theta = in_.theta, a.induced = w;
  std::vector<double> r(nx_ + nz_);
  model_.residual(a, r);
  return r;
}

void DaeIntegrator::jacobians(double t, std::span<const double> xdot, std::span<const double> x,
                              std::span<const double> z, std::vector<double>& Fxdot, std::vector<double>& Fx,
                              std::vector<double>& Fz) const {
  const std::size_t m = nx_ + nz_, n = 2 * nx_ + nz_;
  Fxdot.assign(m * nx_, 0.0), Fx.assign(m * nx_, 0.0), Fz.assign(m * nz_, 0.0);
  std::vector<double> ud(nu_);
  in_.controls(t, ud);
  const auto wd = in_.induced(t);
  std::vector<Dual1> u(ud.begin(), ud.end()), th(in_.theta.begin(), in_.theta.end());
  std::vector<Vec3<Dual1>> w;
  for (const auto& v : wd) w.push_back(vec3_cast<Dual1>(v));
  std::vector<Dual1> xd(nx_), xx(nx_), zz(nz_), r(m);
  for (std::size_t c0 = 0; c0 < n; c0 += kDualDirections) {
    auto seed = [&](std::size_t k, double v) {
      Dual1 d(v);
      if (k >= c0 && k < c0 + kDualDirections) d.d[k - c0] = 1.0;
      return d;
    };
    for (std::size_t i = 0; i < nx_; ++i) xd[i] = seed(i, xdot[i]), xx[i] = seed(nx_ + i, x[i]);
    for (std::size_t i = 0; i < nz_; ++i) zz[i] = seed(2 * nx_ + i, z[i]);
    DaeArguments<Dual1> a;
    a.time = t, a.xdot = xd, a.x = xx, a.u = u, a.z = zz, a.theta = th, a.induced = w;
    model_.residual(a, r);
    for (std::size_t row = 0; row < m; ++row)
      for (std::size_t k = c0; k < std::min(n, c0 + kDualDirections); ++k) {
        const double v = r[row].d[k - c0];
        if (k < nx_) Fxdot[row * nx_ + k] = v;
        else if (k < 2 * nx_) Fx[row * nx_ + (k - nx_)] = v;
        else Fz[row * nz_ + (k - 2 * nx_)] = v;
      }
  }
}

bool DaeIntegrator::solve_consistent(double t, std::span<const double> x, std::span<double> xdot, std::span<double> z,
                                     int max_iterations) const {
  const std::size_t m = nx_ + nz_;
  std::vector<double> Fxdot, Fx, Fz;
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it < max_iterations; ++it) {
    const auto r = residual(t, xdot, x, z);
    Eigen::VectorXd R = Eigen::Map<const Eigen::VectorXd>(r.data(), m);
    if (!finite(R))
      throw RunError(fmt::format("t = {} s: the model's residual is not finite at this state (e.g. zero airspeed: "
                                 "no lift direction; or a wing at its tether anchor)", t));
    jacobians(t, xdot, x, z, Fxdot, Fx, Fz);
    Eigen::MatrixXd J(m, m);
    for (std::size_t i = 0; i < m; ++i) {
      for (std::size_t k = 0; k < nx_; ++k) J(i, k) = Fxdot[i * nx_ + k];
      for (std::size_t k = 0; k < nz_; ++k) J(i, nx_ + k) = Fz[i * nz_ + k];
    }
    Eigen::PartialPivLU<Eigen::MatrixXd> lu(J);
    const Eigen::VectorXd d = lu.solve(-R);
    if (!finite(d)) throw RunError(fmt::format("t = {} s: consistent initialization failed (singular DAE Jacobian)", t));
    for (std::size_t k = 0; k < nx_; ++k) xdot[k] += d[k];
    for (std::size_t k = 0; k < nz_; ++k) z[k] += d[nx_ + k];
    double scale = 0;
    for (std::size_t k = 0; k < nx_; ++k) scale = std::max(scale, std::abs(d[k]) / weight(xdot[k]));
    for (std::size_t k = 0; k < nz_; ++k) scale = std::max(scale, std::abs(d[nx_ + k]) / weight(z[k]));
    if (newton_converged(scale, previous)) return true;
    previous = scale;
  }
  return false;
}

void DaeIntegrator::initialize(double t, std::span<const double> x, std::span<double> xdot, std::span<double> z) const {
  if (!solve_consistent(t, x, xdot, z, 30))
    throw RunError(fmt::format("t = {} s: consistent initialization (solving F = 0 for xdot and z) did not converge", t));
}

bool DaeIntegrator::fixed_step(double t, double h, const std::vector<double>& x, const std::vector<double>& z,
                               std::vector<double>& x_out, std::vector<double>& z_out) const {
  const std::size_t m = nx_ + nz_, N = 3 * m;
  std::vector<double> xdot0(nx_, 0.0), z0 = z;
  // Start Newton from the consistent derivatives at t (a few iterations
  // suffice: they are only the starting guess and the Jacobian's point).
  try {
    solve_consistent(t, x, xdot0, z0, 3);
  } catch (const RunError&) {
    return false;
  }
  std::vector<double> Fxdot, Fx, Fz;
  jacobians(t, xdot0, x, z0, Fxdot, Fx, Fz);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(N, N);
  for (int i = 0; i < 3; ++i)
    for (std::size_t row = 0; row < m; ++row) {
      for (int j = 0; j < 3; ++j)
        for (std::size_t k = 0; k < nx_; ++k)
          J(i * m + row, j * m + k) = (i == j ? Fxdot[row * nx_ + k] : 0.0) + h * kA[i][j] * Fx[row * nx_ + k];
      for (std::size_t k = 0; k < nz_; ++k) J(i * m + row, i * m + nx_ + k) = Fz[row * nz_ + k];
    }
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(J);
  // Unknowns: per stage, K (nx) then Z (nz).
  Eigen::VectorXd Y(N);
  for (int i = 0; i < 3; ++i) {
    for (std::size_t k = 0; k < nx_; ++k) Y[i * m + k] = xdot0[k];
    for (std::size_t k = 0; k < nz_; ++k) Y[i * m + nx_ + k] = z0[k];
  }
  std::vector<double> Xi(nx_);
  double previous = std::numeric_limits<double>::infinity();
  for (int it = 0; it < opt_.max_newton; ++it) {
    Eigen::VectorXd G(N);
    for (int i = 0; i < 3; ++i) {
      for (std::size_t k = 0; k < nx_; ++k) {
        double s = x[k];
        for (int j = 0; j < 3; ++j) s += h * kA[i][j] * Y[j * m + k];
        Xi[k] = s;
      }
      const std::vector<double> K(Y.data() + i * m, Y.data() + i * m + nx_), Z(Y.data() + i * m + nx_, Y.data() + (i + 1) * m);
      const auto r = residual(t + kC[i] * h, K, Xi, Z);
      for (std::size_t k = 0; k < m; ++k) G[i * m + k] = r[k];
    }
    if (!finite(G)) return false;
    const Eigen::VectorXd d = lu.solve(-G);
    if (!finite(d)) return false;
    Y += d;
    double scale = 0;
    for (std::size_t k = 0; k < N; ++k) scale = std::max(scale, std::abs(d[k]) / weight(Y[k]));
    // A simplified Newton iteration that grows its update diverges: give up
    // at once so that the step is retried smaller.
    if (it > 1 && scale > previous) return false;
    if (newton_converged(scale, previous)) {
      x_out.assign(nx_, 0.0);
      for (std::size_t k = 0; k < nx_; ++k) {
        double s = x[k];
        for (int j = 0; j < 3; ++j) s += h * kA[2][j] * Y[j * m + k];
        x_out[k] = s;
      }
      z_out.assign(Y.data() + 2 * m + nx_, Y.data() + 3 * m);
      return true;
    }
    previous = scale;
  }
  return false;
}

double DaeIntegrator::advance(double& t, std::vector<double>& x, std::vector<double>& z, double& h_try) const {
  double h = std::min(h_try, opt_.max_step);
  std::vector<double> x1, z1, xa, za, x2, z2;
  while (true) {
    if (h < opt_.min_step)
      throw RunError(fmt::format("t = {:.6g} s: the integrator's step fell below {:.3g} s (Newton failed or the "
                                 "error could not be controlled)", t, opt_.min_step));
    const bool ok = fixed_step(t, h, x, z, x1, z1) && fixed_step(t, h / 2, x, z, xa, za) &&
                    fixed_step(t + h / 2, h / 2, xa, za, x2, z2);
    if (!ok) {
      h /= 4;
      continue;
    }
    double err = 0;
    for (std::size_t k = 0; k < nx_; ++k)
      err = std::max(err, std::abs(x2[k] - x1[k]) / 31.0 / (opt_.atol + opt_.rtol * std::abs(x2[k])));
    if (err <= 1.0) {
      t += h;
      x = x2, z = z2;
      h_try = h * std::min(4.0, std::max(0.2, 0.9 * std::pow(std::max(err, 1e-12), -1.0 / 6)));
      return h;
    }
    h *= std::max(0.2, 0.9 * std::pow(err, -1.0 / 6));
  }
}

}  // namespace kitewake
