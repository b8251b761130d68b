#include "threads.h"

#include <tbb/global_control.h>

#include "commands.h"

namespace hvsa::cli {

ThreadLimit::ThreadLimit(int threads) {
  if (threads > 0)
    control_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                     static_cast<std::size_t>(threads));
}

ThreadLimit::~ThreadLimit() = default;

void add_threads_option(CLI::App* cmd, int& threads) {
  cmd->add_option("--threads", threads,
                  "Threads of the parallel loops (0: every core); the outputs are the same for "
                  "any count")
      ->check(between(0, 1024))
      ->capture_default_str();
}

}  // namespace hvsa::cli
