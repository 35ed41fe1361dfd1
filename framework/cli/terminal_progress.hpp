#pragma once
// A run's phases on stderr. On a terminal: one status line, redrawn in place, for each phase that
// has lasted longer than half a second, and erased when the phase ends, so that a quick run shows
// nothing and a long one is never silent. Elsewhere (a pipe, a log file, asked for with
// --progress): a plain line per second of a long phase, and one when it ends.
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "chladni/progress.hpp"

namespace chladni::cli {

class TerminalProgress final : public ProgressReporter {
 public:
  /// `terminal`: redraw one line (stderr is a terminal); otherwise print plain lines.
  TerminalProgress(std::FILE* out, bool terminal);
  ~TerminalProgress() override;
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  void begin(std::string_view phase) override;
  void status(std::string_view text) override;
  void end() override;

  /// How long a phase runs before it is shown.
  static constexpr std::chrono::milliseconds kShowAfter{500};

 private:
  using Clock = std::chrono::steady_clock;
  struct Phase {
    std::string name, status;
    Clock::time_point start;
  };
  void tick();
  void draw(const Phase& p);
  void erase();

  std::FILE* out_;
  bool terminal_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<Phase> phases_;  ///< innermost last
  bool drawn_ = false;         ///< a status line is on the terminal
  bool stopping_ = false;
  std::thread ticker_;
};

/// The reporter the command line uses for `run` and `drive`: shown on a terminal, on a pipe
/// only with --progress, never with -q. nullptr: none.
std::unique_ptr<TerminalProgress> make_progress(bool asked, bool quiet);

}  // namespace chladni::cli
