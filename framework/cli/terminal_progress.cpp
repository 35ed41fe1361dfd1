#include "terminal_progress.hpp"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <memory>

namespace chladni::cli {
namespace {

// The terminal's width, so that a long status never wraps onto a second line (which "\r" could
// not take back).
std::size_t terminal_columns(std::FILE* out) {
  winsize size{};
  if (::ioctl(::fileno(out), TIOCGWINSZ, &size) == 0 && size.ws_col > 10) return size.ws_col;
  return 80;
}

// Cuts a UTF-8 line to `columns` code points (the status texts use σ, ≈, ᵀ).
std::string fit(const std::string& line, std::size_t columns) {
  std::size_t points = 0;
  for (std::size_t at = 0; at < line.size(); ++at) {
    if ((static_cast<unsigned char>(line[at]) & 0xC0) == 0x80) continue;
    if (++points > columns) return line.substr(0, at);
  }
  return line;
}

}  // namespace

TerminalProgress::TerminalProgress(std::FILE* out, bool terminal)
    : out_(out), terminal_(terminal), ticker_([this] { tick(); }) {}

TerminalProgress::~TerminalProgress() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    erase();
  }
  wake_.notify_all();
  ticker_.join();
}

void TerminalProgress::begin(std::string_view phase) {
  const std::lock_guard lock(mutex_);
  phases_.push_back({std::string(phase), {}, Clock::now()});
}

void TerminalProgress::status(std::string_view text) {
  const std::lock_guard lock(mutex_);
  if (!phases_.empty()) phases_.back().status = text;
}

void TerminalProgress::end() {
  const std::lock_guard lock(mutex_);
  if (phases_.empty()) return;
  const Phase done = phases_.back();
  phases_.pop_back();
  erase();
  const auto lasted = Clock::now() - done.start;
  if (!terminal_ && lasted >= kShowAfter)
    fmt::print(out_, "progress: {} done in {:.2f} s\n", done.name,
               std::chrono::duration<double>(lasted).count());
  std::fflush(out_);
}

void TerminalProgress::tick() {
  // A terminal line is redrawn ten times a second; a log gets one line a second.
  const auto period = terminal_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(1000);
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, period, [this] { return stopping_; })) {
    if (phases_.empty() || Clock::now() - phases_.back().start < kShowAfter) continue;
    draw(phases_.back());
  }
}

void TerminalProgress::draw(const Phase& p) {
  const double seconds = std::chrono::duration<double>(Clock::now() - p.start).count();
  const std::string line =
      fmt::format("{} {:.1f} s{}{}", p.name, seconds, p.status.empty() ? "" : ": ", p.status);
  if (terminal_) {
    fmt::print(out_, "\r{}\x1b[K", fit(line, terminal_columns(out_) - 1));
    drawn_ = true;
  } else {
    fmt::print(out_, "progress: {}\n", line);
  }
  std::fflush(out_);
}

void TerminalProgress::erase() {
  if (!drawn_) return;
  fmt::print(out_, "\r\x1b[K");
  std::fflush(out_);
  drawn_ = false;
}

std::unique_ptr<TerminalProgress> make_progress(bool asked, bool quiet) {
  if (quiet) return nullptr;
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  if (!terminal && !asked) return nullptr;
  return std::make_unique<TerminalProgress>(stderr, terminal);
}

}  // namespace chladni::cli
