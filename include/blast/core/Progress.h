#pragma once
// Progress of a long run on stderr: simulated time, steps, rate and ETA.
// Silent for the first second so that short runs and tests print nothing. On a terminal the line
// is rewritten in place a few times a second; into a file or a pipe (a batch job's log) a whole
// line is written every 10 s instead (the first after 5 s), so that the log reads line by line.
#include <chrono>
#include <cstdio>
#include <string>

namespace blast {

class Progress {
public:
  struct Style {
    bool rewriteLine = true; // carriage return, one line rewritten (a terminal)
    double silentFor = 1.0;  // s of wall time before the first line
    double interval = 0.25;  // s of wall time between two lines
    // The style for `stream`: rewritten on a terminal, a line every 10 s otherwise.
    [[nodiscard]] static Style forStream(std::FILE *stream);
  };

  Progress(std::string label, double startTime, double endTime, std::FILE *stream = stderr);
  Progress(std::string label, double startTime, double endTime, std::FILE *stream, Style style);
  ~Progress();
  Progress(const Progress &) = delete;
  Progress &operator=(const Progress &) = delete;

  // Called as often as convenient; prints at most once per the style's interval.
  void update(double simulatedTime, long steps);
  void finish(double simulatedTime, long steps);

private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  double startTime_;
  double endTime_;
  std::FILE *stream_;
  Style style_;
  Clock::time_point wallStart_;
  Clock::time_point lastPrint_;
  bool printed_ = false; // a rewritten line is on the terminal, not yet ended
  bool anyLine_ = false; // something was printed (finish() then prints the closing line)
};

} // namespace blast
