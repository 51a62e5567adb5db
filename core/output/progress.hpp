// Progress of a run or sweep on stderr (stdout carries the summary): on a
// terminal a bar with percentage, simulated time and ETA redrawn in place;
// otherwise (a log file, a pipe, CI) one plain line at every 10 % and at least
// one a minute; nothing when quiet. A closed stderr (EPIPE: SIGPIPE is
// ignored, core/util/stop_signals.hpp) only loses the lines.
#pragma once

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

namespace railcar {

class Progress {
 public:
  enum class Mode { none, bar, lines };
  /// `label` starts each line ("run", "sweep"). Mode: none if quiet, bar if
  /// stderr is a terminal, else lines.
  Progress(std::string label, bool quiet);
  Progress(std::string label, Mode mode);
  /// For tests: the clock read at each update and the stream written (stderr above).
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  Progress(std::string label, Mode mode, Clock clock, std::FILE* out);
  /// fraction of the work done, in [0, 1]; cheap when nothing is to be shown.
  void update(double fraction);
  /// A run's simulated duration [s]: the lines then also say "t = X of Y s".
  void set_simulated_time(double duration) { sim_duration_ = duration; }
  /// Ends the bar's line (the last state stays visible).
  void finish();
  Mode mode() const { return mode_; }

 private:
  std::string sim_text(double fraction) const;
  std::string label_;
  Mode mode_;
  Clock clock_;
  std::FILE* out_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  int next_tenth_ = 1;  // lines: the next 10 % step to report
  double sim_duration_ = 0;  // 0: not a single run (no simulated time shown)
  bool drawn_ = false;
};

}  // namespace railcar
