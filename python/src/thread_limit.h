// threads=N of a call: how many threads the library's parallel loops may use
// while it runs (0: every core). The results do not depend on it.
#pragma once
#include <memory>
#include <string>

#include <tbb/global_control.h>

#include "hvsa/errors.h"

namespace hvsa::python {

class ThreadLimit {
 public:
  explicit ThreadLimit(int threads) {
    if (threads < 0 || threads > 1024)
      throw UsageError("threads must be in 0..1024 (got " + std::to_string(threads) + ")");
    if (threads > 0)
      control_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                       static_cast<std::size_t>(threads));
  }

 private:
  std::unique_ptr<tbb::global_control> control_;
};

}  // namespace hvsa::python
