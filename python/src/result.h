// What approximate() returns: the partition in Python form (labels,
// proxies, energy, report) and the library's Result, which project() and
// remesh() take back.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "hvsa/approximate.h"

namespace hvsa::python {

struct PyResult {
  Result result;
  std::size_t vertices = 0, faces = 0;  ///< of the mesh it partitions
  pybind11::array_t<std::int32_t> labels;
  pybind11::list proxies;
  double energy = 0;
  pybind11::dict report;
};

}  // namespace hvsa::python
