#include "progress_line.h"

#include <cstdio>
#include <filesystem>

#include "hvsa/io.h"

namespace hvsa::cli {

ProgressLine::ProgressLine(std::string label, bool quiet) : ProgressLine(std::move(label), quiet, Clock::now()) {}

ProgressLine::ProgressLine(std::string label, bool quiet, Clock::time_point origin)
    : label_(std::move(label)), quiet_(quiet), origin_(origin) {
  if (!quiet_) ticker_ = std::thread([this] { tick(); });
}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::finish() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (ticker_.joinable()) ticker_.join();
  const std::lock_guard<std::mutex> lock(mutex_);
  if (shown_) std::fprintf(stderr, "\r%*s\r", static_cast<int>(width_), "");
  shown_ = false;
}

void ProgressLine::tick() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, std::chrono::milliseconds(250));
    if (!stop_) print_if_due(Clock::now(), false);
  }
}

void ProgressLine::print_if_due(Clock::time_point now, bool force) {
  if (quiet_ || stop_) return;
  if (now - start_ < std::chrono::seconds(1)) return;
  if (!force && now - last_ < std::chrono::milliseconds(500)) return;
  last_ = now;
  char percent[16] = "";
  if (fraction_ >= 0) std::snprintf(percent, sizeof percent, " %3.0f %% ", 100 * fraction_);
  char text[512];
  const int n = std::snprintf(text, sizeof text, "[%s%s%s]%s %s%.1f s", label_.c_str(), stage_.empty() ? "" : " ",
                              stage_.c_str(), percent, detail_.c_str(),
                              std::chrono::duration<double>(now - origin_).count());
  const std::size_t width = n < 0 ? 0 : std::min<std::size_t>(std::size_t(n), sizeof text - 1);
  // Spaces over what is left of a longer line before.
  std::fprintf(stderr, "\r%s%*s", text, static_cast<int>(width_ > width ? width_ - width : 0), "");
  width_ = std::max(width_, width);
  shown_ = true;
}

void ProgressLine::update(double fraction, const std::string& stage) {
  if (quiet_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const bool done = fraction >= 1 && fraction_ < 1;
  fraction_ = fraction;
  stage_ = stage;
  print_if_due(Clock::now(), done);
}

void ProgressLine::show(std::string label, double fraction, std::string detail) {
  if (quiet_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  label_ = std::move(label);
  stage_.clear();
  fraction_ = fraction;
  detail_ = std::move(detail);
  print_if_due(Clock::now(), false);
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
