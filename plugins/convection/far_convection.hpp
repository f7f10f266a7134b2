#pragma once
// `far` convection (paper B Eq. 32): the free stream plus the far-wake induced
// velocity at the wing at the moment of shedding. Paper B Sect. 4.2 finds it
// the closest of the three to the DUST free-vortex wake.
//
// `induced: along_wind` keeps only the induced velocity's component along the
// free stream, u_conv = (|u_inf| + u_i^f . e_w) e_w with e_w = u_inf / |u_inf|:
// what paper B's own code does (its rings move along x only, with
// dp = u_inf + w_x; reference facts Sect. 7), where the paper's Eq. 32 and the
// default here use all three components.

#include <string>

#include "kitewake/core/error.hpp"
#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake::plugins {

class FarConvection final : public ConvectionLawT<FarConvection> {
 public:
  explicit FarConvection(const Parameters& p) : along_wind_(p.get_string("induced") == "along_wind") {}
  static ParameterSpec parameters() {
    ParameterSpec s("u_conv = u_inf + u_i^f(q_i) at shedding (paper B Eq. 32).");
    s.enumeration("induced", {"full", "along_wind"}, "full",
                  "Which part of the far-wake induced velocity at the wing convects the wake: all of it (Eq. 32), "
                  "or its component along the free stream only, so the wake moves along the wind (paper B's own "
                  "code: u_inf + w_x).");
    return s;
  }
  template <class S>
  Vec3<S> velocity(const ConvectionInput<S>& in) const {
    if (!along_wind_) return in.wind + in.induced;
    const S speed = norm(in.wind);
    if (!(value_of(speed) > 0))
      throw RunError("far convection: the free-stream wind is zero, so `induced: along_wind` has no direction; "
                     "use induced: full");
    const Vec3<S> e = in.wind / speed;
    return e * (speed + dot(in.induced, e));
  }

 private:
  bool along_wind_;
};

}  // namespace kitewake::plugins
