#include "stokes/triangle_quadrature.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace capsflow {

GaussRule gauss_legendre_unit(int n) {
  if (n < 1 || n > 64)
    throw std::invalid_argument("gauss_legendre_unit: n = " + std::to_string(n) +
                                " outside [1, 64]");
  GaussRule rule;
  rule.nodes.resize(n);
  rule.weights.resize(n);
  // Three-term recurrence: returns P_n(x) and sets P_{n-1}(x).
  auto legendre = [n](double x, double& p_prev) {
    double p0 = 1.0, p1 = x;
    for (int k = 2; k <= n; ++k) {
      const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    p_prev = p0;
    return p1;
  };
  for (int i = 0; i < n; ++i) {
    // Root i of P_n on [-1, 1], starting from the Chebyshev-like estimate.
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double p_prev = 0.0;
    for (int iter = 0; iter < 100; ++iter) {
      const double p = legendre(x, p_prev);
      const double dx = p / (n * (x * p - p_prev) / (x * x - 1.0));
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const double p = legendre(x, p_prev);
    const double dp = n * (x * p - p_prev) / (x * x - 1.0);
    rule.nodes[i] = 0.5 * (1.0 - x);
    rule.weights[i] = 1.0 / ((1.0 - x * x) * dp * dp);  // 2 / ((1 - x^2) P_n'^2), halved
  }
  return rule;
}

const TriangleRule7& radon_rule7() {
  static const TriangleRule7 rule = [] {
    const double s15 = std::sqrt(15.0);
    const double a1 = (6.0 - s15) / 21.0, a2 = (6.0 + s15) / 21.0;
    const double w1 = (155.0 - s15) / 1200.0, w2 = (155.0 + s15) / 1200.0;
    TriangleRule7 r;
    r.barycentric[0] = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
    r.weights[0] = 9.0 / 40.0;
    const double b1 = 1.0 - 2.0 * a1, b2 = 1.0 - 2.0 * a2;
    r.barycentric[1] = {a1, a1, b1};
    r.barycentric[2] = {a1, b1, a1};
    r.barycentric[3] = {b1, a1, a1};
    r.barycentric[4] = {a2, a2, b2};
    r.barycentric[5] = {a2, b2, a2};
    r.barycentric[6] = {b2, a2, a2};
    for (int k = 1; k <= 3; ++k) r.weights[k] = w1;
    for (int k = 4; k <= 6; ++k) r.weights[k] = w2;
    return r;
  }();
  return rule;
}

const PaddedRule7& padded_radon_rule7() {
  static const PaddedRule7 padded = [] {
    const TriangleRule7& r = radon_rule7();
    PaddedRule7 p{};
    for (int q = 0; q < 7; ++q) {
      p.l0[q] = r.barycentric[q][0], p.l1[q] = r.barycentric[q][1], p.l2[q] = r.barycentric[q][2];
      p.weights[q] = r.weights[q];
    }
    p.l0[7] = p.l1[7] = p.l2[7] = 1.0 / 3.0;
    return p;
  }();
  return padded;
}

}  // namespace capsflow
