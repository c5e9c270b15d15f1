#include "stokes/near_field.hpp"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "stokes/near_field.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "stokes/stokeslet_simd-inl.h"
#include "stokes/triangle_quadrature.hpp"

HWY_BEFORE_NAMESPACE();
namespace capsflow::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// 1/sqrt(r2) at the precision of the lanes' type (stokeslet_simd-inl.h).
template <class D>
HWY_INLINE hn::Vec<D> Rsqrt(D d, hn::Vec<D> r2) {
  if constexpr (sizeof(hn::TFromD<D>) == sizeof(float)) {
    return rsqrt_f32(d, r2);
  } else {
    return rsqrt_f64(d, r2);
  }
}

// Adds psi G f of the lanes in `inside` (s = r2 / rho^2 there in (kCoincidentPoint, 1)) to the
// accumulators.
template <class D, class V = hn::Vec<D>, class M>
HWY_INLINE void AddBlendedStokeslets(D d, M inside, V rx, V ry, V rz, V r2, V s, V fx, V fy, V fz,
                                     V& ax, V& ay, V& az) {
  const V psi = BlendWeightInside(d, s);
  const V inv_r = hn::IfThenElseZero(inside, Rsqrt(d, r2));
  const V a = hn::Mul(psi, inv_r);
  const V rf = hn::MulAdd(rz, fz, hn::MulAdd(ry, fy, hn::Mul(rx, fx)));
  const V b = hn::Mul(hn::Mul(a, rf), hn::Mul(inv_r, inv_r));
  ax = hn::MulAdd(rx, b, hn::MulAdd(fx, a, ax));
  ay = hn::MulAdd(ry, b, hn::MulAdd(fy, a, ay));
  az = hn::MulAdd(rz, b, hn::MulAdd(fz, a, az));
}

// The loop of the point sums: psi G f of the points in the ranges, in lanes of D, added to the
// accumulators; before_vector(i) runs before the vector of points i .. i + lanes - 1.
template <class D, class T, class BeforeVector, class V = hn::Vec<D>>
HWY_INLINE void SumOverRanges(D d, const PointArrays<T>& p, const PointRange* ranges,
                              int range_count, T x, T y, T z, T inv_rho2, V& ax, V& ay, V& az,
                              BeforeVector&& before_vector) {
  const int lanes = static_cast<int>(hn::Lanes(d));
  const V tx = hn::Set(d, x), ty = hn::Set(d, y), tz = hn::Set(d, z);
  const V k = hn::Set(d, inv_rho2), one = hn::Set(d, T(1));
  const V coincident = hn::Set(d, static_cast<T>(kCoincidentPoint));
  for (int r = 0; r < range_count; ++r) {
    for (int i = ranges[r].begin; i < ranges[r].end; i += lanes) {
      before_vector(i);
      const auto in_range = hn::FirstN(d, static_cast<std::size_t>(ranges[r].end - i));
      const V rx = hn::Sub(tx, hn::LoadU(d, p.x + i));
      const V ry = hn::Sub(ty, hn::LoadU(d, p.y + i));
      const V rz = hn::Sub(tz, hn::LoadU(d, p.z + i));
      const V r2 = hn::MulAdd(rz, rz, hn::MulAdd(ry, ry, hn::Mul(rx, rx)));
      const V s = hn::Mul(r2, k);
      const auto inside = hn::And(in_range, hn::And(hn::Lt(s, one), hn::Gt(s, coincident)));
      // No early exit for vectors without a lane inside the ball: which ones those are follows
      // the cells' corners irregularly, and the mispredicted branch cost more than the masked
      // arithmetic (docs/notes/step-cost.md). Masked lanes add exact zeros.
      AddBlendedStokeslets(d, inside, rx, ry, rz, r2, s, hn::LoadU(d, p.fx + i),
                           hn::LoadU(d, p.fy + i), hn::LoadU(d, p.fz + i), ax, ay, az);
    }
  }
}

void BlendedPointSum(const BlendedPoints& p, const PointRange* ranges, int range_count, double x,
                     double y, double z, double inv_rho2, double* out) {
  const hn::ScalableTag<double> d;
  auto ax = hn::Zero(d), ay = ax, az = ax;
  SumOverRanges(d, p, ranges, range_count, x, y, z, inv_rho2, ax, ay, az, [](int) {});
  StoreLaneSums(d, ax, ay, az, out);
}

// Float lanes (twice as many per vector); each lane's float sum is added to a double one every
// kMixedFlush vectors, so no float sum holds more than kMixedFlush terms, and the lanes' double
// sums are added in lane order at the end. by_index: the groups of kMixedFlush vectors are fixed
// by the points' indices (i / (kMixedFlush lanes)), not counted along the ranges, so that a
// superset of aligned ranges whose extra points add zeros gives the same bits
// (blended_block_sum_mixed).
constexpr int kMixedFlush = 128;

void BlendedPointSumMixed(const BlendedPointsMixed& p, const PointRange* ranges, int range_count,
                          double x, double y, double z, double inv_rho2, bool by_index,
                          double* out) {
  const hn::ScalableTag<float> d;
  const int lanes = static_cast<int>(hn::Lanes(d));
  const auto zero = hn::Zero(d);
  auto ax = zero, ay = zero, az = zero;
  HWY_ALIGN float lane_sums[3][64 / sizeof(float)];
  double total[3][64 / sizeof(float)] = {};
  const auto flush = [&] {
    hn::Store(ax, d, lane_sums[0]);
    hn::Store(ay, d, lane_sums[1]);
    hn::Store(az, d, lane_sums[2]);
    for (int c = 0; c < 3; ++c)
      for (int l = 0; l < lanes; ++l) total[c][l] += lane_sums[c][l];
    ax = ay = az = zero;
  };
  int vectors = 0, group = -1;
  const int group_points = kMixedFlush * lanes;
  SumOverRanges(d, p, ranges, range_count, static_cast<float>(x), static_cast<float>(y),
                static_cast<float>(z), static_cast<float>(inv_rho2), ax, ay, az, [&](int i) {
                  if (by_index) {
                    if (i / group_points != group) flush(), group = i / group_points;
                  } else if (vectors++ == kMixedFlush) {
                    flush(), vectors = 1;
                  }
                });
  flush();
  for (int c = 0; c < 3; ++c) {
    out[c] = 0.0;
    for (int l = 0; l < lanes; ++l) out[c] += total[c][l];
  }
}

// At most 8 lanes, so that the padded rule's 8 points are whole vectors (one on AVX-512).
void FlatPieceSum(const double* pieces, int count, double x, double y, double z, double inv_rho2,
                  double* out) {
  const hn::CappedTag<double, 8> d;
  using V = hn::Vec<decltype(d)>;
  const int lanes = static_cast<int>(hn::Lanes(d));
  const PaddedRule7& rule = padded_radon_rule7();
  const V tx = hn::Set(d, x), ty = hn::Set(d, y), tz = hn::Set(d, z);
  const V k = hn::Set(d, inv_rho2), one = hn::Set(d, 1.0);
  const V coincident = hn::Set(d, kCoincidentPoint);
  V ax = hn::Zero(d), ay = hn::Zero(d), az = hn::Zero(d);
  for (int n = 0; n < count; ++n) {
    const double* c = pieces + static_cast<std::ptrdiff_t>(n) * PieceBuffer::kPieceValues;
    for (int q = 0; q < 8; q += lanes) {
      const V l0 = hn::Load(d, rule.l0.data() + q), l1 = hn::Load(d, rule.l1.data() + q),
              l2 = hn::Load(d, rule.l2.data() + q);
      // sum_k lambda_k v_k for the corner values v_k = c[i], c[i + 3], c[i + 6]
      const auto combine = [&](int i) {
        return hn::MulAdd(l2, hn::Set(d, c[i + 6]),
                          hn::MulAdd(l1, hn::Set(d, c[i + 3]), hn::Mul(l0, hn::Set(d, c[i]))));
      };
      const V rx = hn::Sub(tx, combine(0)), ry = hn::Sub(ty, combine(1)),
              rz = hn::Sub(tz, combine(2));
      const V r2 = hn::MulAdd(rz, rz, hn::MulAdd(ry, ry, hn::Mul(rx, rx)));
      const V s = hn::Mul(r2, k);
      const auto inside = hn::And(hn::Lt(s, one), hn::Gt(s, coincident));
      if (hn::AllFalse(d, inside)) continue;
      const V w = hn::Load(d, rule.weights.data() + q);
      AddBlendedStokeslets(d, inside, rx, ry, rz, r2, s, hn::Mul(w, combine(9)),
                           hn::Mul(w, combine(10)), hn::Mul(w, combine(11)), ax, ay, az);
    }
  }
  StoreLaneSums(d, ax, ay, az, out);
}

}  // namespace capsflow::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace capsflow {
HWY_EXPORT(BlendedPointSum);
HWY_EXPORT(BlendedPointSumMixed);
HWY_EXPORT(FlatPieceSum);

void PointBuffer::reserve(int points) {
  const std::size_t want = static_cast<std::size_t>(points + kPad);
  if (x_.size() >= want) return;
  for (auto* v : {&x_, &y_, &z_, &fx_, &fy_, &fz_}) v->resize(want, 0.0);
}

void PointBuffer::grow(int count) { reserve(2 * (size_ + count) + 256); }

BlendedPoints PointBuffer::view() {
  reserve(size_);  // an empty, never-reserved buffer still needs its padding
  return {x_.data(), y_.data(), z_.data(), fx_.data(), fy_.data(), fz_.data()};
}

std::array<double, 3> blended_point_sum(const BlendedPoints& points, const PointRange* ranges,
                                        int range_count, double x, double y, double z,
                                        double inv_rho2) {
  std::array<double, 3> out{};
  HWY_DYNAMIC_DISPATCH(BlendedPointSum)(points, ranges, range_count, x, y, z, inv_rho2, out.data());
  return out;
}

std::array<double, 3> blended_point_sum_mixed(const BlendedPointsMixed& points,
                                              const PointRange* ranges, int range_count, double x,
                                              double y, double z, double inv_rho2) {
  std::array<double, 3> out{};
  HWY_DYNAMIC_DISPATCH(BlendedPointSumMixed)
  (points, ranges, range_count, x, y, z, inv_rho2, false, out.data());
  return out;
}

std::array<double, 3> blended_block_sum_mixed(const BlendedPointsMixed& points,
                                              const PointRange* ranges, int range_count, double x,
                                              double y, double z, double inv_rho2) {
  std::array<double, 3> out{};
  HWY_DYNAMIC_DISPATCH(BlendedPointSumMixed)
  (points, ranges, range_count, x, y, z, inv_rho2, true, out.data());
  return out;
}

std::array<double, 3> flat_piece_sum(const double* pieces, int count, double x, double y, double z,
                                     double inv_rho2) {
  std::array<double, 3> out{};
  HWY_DYNAMIC_DISPATCH(FlatPieceSum)(pieces, count, x, y, z, inv_rho2, out.data());
  return out;
}

}  // namespace capsflow
#endif
