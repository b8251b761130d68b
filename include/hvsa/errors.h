// Typed errors. The library throws; the CLI maps them to exit codes.
#pragma once
#include <stdexcept>
#include <string>

namespace hvsa {

/// Bad data: a file that cannot be read, garbled content, a mesh that does not
/// fit the request (k larger than the face count, ...). CLI exit code 1.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A bad parameter value (k < 1, unknown option value). CLI exit code 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hvsa
