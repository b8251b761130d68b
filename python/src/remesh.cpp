// remesh(V, F, r, faces=...) -> dict: the structure-preserving remesh
// (paper §4), remeshed.ply of the CLI, with the CLI's defaults and spellings.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>

#include "arrays.h"
#include "hvsa/io.h"
#include "interrupt.h"
#include "bindings.h"
#include "hvsa/errors.h"
#include "hvsa/remesh.h"
#include "json_to_python.h"
#include "report_file.h"
#include "result_check.h"
#include "thread_limit.h"

namespace py = pybind11;

namespace hvsa::python {
namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw UsageError(what);
}

// faces: "auto" (16 per proxy, as the CLI) or a count >= 1.
std::size_t target_of(py::handle faces, const PyResult& r) {
  if (py::isinstance<py::str>(faces)) {
    require(faces.cast<std::string>() == "auto",
            "faces: expected 'auto' or a count >= 1 (got '" + faces.cast<std::string>() + "')");
    return 16 * r.result.regions.size();
  }
  if (PyBool_Check(faces.ptr()) || !PyIndex_Check(faces.ptr()))
    throw py::type_error("remesh(): faces must be 'auto' or an integer");
  const long long n = faces.cast<long long>();
  require(n >= 1, "faces: expected 'auto' or a count >= 1 (got " + std::to_string(n) + ")");
  return static_cast<std::size_t>(n);
}

py::dict run(py::handle V, py::handle F, const PyResult& r, py::handle faces, const std::string& source,
             const std::string& placement, double boundary_factor, double boundary_weight, int fit_rounds,
             double fit_power, const std::string& variant, int threads, py::object progress) {
  Mesh mesh = mesh_from_arrays(V, F);
  // As read_mesh orients a file's faces: arrays from elsewhere may not be.
  orient_consistently(mesh);
  check_matches(mesh, r, "remesh");
  require(source == "input" || source == "projected", "source: expected 'input' or 'projected' (got '" + source + "')");
  require(placement == "quadric" || placement == "proxies",
          "placement: expected 'quadric' or 'proxies' (got '" + placement + "')");
  require(variant == "default" || variant == "paper", "variant: expected 'default' or 'paper' (got '" + variant + "')");
  // The CLI's ranges (apps/hvsa/cmd_approximate.cpp).
  require(std::isfinite(boundary_factor) && boundary_factor > 0, "boundary_factor must be a finite number > 0");
  require(std::isfinite(boundary_weight) && boundary_weight >= 0, "boundary_weight must be a finite number >= 0");
  require(fit_rounds >= 0 && fit_rounds <= 100, "fit_rounds must be in 0..100");
  require(std::isfinite(fit_power) && fit_power >= 2 && fit_power <= 64, "fit_power must be in [2, 64]");
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("remesh(): progress must be None or callable");

  const std::size_t target = target_of(faces, r);
  RemeshOptions options;
  if (variant == "paper") {
    options = RemeshOptions::paper(target);
  } else {
    options.target_faces = target;
    options.placement = placement == "proxies" ? RemeshPlacement::OnProxies : RemeshPlacement::Quadric;
    options.boundary_factor = boundary_factor;
    options.boundary_weight = boundary_weight;
    options.fit_rounds = fit_rounds;
    options.fit_power = fit_power;
  }
  options.source = source == "projected" ? RemeshSource::Projected : RemeshSource::Input;
  Interrupt interrupt(progress);
  options.progress = [&interrupt](const RemeshProgress& p) {
    interrupt.step([&] { return py::dict(py::arg("phase") = p.phase, py::arg("fraction") = p.fraction); });
  };
  RemeshResult out;
  nlohmann::json info;
  {
    py::gil_scoped_release release;
    const ThreadLimit limit(threads);
    out = remesh(mesh, r.result, options);
    info = cli::remeshed_json(options, out, variant);
  }
  py::dict d;
  d["vertices"] = vertices_array(out.mesh);
  d["faces"] = faces_array(out.mesh);
  d["regions"] = int32_array(out.face_region);
  d["info"] = to_python(info);
  return d;
}

}  // namespace

void bind_remesh(py::module_& m) {
  const RemeshOptions d;
  m.def("remesh", &run, py::arg("V"), py::arg("F"), py::arg("r"), py::kw_only(), py::arg("faces") = "auto",
        py::arg("source") = "input", py::arg("placement") = "quadric",
        py::arg("boundary_factor") = d.boundary_factor, py::arg("boundary_weight") = d.boundary_weight,
        py::arg("fit_rounds") = d.fit_rounds, py::arg("fit_power") = d.fit_power,
        py::arg("variant") = "default", py::arg("threads") = 0, py::arg("progress") = py::none(),
        "remesh(V, F, r, *, faces='auto', ...) -> dict(vertices, faces, regions, info) (see hvsa.remesh)");
}

}  // namespace hvsa::python
