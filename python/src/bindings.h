// The parts of the module hvsa._hvsa: each file binds one concept.
#pragma once
#include <pybind11/pybind11.h>

namespace hvsa::python {

void bind_errors(pybind11::module_& m);       // errors.cpp: hvsa.Error and its kinds
void bind_mesh_io(pybind11::module_& m);      // mesh_io.cpp: read_mesh
void bind_options(pybind11::module_& m);      // options.cpp: approximate()'s keywords
void bind_approximate(pybind11::module_& m);  // approximate.cpp: approximate, Result
void bind_projection(pybind11::module_& m);   // projection.cpp: project
void bind_remesh(pybind11::module_& m);       // remesh.cpp: remesh
void bind_distance(pybind11::module_& m);     // distance.cpp: distance

}  // namespace hvsa::python
