#pragma once
// What the wake needs from a wing, written once for every consumer (the OCP's
// shedding blocks, the marched wake, the periodic wake of prescribed orbits):
// the shedding law's input (paper B Eq. 22, 30) and the convection law's
// (Eq. 21) from the wing's state.

#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/interfaces/wake_model.hpp"

namespace kitewake::kernels {

template <class S>
SheddingInput<S> shedding_input(const WingState<S>& w, const WingInfo& info) {
  return SheddingInput<S>{w.position, w.apparent_wind, w.lift_direction, w.lift_coefficient,
                          info.span,  info.aspect_ratio, info.span_efficiency};
}

// `induced`: the induced velocity at the wing that the convection law may use
// (the far wake's lifted value in the OCP, the marched or periodic wake's).
template <class S>
ConvectionInput<S> convection_input(const WingState<S>& w, const Vec3<S>& induced, const WingInfo& info) {
  return ConvectionInput<S>{w.wind, induced, w.lift_coefficient, norm(w.apparent_wind), info.aspect_ratio,
                            info.span_efficiency};
}

}  // namespace kitewake::kernels
