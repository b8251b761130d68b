// The library's errors as Python exceptions: hvsa.InputError (bad data) and
// hvsa.UsageError (a bad parameter), both hvsa.Error, itself a ValueError,
// each with the library's message (which names the file and line).
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "hvsa/errors.h"

namespace py = pybind11;

namespace hvsa::python {

void bind_errors(py::module_& m) {
  // Created with PyErr_NewException and kept by the module for the lifetime
  // of the interpreter; the translator below finds them there.
  static PyObject* error = PyErr_NewException("hvsa.Error", PyExc_ValueError, nullptr);
  static PyObject* input_error = PyErr_NewException("hvsa.InputError", error, nullptr);
  static PyObject* usage_error = PyErr_NewException("hvsa.UsageError", error, nullptr);
  m.add_object("Error", py::handle(error));
  m.add_object("InputError", py::handle(input_error));
  m.add_object("UsageError", py::handle(usage_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const hvsa::InputError& e) {
      PyErr_SetString(input_error, e.what());
    } catch (const hvsa::UsageError& e) {
      PyErr_SetString(usage_error, e.what());
    }
  });
}

}  // namespace hvsa::python
