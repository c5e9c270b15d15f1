#pragma once
// Quadrature rules on the unit interval and on triangles, used by the element integrals of the
// single layer (element_integrals.hpp).
#include <array>
#include <vector>

namespace capsflow {

// n-point Gauss-Legendre rule mapped to [0, 1] (weights sum to 1); exact for polynomials of degree
// 2n - 1. Nodes from Newton's iteration on P_n (Golub-Welsch would give the same to round-off).
struct GaussRule {
  std::vector<double> nodes;
  std::vector<double> weights;
};
GaussRule gauss_legendre_unit(int n);

// Radon's 7-point degree-5 rule on a triangle (Stroud 1971, formula T2:5-1), in barycentric
// coordinates; weights sum to 1 (multiply by the triangle's area).
struct TriangleRule7 {
  std::array<std::array<double, 3>, 7> barycentric;
  std::array<double, 7> weights;
};
const TriangleRule7& radon_rule7();

// The same rule as four 8-lane arrays for vector code (near_field.cpp): points 0-6 as above, the
// eighth lane the centroid with weight 0.
struct PaddedRule7 {
  alignas(64) std::array<double, 8> l0, l1, l2, weights;
};
const PaddedRule7& padded_radon_rule7();

}  // namespace capsflow
