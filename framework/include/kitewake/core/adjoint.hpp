#pragma once
// Reverse-mode automatic differentiation over a forward-mode value type
// (forward-over-reverse). Adjoint<T> records each operation on a tape with
// its partial derivatives, which are themselves T. A reverse sweep from a
// weighted sum of outputs, L = sum_o w_o f_o, gives dL/dx_i for every input;
// with T = Dual1 and the inputs' Dual1 parts seeded along directions s_k,
// the derivative parts of dL/dx_i are (H s_k)_i: up to 16 columns of the
// Hessian of L per sweep, at a few times the cost of one Dual1 evaluation
// (a Dual2 pass gives a 16 x 16 block of each output's Hessian for about 17
// times that cost). BlockNlp uses it for the Lagrangian Hessian.
//
// The tape is owned by the caller (one per thread) and reached through the
// values: a value that carries no tape is a constant. Operations whose
// partials are plain numbers (sums, differences, scaling) store doubles, and
// adding a constant records nothing (the result shares its operand's node).
// Comparisons look at values only, like Dual's.

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "kitewake/core/dual.hpp"
#include "kitewake/core/error.hpp"

namespace kitewake {

template <class T>
class AdjointTape {
 public:
  struct Node {
    int a = -1, b = -1;     // parents, -1: none
    int partials = -1;      // first of its partials (one per parent) in general nodes; -1: linear (ca, cb)
    double ca = 0, cb = 0;  // partials of a linear node
  };

  void clear() {
    nodes_.clear();
    partials_.clear();
  }
  std::size_t size() const { return nodes_.size(); }
  // Recording more nodes than this throws TapeBudgetExceeded (a budget for
  // callers that cannot afford the memory of a long evaluation).
  void set_limit(std::size_t nodes) { limit_ = nodes; }

  int variable() { return push(Node{}); }
  int linear(int a, double ca, int b, double cb) { return push(Node{a, b, -1, ca, cb}); }
  int general(int a, const T& da, int b, const T& db) {
    const int first = static_cast<int>(partials_.size());
    if (a >= 0) partials_.push_back(da);
    if (b >= 0) partials_.push_back(db);
    return push(Node{a, b, first, 0, 0});
  }

  // Propagates `adjoint` (one entry per node, the outputs' seeds set by the
  // caller, the rest zero; `live` marks the nonzero ones) from the last node
  // back to the first.
  void reverse(std::vector<T>& adjoint, std::vector<char>& live) const {
    for (std::size_t k = nodes_.size(); k-- > 0;) {
      if (!live[k]) continue;
      const Node& n = nodes_[k];
      const T& w = adjoint[k];
      if (n.partials < 0) {
        if (n.a >= 0) adjoint[n.a] += w * n.ca, live[n.a] = 1;
        if (n.b >= 0) adjoint[n.b] += w * n.cb, live[n.b] = 1;
      } else {
        int p = n.partials;
        if (n.a >= 0) adjoint[n.a] += w * partials_[p++], live[n.a] = 1;
        if (n.b >= 0) adjoint[n.b] += w * partials_[p], live[n.b] = 1;
      }
    }
  }

 private:
  int push(const Node& n) {
    if (nodes_.size() >= limit_)
      throw TapeBudgetExceeded("the reverse-mode tape exceeds its budget of " + std::to_string(limit_) + " operations");
    nodes_.push_back(n);
    return static_cast<int>(nodes_.size()) - 1;
  }
  std::vector<Node> nodes_;
  std::vector<T> partials_;
  std::size_t limit_ = static_cast<std::size_t>(-1);
};

template <class T>
struct Adjoint {
  T v{};
  AdjointTape<T>* tape = nullptr;  // null: a constant
  int id = -1;

  Adjoint() = default;
  Adjoint(double x) : v(x) {}  // NOLINT: implicit, constants mix with the recorded values
  Adjoint(const T& value, AdjointTape<T>* t, int node) : v(value), tape(t), id(node) {}

  bool recorded() const { return id >= 0; }

  Adjoint& operator+=(const Adjoint& o) { return *this = *this + o; }
  Adjoint& operator-=(const Adjoint& o) { return *this = *this - o; }
  Adjoint& operator*=(const Adjoint& o) { return *this = *this * o; }
  Adjoint& operator/=(const Adjoint& o) { return *this = *this / o; }

  friend Adjoint operator+(const Adjoint& a, const Adjoint& b) {
    if (!b.recorded()) return {a.v + b.v, a.tape, a.id};
    if (!a.recorded()) return {a.v + b.v, b.tape, b.id};
    return {a.v + b.v, a.tape, a.tape->linear(a.id, 1.0, b.id, 1.0)};
  }
  friend Adjoint operator-(const Adjoint& a, const Adjoint& b) {
    if (!b.recorded()) return {a.v - b.v, a.tape, a.id};
    if (!a.recorded()) return {a.v - b.v, b.tape, b.tape->linear(b.id, -1.0, -1, 0.0)};
    return {a.v - b.v, a.tape, a.tape->linear(a.id, 1.0, b.id, -1.0)};
  }
  friend Adjoint operator-(const Adjoint& a) {
    if (!a.recorded()) return {-a.v, nullptr, -1};
    return {-a.v, a.tape, a.tape->linear(a.id, -1.0, -1, 0.0)};
  }
  friend Adjoint operator*(const Adjoint& a, const Adjoint& b) {
    if (!a.recorded() && !b.recorded()) return {a.v * b.v, nullptr, -1};
    // A constant factor's value has no derivative parts: a linear node.
    if (!b.recorded()) return {a.v * b.v, a.tape, a.tape->linear(a.id, value_of(b.v), -1, 0.0)};
    if (!a.recorded()) return {a.v * b.v, b.tape, b.tape->linear(b.id, value_of(a.v), -1, 0.0)};
    return {a.v * b.v, a.tape, a.tape->general(a.id, b.v, b.id, a.v)};
  }
  friend Adjoint operator/(const Adjoint& a, const Adjoint& b) {
    if (!b.recorded()) {
      if (!a.recorded()) return {a.v / b.v, nullptr, -1};
      const double inv = 1.0 / value_of(b.v);
      return {a.v * inv, a.tape, a.tape->linear(a.id, inv, -1, 0.0)};
    }
    const T inv = 1.0 / b.v;
    const T r = a.v * inv;
    if (!a.recorded()) return {r, b.tape, b.tape->general(b.id, -r * inv, -1, T())};
    return {r, a.tape, a.tape->general(a.id, inv, b.id, -r * inv)};
  }
  friend Adjoint operator+(const Adjoint& a, double b) { return {a.v + b, a.tape, a.id}; }
  friend Adjoint operator+(double b, const Adjoint& a) { return {a.v + b, a.tape, a.id}; }
  friend Adjoint operator-(const Adjoint& a, double b) { return {a.v - b, a.tape, a.id}; }
  friend Adjoint operator-(double b, const Adjoint& a) { return -a + b; }
  friend Adjoint operator*(const Adjoint& a, double s) {
    if (!a.recorded()) return {a.v * s, nullptr, -1};
    return {a.v * s, a.tape, a.tape->linear(a.id, s, -1, 0.0)};
  }
  friend Adjoint operator*(double s, const Adjoint& a) { return a * s; }
  friend Adjoint operator/(const Adjoint& a, double s) { return a * (1.0 / s); }
  friend Adjoint operator/(double s, const Adjoint& b) { return Adjoint(s) / b; }

  friend bool operator<(const Adjoint& a, const Adjoint& b) { return value_of(a.v) < value_of(b.v); }
  friend bool operator>(const Adjoint& a, const Adjoint& b) { return value_of(a.v) > value_of(b.v); }
  friend bool operator<=(const Adjoint& a, const Adjoint& b) { return value_of(a.v) <= value_of(b.v); }
  friend bool operator>=(const Adjoint& a, const Adjoint& b) { return value_of(a.v) >= value_of(b.v); }
  friend bool operator==(const Adjoint& a, const Adjoint& b) { return value_of(a.v) == value_of(b.v); }
  friend bool operator<(const Adjoint& a, double b) { return value_of(a.v) < b; }
  friend bool operator>(const Adjoint& a, double b) { return value_of(a.v) > b; }
  friend bool operator<=(const Adjoint& a, double b) { return value_of(a.v) <= b; }
  friend bool operator>=(const Adjoint& a, double b) { return value_of(a.v) >= b; }
  friend bool operator<(double a, const Adjoint& b) { return a < value_of(b.v); }
  friend bool operator>(double a, const Adjoint& b) { return a > value_of(b.v); }
};

template <class T>
double value_of(const Adjoint<T>& x) {
  return value_of(x.v);
}

namespace detail {
// f(x) with f(x.v) = fv and f'(x.v) = dfv.
template <class T>
Adjoint<T> chain(const Adjoint<T>& x, const T& fv, const T& dfv) {
  if (!x.recorded()) return {fv, nullptr, -1};
  return {fv, x.tape, x.tape->general(x.id, dfv, -1, T())};
}
}  // namespace detail

template <class T>
Adjoint<T> sqrt(const Adjoint<T>& x) {
  using std::sqrt;
  const T s = sqrt(x.v);
  return detail::chain(x, s, T(0.5) / s);
}
template <class T>
Adjoint<T> exp(const Adjoint<T>& x) {
  using std::exp;
  const T e = exp(x.v);
  return detail::chain(x, e, e);
}
template <class T>
Adjoint<T> log(const Adjoint<T>& x) {
  using std::log;
  return detail::chain(x, log(x.v), T(1.0) / x.v);
}
template <class T>
Adjoint<T> sin(const Adjoint<T>& x) {
  using std::cos;
  using std::sin;
  return detail::chain(x, sin(x.v), cos(x.v));
}
template <class T>
Adjoint<T> cos(const Adjoint<T>& x) {
  using std::cos;
  using std::sin;
  return detail::chain(x, cos(x.v), -sin(x.v));
}
template <class T>
Adjoint<T> tan(const Adjoint<T>& x) {
  using std::tan;
  const T t = tan(x.v);
  return detail::chain(x, t, T(1.0) + t * t);
}
template <class T>
Adjoint<T> tanh(const Adjoint<T>& x) {
  using std::tanh;
  const T t = tanh(x.v);
  return detail::chain(x, t, T(1.0) - t * t);
}
template <class T>
Adjoint<T> atan(const Adjoint<T>& x) {
  using std::atan;
  return detail::chain(x, atan(x.v), T(1.0) / (T(1.0) + x.v * x.v));
}
template <class T>
Adjoint<T> asin(const Adjoint<T>& x) {
  using std::asin;
  using std::sqrt;
  return detail::chain(x, asin(x.v), T(1.0) / sqrt(T(1.0) - x.v * x.v));
}
template <class T>
Adjoint<T> acos(const Adjoint<T>& x) {
  using std::acos;
  using std::sqrt;
  return detail::chain(x, acos(x.v), T(-1.0) / sqrt(T(1.0) - x.v * x.v));
}
template <class T>
Adjoint<T> abs(const Adjoint<T>& x) {
  return value_of(x.v) < 0.0 ? -x : x;
}
template <class T>
Adjoint<T> pow(const Adjoint<T>& x, double p) {
  using std::pow;
  return detail::chain(x, pow(x.v, p), p * pow(x.v, p - 1.0));
}
template <class T>
Adjoint<T> pow(const Adjoint<T>& x, const Adjoint<T>& p) {
  return exp(p * log(x));
}
template <class T>
Adjoint<T> atan2(const Adjoint<T>& y, const Adjoint<T>& x) {
  using std::atan2;
  const T r2 = x.v * x.v + y.v * y.v;
  const T v = atan2(y.v, x.v);
  if (!x.recorded() && !y.recorded()) return {v, nullptr, -1};
  AdjointTape<T>* t = y.recorded() ? y.tape : x.tape;
  return {v, t, t->general(y.id, x.v / r2, x.id, -y.v / r2)};
}
template <class T>
bool isfinite(const Adjoint<T>& x) {
  using std::isfinite;
  return isfinite(x.v);
}

}  // namespace kitewake
