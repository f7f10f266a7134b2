#pragma once
// A plain 3-vector over any scalar of the closed set. The plugin interfaces
// pass these instead of Eigen types: plain aggregates have no alignment
// requirements, so nothing about them can differ between the framework and a
// plugin (Ceres' lesson: small numeric interfaces in plain types).

#include <cmath>

#include "kitewake/core/dual.hpp"

namespace kitewake {

template <class S>
struct Vec3 {
  S x{}, y{}, z{};

  S& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
  const S& operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }

  Vec3& operator+=(const Vec3& o) { x += o.x; y += o.y; z += o.z; return *this; }
  Vec3& operator-=(const Vec3& o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
  template <class F>
  Vec3& operator*=(const F& s) { x *= s; y *= s; z *= s; return *this; }

  friend Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
  friend Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
  friend Vec3 operator-(const Vec3& a) { return {-a.x, -a.y, -a.z}; }
  friend Vec3 operator*(const Vec3& a, const S& s) { return {a.x * s, a.y * s, a.z * s}; }
  friend Vec3 operator*(const S& s, const Vec3& a) { return {a.x * s, a.y * s, a.z * s}; }
  friend Vec3 operator/(const Vec3& a, const S& s) { return {a.x / s, a.y / s, a.z / s}; }
};

// Scaling by a plain double when S is a dual (avoids lifting the constant).
template <class S>
Vec3<S> operator*(const Vec3<S>& a, double s)
  requires(!std::is_same_v<S, double>)
{
  return {a.x * s, a.y * s, a.z * s};
}
template <class S>
Vec3<S> operator*(double s, const Vec3<S>& a)
  requires(!std::is_same_v<S, double>)
{
  return {a.x * s, a.y * s, a.z * s};
}

template <class S>
S dot(const Vec3<S>& a, const Vec3<S>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class S>
Vec3<S> cross(const Vec3<S>& a, const Vec3<S>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class S>
S squared_norm(const Vec3<S>& a) {
  return dot(a, a);
}
template <class S>
S norm(const Vec3<S>& a) {
  using std::sqrt;
  return sqrt(dot(a, a));
}

// Converts element by element (e.g. a double vector into a constant dual).
template <class To, class From>
Vec3<To> vec3_cast(const Vec3<From>& a) {
  return {To(a.x), To(a.y), To(a.z)};
}
template <class S>
Vec3<double> value_of(const Vec3<S>& a) {
  return {value_of(a.x), value_of(a.y), value_of(a.z)};
}

}  // namespace kitewake
