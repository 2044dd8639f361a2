#pragma once
// One joint's quintic from a moving state to rest, and its exact extremes over the
// move: the velocity, acceleration and position bounds a planned move is checked
// against (jerk roots in closed form, the other extrema by bisection on the
// monotonic pieces between them).
#include <cmath>

namespace boomrt::control {

// One joint's quintic p(t) = sum c[k] t^k on [0, T].
template <typename S>
struct Quintic {
  S c[6] = {S(0), S(0), S(0), S(0), S(0), S(0)};

  // From (p0, v0, a0) at t = 0 to (p1, 0, 0) at t = T > 0.
  static Quintic to_rest(S p0, S v0, S a0, S p1, S T) {
    Quintic q;
    const S D = p1 - p0;
    const S T2 = T * T, T3 = T2 * T, T4 = T3 * T, T5 = T4 * T;
    q.c[0] = p0;
    q.c[1] = v0;
    q.c[2] = S(0.5) * a0;
    q.c[3] = (S(20) * D - S(12) * v0 * T - S(3) * a0 * T2) / (S(2) * T3);
    q.c[4] = (S(-30) * D + S(16) * v0 * T + S(3) * a0 * T2) / (S(2) * T4);
    q.c[5] = (S(12) * D - S(6) * v0 * T - a0 * T2) / (S(2) * T5);
    return q;
  }
  S pos(S t) const { return c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5])))); }
  S vel(S t) const {
    return c[1] + t * (S(2) * c[2] + t * (S(3) * c[3] + t * (S(4) * c[4] + t * S(5) * c[5])));
  }
  S acc(S t) const { return S(2) * c[2] + t * (S(6) * c[3] + t * (S(12) * c[4] + t * S(20) * c[5])); }
  S jerk(S t) const { return S(6) * c[3] + t * (S(24) * c[4] + t * S(60) * c[5]); }
};

namespace detail {

// Sorted points 0 = b[0] <= ... <= b[count-1] = T; between neighbours f is monotonic.
template <typename S>
struct Breaks {
  S b[6] = {};
  int count = 0;
  void add(S t) { b[count++] = t; }
  void sort() {  // at most 6 entries
    for (int i = 1; i < count; ++i) {
      for (int j = i; j > 0 && b[j] < b[j - 1]; --j) {
        const S tmp = b[j];
        b[j] = b[j - 1];
        b[j - 1] = tmp;
      }
    }
  }
};

constexpr int kBisectionSteps = 40;

// Root of f on [lo, hi] where f(lo), f(hi) have opposite signs (f monotonic there).
template <typename S, typename F>
S bisect(F f, S lo, S hi) {
  S flo = f(lo);
  for (int k = 0; k < kBisectionSteps; ++k) {
    const S mid = S(0.5) * (lo + hi);
    const S fm = f(mid);
    if ((fm < S(0)) == (flo < S(0))) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return S(0.5) * (lo + hi);
}

// Zeros of the jerk (a quadratic) in (0, T), closed form.
template <typename S>
Breaks<S> jerk_zeros(const Quintic<S>& p, S T) {
  Breaks<S> br;
  br.add(S(0));
  const S A = S(60) * p.c[5], B = S(24) * p.c[4], C = S(6) * p.c[3];
  const S scale = std::fabs(A) * T * T + std::fabs(B) * T + std::fabs(C);
  if (std::fabs(A) * T * T > S(1e-12) * scale) {
    const S disc = B * B - S(4) * A * C;
    if (disc > S(0)) {
      const S sq = std::sqrt(disc);
      // Numerically stable pair.
      const S qq = -S(0.5) * (B + (B >= S(0) ? sq : -sq));
      const S r1 = qq / A;
      const S r2 = qq != S(0) ? C / qq : r1;
      if (r1 > S(0) && r1 < T) br.add(r1);
      if (r2 > S(0) && r2 < T && r2 != r1) br.add(r2);
    }
  } else if (std::fabs(B) * T > S(1e-12) * scale) {
    const S r = -C / B;
    if (r > S(0) && r < T) br.add(r);
  }
  br.add(T);
  br.sort();
  return br;
}

// Zeros of g on [0, T], given the breaks between which g is monotonic; returned with
// 0 and T as the breaks of g's antiderivative.
template <typename S, typename G>
Breaks<S> zeros_between(G g, const Breaks<S>& mono, S T) {
  Breaks<S> br;
  br.add(S(0));
  for (int i = 0; i + 1 < mono.count; ++i) {
    const S lo = mono.b[i], hi = mono.b[i + 1];
    const S glo = g(lo), ghi = g(hi);
    if (hi > lo && ((glo < S(0) && ghi > S(0)) || (glo > S(0) && ghi < S(0)))) {
      br.add(bisect(g, lo, hi));
    }
  }
  br.add(T);
  br.sort();
  return br;
}

}  // namespace detail

// Largest |qd|, |qdd| and the q range of a quintic over [0, T].
template <typename S>
struct QuinticExtremes {
  S qd_abs_max = S(0);
  S qdd_abs_max = S(0);
  S q_min = S(0);
  S q_max = S(0);
};

template <typename S>
QuinticExtremes<S> extremes(const Quintic<S>& p, S T) {
  QuinticExtremes<S> e;
  const detail::Breaks<S> j0 = detail::jerk_zeros(p, T);
  for (int i = 0; i < j0.count; ++i) e.qdd_abs_max = std::fmax(e.qdd_abs_max, std::fabs(p.acc(j0.b[i])));
  const detail::Breaks<S> a0 = detail::zeros_between([&p](S t) { return p.acc(t); }, j0, T);
  for (int i = 0; i < a0.count; ++i) e.qd_abs_max = std::fmax(e.qd_abs_max, std::fabs(p.vel(a0.b[i])));
  const detail::Breaks<S> v0 = detail::zeros_between([&p](S t) { return p.vel(t); }, a0, T);
  e.q_min = p.pos(S(0));
  e.q_max = e.q_min;
  for (int i = 0; i < v0.count; ++i) {
    const S x = p.pos(v0.b[i]);
    e.q_min = std::fmin(e.q_min, x);
    e.q_max = std::fmax(e.q_max, x);
  }
  return e;
}

}  // namespace boomrt::control
