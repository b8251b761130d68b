// One progress line on stderr, rewritten in place as a phase runs: silent
// for the phase's first second (short phases stay quiet), then at most twice
// a second, and cleared when the phase is done.
#pragma once
#include <chrono>
#include <functional>
#include <string>

#include "hvsa/mesh.h"

namespace hvsa::cli {

class ProgressLine {
 public:
  /// `label` names the phase ("read fandisk.off"); `quiet`: never prints.
  ProgressLine(std::string label, bool quiet);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Prints "[label]  42 %  1.3 s" when due ("[label stage] ..." with a stage).
  void update(double fraction, const std::string& stage = "");
  /// update() as a callback for the library's progress options (empty when quiet).
  std::function<void(double)> callback();

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  bool quiet_;
  bool shown_ = false;
  Clock::time_point start_ = Clock::now(), last_ = start_;
};

/// read_mesh with a progress line "[read FILE]" (a mesh of 10^6 faces takes seconds).
Mesh read_mesh_shown(const std::string& path, bool quiet);

}  // namespace hvsa::cli
