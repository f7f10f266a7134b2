#pragma once
// Forward-mode automatic differentiation: a dual number with a fixed number of
// directions. Dual<double, N> carries a value and N first derivatives;
// Dual<Dual<double, N>, N> (nested) carries second derivatives too. Kernels are
// written once as templates over the scalar type and instantiated for the
// closed set in scalar.hpp, so the optimizer gets exact derivatives.
//
// Why our own type and not Eigen's AutoDiffScalar: a plain aggregate with a
// std::array of derivatives has no expression templates, no dynamic size
// checks, nests without special cases and compiles quickly; its layout is
// fixed, which the plugin ABI handshake checks (sizeof of each scalar type).

#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>

namespace kitewake {

template <class T, int N>
struct Dual {
  static_assert(N > 0, "a dual number needs at least one direction");
  using value_type = T;
  static constexpr int directions = N;

  T v;                 // value
  std::array<T, N> d;  // derivatives along the N seeded directions

  constexpr Dual() : v(), d() {}
  constexpr Dual(double x) : v(x), d() {}  // NOLINT: implicit, constants mix with duals
  constexpr Dual(const T& x, const std::array<T, N>& dx) : v(x), d(dx) {}
  template <class U = T, std::enable_if_t<!std::is_same_v<U, double>, int> = 0>
  constexpr Dual(const T& x) : v(x), d() {}  // NOLINT: lifts an inner dual as a constant

  // Results of arithmetic are built without first zeroing the derivatives.
  struct Uninitialized {};
  explicit Dual(Uninitialized) {}

  Dual& operator+=(const Dual& o) {
    v += o.v;
    for (int i = 0; i < N; ++i) d[i] += o.d[i];
    return *this;
  }
  Dual& operator-=(const Dual& o) {
    v -= o.v;
    for (int i = 0; i < N; ++i) d[i] -= o.d[i];
    return *this;
  }
  Dual& operator*=(const Dual& o) {
    for (int i = 0; i < N; ++i) d[i] = d[i] * o.v + v * o.d[i];
    v *= o.v;
    return *this;
  }
  Dual& operator/=(const Dual& o) {
    const T inv = 1.0 / o.v;
    v *= inv;
    for (int i = 0; i < N; ++i) d[i] = (d[i] - v * o.d[i]) * inv;
    return *this;
  }
  Dual& operator*=(double s) {
    v *= s;
    for (auto& x : d) x *= s;
    return *this;
  }
  Dual& operator/=(double s) { return *this *= (1.0 / s); }

  friend Dual operator+(Dual a, const Dual& b) { return a += b; }
  friend Dual operator-(Dual a, const Dual& b) { return a -= b; }
  friend Dual operator+(Dual a, double b) { a.v += b; return a; }
  friend Dual operator+(double b, Dual a) { a.v += b; return a; }
  friend Dual operator-(Dual a, double b) { a.v -= b; return a; }
  friend Dual operator-(double b, const Dual& a) { return -a + b; }
  friend Dual operator-(Dual a) {
    a.v = -a.v;
    for (auto& x : a.d) x = -x;
    return a;
  }
  friend Dual operator*(const Dual& a, const Dual& b) {
    Dual r{Uninitialized{}};
    r.v = a.v * b.v;
    for (int i = 0; i < N; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
    return r;
  }
  friend Dual operator*(Dual a, double s) { return a *= s; }
  friend Dual operator*(double s, Dual a) { return a *= s; }
  friend Dual operator/(const Dual& a, const Dual& b) {
    Dual r{Uninitialized{}};
    const T inv = 1.0 / b.v;
    r.v = a.v * inv;
    for (int i = 0; i < N; ++i) r.d[i] = (a.d[i] - r.v * b.d[i]) * inv;
    return r;
  }
  friend Dual operator/(Dual a, double s) { return a *= (1.0 / s); }
  friend Dual operator/(double s, const Dual& b) {
    Dual r{Uninitialized{}};
    const T inv = 1.0 / b.v;
    r.v = s * inv;
    const T f = -r.v * inv;
    for (int i = 0; i < N; ++i) r.d[i] = f * b.d[i];
    return r;
  }

  // Comparisons look at the value only: branches in kernels pick a formula,
  // the derivative is that of the formula picked.
  friend bool operator<(const Dual& a, const Dual& b) { return a.v < b.v; }
  friend bool operator>(const Dual& a, const Dual& b) { return a.v > b.v; }
  friend bool operator<=(const Dual& a, const Dual& b) { return a.v <= b.v; }
  friend bool operator>=(const Dual& a, const Dual& b) { return a.v >= b.v; }
  friend bool operator==(const Dual& a, const Dual& b) { return a.v == b.v; }
  friend bool operator<(const Dual& a, double b) { return a.v < b; }
  friend bool operator>(const Dual& a, double b) { return a.v > b; }
  friend bool operator<=(const Dual& a, double b) { return a.v <= b; }
  friend bool operator>=(const Dual& a, double b) { return a.v >= b; }
  friend bool operator<(double a, const Dual& b) { return a < b.v; }
  friend bool operator>(double a, const Dual& b) { return a > b.v; }
};

template <class T>
struct is_dual : std::false_type {};
template <class T, int N>
struct is_dual<Dual<T, N>> : std::true_type {};
template <class T>
inline constexpr bool is_dual_v = is_dual<T>::value;

// The plain double inside any (nested) scalar.
inline double value_of(double x) { return x; }
template <class T, int N>
double value_of(const Dual<T, N>& x) {
  return value_of(x.v);
}

namespace detail {
// f(x) with f(x.v) = fv and f'(x.v) = dfv: the chain rule for one argument.
template <class T, int N>
Dual<T, N> chain(const Dual<T, N>& x, const T& fv, const T& dfv) {
  Dual<T, N> r{typename Dual<T, N>::Uninitialized{}};
  r.v = fv;
  for (int i = 0; i < N; ++i) r.d[i] = dfv * x.d[i];
  return r;
}
}  // namespace detail

// Elementary functions. Each uses only the operations above on T, so nesting
// gives exact higher derivatives.
template <class T, int N>
Dual<T, N> sqrt(const Dual<T, N>& x) {
  using std::sqrt;
  const T s = sqrt(x.v);
  return detail::chain(x, s, T(0.5) / s);
}
template <class T, int N>
Dual<T, N> exp(const Dual<T, N>& x) {
  using std::exp;
  const T e = exp(x.v);
  return detail::chain(x, e, e);
}
template <class T, int N>
Dual<T, N> log(const Dual<T, N>& x) {
  using std::log;
  return detail::chain(x, log(x.v), T(1.0) / x.v);
}
template <class T, int N>
Dual<T, N> sin(const Dual<T, N>& x) {
  using std::cos;
  using std::sin;
  return detail::chain(x, sin(x.v), cos(x.v));
}
template <class T, int N>
Dual<T, N> cos(const Dual<T, N>& x) {
  using std::cos;
  using std::sin;
  return detail::chain(x, cos(x.v), -sin(x.v));
}
template <class T, int N>
Dual<T, N> tan(const Dual<T, N>& x) {
  using std::tan;
  const T t = tan(x.v);
  return detail::chain(x, t, T(1.0) + t * t);
}
template <class T, int N>
Dual<T, N> tanh(const Dual<T, N>& x) {
  using std::tanh;
  const T t = tanh(x.v);
  return detail::chain(x, t, T(1.0) - t * t);
}
template <class T, int N>
Dual<T, N> atan(const Dual<T, N>& x) {
  using std::atan;
  return detail::chain(x, atan(x.v), T(1.0) / (T(1.0) + x.v * x.v));
}
template <class T, int N>
Dual<T, N> asin(const Dual<T, N>& x) {
  using std::asin;
  using std::sqrt;
  return detail::chain(x, asin(x.v), T(1.0) / sqrt(T(1.0) - x.v * x.v));
}
template <class T, int N>
Dual<T, N> acos(const Dual<T, N>& x) {
  using std::acos;
  using std::sqrt;
  return detail::chain(x, acos(x.v), T(-1.0) / sqrt(T(1.0) - x.v * x.v));
}
template <class T, int N>
Dual<T, N> abs(const Dual<T, N>& x) {
  return x.v < 0.0 ? -x : x;
}
template <class T, int N>
Dual<T, N> pow(const Dual<T, N>& x, double p) {
  using std::pow;
  return detail::chain(x, pow(x.v, p), p * pow(x.v, p - 1.0));
}
template <class T, int N>
Dual<T, N> pow(const Dual<T, N>& x, const Dual<T, N>& p) {
  return exp(p * log(x));
}
template <class T, int N>
Dual<T, N> atan2(const Dual<T, N>& y, const Dual<T, N>& x) {
  using std::atan2;
  const T r2 = x.v * x.v + y.v * y.v;
  Dual<T, N> r{typename Dual<T, N>::Uninitialized{}};
  r.v = atan2(y.v, x.v);
  for (int i = 0; i < N; ++i) r.d[i] = (x.v * y.d[i] - y.v * x.d[i]) / r2;
  return r;
}
template <class T, int N>
bool isfinite(const Dual<T, N>& x) {
  using std::isfinite;
  if (!isfinite(x.v)) return false;
  for (const auto& di : x.d)
    if (!isfinite(di)) return false;
  return true;
}

}  // namespace kitewake
