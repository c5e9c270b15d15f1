#pragma once
// The blended local sum of the single layer's near field (single_layer.hpp, docs/stokes.md):
//   u(x) = sum_p psi(|x - y_p|^2 / rho^2) G(x - y_p) f_p   over points with 1e-10 rho < |x - y_p| <
//   rho,
// psi = (1 - s)^3 (1 + 3 s) the blending weight of element_integrals.hpp, G the Stokeslet
// (no 1/(8 pi)), f_p a weighted density: Radon's 7 points of every element with w_q A_e f(y_q), and
// the nodes with -A_j f_j (the local part of the far field's vertex rule, taken away). The points
// are sorted by grid cell, and a target visits the ranges of its neighbouring cells.
// Explicit SIMD through Highway over the points of a range (the lanes' partial sums are reduced
// in a fixed order at the end), dispatched at run time like far_field.hpp.
#include <array>
#include <cstddef>
#include <vector>

namespace capsflow {

// |x - y_p|^2 / rho^2 at or below which y_p counts as the target itself and is skipped, in every
// sum alike. A point a rounding error away from the target (a target placed on a quadrature point,
// e.g. an element centroid computed another way) would otherwise add G ~ 1e16 to one sum and take
// it away in another, and the cancellation would wipe out the rest of both sums.
inline constexpr double kCoincidentPoint = 1e-20;

// A point set's positions and weighted densities, SoA: double, or float in mixed precision.
template <class T>
struct PointArrays {
  const T *x, *y, *z, *fx, *fy, *fz;
};
using BlendedPoints = PointArrays<double>;
using BlendedPointsMixed = PointArrays<float>;

// Where a group of points appended to a PointBuffer goes.
struct BlendedSlots {
  double* x;
  double* y;
  double* z;
  double* fx;
  double* fy;
  double* fz;
};

struct PointRange {
  int begin, end;
};

// A growable point set in the layout blended_point_sum reads (one vector of padding kept past the
// end): the adaptive quadrature points of a target's close elements (element_integrals.hpp).
// clear() keeps the capacity, so a warmed-up buffer does not allocate.
class alignas(64) PointBuffer {  // one cache line per thread's buffer: no false sharing
 public:
  static constexpr int kPad = 8;  // one vector of the widest target
  void clear() { size_ = 0; }
  int size() const { return size_; }
  int capacity() const { return x_.empty() ? 0 : static_cast<int>(x_.size()) - kPad; }
  // Appends `count` points and returns where to write them (valid until the next append): one
  // capacity check per group of points, and the writes go through local pointers (a per-point
  // push reloaded the buffer's pointers after every store).
  BlendedSlots append(int count) {
    if (size_ + count + kPad > static_cast<int>(x_.size())) grow(count);
    const int at = size_;
    size_ += count;
    return {x_.data() + at,  y_.data() + at,  z_.data() + at,
            fx_.data() + at, fy_.data() + at, fz_.data() + at};
  }
  void reserve(int points);
  // Valid until the next append. append() keeps kPad readable entries past the end; they hold
  // zeros or earlier finite points, which blended_point_sum masks out.
  BlendedPoints view();

 private:
  void grow(int count);
  std::vector<double> x_, y_, z_, fx_, fy_, fz_;
  int size_ = 0;
};

// The sum above over points p in the given ranges; the arrays must stay readable for one vector
// width (8 doubles) past every range's end. inv_rho2 = 1 / rho^2 > 0.
std::array<double, 3> blended_point_sum(const BlendedPoints& points, const PointRange* ranges,
                                        int range_count, double x, double y, double z,
                                        double inv_rho2);

// The same point sum with positions and weighted densities rounded to float once (the lanes' type
// of solver.precision = "mixed", far_field.hpp), pair arithmetic in float and double sums (no
// float sum holds more than 128 terms); the arrays must stay readable for 16 floats past every
// range's end. The target is rounded to float like the points, so a point at the target stays
// exactly on it and is skipped.
inline constexpr int kMixedPointPad = 16;

std::array<double, 3> blended_point_sum_mixed(const BlendedPointsMixed& points,
                                              const PointRange* ranges, int range_count, double x,
                                              double y, double z, double inv_rho2);

// Both sums over ranges whose ends are multiples of 16 points (NearNeighbourLists' blocks), with
// every point's lane and float group fixed by its index: the result is the same, bit for bit, for
// any set of such ranges that holds the same points inside the ball (those outside add exact
// zeros). In double blended_point_sum is already so: its vectors start at the ranges' aligned
// begins.
std::array<double, 3> blended_block_sum_mixed(const BlendedPointsMixed& points,
                                              const PointRange* ranges, int range_count, double x,
                                              double y, double z, double inv_rho2);

// The flat pieces of a target's close elements (element_integrals.hpp's adaptive subdivision),
// each stored as kPieceValues doubles: its corners p0, p1, p2 and its area times the corner
// densities, A f0, A f1, A f2 (x, y, z each). flat_piece_sum expands them into Radon's 7 points
// inside the vector unit, so the points never go through memory: writing them out was most of the
// subdivision's cost under callgrind (docs/notes/step-cost.md). clear() keeps the capacity, so a
// warmed-up buffer does not allocate.
class alignas(64) PieceBuffer {  // one cache line per thread's buffer: no false sharing
 public:
  static constexpr int kPieceValues = 18;
  void clear() { size_ = 0; }
  int size() const { return size_; }
  int capacity() const { return static_cast<int>(values_.size() / kPieceValues); }
  void reserve(int pieces) {
    if (pieces > capacity()) values_.resize(static_cast<std::size_t>(pieces) * kPieceValues);
  }
  const double* data() const { return values_.data(); }
  // Room for one more piece; valid until the next append.
  double* append() {
    if (static_cast<std::size_t>(size_ + 1) * kPieceValues > values_.size())
      values_.resize(2 * static_cast<std::size_t>(size_ + 1) * kPieceValues + 64 * kPieceValues);
    return values_.data() + static_cast<std::size_t>(size_++) * kPieceValues;
  }

 private:
  std::vector<double> values_;
  int size_ = 0;
};

// The sum above over the 7 points y_q of every piece, with f_q = w_q (sum_k lambda_k(y_q) A f_k)
// (triangle_quadrature.hpp's rule).
std::array<double, 3> flat_piece_sum(const double* pieces, int count, double x, double y, double z,
                                     double inv_rho2);

}  // namespace capsflow
