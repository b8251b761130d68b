// approximate(V, F, **options) -> Result: the partition, without the GIL
// but between steps (interrupt.h).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "arrays.h"
#include "hvsa/io.h"
#include "interrupt.h"
#include "bindings.h"
#include "json_to_python.h"
#include "options.h"
#include "proxies_file.h"
#include "report_file.h"
#include "result.h"
#include "thread_limit.h"

namespace py = pybind11;

namespace hvsa::python {
namespace {

py::dict progress_dict(const Progress& p) {
  py::dict d;
  d["phase"] = p.phase;
  d["stage"] = p.stage;
  d["iteration"] = p.iteration;
  d["proxies"] = p.proxies;
  d["energy"] = p.energy;
  d["fraction"] = p.fraction;
  return d;
}

PyResult run(py::handle V, py::handle F, const py::kwargs& keywords) {
  ApproximateCall call = parse_options(keywords);
  Mesh mesh = mesh_from_arrays(V, F);
  // As read_mesh orients a file's faces: arrays from elsewhere may not be.
  orient_consistently(mesh);
  Interrupt interrupt(call.progress);
  call.options.progress = [&interrupt](const Progress& p) { interrupt.step([&] { return progress_dict(p); }); };
  PyResult out;
  nlohmann::json proxies, report;
  std::vector<int> labels;
  {
    py::gil_scoped_release release;
    const ThreadLimit limit(call.threads);
    out.result = approximate(mesh, call.options);
    labels = input_face_labels(mesh, out.result);
    // The CLI's forms, from the same functions as proxies.json and report.json.
    proxies = cli::proxies_json(out.result, labels, call.options)["proxies"];
    report = cli::partition_report(call.options, call.primitives, mesh, out.result);
  }
  out.vertices = mesh.num_vertices();
  out.faces = mesh.num_faces();
  out.labels = int32_array(labels);
  out.labels.attr("setflags")(py::arg("write") = false);  // a copy: writing to it would change nothing
  out.proxies = to_python(proxies);
  out.energy = out.result.energy;
  out.report = to_python(report);
  return out;
}

}  // namespace

void bind_approximate(py::module_& m) {
  py::class_<PyResult>(m, "Result", "A partition by approximate(): labels, proxies, energy, report")
      .def_readonly("labels", &PyResult::labels, "int32 (m,): the region id (0..k-1) of each face of F")
      .def_readonly("proxies", &PyResult::proxies,
                    "one dict per region, as the entries of proxies.json: id, type, parameters, "
                    "normal_flipped, face_count, area, energy, faces")
      .def_readonly("energy", &PyResult::energy,
                    "total energy under the metric of the proxies delivered (each curved one "
                    "refined by distance to its faces)")
      .def_property_readonly("partition_energy", [](const PyResult& r) { return r.result.partition_energy; },
                             "the energy the engine reached with its own fits, before that refinement")
      .def_readonly("report", &PyResult::report,
                    "report.json's parts that apply: mesh, options, phases, energy_per_iteration, "
                    "iterations, converged, teleports, regions_by_type, seconds, ...")
      .def_property_readonly("k", [](const PyResult& r) { return r.result.regions.size(); },
                             "number of regions")
      .def("__repr__", [](const PyResult& r) {
        return "<hvsa.Result: " + std::to_string(r.result.regions.size()) + " regions of " +
               std::to_string(r.faces) + " faces, energy " + py::repr(py::float_(r.energy)).cast<std::string>() +
               ">";
      });
  m.def("approximate", &run, py::arg("V"), py::arg("F"),
        "approximate(V, F, **options) -> Result (see hvsa.approximate)");
}

}  // namespace hvsa::python
