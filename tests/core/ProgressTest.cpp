#include "blast/core/Progress.h"

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

using blast::Progress;

namespace {
std::string contents(std::FILE *file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) {
    text += static_cast<char>(c);
  }
  return text;
}

// Updates for `seconds` of wall time, a few thousand a second, as a run's step loop does.
void run(Progress &progress, double seconds) {
  const auto start = std::chrono::steady_clock::now();
  long steps = 0;
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < seconds) {
    ++steps;
    progress.update(1e-6 * static_cast<double>(steps), steps);
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  progress.finish(1e-6 * static_cast<double>(steps), steps);
}
} // namespace

TEST_CASE("Progress into a file or pipe writes whole lines, one per interval", "[core][progress]") {
  std::FILE *log = std::tmpfile();
  REQUIRE(log != nullptr);
  CHECK_FALSE(Progress::Style::forStream(log).rewriteLine); // a file is not a terminal
  CHECK(Progress::Style::forStream(log).interval == 10.0);
  {
    Progress progress("coupled", 0.0, 1.0, log, Progress::Style{false, 0.1, 0.1});
    run(progress, 0.55);
  }
  const std::string text = contents(log);
  std::fclose(log);
  CHECK(text.find('\r') == std::string::npos);
  // Lines at about 0.1, 0.2, 0.3, 0.4 and 0.5 s (a busy machine may skip some), then the last.
  std::size_t lines = 0;
  for (const char c : text) {
    lines += c == '\n' ? 1 : 0;
  }
  CHECK(lines >= 2);
  CHECK(lines <= 6);
  CHECK(text.rfind("coupled: t = ", 0) == 0);
  CHECK(text.find("(done)") != std::string::npos);
  CHECK(text.back() == '\n');
}

TEST_CASE("Progress on a terminal rewrites one line and ends it once", "[core][progress]") {
  std::FILE *screen = std::tmpfile();
  REQUIRE(screen != nullptr);
  {
    Progress progress("gas", 0.0, 1.0, screen, Progress::Style{true, 0.1, 0.1});
    run(progress, 0.35);
  }
  const std::string text = contents(screen);
  std::fclose(screen);
  CHECK(text.find('\r') != std::string::npos);
  CHECK(text.find('\n') == text.size() - 1); // only the closing line ends in a newline
  CHECK(text.find("(done)") != std::string::npos);
}

TEST_CASE("Progress stays silent for a run shorter than its silence", "[core][progress]") {
  std::FILE *log = std::tmpfile();
  REQUIRE(log != nullptr);
  {
    Progress progress("solid", 0.0, 1.0, log, Progress::Style{false, 30.0, 30.0});
    run(progress, 0.05);
  }
  CHECK(contents(log).empty());
  std::fclose(log);
}
