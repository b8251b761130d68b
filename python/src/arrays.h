// numpy arrays in and out: V (n, 3) float64, F (m, 3) int32, checked before
// the library sees them so that a bad array is a Python exception.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <string>
#include <vector>

#include "hvsa/mesh.h"

namespace hvsa::python {

namespace py = pybind11;

/// The mesh of V (anything numpy reads as real numbers, shape (n, 3)) and
/// F (integers, shape (m, 3), each in [0, n)), named `v_name` and `f_name`
/// in errors. \throw TypeError for a wrong dtype, ValueError for a wrong
/// shape, an index out of range or a coordinate that is not finite.
Mesh mesh_from_arrays(py::handle V, py::handle F, const std::string& v_name = "V",
                      const std::string& f_name = "F");

/// (#V, 3) float64 and (#F, 3) int32 copies.
py::array_t<double> vertices_array(const Mesh& mesh);
py::array_t<std::int32_t> faces_array(const Mesh& mesh);
py::array_t<std::int32_t> int32_array(const std::vector<int>& values);

}  // namespace hvsa::python
