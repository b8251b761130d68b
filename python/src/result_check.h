// project() and remesh() take a Result back with the mesh it partitions.
#pragma once
#include <pybind11/pybind11.h>
#include <string>

#include "hvsa/mesh.h"
#include "result.h"

namespace hvsa::python {

/// \throw ValueError when `mesh` has not as many faces as the partitioned one.
inline void check_matches(const Mesh& mesh, const PyResult& r, const char* function) {
  if (mesh.num_faces() != r.faces)
    throw pybind11::value_error(std::string(function) + "(): r partitions a mesh of " + std::to_string(r.faces) +
                                " faces, F has " + std::to_string(mesh.num_faces()) + " rows");
}

}  // namespace hvsa::python
