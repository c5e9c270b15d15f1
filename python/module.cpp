// The extension module capsflow._capsflow; capsflow/__init__.py re-exports it with a few
// pure-Python helpers (docs/python.md).
#include "base/code_version.hpp"
#include "io/config_error.hpp"
#include "mesh/mesh_error.hpp"
#include "python/bindings.hpp"
#include "run/simulation.hpp"

namespace capsflow::python {

void bind_errors(pybind::module_& m) {
  pybind::register_exception<ConfigError>(m, "ConfigError", PyExc_ValueError);
  pybind::register_exception<MeshError>(m, "MeshError", PyExc_ValueError);
  pybind::register_exception<SimulationDiverged>(m, "SimulationDiverged", PyExc_RuntimeError);
}

}  // namespace capsflow::python

PYBIND11_MODULE(_capsflow, m) {
  namespace cp = capsflow::python;
  m.doc() = "capsflow C++ core (BEM Stokes flow + FEM membrane), see help(capsflow).";
  m.attr("__version__") = capsflow::code_version();
  cp::bind_errors(m);
  cp::bind_mesh(m);
  cp::bind_stokes(m);
  cp::bind_membrane(m);
  cp::bind_model(m);
  cp::bind_simulation(m);
  cp::bind_analysis(m);
  cp::bind_theory(m);
}
