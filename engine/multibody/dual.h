#pragma once
// A forward-mode dual number with N derivative directions held inline (no heap): value v and
// derivatives d, propagated by the chain rule through + - * / and the functions the twin uses.
// With NumTraits below it is an Eigen scalar, so the twin's templated algorithms run on it. The
// value and derivatives are of scalar type S (double; a dual number itself for second
// derivatives: Dual<N, Dual<N>> carries the Hessian in its derivatives' derivatives).

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#include "models/scalar_value.h"

namespace dhsim::engine {

template <int N, class S = double>
struct Dual {
  S v = S(0.0);
  S d[N] = {};

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: a constant is a dual with zero derivatives
  template <class U = S, class = std::enable_if_t<!std::is_same_v<U, double>>>
  Dual(const S& value) : v(value) {}  // NOLINT: likewise for a nested scalar

  /// The variable `value` along direction `direction` (derivative 1 there, 0 elsewhere).
  static Dual variable(const S& value, int direction) {
    Dual x(value);
    x.d[direction] = S(1.0);
    return x;
  }

  Dual& operator+=(const Dual& b) {
    v += b.v;
    for (int i = 0; i < N; ++i) d[i] += b.d[i];
    return *this;
  }
  Dual& operator-=(const Dual& b) {
    v -= b.v;
    for (int i = 0; i < N; ++i) d[i] -= b.d[i];
    return *this;
  }
  Dual& operator*=(const Dual& b) {
    for (int i = 0; i < N; ++i) d[i] = d[i] * b.v + v * b.d[i];
    v *= b.v;
    return *this;
  }
  Dual& operator/=(const Dual& b) {
    const S inv = S(1.0) / b.v, q = v * inv;
    for (int i = 0; i < N; ++i) d[i] = (d[i] - q * b.d[i]) * inv;
    v = q;
    return *this;
  }
};

/// f(x) with f(x.v) = value and f'(x.v) = slope.
template <int N, class S>
Dual<N, S> chain(const Dual<N, S>& x, const S& value, const S& slope) {
  Dual<N, S> r(value);
  for (int i = 0; i < N; ++i) r.d[i] = slope * x.d[i];
  return r;
}

template <int N, class S>
Dual<N, S> operator+(Dual<N, S> a, const Dual<N, S>& b) {
  return a += b;
}
template <int N, class S>
Dual<N, S> operator-(Dual<N, S> a, const Dual<N, S>& b) {
  return a -= b;
}
template <int N, class S>
Dual<N, S> operator*(Dual<N, S> a, const Dual<N, S>& b) {
  return a *= b;
}
template <int N, class S>
Dual<N, S> operator/(Dual<N, S> a, const Dual<N, S>& b) {
  return a /= b;
}
template <int N, class S>
Dual<N, S> operator-(const Dual<N, S>& a) {
  return chain(a, S(-a.v), S(-1.0));
}
template <int N, class S>
Dual<N, S> operator+(Dual<N, S> a, double b) {
  a.v += b;
  return a;
}
template <int N, class S>
Dual<N, S> operator+(double a, Dual<N, S> b) {
  b.v += a;
  return b;
}
template <int N, class S>
Dual<N, S> operator-(Dual<N, S> a, double b) {
  a.v -= b;
  return a;
}
template <int N, class S>
Dual<N, S> operator-(double a, const Dual<N, S>& b) {
  return chain(b, S(a - b.v), S(-1.0));
}
template <int N, class S>
Dual<N, S> operator*(const Dual<N, S>& a, double b) {
  return chain(a, S(a.v * b), S(b));
}
template <int N, class S>
Dual<N, S> operator*(double a, const Dual<N, S>& b) {
  return chain(b, S(a * b.v), S(a));
}
template <int N, class S>
Dual<N, S> operator/(const Dual<N, S>& a, double b) {
  return chain(a, S(a.v / b), S(1.0 / b));
}
template <int N, class S>
Dual<N, S> operator/(double a, const Dual<N, S>& b) {
  const S inv = S(1.0) / b.v;
  return chain(b, S(a * inv), S(-a * inv * inv));
}
template <int N, class S>
bool operator<(const Dual<N, S>& a, const Dual<N, S>& b) {
  return a.v < b.v;
}
template <int N, class S>
bool operator>(const Dual<N, S>& a, const Dual<N, S>& b) {
  return a.v > b.v;
}
template <int N, class S>
bool operator==(const Dual<N, S>& a, const Dual<N, S>& b) {
  return a.v == b.v;
}
template <int N, class S>
bool operator!=(const Dual<N, S>& a, const Dual<N, S>& b) {
  return a.v != b.v;
}

// The functions of the value use std's for double and these same overloads for a nested dual.
template <int N, class S>
Dual<N, S> sin(const Dual<N, S>& x) {
  using std::cos;
  using std::sin;
  return chain(x, S(sin(x.v)), S(cos(x.v)));
}
template <int N, class S>
Dual<N, S> cos(const Dual<N, S>& x) {
  using std::cos;
  using std::sin;
  return chain(x, S(cos(x.v)), S(-sin(x.v)));
}
template <int N, class S>
Dual<N, S> exp(const Dual<N, S>& x) {
  using std::exp;
  const S e = exp(x.v);
  return chain(x, e, e);
}
template <int N, class S>
Dual<N, S> sqrt(const Dual<N, S>& x) {
  using std::sqrt;
  const S r = sqrt(x.v);
  return chain(x, r, S(0.5 / r));
}
template <int N, class S>
Dual<N, S> tanh(const Dual<N, S>& x) {
  using std::tanh;
  const S t = tanh(x.v);
  return chain(x, t, S(1.0 - t * t));
}
template <int N, class S>
Dual<N, S> pow(const Dual<N, S>& x, double p) {
  using std::pow;
  return chain(x, S(pow(x.v, p)), S(p * pow(x.v, p - 1.0)));
}
template <int N, class S>
Dual<N, S> abs(const Dual<N, S>& x) {
  return scalarValue(x) < 0.0 ? -x : x;
}

/// The value of a dual number (for branches on which side of a stop or friction law).
template <int N, class S>
double scalarValue(const Dual<N, S>& x) {
  using models::scalarValue;
  return scalarValue(x.v);
}

}  // namespace dhsim::engine

namespace Eigen {

template <int N, class S>
struct NumTraits<dhsim::engine::Dual<N, S>> : NumTraits<double> {
  using Real = dhsim::engine::Dual<N, S>;
  using NonInteger = dhsim::engine::Dual<N, S>;
  using Nested = dhsim::engine::Dual<N, S>;
  using Literal = dhsim::engine::Dual<N, S>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = N + 1,
    AddCost = N + 1,
    MulCost = 2 * N + 1,
  };
};

}  // namespace Eigen
