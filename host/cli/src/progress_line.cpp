#include "progress_line.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace phormica::cli {

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s >= 3600) return fmt::format("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
  return fmt::format("{}:{:02}", s / 60, s % 60);
}

ProgressLine::ProgressLine(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO) == 1) {}

bool ProgressLine::due(const std::string& key, bool last) {
  if (quiet_) return false;
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (!last && shown_ && now - last_ < std::chrono::milliseconds(250)) return false;
  } else if (keyed_ && key == last_key_) {
    return false;
  }
  last_ = now;
  last_key_ = key;
  keyed_ = true;
  return true;
}

void ProgressLine::show(const std::string& text) {
  std::fprintf(stderr, "%s%s%s", tty_ ? "\r" : "", text.c_str(), tty_ ? "\x1b[K" : "\n");
  std::fflush(stderr);
  shown_ = true;
}

void ProgressLine::done() {
  if (shown_ && tty_) std::fputc('\n', stderr);
}

void show_design_progress(ProgressLine& line, const design::Progress& p, const char* round) {
  const uint64_t total = std::max<uint64_t>(1, p.runs_total);
  if (!line.due(std::to_string(p.runs_done * 20 / total), p.runs_done >= p.runs_total)) return;
  const std::string best = p.has_best ? fmt::format("{:.6g}", p.best_mean_score) : "-";
  line.show(fmt::format("design: {}/{} runs ({:.0f}%) | {} elapsed, ETA {} | {} {}/{} | best {}",
                        p.runs_done, p.runs_total, 100.0 * double(p.runs_done) / double(total),
                        clock_text(p.elapsed_s), clock_text(p.eta_s), round, p.iteration,
                        std::max(p.iteration, p.iterations), best));
}

}  // namespace phormica::cli
