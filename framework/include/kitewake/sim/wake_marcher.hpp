#pragma once
// The wake built up by time marching from a vortex-free start (paper B
// Sect. 4.3: DUST's build-up in Fig. 6), for wings on prescribed trajectories:
// every step dt each wing sheds one element (the wake model's shedding law,
// length ds = |u_a| dt), which then moves rigidly with the convection
// velocity fixed at its shedding (Eq. 21, 31-33; `far` takes the wing's
// induced velocity from the wake as it stands). The induced velocity is the
// discrete sum of Eq. 51 over the elements shed so far. After many periods it
// approaches the periodic wake of PeriodicWake on the same orbit.

#include <memory>
#include <vector>

#include "kitewake/core/export.hpp"
#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/sim/periodic_wake.hpp"

namespace kitewake {

class KITEWAKE_API WakeMarcher {
 public:
  WakeMarcher(std::vector<PeriodicWing> wings, std::shared_ptr<const ElementWakeModel> wake,
              std::shared_ptr<const ConvectionLaw> convection, Vec3<double> wind, double near_wake_cutoff, double dt);

  // Sheds the elements of [t, t + dt] and advances the wake to t + dt.
  void step();
  double time() const { return t_; }
  // Induced velocity of the current wake at a point, seen by wing `observer`
  // (its own wake younger than the near-wake cutoff is ignored), or -1.
  Vec3<double> induced_velocity(const Vec3<double>& point, int observer) const;
  std::size_t elements() const { return elements_.size(); }

 private:
  struct Element {
    WakeElement<double> e;
    Vec3<double> velocity;  // convection, fixed at shedding
    double ds;              // |u_a| dt
    double born;            // shedding time
    int wing;
  };
  std::vector<PeriodicWing> wings_;
  std::shared_ptr<const ElementWakeModel> wake_;
  std::shared_ptr<const ConvectionLaw> convection_;
  Vec3<double> wind_;
  double cutoff_, dt_, t_ = 0;
  std::vector<Element> elements_;
};

}  // namespace kitewake
