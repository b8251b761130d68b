#include "json_to_python.h"

#include <cmath>
#include <cstdint>

namespace py = pybind11;

namespace hvsa::python {
namespace {

template <class Json>
py::object convert(const Json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;  // keeps the JSON's key order
      for (const auto& [key, value] : j.items()) d[py::str(key)] = convert(value);
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& value : j) l.append(convert(value));
      return l;
    }
    case nlohmann::json::value_t::string: return py::str(j.template get_ref<const std::string&>());
    case nlohmann::json::value_t::boolean: return py::bool_(j.template get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.template get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.template get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: {
      // As the file has it: nlohmann writes NaN and infinities as null.
      const double x = j.template get<double>();
      return std::isfinite(x) ? py::object(py::float_(x)) : py::object(py::none());
    }
    default: return py::none();  // null (and nlohmann's discarded/binary, never made here)
  }
}

}  // namespace

py::object to_python(const nlohmann::json& j) { return convert(j); }
py::object to_python(const nlohmann::ordered_json& j) { return convert(j); }

}  // namespace hvsa::python
