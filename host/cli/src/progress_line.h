// The live progress line of the long commands (design, compare) on stderr.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "phormica/design/design.h"

namespace phormica::cli {

// "m:ss" below an hour, "h:mm:ss" from an hour on.
std::string clock_text(double seconds);

// On a terminal the line is rewritten in place, at most 4 times a second (the last update always
// shows); elsewhere (logs, CI) a new line is printed only when the caller's `key` changes, for
// example the stage or the share of the budget done.
class ProgressLine {
 public:
  explicit ProgressLine(bool quiet);
  // Whether an update with this key is to be shown now; `last`: the final update.
  bool due(const std::string& key, bool last);
  void show(const std::string& text);
  // Ends the line on a terminal.
  void done();

 private:
  bool quiet_, tty_, shown_ = false;
  std::chrono::steady_clock::time_point last_{};
  std::string last_key_;
  bool keyed_ = false;
};

// A design's line, "design: 500/1000 runs (50%) | 0:10 elapsed, ETA 0:10 | iteration 3/8 |
// best 812" (`round` names the loop: "iteration", "generation"); off a terminal one line per 5 %
// of the budget.
void show_design_progress(ProgressLine& line, const design::Progress& p, const char* round);

}  // namespace phormica::cli
