#include "process_group.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#ifdef CHLADNI_WITH_MPI
// The C interface only: Open MPI's mpi.h would otherwise pull in its C++ bindings' library.
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace chladni::cli {
namespace {

// Open MPI, MPICH/Hydra and PMIx export the job size before the program starts.
int launcher_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_SIZE", "PMI_SIZE"})
    if (const char* v = std::getenv(name)) return std::max(1, std::atoi(v));
  return 1;
}

}  // namespace

int launcher_rank() {
  // Open MPI, MPICH/Hydra and PMIx launchers export the rank before the program starts.
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
    if (const char* v = std::getenv(name)) return std::atoi(v);
  return 0;
}

SweepProcesses::SweepProcesses() {
  if (launcher_size() <= 1) return;
#ifdef CHLADNI_WITH_MPI
  int provided = 0;
  // Worker threads solve points, but only the main thread calls MPI.
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  mpi_ = true;
  if (provided < MPI_THREAD_FUNNELED)
    throw std::runtime_error("the MPI library does not support threads (MPI_THREAD_FUNNELED)");
  MPI_Comm_rank(MPI_COMM_WORLD, &group_.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &group_.size);
  group_.sum_all = [](long long v) {
    long long total = 0;
    MPI_Allreduce(&v, &total, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    return total;
  };
#else
  throw std::runtime_error(
      "this chladni was built without MPI, so `mpirun -np N chladni sweep` would compute every "
      "point N times; run it without mpirun, or rebuild with MPI (libopenmpi-dev)");
#endif
}

SweepProcesses::~SweepProcesses() {
#ifdef CHLADNI_WITH_MPI
  int finalized = 0;
  if (mpi_ && (MPI_Finalized(&finalized), !finalized)) MPI_Finalize();
#endif
}

void SweepProcesses::abort(int code) {
#ifdef CHLADNI_WITH_MPI
  if (mpi_) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

}  // namespace chladni::cli
