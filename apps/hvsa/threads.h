// --threads N: how many threads the library's parallel loops may use. The
// results do not depend on it (every parallel loop writes per index and
// reduces in a fixed order); only the time does.
#pragma once
#include <CLI/CLI.hpp>
#include <memory>

#include <tbb/global_control.h>

namespace hvsa::cli {

class ThreadLimit {
 public:
  /// 0: every core (TBB's default).
  explicit ThreadLimit(int threads);
  ~ThreadLimit();
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  std::unique_ptr<tbb::global_control> control_;
};

/// Registers --threads on a subcommand, bound to `threads`.
void add_threads_option(CLI::App* cmd, int& threads);

}  // namespace hvsa::cli
