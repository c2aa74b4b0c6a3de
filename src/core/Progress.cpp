#include "blast/core/Progress.h"

#include <unistd.h>

#include <algorithm>

namespace blast {

Progress::Style Progress::Style::forStream(std::FILE *stream) {
  Style style;
  if (stream != nullptr && ::isatty(::fileno(stream)) == 0) {
    // A log file or a pipe: a line every 10 s (the first after 5 s) follows a run closely enough
    // (a harness that reads the pipe tells a long run from a hung one by two lines in 30 s) and
    // keeps an hour's log at 360 lines.
    style.rewriteLine = false;
    style.silentFor = 5.0;
    style.interval = 10.0;
  }
  return style;
}

Progress::Progress(std::string label, double startTime, double endTime, std::FILE *stream)
    : Progress(std::move(label), startTime, endTime, stream, Style::forStream(stream)) {}

Progress::Progress(std::string label, double startTime, double endTime, std::FILE *stream, Style style)
    : label_(std::move(label)), startTime_(startTime), endTime_(endTime), stream_(stream), style_(style),
      wallStart_(Clock::now()), lastPrint_(wallStart_) {}

Progress::~Progress() {
  if (printed_ && stream_ != nullptr) {
    std::fputc('\n', stream_);
  }
}

void Progress::update(double simulatedTime, long steps) {
  if (stream_ == nullptr) {
    return;
  }
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - wallStart_).count();
  if (elapsed < style_.silentFor ||
      (anyLine_ && std::chrono::duration<double>(now - lastPrint_).count() < style_.interval)) {
    return;
  }
  lastPrint_ = now;
  anyLine_ = true;
  const double span = endTime_ - startTime_;
  const double fraction = span > 0 ? std::clamp((simulatedTime - startTime_) / span, 0.0, 1.0) : 1.0;
  const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
  const char *format = style_.rewriteLine
                           ? "\r%s: t = %.4e s (%5.1f%%), %ld steps, %.0f steps/s, ETA %.0f s   "
                           : "%s: t = %.4e s (%5.1f%%), %ld steps, %.0f steps/s, ETA %.0f s\n";
  std::fprintf(stream_, format, label_.c_str(), simulatedTime, 100.0 * fraction, steps,
               static_cast<double>(steps) / elapsed, eta);
  printed_ = style_.rewriteLine;
  std::fflush(stream_);
}

void Progress::finish(double simulatedTime, long steps) {
  if (anyLine_ && stream_ != nullptr) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - wallStart_).count();
    if (style_.rewriteLine) {
      std::fprintf(stream_, "\r%s: t = %.4e s (done), %ld steps in %.1f s%30s\n", label_.c_str(),
                   simulatedTime, steps, elapsed, "");
    } else {
      std::fprintf(stream_, "%s: t = %.4e s (done), %ld steps in %.1f s\n", label_.c_str(), simulatedTime,
                   steps, elapsed);
    }
    printed_ = false;
    anyLine_ = false;
  }
}

} // namespace blast
