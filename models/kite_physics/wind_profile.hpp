#pragma once
// Wind profiles along +x (paper B Sect. 2.2): uniform, logarithmic and power
// law, as functions of the altitude z, templated on the scalar type.

#include <cmath>
#include <string>

#include "kitewake/core/error.hpp"
#include "kitewake/core/vec3.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake::models {

struct WindProfile {
  enum class Kind { uniform, log, power } kind = Kind::uniform;
  double speed = 12;              // m/s at the reference height (uniform: everywhere)
  double reference_height = 100;  // m
  double roughness = 0.1;         // m, log profile
  double exponent = 0.15;         // power law

  explicit WindProfile(const Parameters& p)
      : kind(p.get_string("wind_profile") == "log"     ? Kind::log
             : p.get_string("wind_profile") == "power" ? Kind::power
                                                       : Kind::uniform),
        speed(p.get_real("wind_speed")),
        reference_height(p.get_real("wind_reference_height")),
        roughness(p.get_real("wind_roughness")),
        exponent(p.get_real("wind_exponent")) {
    if (kind == Kind::log && !(reference_height > roughness))
      throw InputError("wind_reference_height must exceed wind_roughness for the log profile");
  }

  static void declare(ParameterSpec& s, double default_speed) {
    s.enumeration("wind_profile", {"uniform", "log", "power"}, "uniform",
                  "Wind profile along +x: uniform, logarithmic u_ref ln(z/z0)/ln(z_ref/z0), or power law "
                  "u_ref (z/z_ref)^alpha.");
    s.real("wind_speed", default_speed, "m/s", "Wind speed (at the reference height for log and power profiles).").at_least(0);
    s.real("wind_reference_height", 100, "m", "Reference height z_ref of the log and power profiles.").above(0);
    s.real("wind_roughness", 0.1, "m", "Roughness length z0 of the log profile.").above(0);
    s.real("wind_exponent", 0.15, "1", "Exponent alpha of the power-law profile.").at_least(0);
  }

  template <class S>
  Vec3<S> at(const Vec3<S>& q) const {
    return at(q, S(speed));
  }
  // With the reference speed as an input (a model parameter the optimizer
  // can differentiate by).
  template <class S>
  Vec3<S> at(const Vec3<S>& q, const S& u_ref) const {
    using std::log;
    using std::pow;
    switch (kind) {
      case Kind::uniform: return {u_ref, S(0.0), S(0.0)};
      case Kind::log: {
        // Below the roughness length the log law has no meaning: hold it at zero.
        const S z = value_of(q.z) > roughness ? q.z : S(roughness);
        return {u_ref * log(z / roughness) / std::log(reference_height / roughness), S(0.0), S(0.0)};
      }
      case Kind::power: {
        const S z = value_of(q.z) > 1e-3 ? q.z : S(1e-3);
        return {u_ref * pow(z / reference_height, exponent), S(0.0), S(0.0)};
      }
    }
    return {};
  }
};

// The profile at a given reference speed, for functions that take a wind
// (e.g. lumped_tether_drag).
template <class S>
struct WindAtSpeed {
  const WindProfile& profile;
  S speed;
  Vec3<S> at(const Vec3<S>& q) const { return profile.at(q, speed); }
};

}  // namespace kitewake::models
