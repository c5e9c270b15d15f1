#include "mesh/delaunay_flips.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>

#include "mesh/mesh_error.hpp"

namespace capsflow {
namespace {

constexpr int kMaxSweeps = 100;

// The angle at c of the triangle (a, b, c).
double angle_at(const Vec3& c, const Vec3& a, const Vec3& b) {
  const Vec3 u = a - c, v = b - c;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace

int make_delaunay_by_flips(SurfaceMesh& mesh) {
  const std::int64_t n = mesh.node_count();
  Eigen::Matrix3Xi& t = mesh.triangles;
  // Directed edge a -> b (a * n + b) to the triangle that holds it in its counter-clockwise order.
  std::unordered_map<std::int64_t, int> owner;
  owner.reserve(3 * static_cast<std::size_t>(t.cols()));
  const auto key = [n](int a, int b) { return a * n + b; };
  for (int j = 0; j < t.cols(); ++j)
    for (int k = 0; k < 3; ++k) owner[key(t(k, j), t((k + 1) % 3, j))] = j;
  int flips = 0;
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    int flips_this_sweep = 0;
    for (int j = 0; j < t.cols(); ++j) {
      for (int k = 0; k < 3; ++k) {
        const int a = t(k, j), b = t((k + 1) % 3, j), c = t((k + 2) % 3, j);
        const auto across = owner.find(key(b, a));
        if (across == owner.end()) throw MeshError("make_delaunay_by_flips: the surface is open");
        const int s = across->second;
        int d = -1;
        for (int m = 0; m < 3; ++m)
          if (t(m, s) != a && t(m, s) != b) d = t(m, s);
        const auto x = [&](int i) -> Vec3 { return mesh.nodes.col(i); };
        if (angle_at(x(c), x(a), x(b)) + angle_at(x(d), x(a), x(b)) <= std::numbers::pi + 1e-12)
          continue;
        if (owner.count(key(c, d)) || owner.count(key(d, c))) continue;
        // abc and bad become adc and dbc: the quad a -> d -> b -> c keeps its orientation.
        t.col(j) << a, d, c;
        t.col(s) << d, b, c;
        owner.erase(key(a, b));
        owner.erase(key(b, a));
        owner[key(a, d)] = j;
        owner[key(d, c)] = j;
        owner[key(c, a)] = j;
        owner[key(d, b)] = s;
        owner[key(b, c)] = s;
        owner[key(c, d)] = s;
        ++flips_this_sweep;
        break;  // triangle j changed: its other edges are seen in the next sweep
      }
    }
    flips += flips_this_sweep;
    if (flips_this_sweep == 0) return flips;
  }
  throw MeshError("make_delaunay_by_flips: flips did not settle after " +
                  std::to_string(kMaxSweeps) + " sweeps");
}

}  // namespace capsflow
