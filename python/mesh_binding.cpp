// Meshes: SurfaceMesh with its geometry (mesh/geometry.hpp), generators and OFF/OBJ files.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "membrane/dual_areas.hpp"
#include "mesh/geometry.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/isotropic_spheroid.hpp"
#include "mesh/mesh_io.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/point_surface_distance.hpp"
#include "mesh/topology.hpp"
#include "python/bindings.hpp"
#include "python/numpy_arrays.hpp"
#include "stokes/uniform_pressure.hpp"

namespace capsflow::python {

namespace {

void check_level(int level, int max_level) {
  if (level < 0 || level > max_level) {
    throw py::value_error("level must be in [0, " + std::to_string(max_level) + "], got " +
                          std::to_string(level));
  }
}

}  // namespace

void bind_mesh(py::module_& m) {
  py::class_<SurfaceMesh>(m, "SurfaceMesh", R"doc(
A closed triangulated surface (mesh/surface_mesh.hpp).

nodes:     float64 array (3, N), column i = node i (dimensionless, lengths in a_c).
triangles: int32 array (3, M), counter-clockwise seen from outside, so that
           (x1 - x0) x (x2 - x0) points along the outward normal.

Both properties are views of the C++ storage (no copy); `nodes` is writable in place and can be
replaced by an array of the same shape. Construct from arrays with SurfaceMesh(nodes, triangles),
which checks shapes, dtypes, indices and that the surface is closed and consistently oriented
(MeshError otherwise), or use icosphere / prolate_spheroid / read_mesh.)doc")
      .def(py::init([](const py::object& nodes, const py::object& triangles, bool validate) {
             SurfaceMesh mesh;
             mesh.nodes = to_points(nodes, "nodes");
             mesh.triangles = to_triangles(triangles, "triangles", mesh.nodes.cols());
             if (validate) validate_closed_surface(mesh);
             return mesh;
           }),
           py::arg("nodes"), py::arg("triangles"), py::arg("validate") = true)
      .def_property(
          "nodes",
          [](py::object self) {
            auto& mesh = self.cast<SurfaceMesh&>();
            return view_points(mesh.nodes.data(), mesh.nodes.cols(), self, true);
          },
          [](SurfaceMesh& mesh, const py::object& nodes) {
            // Copy-assign into the existing buffer (same size: no reallocation), so that views
            // handed out before stay valid.
            const Eigen::Matrix3Xd replacement = to_points(nodes, "nodes", mesh.nodes.cols());
            mesh.nodes = replacement;
          },
          "Node positions, float64 (3, N) view (writable).")
      .def_property_readonly(
          "triangles",
          [](py::object self) {
            auto& mesh = self.cast<SurfaceMesh&>();
            return view_triangles(mesh.triangles.data(), mesh.triangles.cols(), self);
          },
          "Triangle node indices, int32 (3, M) read-only view.")
      .def_property_readonly("node_count", &SurfaceMesh::node_count)
      .def_property_readonly("triangle_count", &SurfaceMesh::triangle_count)
      .def(
          "copy", [](const SurfaceMesh& mesh) { return SurfaceMesh(mesh); }, "A deep copy.")
      .def("__copy__", [](const SurfaceMesh& mesh) { return SurfaceMesh(mesh); })
      .def("__deepcopy__", [](const SurfaceMesh& mesh, py::dict) { return SurfaceMesh(mesh); })
      .def("validate", &validate_closed_surface,
           "Raises MeshError unless the surface is closed, manifold and consistently oriented.")
      .def("surface_area", &surface_area, "Total area, sum of the flat triangles' areas.")
      .def("volume", &enclosed_volume,
           "Enclosed volume of the polyhedron (signed tetrahedra; positive for outward triangles).")
      .def(
          "signed_distance",
          [](const SurfaceMesh& mesh, const py::handle& point) {
            return signed_distance_inside(mesh, to_vec3(point, "point"));
          },
          py::arg("point"),
          "Distance from the point to the nearest point of the polyhedron, positive inside, "
          "negative outside.")
      .def(
          "volume_centre", [](const SurfaceMesh& mesh) { return to_numpy(volume_centre(mesh)); },
          "Volume centre r_c = (1/V) int_V x dV, exact for the polyhedron (docs/model.md §6), "
          "shape (3,).")
      .def(
          "triangle_areas", [](const SurfaceMesh& mesh) { return to_numpy(triangle_areas(mesh)); },
          "Area of every triangle, shape (M,).")
      .def(
          "triangle_normals",
          [](const SurfaceMesh& mesh) { return to_numpy(triangle_normals(mesh)); },
          "Unit outward normal of every triangle, shape (3, M).")
      .def(
          "nodal_areas", [](const SurfaceMesh& mesh) { return to_numpy(nodal_areas(mesh)); },
          "Barycentric nodal areas A_i = sum of 1/3 of the incident triangle areas (the integral "
          "of\n"
          "the hat function; what the BEM uses), shape (N,).")
      .def(
          "normal_integrals",
          [](const SurfaceMesh& mesh) {
            Eigen::Matrix3Xd n;
            nodal_normal_integrals(mesh, n);
            return to_numpy(std::move(n));
          },
          "N_i = int phi_i n dS = (1/3) sum of A n over the incident triangles, shape (3, N); on "
          "a\n"
          "closed polyhedron also the volume's gradient dV/dx_i.")
      .def(
          "dual_nodal_areas",
          [](const SurfaceMesh& mesh) { return to_numpy(dual_nodal_areas(mesh)); },
          "Circumcentric (Voronoi) dual areas (Meyer et al. 2003, Eq. 7), shape (N,).")
      .def(
          "volume_second_moment",
          [](const SurfaceMesh& mesh) {
            return to_numpy(Eigen::MatrixXd(volume_second_moment(mesh)));
          },
          "M = int_V (x - r_c)(x - r_c)^T dV, shape (3, 3).")
      .def("taylor_parameter", &taylor_parameter,
           "Taylor deformation D = (L - B)/(L + B) of the inertia-equivalent ellipsoid (semi-axes\n"
           "sqrt(5 m_i / V), m_i the eigenvalues of the volume second moment).")
      .def(
          "inertia_ellipsoid",
          [](const SurfaceMesh& mesh) {
            const InertiaEllipsoid e = inertia_ellipsoid(mesh);
            return py::make_tuple(to_numpy(Eigen::Vector3d(e.semi_axes)),
                                  to_numpy(Eigen::MatrixXd(e.directions)));
          },
          "(semi_axes ascending (3,), directions as columns (3, 3)) of the inertia-equivalent "
          "ellipsoid.")
      .def(
          "quality",
          [](const SurfaceMesh& mesh) {
            const MeshQuality q = mesh_quality(mesh);
            py::dict d;
            d["min_angle_deg"] = q.min_angle_deg;
            d["max_edge_ratio"] = q.max_edge_ratio;
            d["min_edge_length"] = q.min_edge_length;
            d["max_edge_length"] = q.max_edge_length;
            return d;
          },
          "Element quality: smallest angle (deg), largest edge ratio within a triangle, edge "
          "lengths.")
      .def(
          "write",
          [](const SurfaceMesh& mesh, const std::filesystem::path& path) {
            write_mesh(mesh, path);
          },
          py::arg("path"), "Writes an .off or .obj file atomically, full double precision.")
      .def("__repr__", [](const SurfaceMesh& mesh) {
        return "<capsflow.SurfaceMesh nodes=" + std::to_string(mesh.node_count()) +
               " triangles=" + std::to_string(mesh.triangle_count()) + ">";
      });

  m.def(
      "icosphere",
      [](int level, double radius, const py::object& centre) {
        check_level(level, 7);
        if (!(radius > 0.0)) throw py::value_error("radius must be > 0");
        return icosphere(level, radius, to_vec3(centre, "centre"));
      },
      py::arg("level"), py::arg("radius") = 1.0, py::arg("centre") = py::make_tuple(0.0, 0.0, 0.0),
      R"doc(Icosahedron subdivided `level` times (0..7), nodes projected onto the sphere of `radius`
about `centre`. Level L has 20*4^L triangles and 10*4^L + 2 nodes (level 2: 320/162, the paper's
rigid sphere; level 4: 5,120/2,562, the paper's membrane).)doc");
  m.def(
      "prolate_spheroid",
      [](int level, double aspect, const std::string& axis) {
        check_level(level, 7);
        if (!(aspect >= 1.0)) throw py::value_error("aspect must be >= 1");
        return prolate_spheroid(level, aspect, parse_axis(axis));
      },
      py::arg("level"), py::arg("aspect"), py::arg("axis") = "z",
      R"doc(Prolate spheroid with semi-axes (a1, a2, a2), a1/a2 = aspect >= 1, a1 along `axis`
("x", "y" or "z"), scaled to unit characteristic length (a1 a2^2)^(1/3) = 1
(docs/model.md §1).)doc");
  m.def(
      "isotropic_prolate_spheroid",
      [](int level, double aspect, const std::string& axis, double ring_gap) {
        check_level(level, 7);
        if (!(aspect >= 1.0)) throw py::value_error("aspect must be >= 1");
        return isotropic_prolate_spheroid(level, aspect, parse_axis(axis), ring_gap);
      },
      py::arg("level"), py::arg("aspect"), py::arg("axis") = "z", py::arg("ring_gap") = 0.0,
      R"doc(The same spheroid meshed with near-equilateral triangles of one size, about as many
nodes as the icosphere of the level (mesh/isotropic_spheroid.hpp; the mesh.membrane_mesh =
"isotropic" of a run). With 0 < ring_gap < 1 the circles |xi| = ring_gap a1 fall midway between
two rings (a run passes its capsule.spring_band).)doc");
  m.def(
      "spheroid_axes",
      [](double aspect) {
        const SpheroidAxes a = spheroid_axes(aspect);
        return py::make_tuple(a.major, a.minor);
      },
      py::arg("aspect"), "(a1, a2) of the unit-volume-equivalent spheroid with a1/a2 = aspect.");
  m.def("read_mesh", &read_mesh, py::arg("path"),
        "Reads an OFF or OBJ surface (by extension) and validates it (MeshError naming file and "
        "line).");
  m.def("write_mesh", &write_mesh, py::arg("mesh"), py::arg("path"),
        "Writes an .off or .obj file atomically, full double precision.");
}

}  // namespace capsflow::python
