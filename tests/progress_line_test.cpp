// The CLI's progress line (apps/hvsa/progress_line.h): silent for a phase's
// first second, then rewritten at least twice a second with the elapsed
// time, also while the phase reports nothing, and cleared at the end.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "progress_line.h"

namespace {

using hvsa::cli::ProgressLine;

// What `body` writes to stderr.
template <class F>
std::string captured_stderr(F body) {
  char name[] = "/tmp/hvsa-progress-XXXXXX";
  const int fd = ::mkstemp(name);
  EXPECT_GE(fd, 0);
  std::fflush(stderr);
  const int saved = ::dup(2);
  ::dup2(fd, 2);
  body();
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  ::close(fd);
  std::ifstream in(name, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  ::unlink(name);
  return ss.str();
}

// The elapsed seconds of each "[label ...] ... T s" rewrite.
std::vector<double> times_shown(const std::string& text, const std::string& label) {
  std::vector<double> out;
  const std::regex line("\\[" + label + "[^\\]]*\\][^\\r]*?([0-9]+\\.[0-9]) s");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line); it != std::sregex_iterator(); ++it)
    out.push_back(std::stod((*it)[1].str()));
  return out;
}

TEST(ProgressLine, ASilentPhaseStillShowsItsTimeMovingAndIsCleared) {
  const std::string text = captured_stderr([] {
    ProgressLine line("parse", false);
    line.update(0.1);  // then nothing for 2.6 s
    std::this_thread::sleep_for(std::chrono::milliseconds(2600));
  });
  const std::vector<double> t = times_shown(text, "parse");
  ASSERT_GE(t.size(), 2u) << text;
  EXPECT_GE(t.front(), 1.0);  // the first second is silent
  EXPECT_GT(t.back(), t.front());
  EXPECT_NE(text.find(" 10 %"), std::string::npos) << text;
  // Cleared: it ends with a carriage return after blanks over the line.
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\r');
  EXPECT_NE(text.find_last_not_of(" \r"), text.size() - 1);
}

TEST(ProgressLine, AShortPhaseAndAQuietOnePrintNothing) {
  EXPECT_EQ(captured_stderr([] {
              ProgressLine line("short", false);
              line.update(0.5);
              line.update(1.0);
            }),
            "");
  EXPECT_EQ(captured_stderr([] {
              ProgressLine line("quiet", true);
              line.update(0.5);
              std::this_thread::sleep_for(std::chrono::milliseconds(1300));
              line.update(1.0);
            }),
            "");
}

TEST(ProgressLine, UpdatesFromSeveralThreadsAreSafe) {
  const std::string text = captured_stderr([] {
    ProgressLine line("threads", false);
    std::vector<std::thread> workers;
    for (int w = 0; w < 4; ++w)
      workers.emplace_back([&line, w] {
        for (int i = 0; i < 30000; ++i) line.show("threads " + std::to_string(w), (i % 100) / 100.0, "x ");
      });
    for (auto& t : workers) t.join();
    std::this_thread::sleep_for(std::chrono::milliseconds(1200));
  });
  EXPECT_FALSE(times_shown(text, "threads").empty()) << text;
}

}  // namespace
