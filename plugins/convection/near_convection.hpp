#pragma once
// `near` convection (paper B Eq. 33, after Trevisi et al.): the free stream
// reduced by the near-wake self-induction of an elliptic wing,
//   u_conv = u_inf - C_L |u_a| / (pi AR e) e_x.
// The paper's e_x is the wind direction of its frame; `direction` chooses
// between the local free-stream direction (default, frame-independent) and
// the global x axis (the paper's formula verbatim).

#include <numbers>
#include <string>

#include "kitewake/core/error.hpp"
#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake::plugins {

class NearConvection final : public ConvectionLawT<NearConvection> {
 public:
  explicit NearConvection(const Parameters& p) : along_wind_(p.get_string("direction") == "wind") {}

  static ParameterSpec parameters() {
    ParameterSpec s("u_conv = u_inf - C_L |u_a| / (pi AR e) e_x (paper B Eq. 33).");
    s.enumeration("direction", {"wind", "x"}, "wind",
                  "Direction of the velocity deficit: the free-stream direction at the wing, or "
                  "the global x axis (identical when the wind blows along x, as in paper B).");
    return s;
  }

  template <class S>
  Vec3<S> velocity(const ConvectionInput<S>& in) const {
    if (!(in.aspect_ratio > 0) || !(in.span_efficiency > 0))
      throw RunError("near convection: the wing needs a positive aspect ratio and span efficiency");
    Vec3<S> ex{S(1.0), S(0.0), S(0.0)};
    if (along_wind_) {
      const S speed = norm(in.wind);
      if (!(value_of(speed) > 0))
        throw RunError("near convection: the free-stream wind is zero, so its direction is "
                       "undefined; set direction: x");
      ex = in.wind / speed;
    }
    const S deficit =
        in.lift_coefficient * in.airspeed / (std::numbers::pi * in.aspect_ratio * in.span_efficiency);
    return in.wind - ex * deficit;
  }

 private:
  bool along_wind_;
};

}  // namespace kitewake::plugins
