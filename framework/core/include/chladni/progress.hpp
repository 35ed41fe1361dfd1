#pragma once
// How long work says how far it has got. The assembler, the backends and the run report phases
// and their status; the command line shows them as a status line on a terminal. Reporting is
// optional everywhere: a null reporter means nobody is watching.
#include <string>
#include <string_view>

namespace chladni {

class ProgressReporter {
 public:
  virtual ~ProgressReporter() = default;
  /// A phase begins: "assembly", "factorization", "iteration", "completeness", "outputs".
  virtual void begin(std::string_view phase) = 0;
  /// What the current phase has done so far, e.g. "12 of 20 modes converged". Cheap; may be
  /// called often (a reporter throttles what it shows) but from one thread at a time.
  virtual void status(std::string_view text) = 0;
  /// The current phase is over.
  virtual void end() = 0;
};

/// Reports one phase to an optional reporter and ends it when the scope closes, also when the
/// work throws.
class ProgressPhase {
 public:
  ProgressPhase(ProgressReporter* reporter, std::string_view phase) : reporter_(reporter) {
    if (reporter_) reporter_->begin(phase);
  }
  ~ProgressPhase() {
    if (reporter_) reporter_->end();
  }
  ProgressPhase(const ProgressPhase&) = delete;
  ProgressPhase& operator=(const ProgressPhase&) = delete;
  void status(std::string_view text) const {
    if (reporter_) reporter_->status(text);
  }
  explicit operator bool() const { return reporter_ != nullptr; }

 private:
  ProgressReporter* reporter_;
};

}  // namespace chladni
