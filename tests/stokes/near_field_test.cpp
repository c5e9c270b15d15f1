// The near field's vectorised sums (stokes/near_field.hpp, stokes/polar_rule.hpp) against plain
// scalar forms, at every instruction set Highway dispatches to: the blended point sum over ranges
// of a point set, the flat-piece sum that expands pieces into Radon's 7 points in the vector unit
// (against a loop with exact sqrt and division; points outside the ball and on the target itself
// contribute nothing), and the polar rule of the singular elements (against the scalar blocks of
// element_integrals.hpp, with rays inside and leaving the blending ball).
#include "stokes/near_field.hpp"

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cmath>
#include <random>
#include <vector>

#include "stokes/element_integrals.hpp"
#include "stokes/triangle_quadrature.hpp"
#include "tests/support/simd_targets.hpp"

namespace capsflow {
namespace {

using testing::available_targets;
using testing::force_target;

// psi G f summed the plain way (element_integrals.hpp's blend_weight, stokeslet.hpp).
Vec3 reference_term(const Vec3& x, const Vec3& y, const Vec3& f, double inv_rho2) {
  const Vec3 r = x - y;
  const double r2 = r.squaredNorm();
  if (r2 * inv_rho2 <= kCoincidentPoint) return Vec3::Zero();
  const double psi = blend_weight(r2, inv_rho2);
  if (psi == 0.0) return Vec3::Zero();
  const double d = std::sqrt(r2);
  return psi * (f / d + r * r.dot(f) / (d * d * d));
}

double relative_error(const std::array<double, 3>& u, const Vec3& ref) {
  return (Vec3(u[0], u[1], u[2]) - ref).norm() / ref.norm();
}

// Random flat pieces around the origin (some reaching past rho = 1), one with a corner on the
// target, whose Radon points then lie near it but not on it.
struct Pieces {
  std::vector<double> values;
  int count = 0;
};

Pieces random_pieces(int count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> centre(-0.9, 0.9), corner(-0.15, 0.15), density(-1.0, 1.0);
  Pieces p;
  for (int n = 0; n < count; ++n) {
    const Vec3 c(centre(rng), centre(rng), centre(rng));
    for (int k = 0; k < 3; ++k) {
      const Vec3 v =
          n == 0 && k == 0 ? Vec3::Zero() : Vec3(c + Vec3(corner(rng), corner(rng), corner(rng)));
      for (int i = 0; i < 3; ++i) p.values.push_back(v[i]);
    }
    for (int k = 0; k < 9; ++k) p.values.push_back(density(rng));
    ++p.count;
  }
  return p;
}

TEST(NearField, FlatPieceSumMatchesPlainLoopAtEveryDispatchedInstructionSet) {
  const Pieces pieces = random_pieces(157, 5);
  const TriangleRule7& rule = radon_rule7();
  const Vec3 x = Vec3::Zero();
  const double inv_rho2 = 1.0;
  Vec3 ref = Vec3::Zero();
  for (int n = 0; n < pieces.count; ++n) {
    const double* c = pieces.values.data() + PieceBuffer::kPieceValues * n;
    for (int q = 0; q < 7; ++q) {
      const auto& l = rule.barycentric[q];
      Vec3 y = Vec3::Zero(), f = Vec3::Zero();
      for (int k = 0; k < 3; ++k) {
        y += l[k] * Vec3(c[3 * k], c[3 * k + 1], c[3 * k + 2]);
        f += l[k] * Vec3(c[9 + 3 * k], c[10 + 3 * k], c[11 + 3 * k]);
      }
      ref += reference_term(x, y, rule.weights[q] * f, inv_rho2);
    }
  }
  const std::vector<std::int64_t> targets = available_targets();
  ASSERT_FALSE(targets.empty());
  for (std::int64_t target : targets) {
    force_target(target);
    const auto u =
        flat_piece_sum(pieces.values.data(), pieces.count, x.x(), x.y(), x.z(), inv_rho2);
    EXPECT_LT(relative_error(u, ref), 1e-14) << hwy::TargetName(target);
  }
  hwy::DisableTargets(0);
}

TEST(NearField, BlendedPointSumMatchesPlainLoopOverRangesAtEveryDispatchedInstructionSet) {
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  const int n = 203;  // ranges end at no multiple of a vector width
  std::vector<double> px, py, pz, fx, fy, fz;
  for (int i = 0; i < n + PointBuffer::kPad; ++i) {
    const bool pad = i >= n;
    px.push_back(pad ? 0.0 : u(rng)), py.push_back(pad ? 0.0 : u(rng)),
        pz.push_back(pad ? 0.0 : u(rng));
    fx.push_back(pad ? 0.0 : u(rng)), fy.push_back(pad ? 0.0 : u(rng)),
        fz.push_back(pad ? 0.0 : u(rng));
  }
  px[17] = py[17] = pz[17] = 0.25;  // on the target: skipped
  const Vec3 x(0.25, 0.25, 0.25);
  const double inv_rho2 = 1.0 / 0.81;
  const std::array<PointRange, 3> ranges{PointRange{0, 41}, PointRange{50, 51}, PointRange{77, n}};
  Vec3 ref = Vec3::Zero();
  for (const PointRange& r : ranges)
    for (int i = r.begin; i < r.end; ++i)
      ref += reference_term(x, Vec3(px[i], py[i], pz[i]), Vec3(fx[i], fy[i], fz[i]), inv_rho2);
  const BlendedPoints points{px.data(), py.data(), pz.data(), fx.data(), fy.data(), fz.data()};
  for (std::int64_t target : available_targets()) {
    force_target(target);
    const auto sum = blended_point_sum(points, ranges.data(), 3, x.x(), x.y(), x.z(), inv_rho2);
    EXPECT_LT(relative_error(sum, ref), 1e-14) << hwy::TargetName(target);
  }
  hwy::DisableTargets(0);
}

TEST(NearField, MixedBlendedPointSumAgreesWithDoubleToSinglePrecisionAtEveryInstructionSet) {
  // Enough points for several flushes of the float sums (128 vectors each), ranges ending at no
  // multiple of a vector width, one point on the target (skipped in float too).
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  const int n = 6007;
  std::array<std::vector<double>, 6> v;
  std::array<std::vector<float>, 6> f;
  for (int c = 0; c < 6; ++c) {
    for (int i = 0; i < n; ++i) v[c].push_back(u(rng));
    for (int i = 0; i < n; ++i) f[c].push_back(static_cast<float>(v[c][i]));
    f[c].resize(n + kMixedPointPad, 0.0f);
  }
  const Vec3 x(0.25, 0.25, 0.25);
  for (int c = 0; c < 3; ++c) v[c][17] = 0.25, f[c][17] = 0.25f;
  const double inv_rho2 = 1.0 / 0.81;
  const std::array<PointRange, 3> ranges{PointRange{0, 41}, PointRange{50, 51}, PointRange{77, n}};
  Vec3 ref = Vec3::Zero();
  for (const PointRange& r : ranges)
    for (int i = r.begin; i < r.end; ++i)
      ref += reference_term(x, Vec3(v[0][i], v[1][i], v[2][i]), Vec3(v[3][i], v[4][i], v[5][i]),
                            inv_rho2);
  const BlendedPointsMixed points{f[0].data(), f[1].data(), f[2].data(),
                                  f[3].data(), f[4].data(), f[5].data()};
  for (std::int64_t target : available_targets()) {
    force_target(target);
    const auto sum =
        blended_point_sum_mixed(points, ranges.data(), 3, x.x(), x.y(), x.z(), inv_rho2);
    // Float rounding of the inputs and the pair arithmetic, the far field's mixed bound; measured
    // 0.8e-7 to 2.5e-7.
    EXPECT_LT(relative_error(sum, ref), 1e-6) << hwy::TargetName(target);
    EXPECT_GT(relative_error(sum, ref), 1e-12) << hwy::TargetName(target) << ": not float";
  }
  hwy::DisableTargets(0);
}

TEST(NearField, BlockSumsDoNotDependOnTheBlocksOutsideTheBallAtEveryInstructionSet) {
  // Blocks of 16 points clustered around random centres, more than one 128-vector float group
  // (2,048 points at 16 lanes): the sums over the blocks that hold a point inside the ball and
  // over those plus every other block in between (adding exact zeros) agree bit for bit, in
  // double and in mixed precision (near_neighbour_lists.hpp relies on it).
  constexpr int kBlock = 16;
  const int blocks = 400;
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> centre(-1.6, 1.6), offset(-0.05, 0.05), u(-1.0, 1.0);
  std::array<std::vector<double>, 6> v;
  for (int b = 0; b < blocks; ++b) {
    const Vec3 c(centre(rng), centre(rng), centre(rng));
    for (int i = 0; i < kBlock; ++i) {
      for (int d = 0; d < 3; ++d) v[d].push_back(c[d] + offset(rng));
      for (int d = 3; d < 6; ++d) v[d].push_back(u(rng));
    }
  }
  std::array<std::vector<float>, 6> f;
  for (int c = 0; c < 6; ++c) {
    for (double value : v[c]) f[c].push_back(static_cast<float>(value));
    f[c].resize(v[c].size() + kMixedPointPad, 0.0f);
  }
  const Vec3 x(0.1, -0.2, 0.3);
  const double inv_rho2 = 1.0 / 0.81;
  std::vector<PointRange> needed, spanning;
  Vec3 ref = Vec3::Zero();
  for (int b = 0; b < blocks; ++b) {
    bool inside = false;
    for (int i = b * kBlock; i < (b + 1) * kBlock; ++i) {
      const Vec3 y(v[0][i], v[1][i], v[2][i]);
      inside = inside || (y - x).squaredNorm() * inv_rho2 < 1.0;
      ref += reference_term(x, y, Vec3(v[3][i], v[4][i], v[5][i]), inv_rho2);
    }
    if (!inside) continue;
    if (!needed.empty() && needed.back().end == b * kBlock) {
      needed.back().end += kBlock;
    } else {
      needed.push_back({b * kBlock, (b + 1) * kBlock});
    }
  }
  ASSERT_GT(needed.size(), 10u);
  spanning.push_back({needed.front().begin, needed.back().end});
  const BlendedPoints points{v[0].data(), v[1].data(), v[2].data(),
                             v[3].data(), v[4].data(), v[5].data()};
  const BlendedPointsMixed mixed{f[0].data(), f[1].data(), f[2].data(),
                                 f[3].data(), f[4].data(), f[5].data()};
  const int n_needed = static_cast<int>(needed.size());
  for (std::int64_t target : available_targets()) {
    force_target(target);
    const auto a =
        blended_point_sum(points, needed.data(), n_needed, x.x(), x.y(), x.z(), inv_rho2);
    const auto b = blended_point_sum(points, spanning.data(), 1, x.x(), x.y(), x.z(), inv_rho2);
    EXPECT_EQ(a, b) << hwy::TargetName(target);
    EXPECT_LT(relative_error(a, ref), 1e-14) << hwy::TargetName(target);
    const auto am =
        blended_block_sum_mixed(mixed, needed.data(), n_needed, x.x(), x.y(), x.z(), inv_rho2);
    const auto bm =
        blended_block_sum_mixed(mixed, spanning.data(), 1, x.x(), x.y(), x.z(), inv_rho2);
    EXPECT_EQ(am, bm) << hwy::TargetName(target);
    EXPECT_LT(relative_error(am, ref), 1e-6) << hwy::TargetName(target);
  }
  hwy::DisableTargets(0);
}

TEST(NearField, PolarRuleMatchesScalarBlocksAtEveryDispatchedInstructionSet) {
  const Vec3 a(0.1, -0.2, 0.3), b(1.3, 0.1, 0.2), c(0.4, 0.9, -0.1);
  const Vec3 fa(1.0, -0.5, 0.2), fb(0.3, 0.8, -1.1), fc(-0.7, 0.4, 0.6);
  const ElementQuadratureOptions options;
  // rho = 0: no blending; 3: every ray from a inside the ball (closed-form moments); 1.225: the
  // rays towards c (|c - a| = 1.21) inside, those towards b (1.24) leaving it (Gauss moments);
  // 0.9: every ray leaving it.
  for (const double rho : {0.0, 3.0, 1.225, 0.9}) {
    const ElementBlocks blocks = stokeslet_element_singular(0, a, b, c, options, rho);
    Vec3 ref = Vec3::Zero();
    for (int k = 0; k < 3; ++k) {
      const Vec3& f = k == 0 ? fa : k == 1 ? fb : fc;
      const auto g = sym3_apply(blocks[k], f.x(), f.y(), f.z());
      ref += Vec3(g[0], g[1], g[2]);
    }
    for (std::int64_t target : available_targets()) {
      force_target(target);
      const Vec3 u = stokeslet_element_apply_singular(0, a, b, c, fa, fb, fc, options, rho);
      EXPECT_LT((u - ref).norm(), 1e-14 * ref.norm()) << hwy::TargetName(target) << ", rho " << rho;
    }
    hwy::DisableTargets(0);
  }
}

}  // namespace
}  // namespace capsflow
