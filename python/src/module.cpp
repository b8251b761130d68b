// hvsa._hvsa: the compiled half of the package hvsa (python/hvsa/__init__.py
// re-exports it with the documentation).
#include "bindings.h"

PYBIND11_MODULE(_hvsa, m) {
  m.doc() = "Hybrid Variational Surface Approximation (the compiled part of the package hvsa)";
  hvsa::python::bind_errors(m);
  hvsa::python::bind_mesh_io(m);
  hvsa::python::bind_options(m);
  hvsa::python::bind_approximate(m);
  hvsa::python::bind_projection(m);
  hvsa::python::bind_remesh(m);
  hvsa::python::bind_distance(m);
}
