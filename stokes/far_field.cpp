#include "stokes/far_field.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "stokes/far_field.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "stokes/stokeslet_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace capsflow::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// Targets per tile: kVectors vectors, held in registers with their accumulators while the tile
// runs over a block of sources (each source broadcast to all lanes).
constexpr int kVectors = 4;
// Sources per block: 6 arrays of 1,024 doubles (48 KB) stay in L1/L2 while every tile of the
// thread's range passes over them; accumulators go to memory between blocks. The sum of target t
// still runs over j = 0, 1, ... in order, so blocking changes no bit.
constexpr std::ptrdiff_t kSourceBlock = 1024;

// One pair for a vector of targets p and a broadcast source y with weight w:
//   a += w / |r| + r (r . w) / |r|^3,  r = p - y, lanes with |r|^2 <= skip2 skipped
// (kFarFieldOpsPerPair in bench/fma_probe.hpp counts these operations).
template <class D, class V = hn::Vec<D>>
HWY_INLINE void add_pair(D d, V px, V py, V pz, V yx, V yy, V yz, V wx, V wy, V wz, V skip2, V& ax,
                         V& ay, V& az) {
  const V rx = hn::Sub(px, yx), ry = hn::Sub(py, yy), rz = hn::Sub(pz, yz);
  const V r2 = hn::MulAdd(rz, rz, hn::MulAdd(ry, ry, hn::Mul(rx, rx)));
  V estimate;
  if constexpr (sizeof(hn::TFromD<D>) == 8) {
    estimate = rsqrt_f64(d, r2);
  } else {
    estimate = rsqrt_f32(d, r2);
  }
  const V inv_r = hn::IfThenElseZero(hn::Gt(r2, skip2), estimate);
  const V inv_r3 = hn::Mul(inv_r, hn::Mul(inv_r, inv_r));
  const V rw = hn::Mul(hn::MulAdd(rz, wz, hn::MulAdd(ry, wy, hn::Mul(rx, wx))), inv_r3);
  ax = hn::MulAdd(rx, rw, hn::MulAdd(wx, inv_r, ax));
  ay = hn::MulAdd(ry, rw, hn::MulAdd(wy, inv_r, ay));
  az = hn::MulAdd(rz, rw, hn::MulAdd(wz, inv_r, az));
}

// Targets t0 .. t0 + count - 1 of the double kernel (count <= tile size; the tile is padded with
// the first target), results to u{x,y,z}[0 .. count - 1].
void TileDouble(const PointStokesletSources& s, const double* HWY_RESTRICT tx,
                const double* HWY_RESTRICT ty, const double* HWY_RESTRICT tz, std::ptrdiff_t t0,
                int count, double* HWY_RESTRICT ux, double* HWY_RESTRICT uy,
                double* HWY_RESTRICT uz) {
  const hn::ScalableTag<double> d;
  using V = hn::Vec<decltype(d)>;
  const int lanes = static_cast<int>(hn::Lanes(d));
  const int tile = kVectors * lanes;
  HWY_ALIGN double buf[6][kVectors * 64 / sizeof(double)];
  for (int t = 0; t < tile; ++t) {
    const std::ptrdiff_t src = t0 + (t < count ? t : 0);
    buf[0][t] = tx[src], buf[1][t] = ty[src], buf[2][t] = tz[src];
    buf[3][t] = buf[4][t] = buf[5][t] = 0.0;
  }
  V px[kVectors], py[kVectors], pz[kVectors], ax[kVectors], ay[kVectors], az[kVectors];
  for (int v = 0; v < kVectors; ++v) {
    px[v] = hn::Load(d, buf[0] + v * lanes);
    py[v] = hn::Load(d, buf[1] + v * lanes);
    pz[v] = hn::Load(d, buf[2] + v * lanes);
    ax[v] = ay[v] = az[v] = hn::Zero(d);
  }
  const V skip2 = hn::Set(d, s.skip_radius2);
  for (std::ptrdiff_t j = 0; j < s.count; ++j) {
    const V yx = hn::Set(d, s.x[j]), yy = hn::Set(d, s.y[j]), yz = hn::Set(d, s.z[j]);
    const V wx = hn::Set(d, s.wx[j]), wy = hn::Set(d, s.wy[j]), wz = hn::Set(d, s.wz[j]);
#pragma GCC unroll 8
    for (int v = 0; v < kVectors; ++v) {
      add_pair(d, px[v], py[v], pz[v], yx, yy, yz, wx, wy, wz, skip2, ax[v], ay[v], az[v]);
    }
  }
  for (int v = 0; v < kVectors; ++v) {
    hn::Store(ax[v], d, buf[3] + v * lanes);
    hn::Store(ay[v], d, buf[4] + v * lanes);
    hn::Store(az[v], d, buf[5] + v * lanes);
  }
  for (int t = 0; t < count; ++t) ux[t] = buf[3][t], uy[t] = buf[4][t], uz[t] = buf[5][t];
}

// Mixed precision: positions and weights rounded to float once per call (in `f`), pair
// arithmetic in float, and every kMixedChunk sources the tile's float partial sums are added to
// double accumulators in a fixed order.
constexpr std::ptrdiff_t kMixedChunk = 128;

void TileMixed(const float* HWY_RESTRICT const* f, std::ptrdiff_t source_count, float skip_radius2,
               const double* HWY_RESTRICT tx, const double* HWY_RESTRICT ty,
               const double* HWY_RESTRICT tz, std::ptrdiff_t t0, int count, double* HWY_RESTRICT ux,
               double* HWY_RESTRICT uy, double* HWY_RESTRICT uz) {
  const hn::ScalableTag<float> d;
  using V = hn::Vec<decltype(d)>;
  constexpr int kF = 2;  // float vectors per tile
  const int lanes = static_cast<int>(hn::Lanes(d));
  const int tile = kF * lanes;
  HWY_ALIGN float buf[6][kF * 64 / sizeof(float)];
  double acc[3][kF * 64 / sizeof(float)] = {};
  for (int t = 0; t < tile; ++t) {
    const std::ptrdiff_t src = t0 + (t < count ? t : 0);
    buf[0][t] = static_cast<float>(tx[src]), buf[1][t] = static_cast<float>(ty[src]),
    buf[2][t] = static_cast<float>(tz[src]);
  }
  V px[kF], py[kF], pz[kF];
  for (int v = 0; v < kF; ++v) {
    px[v] = hn::Load(d, buf[0] + v * lanes);
    py[v] = hn::Load(d, buf[1] + v * lanes);
    pz[v] = hn::Load(d, buf[2] + v * lanes);
  }
  const V zero = hn::Zero(d);
  const V skip2 = hn::Set(d, skip_radius2);
  for (std::ptrdiff_t j0 = 0; j0 < source_count; j0 += kMixedChunk) {
    const std::ptrdiff_t j1 = std::min(source_count, j0 + kMixedChunk);
    V ax[kF], ay[kF], az[kF];
    for (int v = 0; v < kF; ++v) ax[v] = ay[v] = az[v] = zero;
    for (std::ptrdiff_t j = j0; j < j1; ++j) {
      const V yx = hn::Set(d, f[0][j]), yy = hn::Set(d, f[1][j]), yz = hn::Set(d, f[2][j]);
      const V wx = hn::Set(d, f[3][j]), wy = hn::Set(d, f[4][j]), wz = hn::Set(d, f[5][j]);
#pragma GCC unroll 8
      for (int v = 0; v < kF; ++v) {
        add_pair(d, px[v], py[v], pz[v], yx, yy, yz, wx, wy, wz, skip2, ax[v], ay[v], az[v]);
      }
    }
    for (int v = 0; v < kF; ++v) {
      hn::Store(ax[v], d, buf[3] + v * lanes);
      hn::Store(ay[v], d, buf[4] + v * lanes);
      hn::Store(az[v], d, buf[5] + v * lanes);
    }
    for (int t = 0; t < tile; ++t) {
      acc[0][t] += buf[3][t];
      acc[1][t] += buf[4][t];
      acc[2][t] += buf[5][t];
    }
  }
  for (int t = 0; t < count; ++t)
    ux[t0 + t] = acc[0][t], uy[t0 + t] = acc[1][t], uz[t0 + t] = acc[2][t];
}

void RangeDouble(const PointStokesletSources& sources, const double* tx, const double* ty,
                 const double* tz, std::ptrdiff_t begin, std::ptrdiff_t end, double* ux, double* uy,
                 double* uz) {
  const std::ptrdiff_t tile =
      kVectors * static_cast<std::ptrdiff_t>(hn::Lanes(hn::ScalableTag<double>()));
  // Source blocks outermost: each block's partial sums are added to the targets' running sums,
  // so the per-target order is still j = 0, 1, ...; tiles keep their sums in (ux, uy, uz).
  for (std::ptrdiff_t j0 = 0; j0 < sources.count; j0 += kSourceBlock) {
    PointStokesletSources block = sources;
    block.x += j0, block.y += j0, block.z += j0, block.wx += j0, block.wy += j0, block.wz += j0;
    block.count = std::min(kSourceBlock, sources.count - j0);
    for (std::ptrdiff_t t0 = begin; t0 < end; t0 += tile) {
      const int n = static_cast<int>(std::min(tile, end - t0));
      if (j0 == 0) {
        TileDouble(block, tx, ty, tz, t0, n, ux + t0, uy + t0, uz + t0);
        continue;
      }
      double sx[64], sy[64], sz[64];
      TileDouble(block, tx, ty, tz, t0, n, sx, sy, sz);
      for (int t = 0; t < n; ++t) ux[t0 + t] += sx[t], uy[t0 + t] += sy[t], uz[t0 + t] += sz[t];
    }
  }
}

void RangeMixed(const float* HWY_RESTRICT const* f, std::ptrdiff_t source_count, float skip_radius2,
                const double* tx, const double* ty, const double* tz, std::ptrdiff_t begin,
                std::ptrdiff_t end, double* ux, double* uy, double* uz) {
  const std::ptrdiff_t tile = 2 * static_cast<std::ptrdiff_t>(hn::Lanes(hn::ScalableTag<float>()));
  for (std::ptrdiff_t t0 = begin; t0 < end; t0 += tile)
    TileMixed(f, source_count, skip_radius2, tx, ty, tz, t0,
              static_cast<int>(std::min(tile, end - t0)), ux, uy, uz);
}

}  // namespace capsflow::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace capsflow {
HWY_EXPORT(RangeDouble);
HWY_EXPORT(RangeMixed);

namespace {
// Targets per OpenMP work item: a multiple of every target's tile (32 on AVX-512), so that the
// tiles, and with them every result, are the same for any thread count. Small and handed out
// dynamically, so that two threads finish together (41 static items of 64 at level 4 left one
// thread 5 % idle).
constexpr std::ptrdiff_t kWorkItem = 32;
}  // namespace

void stokeslet_point_sum_range(const PointStokesletSources& sources, const double* tx,
                               const double* ty, const double* tz, std::ptrdiff_t begin,
                               std::ptrdiff_t end, double* ux, double* uy, double* uz) {
  HWY_DYNAMIC_DISPATCH(RangeDouble)(sources, tx, ty, tz, begin, end, ux, uy, uz);
}

void stokeslet_point_sum(const PointStokesletSources& sources, const double* tx, const double* ty,
                         const double* tz, std::ptrdiff_t target_count, double* ux, double* uy,
                         double* uz) {
  const std::ptrdiff_t tile = kWorkItem;
  const std::ptrdiff_t tiles = (target_count + tile - 1) / tile;
#pragma omp parallel for schedule(dynamic)
  for (std::ptrdiff_t k = 0; k < tiles; ++k) {
    const std::ptrdiff_t begin = k * tile;
    stokeslet_point_sum_range(sources, tx, ty, tz, begin, std::min(target_count, begin + tile), ux,
                              uy, uz);
  }
}

void stokeslet_point_sum_mixed(const PointStokesletSources& sources, const double* tx,
                               const double* ty, const double* tz, std::ptrdiff_t target_count,
                               double* ux, double* uy, double* uz, std::vector<float>& scratch) {
  const std::ptrdiff_t n = sources.count;
  scratch.resize(6 * static_cast<std::size_t>(n));
  const double* in[6] = {sources.x, sources.y, sources.z, sources.wx, sources.wy, sources.wz};
  const float* f[6];
  for (int c = 0; c < 6; ++c) {
    float* out = scratch.data() + c * n;
    for (std::ptrdiff_t j = 0; j < n; ++j) out[j] = static_cast<float>(in[c][j]);
    f[c] = out;
  }
  const std::ptrdiff_t tiles = (target_count + kWorkItem - 1) / kWorkItem;
#pragma omp parallel for schedule(dynamic)
  for (std::ptrdiff_t k = 0; k < tiles; ++k) {
    const std::ptrdiff_t begin = k * kWorkItem;
    HWY_DYNAMIC_DISPATCH(RangeMixed)
    (f, n, static_cast<float>(sources.skip_radius2), tx, ty, tz, begin,
     std::min(target_count, begin + kWorkItem), ux, uy, uz);
  }
}

}  // namespace capsflow
#endif
