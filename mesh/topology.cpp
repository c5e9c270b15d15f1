#include "mesh/topology.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "mesh/compressed_rows.hpp"
#include "mesh/geometry.hpp"
#include "mesh/mesh_error.hpp"

namespace capsflow {
namespace {

std::string edge_name(int a, int b) {
  return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ")";
}

// The triangles around a manifold node form one closed fan; walk it and check it covers them all.
void check_single_fan(const SurfaceMesh& mesh, int node, const int* tris, int count) {
  if (count < 3)
    throw MeshError("non-manifold node " + std::to_string(node) + ": only " +
                    std::to_string(count) + " incident triangles");
  auto next_of = [&](int t) {  // the node following `node` in triangle t
    for (int j = 0; j < 3; ++j)
      if (mesh.triangles(j, t) == node) return mesh.triangles((j + 1) % 3, t);
    return -1;
  };
  auto prev_of = [&](int t) {
    for (int j = 0; j < 3; ++j)
      if (mesh.triangles(j, t) == node) return mesh.triangles((j + 2) % 3, t);
    return -1;
  };
  int visited = 1;
  int current = tris[0];
  while (true) {
    const int across = next_of(current);
    int following = -1;
    for (int i = 0; i < count; ++i)
      if (prev_of(tris[i]) == across) following = tris[i];
    if (following == tris[0] || following < 0) break;
    current = following;
    if (++visited > count) break;
  }
  if (visited != count) {
    throw MeshError("non-manifold node " + std::to_string(node) +
                    ": its triangles form more than one fan");
  }
}

}  // namespace

MeshTopology build_topology(const SurfaceMesh& mesh) {
  const int n = static_cast<int>(mesh.node_count());
  const int m = static_cast<int>(mesh.triangle_count());
  // Directed half-edges (a -> b) with their triangle; a closed, oriented manifold has each
  // undirected edge exactly once in each direction.
  std::map<std::pair<int, int>, int> half_edges;
  for (int t = 0; t < m; ++t) {
    for (int j = 0; j < 3; ++j) {
      const int a = mesh.triangles(j, t), b = mesh.triangles((j + 1) % 3, t);
      if (!half_edges.emplace(std::make_pair(a, b), t).second) {
        throw MeshError(edge_name(a, b) +
                        " is used twice in the same direction: the surface is "
                        "non-manifold or inconsistently oriented");
      }
    }
  }
  MeshTopology topo;
  std::vector<std::array<int, 4>> edge_rows;
  for (const auto& [ab, t] : half_edges) {
    const auto [a, b] = ab;
    const auto twin = half_edges.find({b, a});
    if (twin == half_edges.end()) {
      throw MeshError(edge_name(a, b) + " has only one triangle: the surface is not closed");
    }
    if (a < b) edge_rows.push_back({a, b, t, twin->second});
  }
  topo.edges.resize(2, static_cast<Eigen::Index>(edge_rows.size()));
  topo.edge_triangles.resize(2, static_cast<Eigen::Index>(edge_rows.size()));
  for (std::size_t e = 0; e < edge_rows.size(); ++e) {
    const auto i = static_cast<Eigen::Index>(e);
    topo.edges.col(i) << edge_rows[e][0], edge_rows[e][1];
    topo.edge_triangles.col(i) << edge_rows[e][2], edge_rows[e][3];
  }
  std::vector<std::pair<int, int>> node_tri, node_nbr;
  for (int t = 0; t < m; ++t)
    for (int j = 0; j < 3; ++j) node_tri.emplace_back(mesh.triangles(j, t), t);
  for (const auto& row : edge_rows) {
    node_nbr.emplace_back(row[0], row[1]);
    node_nbr.emplace_back(row[1], row[0]);
  }
  compress_rows(node_tri, n, topo.node_triangle_offsets, topo.node_triangles);
  compress_rows(node_nbr, n, topo.node_neighbour_offsets, topo.node_neighbours);
  for (int i = 0; i < n; ++i) {
    const int begin = topo.node_triangle_offsets[i];
    check_single_fan(mesh, i, topo.node_triangles.data() + begin,
                     topo.node_triangle_offsets[i + 1] - begin);
  }
  return topo;
}

void validate_closed_surface(const SurfaceMesh& mesh) {
  if (mesh.node_count() < 4 || mesh.triangle_count() < 4) {
    throw MeshError("a closed surface needs at least 4 nodes and 4 triangles");
  }
  for (Eigen::Index i = 0; i < mesh.node_count(); ++i) {
    if (!mesh.nodes.col(i).allFinite()) {
      throw MeshError("node " + std::to_string(i) + " has a non-finite (NaN or inf) coordinate");
    }
  }
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t) {
    for (int j = 0; j < 3; ++j) {
      const int v = mesh.triangles(j, t);
      if (v < 0 || v >= mesh.node_count()) {
        throw MeshError("triangle " + std::to_string(t) + " refers to node " + std::to_string(v) +
                        ", outside [0, " + std::to_string(mesh.node_count() - 1) + "]");
      }
    }
  }
  const Eigen::VectorXd areas = triangle_areas(mesh);
  const double mean_area = areas.mean();
  for (Eigen::Index t = 0; t < mesh.triangle_count(); ++t) {
    if (!(areas[t] > 1e-12 * mean_area)) {
      throw MeshError("triangle " + std::to_string(t) + " is degenerate (zero area)");
    }
  }
  build_topology(mesh);
  if (!(enclosed_volume(mesh) > 0.0)) {
    throw MeshError(
        "the surface is inverted: its triangles are ordered clockwise seen from "
        "outside (enclosed volume <= 0)");
  }
}

}  // namespace capsflow
