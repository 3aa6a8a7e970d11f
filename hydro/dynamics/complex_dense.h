#ifndef FLAPFARM_HYDRO_DYNAMICS_COMPLEX_DENSE_H_
#define FLAPFARM_HYDRO_DYNAMICS_COMPLEX_DENSE_H_

// Complex numbers, small dense matrices and a dense complex linear solve, all templated on the
// real scalar type T, for the one system model (system_model.h): T = double for the studies,
// T = an automatic-differentiation type (ceres::Jet in opt/) for the optimiser's exact gradients.
// std::complex<T> is only specified for float, double and long double, and Eigen's LU on a
// non-standard scalar needs NumTraits; these few types avoid both.
//
// A scalar type T needs: construction from double, + - * / with T and with double, sqrt, atan2
// found by argument-dependent lookup (std:: ones for double), and a specialisation of
// ScalarTraits<T> (value part, whether T carries derivatives, and access to them). hydro/ knows no
// such type by name: opt/jet_traits.h specialises ScalarTraits for ceres::Jet.
//
// Thread safety: plain values and pure functions; no shared state.

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

#include "base/check.h"

namespace flapfarm::hydro {

// Value(x): the real number a scalar stands for (a Jet's value part). kHasDerivatives: true when
// T carries derivative parts (the drag fixed point then iterates on until they have converged
// too, see system_model.h).
template <typename T>
struct ScalarTraits;

template <>
struct ScalarTraits<double> {
  static constexpr bool kHasDerivatives = false;
  static double Value(double x) { return x; }
  // The derivative parts, for code that differentiates implicitly (the array interaction
  // model's linear solve, hydro/interaction/interaction_solver.h): their count, the k-th, and
  // a scalar made of a value and kDimension derivative parts.
  static constexpr int kDimension = 0;
  static double Derivative(double, int) { return 0.0; }
  static double FromParts(double value, const double*) { return value; }
};

template <typename T>
double ValueOf(const T& x) {
  return ScalarTraits<T>::Value(x);
}

// re + i im, for the time convention Re{z exp(+i omega t)} used throughout flapfarm.
template <typename T>
struct Complex {
  T re = T(0.0);
  T im = T(0.0);
  Complex() = default;
  Complex(const T& real, const T& imag) : re(real), im(imag) {}
  explicit Complex(const T& real) : re(real), im(T(0.0)) {}
};

template <typename T>
struct IsComplex : std::false_type {};
template <typename T>
struct IsComplex<Complex<T>> : std::true_type {};

template <typename T>
Complex<T> operator+(const Complex<T>& a, const Complex<T>& b) {
  return {a.re + b.re, a.im + b.im};
}
template <typename T>
Complex<T> operator-(const Complex<T>& a, const Complex<T>& b) {
  return {a.re - b.re, a.im - b.im};
}
template <typename T>
Complex<T> operator-(const Complex<T>& a) {
  return {-a.re, -a.im};
}
template <typename T>
Complex<T> operator*(const Complex<T>& a, const Complex<T>& b) {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
// A real factor (T or double) times a complex number.
template <typename T, typename S, typename = std::enable_if_t<!IsComplex<S>::value>>
Complex<T> operator*(const S& s, const Complex<T>& a) {
  return {s * a.re, s * a.im};
}
template <typename T>
Complex<T>& operator+=(Complex<T>& a, const Complex<T>& b) {
  a.re += b.re;
  a.im += b.im;
  return a;
}
template <typename T>
Complex<T>& operator-=(Complex<T>& a, const Complex<T>& b) {
  a.re -= b.re;
  a.im -= b.im;
  return a;
}
template <typename T>
Complex<T> Conj(const Complex<T>& a) {
  return {a.re, -a.im};
}
// i a.
template <typename T>
Complex<T> TimesI(const Complex<T>& a) {
  return {-a.im, a.re};
}
template <typename T>
T Abs2(const Complex<T>& a) {
  return a.re * a.re + a.im * a.im;
}
// |a|; exactly 0 (with zero derivatives) at a = 0, where sqrt's derivative is infinite.
template <typename T>
T Abs(const Complex<T>& a) {
  using std::sqrt;
  const T a2 = Abs2(a);
  if (!(ValueOf(a2) > 0.0)) return T(0.0);
  return sqrt(a2);
}
template <typename T>
T Arg(const Complex<T>& a) {
  using std::atan2;
  return atan2(a.im, a.re);
}
template <typename T>
Complex<T> Div(const Complex<T>& a, const Complex<T>& b) {
  const T den = b.re * b.re + b.im * b.im;
  return {(a.re * b.re + a.im * b.im) / den, (a.im * b.re - a.re * b.im) / den};
}
// |a| of the value part, for pivoting and checks.
template <typename T>
double ValueAbs(const Complex<T>& a) {
  return std::hypot(ValueOf(a.re), ValueOf(a.im));
}
template <typename T>
bool IsFinite(const Complex<T>& a) {
  return std::isfinite(ValueOf(a.re)) && std::isfinite(ValueOf(a.im));
}

// A row-major dense matrix of any scalar (T or Complex<T>). Owns its entries.
template <typename S>
struct DenseMatrix {
  int rows = 0;
  int cols = 0;
  std::vector<S> data;

  DenseMatrix() = default;
  DenseMatrix(int r, int c) : rows(r), cols(c), data(static_cast<size_t>(r) * c, S()) {}
  // Zero-filled r x c; reuses the storage when the size is unchanged.
  void Resize(int r, int c) {
    rows = r;
    cols = c;
    data.assign(static_cast<size_t>(r) * c, S());
  }
  bool Empty() const { return data.empty(); }
  S& operator()(int i, int j) { return data[static_cast<size_t>(i) * cols + j]; }
  const S& operator()(int i, int j) const { return data[static_cast<size_t>(i) * cols + j]; }
};

// Solves A x = b in place by Gaussian elimination with partial pivoting on the magnitude of the
// value part; on return *b holds x and *a its LU factors. Returns false (contents unspecified)
// when A is singular to working precision (a pivot at most n eps times A's largest entry) or
// holds a non-finite value. Precondition: A square, b of its size.
template <typename T>
bool SolveComplexLinear(DenseMatrix<Complex<T>>* a, std::vector<Complex<T>>* b) {
  FLAPFARM_CHECK(a != nullptr && b != nullptr);
  const int n = a->rows;
  FLAPFARM_CHECK(a->cols == n && static_cast<int>(b->size()) == n);
  DenseMatrix<Complex<T>>& m = *a;
  std::vector<Complex<T>>& x = *b;
  double largest = 0.0;
  for (const Complex<T>& z : m.data) {
    if (!IsFinite(z)) return false;
    largest = std::max(largest, ValueAbs(z));
  }
  for (const Complex<T>& z : x) {
    if (!IsFinite(z)) return false;
  }
  if (n == 0) return true;
  const double tiny = n * std::numeric_limits<double>::epsilon() * largest;
  for (int k = 0; k < n; ++k) {
    int pivot = k;
    double best = ValueAbs(m(k, k));
    for (int i = k + 1; i < n; ++i) {
      const double v = ValueAbs(m(i, k));
      if (v > best) {
        best = v;
        pivot = i;
      }
    }
    if (!(best > tiny)) return false;
    if (pivot != k) {
      for (int j = 0; j < n; ++j) std::swap(m(k, j), m(pivot, j));
      std::swap(x[k], x[pivot]);
    }
    for (int i = k + 1; i < n; ++i) {
      if (ValueAbs(m(i, k)) == 0.0 && !ScalarTraits<T>::kHasDerivatives) continue;
      const Complex<T> f = Div(m(i, k), m(k, k));
      for (int j = k + 1; j < n; ++j) m(i, j) -= f * m(k, j);
      x[i] -= f * x[k];
    }
  }
  for (int k = n - 1; k >= 0; --k) {
    Complex<T> s = x[k];
    for (int j = k + 1; j < n; ++j) s -= m(k, j) * x[j];
    x[k] = Div(s, m(k, k));
  }
  for (const Complex<T>& z : x) {
    if (!IsFinite(z)) return false;
  }
  return true;
}

}  // namespace flapfarm::hydro

#endif  // FLAPFARM_HYDRO_DYNAMICS_COMPLEX_DENSE_H_
