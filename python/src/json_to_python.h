// nlohmann::json to Python objects (dict, list, str, int, float, bool,
// None), numbers as they are: the Python form of the CLI's JSON files
// without a round trip through text.
#pragma once
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace hvsa::python {

pybind11::object to_python(const nlohmann::json& j);
pybind11::object to_python(const nlohmann::ordered_json& j);

}  // namespace hvsa::python
