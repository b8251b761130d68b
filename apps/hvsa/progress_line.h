// One progress line on stderr, rewritten in place as a phase runs: silent
// for the phase's first second (short phases stay quiet), then at most twice
// a second, and cleared when the phase is done. A ticker thread rewrites it
// every half second, so that the elapsed time moves through a step that
// reports nothing for seconds (parsing a file, building a search tree).
#pragma once
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "hvsa/mesh.h"

namespace hvsa::cli {

class ProgressLine {
 public:
  using Clock = std::chrono::steady_clock;

  /// `label` names the phase ("read fandisk.off"); `quiet`: never prints.
  /// The time shown is since `origin` (default: now).
  ProgressLine(std::string label, bool quiet);
  ProgressLine(std::string label, bool quiet, Clock::time_point origin);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// "[label]  42 %  1.3 s" when due ("[label stage] ..." with a stage; no
  /// percentage when `fraction` < 0). Safe from any thread.
  void update(double fraction, const std::string& stage = "");
  /// Everything at once: "[label] 42 %  DETAIL1.3 s".
  void show(std::string label, double fraction, std::string detail);
  /// update() as a callback for the library's progress options (empty when quiet).
  std::function<void(double)> callback();
  /// Stops the ticker and clears the line (the destructor does it too).
  void finish();

 private:
  void print_if_due(Clock::time_point now, bool force);  // with mutex_ held
  void tick();

  std::string label_, stage_, detail_;
  double fraction_ = -1;
  bool quiet_;
  bool shown_ = false;
  std::size_t width_ = 0;  // of the text last printed
  Clock::time_point start_ = Clock::now(), origin_ = start_, last_ = start_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread ticker_;
};

/// read_mesh with a progress line "[read FILE]" (a mesh of 10^6 faces takes seconds).
Mesh read_mesh_shown(const std::string& path, bool quiet);

}  // namespace hvsa::cli
