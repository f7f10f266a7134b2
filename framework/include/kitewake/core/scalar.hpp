#pragma once
// The closed set of scalar types every physics kernel is instantiated for
// (Drake's pattern). Plugins implement their kernels once as templates; the
// CRTP helpers in the interface headers instantiate them for each type here.
//
//   double : values
//   Dual1  : values and exact first derivatives along up to 16 directions
//   Dual2  : Dual1 nested in itself: exact second derivatives (Hessian blocks)
//   Adjoint1 : reverse mode over Dual1 values (forward-over-reverse): Hessian
//              columns of a weighted sum of outputs, 16 per sweep
//
// 16 directions cover one wake element's whole gradient (field point 3 +
// element state 11) in one pass; larger blocks are taken in chunks.

#include "kitewake/core/adjoint.hpp"
#include "kitewake/core/dual.hpp"

namespace kitewake {

inline constexpr int kDualDirections = 16;
using Dual1 = Dual<double, kDualDirections>;
using Dual2 = Dual<Dual1, kDualDirections>;
using Adjoint1 = Adjoint<Dual1>;

// X-macro over the closed scalar set, used to declare one virtual per type.
#define KITEWAKE_FOR_EACH_SCALAR(X) X(double) X(::kitewake::Dual1) X(::kitewake::Dual2) X(::kitewake::Adjoint1)

template <class S>
inline constexpr bool is_kitewake_scalar_v =
    std::is_same_v<S, double> || std::is_same_v<S, Dual1> || std::is_same_v<S, Dual2> || std::is_same_v<S, Adjoint1>;

}  // namespace kitewake
