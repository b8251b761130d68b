// Between the steps of a long call: a pending signal (Ctrl-C) stops it, and
// the user's progress callback, if any, is told. Both need the GIL, which the
// call released; without a callback it is taken at most every 50 ms, so that
// other Python threads are not slowed down by a call that steps often.
#pragma once
#include <pybind11/pybind11.h>

#include <chrono>

namespace hvsa::python {

class Interrupt {
 public:
  explicit Interrupt(pybind11::object callback) : callback_(std::move(callback)) {}

  /// With the GIL released. \throw pybind11::error_already_set for a signal
  /// or an exception of the callback; the library lets it pass.
  template <class MakeArgument>
  void step(MakeArgument&& argument) {
    const auto now = std::chrono::steady_clock::now();
    if (callback_.is_none() && now - last_ < std::chrono::milliseconds(50)) return;
    last_ = now;
    pybind11::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw pybind11::error_already_set();
    if (!callback_.is_none()) callback_(argument());
  }

 private:
  pybind11::object callback_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace hvsa::python
