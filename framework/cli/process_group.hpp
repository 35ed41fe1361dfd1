#pragma once
// The processes of `mpirun -np N chladni sweep`: MPI when the program was built with it and
// launched so, otherwise this process alone.
#include "chladni/sweep_runner.hpp"

namespace chladni::cli {

/// The rank an MPI launcher gave this process (from its environment), 0 when not launched so.
int launcher_rank();

/// Starts MPI when launched by an MPI launcher with more than one process; finalises it when
/// destroyed. Without MPI support such a launch is refused (std::runtime_error), since every
/// process would compute every point.
class SweepProcesses {
 public:
  SweepProcesses();
  ~SweepProcesses();
  SweepProcesses(const SweepProcesses&) = delete;
  SweepProcesses& operator=(const SweepProcesses&) = delete;

  const ProcessGroup& group() const { return group_; }
  /// Ends every process with `code` after a failure on this one, so that none waits forever.
  [[noreturn]] void abort(int code);

 private:
  ProcessGroup group_;
  bool mpi_ = false;
};

}  // namespace chladni::cli
