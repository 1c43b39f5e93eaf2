// Bezier polynomials of the normalized phase s in [0, 1], and their first two derivatives in s.
// Templated so the design tools can differentiate through them with Ceres Jets.
#pragma once

namespace biped {

inline constexpr int kMaxBezierDegree = 8;

template <typename S>
struct BezierValue {
  S value, d1, d2;  // b(s), db/ds, d2b/ds2
};

// alpha: degree + 1 coefficients. Evaluated by de Casteljau-like Bernstein sums (stable on [0,1];
// outside it the polynomial extends smoothly, which the controller relies on near impact).
template <typename S, typename A>
BezierValue<S> bezier(const A* alpha, int degree, const S& s) {
  // Bernstein basis of degree m at s, for m = degree, degree-1, degree-2.
  S basis[kMaxBezierDegree + 1];
  const S one_minus = S(1.0) - s;
  auto fill_basis = [&](int m) {
    basis[0] = S(1.0);
    for (int j = 1; j <= m; ++j) {
      S carry = S(0.0);
      for (int k = 0; k < j; ++k) {
        const S old = basis[k];
        basis[k] = carry + one_minus * old;
        carry = s * old;
      }
      basis[j] = carry;
    }
  };
  BezierValue<S> r{S(0.0), S(0.0), S(0.0)};
  const int m = degree;
  fill_basis(m);
  for (int k = 0; k <= m; ++k) r.value += S(alpha[k]) * basis[k];
  if (m >= 1) {
    fill_basis(m - 1);
    for (int k = 0; k < m; ++k) r.d1 += S(double(m)) * (S(alpha[k + 1]) - S(alpha[k])) * basis[k];
  }
  if (m >= 2) {
    fill_basis(m - 2);
    for (int k = 0; k < m - 1; ++k)
      r.d2 += S(double(m * (m - 1))) * (S(alpha[k + 2]) - S(2.0) * S(alpha[k + 1]) + S(alpha[k])) * basis[k];
  }
  return r;
}

}  // namespace biped
