#include "progress_line.h"

#include <cstdio>
#include <filesystem>

#include "hvsa/io.h"

namespace hvsa::cli {

ProgressLine::ProgressLine(std::string label, bool quiet) : label_(std::move(label)), quiet_(quiet) {}

ProgressLine::~ProgressLine() {
  if (shown_) std::fprintf(stderr, "\r%119s\r", "");
}

void ProgressLine::update(double fraction, const std::string& stage) {
  if (quiet_) return;
  const auto now = Clock::now();
  if (fraction < 1 && now - last_ < std::chrono::milliseconds(500)) return;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (!shown_ && elapsed < 1) return;
  last_ = now;
  shown_ = true;
  std::fprintf(stderr, "\r[%s%s%s] %3.0f %%  %.1f s   ", label_.c_str(), stage.empty() ? "" : " ", stage.c_str(),
               100 * fraction, elapsed);
}

std::function<void(double)> ProgressLine::callback() {
  if (quiet_) return {};
  return [this](double fraction) { update(fraction); };
}

Mesh read_mesh_shown(const std::string& path, bool quiet) {
  ProgressLine line("read " + std::filesystem::path(path).filename().string(), quiet);
  return read_mesh(path, line.callback());
}

}  // namespace hvsa::cli
