// read_mesh(path) -> (V, F): the library's reader, without the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "arrays.h"
#include "bindings.h"
#include "hvsa/io.h"

namespace py = pybind11;

namespace hvsa::python {

void bind_mesh_io(py::module_& m) {
  m.def(
      "read_mesh",
      [](py::object path) {
        // str, bytes or os.PathLike, as open() takes them.
        const std::string name = py::module_::import("os").attr("fsdecode")(path).cast<std::string>();
        Mesh mesh;
        {
          py::gil_scoped_release release;
          mesh = read_mesh(name);
        }
        return py::make_tuple(vertices_array(mesh), faces_array(mesh));
      },
      py::arg("path"),
      "read_mesh(path) -> (V, F)\n\n"
      "Reads .off, .obj, .ply or .stl (ASCII or binary): V float64 (n, 3), F int32 (m, 3). Polygons are "
      "triangulated, STL soups welded, faces oriented.\n"
      "Raises hvsa.InputError (a ValueError) naming the file and, where the format has lines, the line.");
}

}  // namespace hvsa::python
