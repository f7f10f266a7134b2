#pragma once
// The wake built up by time marching from a vortex-free start (paper B
// Sect. 4.3: DUST's build-up in Fig. 6). Every step dt each wing sheds one
// element (the wake model's shedding law, length ds = |u_a| dt) from its
// state at the step's midpoint; the element then moves rigidly with the
// convection velocity fixed at its shedding (Eq. 21, 31-33; `far` takes the
// wing's induced velocity from the wake as it stands). The induced velocity
// is the discrete sum of Eq. 51 over the elements shed so far: the midpoint
// rule in the wake age, so after many periods on a periodic orbit it
// approaches the periodic wake of PeriodicWake with an error O(dt^2).
//
// MarchedWake holds the elements and is fed the wings' states by its user:
// WakeMarcher for wings on prescribed trajectories (simulate, mode
// wake_buildup), the DAE-coupled time marching for wings that fly.

#include <memory>
#include <span>
#include <vector>

#include "kitewake/core/export.hpp"
#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/sim/periodic_wake.hpp"

namespace kitewake {

struct MarchedElement {
  WakeElement<double> e;  // where it is now, with its age (e.age, s) at the marcher's time
  Vec3<double> velocity;  // convection, fixed at shedding
  double ds;              // |u_a| dt
  double dt;              // the step it stands for: ages [age - dt/2, age + dt/2]
  double born;            // shedding time (the step's midpoint)
  int wing;
};

class KITEWAKE_API MarchedWake {
 public:
  MarchedWake(std::shared_ptr<const ElementWakeModel> wake, std::shared_ptr<const ConvectionLaw> convection,
              double near_wake_cutoff);

  // Sheds the elements of [t, t + dt], one per wing, from the wings' states
  // at the midpoint t + dt/2 (`wings` in wing order), and advances the wake
  // to t + dt. The convection velocity of `far` uses the induced velocity of
  // the wake as it stands at the wing.
  void step(double dt, std::span<const WingState<double>> wings, std::span<const WingInfo> info);
  double time() const { return t_; }
  // Induced velocity of the current wake at a point, seen by wing `observer`
  // (its own wake younger than the near-wake cutoff is ignored), or -1.
  Vec3<double> induced_velocity(const Vec3<double>& point, int observer) const;
  const std::vector<MarchedElement>& elements() const { return elements_; }

 private:
  std::shared_ptr<const ElementWakeModel> wake_;
  std::shared_ptr<const ConvectionLaw> convection_;
  double cutoff_, t_ = 0;
  std::vector<MarchedElement> elements_;
};

// Wings on prescribed periodic trajectories, shedding every fixed step dt.
class KITEWAKE_API WakeMarcher {
 public:
  WakeMarcher(std::vector<PeriodicWing> wings, std::shared_ptr<const ElementWakeModel> wake,
              std::shared_ptr<const ConvectionLaw> convection, Vec3<double> wind, double near_wake_cutoff, double dt);

  void step();
  double time() const { return wake_.time(); }
  Vec3<double> induced_velocity(const Vec3<double>& point, int observer) const {
    return wake_.induced_velocity(point, observer);
  }
  std::size_t elements() const { return wake_.elements().size(); }
  const MarchedWake& wake() const { return wake_; }

 private:
  std::vector<PeriodicWing> wings_;
  std::vector<WingInfo> info_;
  MarchedWake wake_;
  Vec3<double> wind_;
  double dt_;
};

}  // namespace kitewake
