// approximate()'s keyword arguments: one table of names, defaults (those of
// hvsa::Options, read from a default-constructed one) and meanings, from
// which the keywords are parsed and python/hvsa/__init__.py builds the
// signature and the docstring.
#pragma once
#include <pybind11/pybind11.h>
#include <string>

#include "hvsa/approximate.h"

namespace hvsa::python {

/// Everything one approximate() call is told.
struct ApproximateCall {
  Options options;
  /// report.json's options.primitives: the allowed types, comma-separated.
  std::string primitives;
  int threads = 0;                  ///< 0: every core
  pybind11::object progress = pybind11::none();  ///< None or a callable taking a dict
};

/// The defaults with `keywords` applied. \throw TypeError for an unknown
/// keyword or a value of the wrong type, ValueError (hvsa.UsageError) for one
/// out of range.
ApproximateCall parse_options(const pybind11::kwargs& keywords);

}  // namespace hvsa::python
