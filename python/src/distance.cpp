// distance(VA, FA, VB, FB, samples=...) -> dict: `hvsa distance`'s JSON
// (but the file names), from the same function.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <chrono>

#include "arrays.h"
#include "bindings.h"
#include "distance_file.h"
#include "hvsa/distance.h"
#include "hvsa/errors.h"
#include "json_to_python.h"
#include "thread_limit.h"

namespace py = pybind11;

namespace hvsa::python {
namespace {

// measure_distance's own check, here so that the message names the arrays.
void require_area(const Mesh& mesh, const std::string& what) {
  for (double area : face_areas(mesh))
    if (area > 0) return;
  throw InputError(what + ": mesh has no face of positive area");
}

py::object run(py::handle VA, py::handle FA, py::handle VB, py::handle FB, long long samples,
               std::uint64_t seed, int threads) {
  if (samples < 0 || samples > 100000000)
    throw UsageError("samples must be in 0..100000000 (got " + std::to_string(samples) + ")");
  const Mesh a = mesh_from_arrays(VA, FA, "VA", "FA");
  const Mesh b = mesh_from_arrays(VB, FB, "VB", "FB");
  require_area(a, "VA, FA");
  require_area(b, "VB, FB");
  DistanceOptions options;
  options.samples = static_cast<std::size_t>(samples);
  options.seed = seed;
  nlohmann::ordered_json report;
  {
    py::gil_scoped_release release;
    const ThreadLimit limit(threads);
    const auto start = std::chrono::steady_clock::now();
    report = cli::distance_json(measure_distance(a, b, options));
    report["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return to_python(report);
}

}  // namespace

void bind_distance(py::module_& m) {
  m.def("distance", &run, py::arg("VA"), py::arg("FA"), py::arg("VB"), py::arg("FB"), py::kw_only(),
        py::arg("samples") = static_cast<long long>(DistanceOptions{}.samples),
        py::arg("seed") = DistanceOptions{}.seed, py::arg("threads") = 0,
        "distance(VA, FA, VB, FB, *, samples=200000, seed=0, threads=0) -> dict (see hvsa.distance)");
}

}  // namespace hvsa::python
