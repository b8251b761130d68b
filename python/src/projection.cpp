// project(V, F, r) -> (V', F): the approximation by vertex projection (paper §4).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "arrays.h"
#include "bindings.h"
#include "hvsa/projection.h"
#include "result_check.h"

namespace py = pybind11;

namespace hvsa::python {

void bind_projection(py::module_& m) {
  m.def(
      "project",
      [](py::handle V, py::handle F, const PyResult& r) {
        const Mesh mesh = mesh_from_arrays(V, F);
        check_matches(mesh, r, "project");
        Mesh projected;
        {
          py::gil_scoped_release release;
          projected = project_vertices(mesh, r.result);
        }
        return py::make_tuple(vertices_array(projected), faces_array(projected));
      },
      py::arg("V"), py::arg("F"), py::arg("r"),
      "project(V, F, r) -> (V2, F2)\n\n"
      "Every vertex moved onto the proxy of each region it belongs to, averaged over those regions "
      "(projected.ply of the CLI); F2 equals F.");
}

}  // namespace hvsa::python
