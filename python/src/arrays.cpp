#include "arrays.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "hvsa/mesh.h"

namespace hvsa::python {
namespace {

std::string shape_of(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

// A numpy array of shape (rows, 3) whose dtype is of one of `kinds` (numpy's
// kind letters), or the reason why not.
py::array table(py::handle object, const std::string& name, const char* rows, const std::string& kinds,
                const std::string& expected) {
  // As np.asarray: lists and tuples work too; what numpy cannot read (a
  // ragged list) is a TypeError.
  py::array a = py::array::ensure(object);
  if (!a) throw py::type_error(name + " must be an array of " + expected);
  // An empty array has numpy's default dtype (float64): its shape decides.
  if (a.size() > 0 && kinds.find(a.dtype().kind()) == std::string::npos)
    throw py::type_error(name + " must be an array of " + expected + " (got dtype " +
                         py::str(a.dtype()).cast<std::string>() + ")");
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error(name + " must have shape (" + rows + ", 3) (got " +
                          shape_of(a) + ")");
  if (a.shape(0) > std::numeric_limits<int>::max())
    throw py::value_error(name + " has too many rows (" + std::to_string(a.shape(0)) + ")");
  return a;
}

}  // namespace

Mesh mesh_from_arrays(py::handle V, py::handle F, const std::string& v_name, const std::string& f_name) {
  // forcecast + c_style: any real or integer dtype and any strides, copied when needed.
  const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
      table(V, v_name, "n", "fiu", "real numbers"));
  const auto f = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(
      table(F, f_name, "m", "iu", "integer vertex indices"));
  if (!v || !f) throw py::type_error(v_name + ", " + f_name + ": cannot convert to float64 and int64 arrays");
  Mesh mesh;
  const auto n = v.shape(0), m = f.shape(0);
  mesh.positions.resize(static_cast<std::size_t>(n));
  const double* pv = v.data();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p(pv[3 * i], pv[3 * i + 1], pv[3 * i + 2]);
    if (!p.allFinite())
      throw py::value_error(v_name + "[" + std::to_string(i) + "] is not finite (" + std::to_string(p.x()) +
                            ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + ")");
    mesh.positions[static_cast<std::size_t>(i)] = p;
  }
  mesh.triangles.resize(static_cast<std::size_t>(m));
  const std::int64_t* pf = f.data();
  for (py::ssize_t i = 0; i < m; ++i)
    for (int c = 0; c < 3; ++c) {
      const std::int64_t index = pf[3 * i + c];
      if (index < 0 || index >= n)
        throw py::value_error(f_name + "[" + std::to_string(i) + ", " + std::to_string(c) + "] = " +
                              std::to_string(index) + " is not a vertex index (" + v_name + " has " +
                              std::to_string(n) + " rows)");
      mesh.triangles[static_cast<std::size_t>(i)][c] = static_cast<int>(index);
    }
  validate(mesh, v_name + ", " + f_name);  // the library's own limits (the bounding box)
  return mesh;
}

py::array_t<double> vertices_array(const Mesh& mesh) {
  py::array_t<double> a({static_cast<py::ssize_t>(mesh.num_vertices()), py::ssize_t{3}});
  double* out = a.mutable_data();
  for (const Eigen::Vector3d& p : mesh.positions) {
    *out++ = p.x();
    *out++ = p.y();
    *out++ = p.z();
  }
  return a;
}

py::array_t<std::int32_t> faces_array(const Mesh& mesh) {
  py::array_t<std::int32_t> a({static_cast<py::ssize_t>(mesh.num_faces()), py::ssize_t{3}});
  std::int32_t* out = a.mutable_data();
  for (const auto& t : mesh.triangles)
    for (int i : t) *out++ = i;
  return a;
}

py::array_t<std::int32_t> int32_array(const std::vector<int>& values) {
  py::array_t<std::int32_t> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

}  // namespace hvsa::python
