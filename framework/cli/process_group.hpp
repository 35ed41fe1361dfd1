#pragma once
// The processes of `mpirun -np N chladni sweep`: MPI, through the run-time module
// libchladni_mpi.so (mpi/mpi_group_api.hpp), when launched so; otherwise this process alone.
#include "chladni/sweep_runner.hpp"

struct chladni_mpi_group;

namespace chladni::cli {

/// The rank an MPI launcher gave this process (from its environment), 0 when not launched so.
int launcher_rank();

/// Starts MPI when launched by an MPI launcher with more than one process (it opens the MPI module
/// only then); finalises it when destroyed. Without the module such a launch is refused
/// (std::runtime_error), since every process would compute every point.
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
  const chladni_mpi_group* mpi_ = nullptr;  ///< the MPI module's functions, when MPI runs
};

}  // namespace chladni::cli
