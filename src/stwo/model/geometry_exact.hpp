// Exact signs of the three polynomials the building geometry decides by
// (geometry.cpp). Each is evaluated in doubles with a proven error bound and,
// only when that bound cannot settle the sign, again without any rounding as a
// floating-point expansion. No division is ever taken before a comparison.
//
// Polynomials (all arguments doubles):
//   orient2d        (b - a) x (c - a)                                  degree 2
//   weighted_sign   (a1 - a0)(b1 - b0) + (c1 - c0)(d1 - d0)            degree 2
//   weighted_orient wp O(c, d, p) + wq O(c, d, q), wp = w.wp1 - w.wp0,
//                   wq = w.wq1 - w.wq0, O(c, d, x) = (d - c) x (x - c) degree 3
//
// Filter. u = 2^-53; fl(x op y) = (x op y)(1 + e), |e| <= u, for + - * while
// nothing underflows or overflows (see Range). Each polynomial is written as
// a sum of terms +-T_i, each T_i a product of differences of two inputs, and
// evaluated as written; along any term's path there are at most k roundings
// (the differences, the products, the additions above it): k = 4, 4, 7. Then
//   computed E = sum_i +-T_i (1 + t_i),  |t_i| <= g_k = k u / (1 - k u)
// (Higham, Accuracy and Stability of Numerical Algorithms, lemma 3.1), so
// |computed E - E| <= g_k M with M = sum_i |T_i|. The same tree run on the
// absolute values of the computed differences gives M' >= (1 - u)^k M (every
// rounding of a non-negative result is at least (1 - u) times its exact value),
// hence for k <= 7
//   |computed E - E| <= g_k M' / (1 - u)^k < (k + 1) u (1 - u) M'
//                    <= fl((k + 1) u M')  ((k + 1) u is exact: one rounding).
// So |computed E| > fl((k + 1) u M') proves the computed sign; and M' = 0
// proves E = 0 (then M = 0: every term has an exactly zero factor).
//
// Exact path. TwoSum (Knuth) and TwoProduct (by fma) are error-free: s + e
// equals a + b, resp. a * b, exactly. Shewchuk's GROW-EXPANSION and
// SCALE-EXPANSION with zero elimination (Adaptive Precision Floating-Point
// Arithmetic, 1997, theorems 10, 12 and 19) turn non-overlapping expansions
// (components by increasing magnitude) into non-overlapping expansions of the
// exact sum or product, and a non-overlapping expansion has the sign of its
// largest component.
//
// Range. Inputs are 0 or between 2^-200 and 2^200 in magnitude (every
// coordinate in metres of any real scene is), so each is an integer multiple
// of 2^-252. Every value either path computes for a degree <= 3 polynomial,
// bounds included, is then 0 or between 2^-960 and 2^610 in magnitude:
// nothing is subnormal and nothing overflows, where both arguments hold.
#pragma once

#include <cmath>

#include "stwo/model/scenario.hpp"

namespace stwo::exact {

inline constexpr double kU = 0x1p-53;

// Sum of n non-zero, non-overlapping components by increasing magnitude.
template <int N>
struct Expansion {
  double c[N];
  int n = 0;
  int sign() const { return n == 0 ? 0 : (c[n - 1] > 0 ? 1 : -1); }
};

inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a, av = s - bv;
  e = (a - av) + (b - bv);
}

inline void two_product(double a, double b, double& p, double& e) {
  p = a * b;
  e = std::fma(a, b, -p);
}

// h[0..n) += b in place (GROW-EXPANSION; component i is read before any
// write at index <= i). Returns the new length (at most n + 1).
inline int grow(double* h, int n, double b) {
  int k = 0;
  double q = b;
  for (int i = 0; i < n; ++i) {
    double s, e;
    two_sum(q, h[i], s, e);
    if (e != 0) h[k++] = e;
    q = s;
  }
  if (q != 0) h[k++] = q;
  return k;
}

inline Expansion<2> diff(double a, double b) {
  Expansion<2> h;
  double s, e;
  two_sum(a, -b, s, e);
  if (e != 0) h.c[h.n++] = e;
  if (s != 0) h.c[h.n++] = s;
  return h;
}

template <int N, int M>
Expansion<N + M> operator+(const Expansion<N>& a, const Expansion<M>& b) {
  Expansion<N + M> h;
  for (int i = 0; i < a.n; ++i) h.c[i] = a.c[i];
  h.n = a.n;
  for (int j = 0; j < b.n; ++j) h.n = grow(h.c, h.n, b.c[j]);
  return h;
}

template <int N>
Expansion<N> operator-(Expansion<N> a) {
  for (int i = 0; i < a.n; ++i) a.c[i] = -a.c[i];
  return a;
}

template <int N, int M>
Expansion<N + M> operator-(const Expansion<N>& a, const Expansion<M>& b) {
  return a + -b;
}

// e * b (SCALE-EXPANSION; TwoSum in place of FastTwoSum, exact either way).
template <int N>
Expansion<2 * N> scale(const Expansion<N>& e, double b) {
  Expansion<2 * N> h;
  if (e.n == 0 || b == 0) return h;
  double q, t;
  two_product(e.c[0], b, q, t);
  if (t != 0) h.c[h.n++] = t;
  for (int i = 1; i < e.n; ++i) {
    double p1, p0, s;
    two_product(e.c[i], b, p1, p0);
    two_sum(q, p0, s, t);
    if (t != 0) h.c[h.n++] = t;
    two_sum(p1, s, q, t);
    if (t != 0) h.c[h.n++] = t;
  }
  if (q != 0) h.c[h.n++] = q;
  return h;
}

template <int N, int M>
Expansion<2 * N * M> operator*(const Expansion<N>& a, const Expansion<M>& b) {
  Expansion<2 * N * M> h;
  for (int j = 0; j < b.n; ++j) {
    const Expansion<2 * N> t = scale(a, b.c[j]);
    for (int i = 0; i < t.n; ++i) h.n = grow(h.c, h.n, t.c[i]);
  }
  return h;
}

inline int sign_of(double v) { return (v > 0) - (v < 0); }

// Decides by the filter when it can (see the header); 2 means "undecided".
inline int filtered(double value, double bound) {
  if (value > bound) return 1;
  if (value < -bound) return -1;
  return bound == 0 ? 0 : 2;
}

inline Expansion<16> orient2d_expansion(Point2 a, Point2 b, Point2 c) {
  return diff(b.x, a.x) * diff(c.y, a.y) - diff(b.y, a.y) * diff(c.x, a.x);
}

// The exact paths, out of line: the filtered paths stay small and need no
// large stack frame.
[[gnu::noinline]] inline int orient2d_exact(Point2 a, Point2 b, Point2 c) { return orient2d_expansion(a, b, c).sign(); }

// Sign of (b - a) x (c - a): +1 when c is left of a->b, 0 when collinear.
inline int orient2d(Point2 a, Point2 b, Point2 c) {
  const double l = (b.x - a.x) * (c.y - a.y), r = (b.y - a.y) * (c.x - a.x);
  const int s = filtered(l - r, 5 * kU * (std::abs(l) + std::abs(r)));
  return s != 2 ? s : orient2d_exact(a, b, c);
}

[[gnu::noinline]] inline int weighted_sign_exact(double a1, double a0, double b1, double b0, double c1, double c0,
                                                 double d1, double d0) {
  return (diff(a1, a0) * diff(b1, b0) + diff(c1, c0) * diff(d1, d0)).sign();
}

// Sign of (a1 - a0)(b1 - b0) + (c1 - c0)(d1 - d0).
inline int weighted_sign(double a1, double a0, double b1, double b0, double c1, double c0, double d1, double d0) {
  const double l = (a1 - a0) * (b1 - b0), r = (c1 - c0) * (d1 - d0);
  const int s = filtered(l + r, 5 * kU * (std::abs(l) + std::abs(r)));
  return s != 2 ? s : weighted_sign_exact(a1, a0, b1, b0, c1, c0, d1, d0);
}

// Weights of a point (wp p + wq q) / (wp + wq) of a segment p-q, each weight
// a difference of two doubles: wp = wp1 - wp0, wq = wq1 - wq0.
struct Weights {
  double wp1, wp0, wq1, wq0;
};

[[gnu::noinline]] inline int weighted_orient_exact(Point2 c, Point2 d, Point2 p, Point2 q, const Weights& w) {
  return (diff(w.wp1, w.wp0) * orient2d_expansion(c, d, p) + diff(w.wq1, w.wq0) * orient2d_expansion(c, d, q)).sign();
}

// Sign of wp O(c, d, p) + wq O(c, d, q).
inline int weighted_orient(Point2 c, Point2 d, Point2 p, Point2 q, const Weights& w) {
  const double ex = d.x - c.x, ey = d.y - c.y;
  const double lp = ex * (p.y - c.y), rp = ey * (p.x - c.x);
  const double lq = ex * (q.y - c.y), rq = ey * (q.x - c.x);
  const double wp = w.wp1 - w.wp0, wq = w.wq1 - w.wq0;
  const double value = wp * (lp - rp) + wq * (lq - rq);
  const double mag = std::abs(wp) * (std::abs(lp) + std::abs(rp)) + std::abs(wq) * (std::abs(lq) + std::abs(rq));
  const int s = filtered(value, 8 * kU * mag);
  return s != 2 ? s : weighted_orient_exact(c, d, p, q, w);
}

}  // namespace stwo::exact
